// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/drive_profile.hpp"

namespace cia = dualcrane::drivers::cia402;
using cia::State;

TEST(Cia402, DecodesTheIssueMasks) {
  // mask 0x6F = 0x27 operation enabled, mask 0x4F = 0x08 fault, mask 0x6F = 0x07 quick stop.
  EXPECT_EQ(cia::decode(0x0627), State::OperationEnabled);
  EXPECT_EQ(cia::decode(0x0237), State::OperationEnabled);  // voltage + remote bits ignored
  EXPECT_EQ(cia::decode(0x0008), State::Fault);
  EXPECT_EQ(cia::decode(0x0218), State::Fault);
  EXPECT_EQ(cia::decode(0x0007), State::QuickStopActive);
  EXPECT_EQ(cia::decode(0x0017), State::QuickStopActive);
  EXPECT_EQ(cia::decode(0x0040), State::SwitchOnDisabled);
  EXPECT_EQ(cia::decode(0x0021), State::ReadyToSwitchOn);
  EXPECT_EQ(cia::decode(0x0023), State::SwitchedOn);
  EXPECT_EQ(cia::decode(0x000F), State::FaultReactionActive);
  EXPECT_EQ(cia::decode(0x0000), State::NotReadyToSwitchOn);
}

TEST(Cia402, EncodeDecodeRoundTrip) {
  for (State s : {State::NotReadyToSwitchOn, State::SwitchOnDisabled, State::ReadyToSwitchOn,
                  State::SwitchedOn, State::OperationEnabled, State::QuickStopActive,
                  State::FaultReactionActive, State::Fault}) {
    // The words a CiA 402 drive reports are its profile's (drive_profile.cpp).
    const auto word =
        dualcrane::drivers::profile(dualcrane::drivers::ProfileId::Cia402Csp).status_word(s, true);
    EXPECT_EQ(cia::decode(word), s) << cia::to_string(s);
  }
}

TEST(Cia402, QuickStopIsNotOperationEnabled) {
  // The quick-stop bit (5) is what separates the two: 0x27 vs 0x07 under mask 0x6F.
  EXPECT_NE(cia::decode(0x0007), cia::decode(0x0027));
}

TEST(Cia402, WordsForOperators) {
  EXPECT_EQ(cia::describe_status(0x0627), "0x0627 Operation enabled");
  EXPECT_STREQ(cia::to_string(State::QuickStopActive), "quick_stop_active");
  EXPECT_EQ(cia::fault_code_name(0x2310), "0x2310 Continuous over-current");
  EXPECT_EQ(cia::fault_code_name(0), "No fault");
  EXPECT_EQ(cia::fault_code_name(0xFF12), "0xFF12 Manufacturer-specific fault");
  EXPECT_EQ(cia::fault_code_name(0x1234), "0x1234 Unknown fault");
}
