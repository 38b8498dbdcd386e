// SPDX-License-Identifier: GPL-3.0-or-later
// Each crane's hoist as a drive of its own (issue 23): the simulator serves them on units 3 and
// 4 with the crane's ropes following their actual positions.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <regex>
#include <thread>

#include "modbus_probe.hpp"
#include "process.hpp"

namespace dualcrane::drivers {
namespace {

constexpr int kEventuallyMsHoists = 15000;

// Polls `pred` every 20 ms until it holds or `limit_ms` of wall clock pass (a condition, not a
// timing: a slow machine only takes longer).
template <class Pred>
bool eventually(Pred pred, int limit_ms = kEventuallyMsHoists) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(limit_ms);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace

// A client that enables unit 3 (crane 1's hoist) and moves it 1 m changes the rope length the
// trolleys' units report at register 22, through the mapping (rope = -position + 12).
TEST(HoistDrives, DrivesimsHoistUnitsMoveTheSimulatedCranesRopes) {
#ifndef DUALCRANE_DRIVESIM
  GTEST_SKIP() << "dualcrane-drivesim is not built";
#else
  test::Child sim({DUALCRANE_DRIVESIM, "--listen", "127.0.0.1:0", "--hoists", "--hoist-direction",
                   "-1", "--hoist-offset", "12", "--hoist-max-speed", "0.5"});
  ASSERT_TRUE(sim.started());
  ASSERT_TRUE(sim.wait_for_err("hoists 3 and 4", kEventuallyMsHoists)) << sim.err();
  const std::string err = sim.err();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("Modbus TCP on 127\\.0\\.0\\.1:(\\d+)")));
  test::ModbusProbe probe(std::stoi(m[1]));
  ASSERT_TRUE(probe.ok());
  // The paper's 10 m ropes: both hoists stand at 12 - 10 = 2 m.
  for (const std::uint8_t unit : {std::uint8_t{3}, std::uint8_t{4}}) {
    const auto d = probe.read(unit);
    ASSERT_TRUE(d.ok) << "unit " << int(unit);
    EXPECT_NEAR(d.x_m, 2.0, 1e-6);
  }
  ASSERT_TRUE(eventually([&] {
    const auto l = probe.read_s32(1, 22);
    return l && std::fabs(*l - 10.0) < 1e-6;
  })) << sim.err();
  // Enable (the drive holds where it stands), then target 3 m (3,000,000 um = 0x002D'C6C0, the
  // low word first: 2 m is 0x001E'8480): rope 1 goes to 9 m, rope 2 stays.
  for (const int cw : {0x06, 0x07, 0x0F})
    ASSERT_EQ(probe.write_register(3, 0, static_cast<std::uint16_t>(cw)), 0);
  ASSERT_TRUE(eventually([&] { return probe.read(3).operation_enabled(); })) << sim.err();
  ASSERT_EQ(probe.write_register(3, 3, 0xC6C0), 0);
  ASSERT_EQ(probe.write_register(3, 2, 0x002D), 0);
  ASSERT_TRUE(eventually([&] {
    const auto l = probe.read_s32(1, 22);
    return l && std::fabs(*l - 9.0) < 1e-3;
  })) << "rope 1 reads "
      << probe.read_s32(1, 22).value_or(NAN) << "\n"
      << sim.err();
  EXPECT_NEAR(probe.read(3).x_m, 3.0, 1e-3);
  EXPECT_NEAR(probe.read_s32(2, 22).value_or(NAN), 10.0, 1e-6);
  // The unequal ropes tilt the payload (registers 14-15, theta3, urad).
  EXPECT_GT(std::fabs(probe.read_s32(1, 14).value_or(0)), 1e-3);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.finish(kEventuallyMsHoists).exit_code, 0);
#endif
}

// --hoists and --hoist-to (hoists someone else runs) are one rope twice.
TEST(HoistDrives, DrivesimRefusesHoistDrivesBesideHoistsSomeoneElseRuns) {
#ifndef DUALCRANE_DRIVESIM
  GTEST_SKIP() << "dualcrane-drivesim is not built";
#else
  const auto r = test::run_process(
      {DUALCRANE_DRIVESIM, "--listen", "127.0.0.1:0", "--hoists", "--hoist-to", "8", "9"},
      kEventuallyMsHoists);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("two answers to one rope"), std::string::npos) << r.err;
#endif
}

}  // namespace dualcrane::drivers
