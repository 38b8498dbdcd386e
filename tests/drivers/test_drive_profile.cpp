// SPDX-License-Identifier: GPL-3.0-or-later
// The drive profiles' tables against the words their vendors' documents give (docs/drives.md),
// and the tables read both ways: the master's encoding and the simulator's decoding agree for
// every command and state of every profile.
#include <gtest/gtest.h>

#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/drive_profile.hpp"

namespace dualcrane::drivers {
namespace {

using C = DriveCommand;
using cia402::State;

constexpr C kAllCommands[] = {C::Shutdown,  C::SwitchOn,       C::EnableOperation,
                              C::QuickStop, C::DisableVoltage, C::FaultReset};
constexpr State kStates[] = {State::NotReadyToSwitchOn,  State::SwitchOnDisabled,
                             State::ReadyToSwitchOn,     State::SwitchedOn,
                             State::OperationEnabled,    State::QuickStopActive,
                             State::FaultReactionActive, State::Fault};

TEST(DriveProfile, WordsAreTheDocumentedOnes) {
  const auto& csp = profile(ProfileId::Cia402Csp);
  EXPECT_EQ(csp.word(C::Shutdown), 0x0006);
  EXPECT_EQ(csp.word(C::SwitchOn), 0x0007);
  EXPECT_EQ(csp.word(C::EnableOperation), 0x000F);
  EXPECT_EQ(csp.word(C::QuickStop), 0x0002);
  EXPECT_EQ(csp.word(C::FaultReset), 0x0080);
  // ABB Drives: 0x0476 -> 0x0477 -> 0x047F with REMOTE_CMD (bit 10) and the ramp bits set; OFF3
  // from operation is bit 2 cleared.
  const auto& abb = profile(ProfileId::AbbDrives);
  EXPECT_EQ(abb.word(C::Shutdown), 0x0476);
  EXPECT_EQ(abb.word(C::SwitchOn), 0x0477);
  EXPECT_EQ(abb.word(C::EnableOperation), 0x047F);
  EXPECT_EQ(abb.word(C::QuickStop), 0x047B);
  EXPECT_TRUE(abb.word(C::FaultReset) & 0x0080);
  // PROFIdrive telegram 1: 0x047E (OFF1) then 0x047F.
  const auto& tel1 = profile(ProfileId::ProfidriveTel1);
  EXPECT_EQ(tel1.word(C::Shutdown), 0x047E);
  EXPECT_EQ(tel1.word(C::EnableOperation), 0x047F);
  EXPECT_EQ(abb.full_scale_counts, 20000);
  EXPECT_EQ(tel1.full_scale_counts, 0x4000);
  EXPECT_EQ(abb.default_map().status_word.address, 3);     // holding register 400004
  EXPECT_EQ(tel1.default_map().control_word.address, 99);  // 40100
  EXPECT_EQ(tel1.default_map().status_word.address, 109);  // 40110
}

TEST(DriveProfile, MasterAndSimulatorReadTheTablesAlike) {
  for (const DriveProfile& p : all_profiles()) {
    SCOPED_TRACE(p.key);
    for (C c : kAllCommands) {
      ASSERT_TRUE(p.command_of(p.word(c)));
      EXPECT_EQ(*p.command_of(p.word(c)), c);
    }
    for (State s : kStates) {
      EXPECT_EQ(p.state(p.status_word(s, true)), s);
      EXPECT_TRUE(p.remote(p.status_word(s, true)));
      EXPECT_FALSE(p.remote(p.status_word(s, false)));
      EXPECT_EQ(p.state(p.status_word(s, false)), s);
    }
    EXPECT_EQ(find_profile(p.key), &p);
    EXPECT_EQ(p.reference == Reference::Speed, p.id != ProfileId::Cia402Csp);
  }
  EXPECT_EQ(find_profile("acs880"), nullptr);
}

TEST(DriveProfile, AbbAndProfidriveIgnoreWordsWithoutTheirMasterBit) {
  for (ProfileId id : {ProfileId::AbbDrives, ProfileId::ProfidriveTel1}) {
    const auto& p = profile(id);
    EXPECT_FALSE(p.command_of(0x000F)) << p.key << ": a CiA 402 word lacks bit 10";
    EXPECT_FALSE(p.reference_enabled(0x040F)) << p.key << ": ramp bits 4-6 clear";
    EXPECT_TRUE(p.reference_enabled(p.word(C::EnableOperation)));
  }
  EXPECT_TRUE(profile(ProfileId::Cia402Pv).command_of(0x000F));
}

TEST(DriveProfile, DescribesTheBitsInTheProfilesNames) {
  const auto& abb = profile(ProfileId::AbbDrives);
  const std::string s = abb.describe_status(abb.status_word(State::OperationEnabled, true));
  EXPECT_NE(s.find("Operation enabled"), std::string::npos) << s;
  EXPECT_NE(s.find("RDY_REF"), std::string::npos) << s;
  EXPECT_NE(s.find("REMOTE"), std::string::npos) << s;
  EXPECT_NE(abb.describe_control(0x047F).find("REMOTE_CMD"), std::string::npos);
}

// The simulated converter walks the same state machine on each profile's own words, and an OFF3
// ends as each profile says: ABB and PROFIdrive in switch-on inhibited once stopped, CiA 402
// (option code 6) in quick stop active.
TEST(DriveProfile, SimulatedDriveFollowsEachProfilesWords) {
  for (const DriveProfile& p : all_profiles()) {
    SCOPED_TRACE(p.key);
    DriveModel m({}, p.default_map(), p.id);
    double t = 0;
    for (C c : {C::Shutdown, C::SwitchOn, C::EnableOperation})
      m.write_control(t += 0.01, p.word(c));
    EXPECT_EQ(m.status(t).state, State::OperationEnabled);
    EXPECT_EQ(p.state(m.status(t).status_word), State::OperationEnabled);
    m.write_setpoint(t, 0.0, 0.5);
    m.advance(t += 1.0);
    if (p.reference == Reference::Speed) {
      EXPECT_GT(m.status(t).velocity_m_s, 0.4);
    }
    m.write_control(t, p.word(C::QuickStop));
    m.advance(t += 2.0);
    EXPECT_NEAR(m.status(t).velocity_m_s, 0.0, 1e-9);
    EXPECT_EQ(m.status(t).state,
              p.quick_stop_ends_inhibited ? State::SwitchOnDisabled : State::QuickStopActive);
    m.write_control(t += 0.01, p.word(C::DisableVoltage));
    EXPECT_EQ(m.status(t).state, State::SwitchOnDisabled);
    m.set_local_control(true);
    EXPECT_FALSE(p.remote(m.status(t).status_word));
    m.write_control(t += 0.01, p.word(C::Shutdown));
    EXPECT_EQ(m.status(t).state, State::SwitchOnDisabled) << "under local control";
    m.set_local_control(false);
    m.write_control(t += 0.01, p.word(C::Shutdown));
    EXPECT_EQ(m.status(t).state, State::ReadyToSwitchOn) << "handed back";
  }
}

}  // namespace
}  // namespace dualcrane::drivers
