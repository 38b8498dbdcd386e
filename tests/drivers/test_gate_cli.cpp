// SPDX-License-Identifier: GPL-3.0-or-later
// Black-box, the motion gate end to end (docs/motion_gate.md): the CLI's dry run and runs meet
// the same slack-rope check as the studio's Start, and a second console or client cannot harm
// a pair that moves under `dualcrane run` against dualcrane-drivesim.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_suite.hpp"
#include "modbus_probe.hpp"

using namespace dualcrane::drivers::test;
using nlohmann::json;
using namespace std::chrono_literals;

namespace {

json dry_run(const std::vector<std::string>& extra, int* code) {
  std::vector<std::string> v = {kCli,
                                "run",
                                kPresets + "/paper-simulation.json",
                                "--drives",
                                kDrives + "/sim.json",
                                "--dry-run",
                                "--json",
                                "--set",
                                "crane.rope_length=15"};
  v.insert(v.end(), extra.begin(), extra.end());
  const auto r = run_process(v, 60000);
  *code = r.exit_code;
  try {
    return json::parse(r.out);
  } catch (const std::exception&) {
    ADD_FAILURE() << r.out << r.err;
    return json::object();
  }
}

bool has_kind(const json& j, const std::string& kind) {
  if (!j.contains("violations")) return false;
  for (const auto& v : j["violations"])
    if (v.value("kind", "") == kind) return true;
  return false;
}

// The studio's Start refused this case ("predicted slack rope ... -0.377 kN"); the CLI ran it,
// with or without --to. Now every plan meets the same check.
TEST(GateCli, TheDryRunRefusesASlackRopeWithAndWithoutATarget) {
  int code = 0;
  const json plain = dry_run({"--set", "shaper.type=unshaped"}, &code);
  EXPECT_EQ(code, 2);
  EXPECT_FALSE(plain.value("plan_ok", true));
  EXPECT_TRUE(has_kind(plain, "slack_rope")) << plain.dump(2);
  const json to = dry_run({"--set", "shaper.type=unshaped", "--to", "10"}, &code);
  EXPECT_EQ(code, 2);
  EXPECT_TRUE(has_kind(to, "slack_rope")) << to.dump(2);
  // Shaped (the preset's ZVD), the same ropes stay taut.
  const json shaped = dry_run({}, &code);
  EXPECT_EQ(code, 0) << shaped.dump(2);
  EXPECT_TRUE(shaped.value("plan_ok", false));
}

// drivesim, a ~8 s move of the experiment preset (3 m at 0.5 m/s) and a drives file with margins
// for a loaded machine (outcomes are tested here, not timing).
class MovingPair {
 public:
  MovingPair() : sim(start_drivesim()) {
    drivesim_drives_file(drives, sim_port(sim.log()), [](json& d) {
      outcome_margins(d);
      both_travel(d, -1, 10);
    });
    trapezoid_config(config, "paper-experiment.json", 3.0, 0.5, 0.5);
  }
  ~MovingPair() {
    for (const auto& f : {drives, config}) ::unlink(f.c_str());
  }
  // `dualcrane run` of the move, started once, and a Modbus client of the test's own.
  Child& run() {
    if (!run_)
      run_ = std::make_unique<Child>(
          std::vector<std::string>{kCli, "run", config, "--drives", drives, "--json"});
    return *run_;
  }
  ModbusProbe& probe() {
    if (!probe_) probe_ = std::make_unique<ModbusProbe>(sim_port(sim.log()));
    return *probe_;
  }
  // Starts the run, then waits until both drives are enabled and trolley 1 moves: the move is
  // under way.
  bool start_moving() {
    run();
    const auto end = std::chrono::steady_clock::now() + 20s;
    while (probe().ok() && std::chrono::steady_clock::now() < end) {
      const auto a = probe().read(1), b = probe().read(2);
      if (a.ok && b.ok && a.operation_enabled() && b.operation_enabled() &&
          std::fabs(a.v_m_s) > 0.1)
        return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
  Background sim;
  std::string drives = temp_path("gate", "drives.json"), config = temp_path("gate", "config.json");

 private:
  std::unique_ptr<Child> run_;
  std::unique_ptr<ModbusProbe> probe_;
};

// `dualcrane reset` from a second console during a move used to write 0x00 to both drives
// (both "switch on disabled" at 0.88 m/s, the run ended drive_state_lost).
TEST(GateCli, AResetFromASecondConsoleDuringAMoveIsRefusedAndTheMoveCompletes) {
  MovingPair m;
  ASSERT_TRUE(m.sim.ok()) << m.sim.log();
  ASSERT_TRUE(m.start_moving());
  Child& run = m.run();
  ModbusProbe& probe = m.probe();
  const auto reset = run_process({kCli, "reset", "--drives", m.drives, "--json"}, 30000);
  EXPECT_NE(reset.exit_code, 0) << reset.out << reset.err;
  EXPECT_NE(reset.out.find("nothing was written"), std::string::npos) << reset.out << reset.err;
  EXPECT_TRUE(probe.read(1).operation_enabled());
  EXPECT_TRUE(probe.read(2).operation_enabled());
  const auto r = run.finish(60000);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j.value("completed", false)) << j.dump(2);
}

// A second client switching off a drive's communication-loss watchdog during a run: noticed at
// once (the register is read back every cycle), both stop, foreign_master.
TEST(GateCli, AWatchdogSwitchedOffByAnotherClientStopsBoth) {
  MovingPair m;
  ASSERT_TRUE(m.sim.ok()) << m.sim.log();
  ASSERT_TRUE(m.start_moving());
  Child& run = m.run();
  ModbusProbe& probe = m.probe();
  ASSERT_EQ(probe.write_register(2, 11, 0), 0);
  const auto r = run.finish(60000);
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.value("stop_reason", ""), "foreign_master") << j.dump(2);
  for (const int unit : {1, 2}) {
    const auto d = probe.read(static_cast<std::uint8_t>(unit));
    EXPECT_LT(std::fabs(d.v_m_s), 0.002) << "drive " << unit;
    EXPECT_FALSE(d.operation_enabled()) << "drive " << unit;
  }
}

}  // namespace
