// SPDX-License-Identifier: GPL-3.0-or-later
// `run --settle` end to end against dualcrane-drivesim: a still load read through a noisy
// sensor fits a "swing" of noise; the settle refuses it (exit 2) and nothing moves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "cli_suite.hpp"
#include "modbus_probe.hpp"

using namespace dualcrane::drivers::test;
using nlohmann::json;

namespace {

// The drivesim drives file on `port`, with margins for a loaded machine (this test is about the
// outcome, not timing).
std::string drives_file(int port) {
  return drivesim_drives_file(temp_path("settle", "drives.json"), port, [](json& d) {
    outcome_margins(d);
    both_travel(d, -1, 10);
  });
}

// A still load, its angle read through 3 deg of noise (the case that was "settled" with an
// 82 mm move): refused before the drives are enabled, the message naming the fitted amplitude
// and the fit RMS; neither trolley moves.
TEST(SettleCli, AStillLoadBehindANoisySensorIsNotSettled) {
  Background sim = start_lab_drivesim({"--sensor-noise-deg", "3"});
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  const std::string drives = drives_file(port);
  ModbusProbe probe(port);
  ASSERT_TRUE(probe.ok());
  const auto before = std::vector{probe.read(1), probe.read(2)};
  const auto r = run_process(
      {kCli, "run", kPresets + "/paper-experiment.json", "--drives", drives, "--settle", "--json"},
      60000);
  const auto after = std::vector{probe.read(1), probe.read(2)};
  ::unlink(drives.c_str());
  std::cout << "[ settle cli ] " << r.err << "\n";
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("fitted swing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fit RMS"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("moving"), std::string::npos) << r.err;
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(before[i].ok && after[i].ok);
    EXPECT_FALSE(after[i].operation_enabled()) << "drive " << i + 1;
    EXPECT_NEAR(after[i].x_m, before[i].x_m, 1e-6) << "drive " << i + 1 << " moved";
    EXPECT_NEAR(after[i].target_m, before[i].target_m, 1e-6) << "drive " << i + 1;
  }
}

// A real swing (left by the drives' quick stop of a move cut by a drive fault) is settled, and
// the residual is promised no finer than the fit resolves it: "< X deg", X at least 3 standard
// errors of the fitted amplitude, not the model's 1e-6 deg.
TEST(SettleCli, ThePredictedResidualIsABoundOfTheFitsResolution) {
  Background sim = start_lab_drivesim({"--fault", "drive=2,at=3.0,code=0x2310"});
  ASSERT_TRUE(sim.ok()) << sim.log();
  const std::string drives = drives_file(sim_port(sim.log()));
  const std::string config =
      trapezoid_config(temp_path("settle", "move.json"), "paper-experiment.json", 3.0, 0.3, 0.5);
  const auto stopped = run_process({kCli, "run", config, "--drives", drives, "--json"}, 30000);
  const auto reset = run_process({kCli, "reset", "--drives", drives, "--json"}, 30000);
  const auto r =
      run_process({kCli, "run", config, "--drives", drives, "--settle", "--hold", "4"}, 60000);
  ::unlink(drives.c_str());
  ::unlink(config.c_str());
  ASSERT_EQ(stopped.exit_code, 3) << stopped.out << stopped.err;
  ASSERT_EQ(reset.exit_code, 0) << reset.err;
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::smatch m;
  const std::regex line(
      R"(measured swing ([0-9.]+) \+- ([0-9.e-]+) deg .*predicted residual < ([0-9.e-]+) deg)");
  ASSERT_TRUE(std::regex_search(r.out, m, line)) << r.out;
  const double measured = std::stod(m[1]), sigma = std::stod(m[2]), bound = std::stod(m[3]);
  std::smatch left;
  std::regex_search(r.out, left, std::regex(R"(residual ([0-9.e-]+) deg over)"));
  std::cout << "[ settle cli ] measured " << measured << " +- " << sigma << " deg, residual < "
            << bound << " deg predicted, " << (left.empty() ? "?" : left[1].str())
            << " deg measured over the hold\n";
  EXPECT_GT(measured, 1.0);
  EXPECT_GT(sigma, 0.0);
  EXPECT_GE(bound, 0.9 * 3 * sigma);  // 2 significant figures of each
  EXPECT_LT(bound, measured);
}

}  // namespace
