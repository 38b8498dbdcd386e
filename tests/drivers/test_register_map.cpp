// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "dualcrane/drivers/register_map.hpp"

using dualcrane::drivers::cover_blocks;
using dualcrane::drivers::RegisterField;
using dualcrane::drivers::RegisterMap;
using dualcrane::drivers::WordOrder;

TEST(RegisterMap, DefaultMapIsTheIssueTable) {
  const RegisterMap m;
  EXPECT_EQ(m.control_word.address, 0);
  EXPECT_EQ(m.status_word.address, 1);
  EXPECT_EQ(m.target_position->address, 2);
  EXPECT_EQ(m.target_position->width, 32u);
  EXPECT_TRUE(m.target_position->is_signed);
  EXPECT_EQ(m.target_velocity.address, 4);
  EXPECT_EQ(m.actual_position->address, 6);
  EXPECT_EQ(m.actual_velocity.address, 8);
  EXPECT_EQ(m.fault_code->address, 10);
  ASSERT_TRUE(m.comm_timeout);
  EXPECT_EQ(m.comm_timeout->address, 11);
  EXPECT_EQ(m.end_address(), 12);
  EXPECT_TRUE(m.problems().empty());
}

TEST(RegisterMap, Int32HighWordFirstInMicrometres) {
  const RegisterField f{2, 32, true, WordOrder::HighFirst, 1e-6};
  // 12.345678 m = 12345678 um = 0x00BC614E.
  EXPECT_EQ(f.encode(12.345678), (std::vector<std::uint16_t>{0x00BC, 0x614E}));
  const std::uint16_t regs[] = {0x00BC, 0x614E};
  EXPECT_DOUBLE_EQ(f.decode(regs), 12.345678);
  // -1 um is 0xFFFFFFFF.
  EXPECT_EQ(f.encode(-1e-6), (std::vector<std::uint16_t>{0xFFFF, 0xFFFF}));
  const std::uint16_t neg[] = {0xFFFF, 0xFFFE};
  EXPECT_EQ(f.decode_raw(neg), -2);
}

TEST(RegisterMap, LowWordFirstAndUnsigned) {
  const RegisterField f{0, 32, false, WordOrder::LowFirst, 1.0};
  EXPECT_EQ(f.encode_raw(0x12345678), (std::vector<std::uint16_t>{0x5678, 0x1234}));
  const std::uint16_t regs[] = {0x5678, 0x1234};
  EXPECT_EQ(f.decode_raw(regs), 0x12345678);
  const RegisterField s16{0, 16, true, WordOrder::HighFirst, 0.5};
  const std::uint16_t r16[] = {0xFFFE};
  EXPECT_DOUBLE_EQ(s16.decode(r16), -1.0);
}

TEST(RegisterMap, OutOfRangeIsAnErrorNotAWrap) {
  const RegisterField f{2, 32, true, WordOrder::HighFirst, 1e-6};
  try {
    (void)f.encode(3000.0, "target position");  // 3e9 um > int32
    FAIL() << "expected out_of_range";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("target position"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("signed 32-bit"), std::string::npos) << e.what();
  }
  const RegisterField u16{0, 16, false, WordOrder::HighFirst, 1.0};
  EXPECT_THROW((void)u16.encode(-1.0), std::out_of_range);
  EXPECT_THROW((void)u16.encode(65536.0), std::out_of_range);
}

TEST(RegisterMap, OverlapsAreReported) {
  RegisterMap m;
  m.target_velocity.address = 3;  // overlaps target_position 2-3
  const auto p = m.problems("drives[0].registers");
  ASSERT_FALSE(p.empty());
  // The field named is the one that moved onto another's registers.
  EXPECT_EQ(p.front().field, "drives[0].registers.target_velocity.address");
  EXPECT_EQ(p.front().value, 3);
  EXPECT_NE(p.front().message.find("target_position"), std::string::npos) << p.front().message;
  EXPECT_NE(p.front().message.find("target_velocity"), std::string::npos) << p.front().message;
}

namespace {

// One request of a block read: `count` registers from `address`.
void expect_block(const dualcrane::drivers::RegisterBlock& b, int address, int count) {
  EXPECT_EQ(b.address, address);
  EXPECT_EQ(b.count, count);
}

}  // namespace

TEST(RegisterMap, CoverBlocksMergesOnlyTouchingFields) {
  const RegisterMap m;
  // Status 1, positions 6-9, fault 10: two blocks, because register 2-5 are not part of it.
  const auto b =
      cover_blocks({m.status_word, *m.fault_code, *m.actual_position, m.actual_velocity});
  ASSERT_EQ(b.size(), 2u);
  expect_block(b[0], 1, 1);
  expect_block(b[1], 6, 5);
  // The cyclic read bridges 2-5 because they are mapped, and takes the watchdog register (11)
  // and the control word (0) along: one request for 0..11.
  const auto f = m.feedback_blocks();
  ASSERT_EQ(f.size(), 1u);
  expect_block(f[0], 0, 12);
  RegisterMap sparse;
  sparse.target_position->address = 20;
  sparse.target_velocity.address = 22;
  // Now 2-5 are unmapped: reading them would earn exception 02, so two reads; the control word
  // still joins the status word's.
  const auto s2 = sparse.feedback_blocks();
  ASSERT_EQ(s2.size(), 2u);
  expect_block(s2[0], 0, 2);
  // A control word far from every block is not read back: never a request of its own.
  RegisterMap far;
  far.control_word.address = 40;
  const auto f3 = far.feedback_blocks();
  ASSERT_EQ(f3.size(), 1u);
  expect_block(f3[0], 1, 11);
  const auto w = cover_blocks({*m.target_position, m.target_velocity});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].count, 4);
}
