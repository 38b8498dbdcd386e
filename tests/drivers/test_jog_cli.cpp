// SPDX-License-Identifier: GPL-3.0-or-later
// Black-box: `dualcrane jog` on the built-in simulated drives (resources/drives/sim.json) with
// the config's crane behind them, and the hoists on dualcrane-drivesim --hoists; the script's
// bad rows are bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_suite.hpp"

using namespace dualcrane::drivers::test;
using nlohmann::json;

namespace {

class Script {
 public:
  Script(const std::string& name, const std::string& text)
      : path_(std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
              "/dualcrane-jog-" + std::to_string(::getpid()) + "-" + name) {
    std::ofstream(path_) << text;
  }
  ~Script() { ::unlink(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

json jog(const std::string& script, bool unshaped, int* exit_code) {
  std::vector<std::string> argv = {kCli,
                                   "jog",
                                   kPresets + "/paper-simulation.json",
                                   "--drives",
                                   kDrives + "/sim.json",
                                   "--script",
                                   script,
                                   "--json"};
  if (unshaped) argv.push_back("--unshaped");
  const auto r = run_process(argv, 50000);
  *exit_code = r.exit_code;
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out.empty() ? json::object() : json::parse(r.out);
}

// A press at 20 % for 2 s (0.6 m/s on sim.json's 3 m/s), released, the load watched 7 s.
TEST(JogCli, ShapedJogOnTheSimulatorLeavesLessSwingThanUnshaped) {
  const Script s("press.csv", "t_s,command\n0,0.2\n2,0\n9,0\n");
  int rc = 0;
  const json shaped = jog(s.path(), false, &rc);
  const json unshaped = jog(s.path(), true, &rc);
  for (const json* j : {&shaped, &unshaped}) {
    for (const char* k : {"completed", "stop_reason", "travel_m", "duration_s", "max_swing_deg",
                          "residual_swing_deg", "log"}) {
      EXPECT_TRUE(j->contains(k)) << k << " missing in " << j->dump();
    }
    EXPECT_TRUE(j->value("completed", false)) << j->dump();
    EXPECT_TRUE((*j)["stop_reason"].is_null());
    // 0.6 m/s for the 2 s press (the ramps' time in and out cancels): 1.2 m.
    EXPECT_NEAR(j->value("travel_m", 0.0), 1.2, 0.05) << j->dump();
    EXPECT_GE(j->value("duration_s", 0.0), 9.0);
  }
  EXPECT_EQ(shaped.value("shaper", std::string()), "zvd");
  EXPECT_EQ(unshaped.value("shaper", std::string()), "unshaped");
  const double res_s = shaped.value("residual_swing_deg", NAN);
  const double res_u = unshaped.value("residual_swing_deg", NAN);
  RecordProperty("residual_shaped_deg", std::to_string(res_s));
  RecordProperty("residual_unshaped_deg", std::to_string(res_u));
  EXPECT_GT(res_u, 0.2) << unshaped.dump();
  // Real time on a shared machine: the strict figure is the simulated-time test's (Jog.*).
  EXPECT_LT(res_s, 0.3 * res_u) << shaped.dump();
}

TEST(JogCli, BadScriptRowsAreBadInputNamingLineFieldAndRange) {
  struct Case {
    const char* text;
    const char* expect;
  };
  for (const Case& c :
       {Case{"t_s,command\n0,0.5\n1,1.5\n",
             ":3: command = 1.5 is out of range (allowed: -1 <= command <= 1)"},
        Case{"0,0.5\n2,0\n1,0\n", ":3: t_s = 1"}, Case{"0,abc\n", ":1: command = \"abc\""},
        Case{"0,0.5,1\n", ":1: expected two fields"}, Case{"0,0\n5,0\n", "no row commands a jog"},
        // A command on the last row would be held for no time: the script must release it.
        Case{"0,1\n", ":1: command = 1 on the last row, which ends the script (allowed: 0"},
        Case{"0,0\n5,1\n", ":2: command = 1 on the last row"},
        // The hoist columns: the same checks, each naming its column.
        Case{"0,0,abc,0\n1,0,0,0\n", ":1: hoist1 = \"abc\" is out of range (allowed: a finite"},
        Case{"0,0,0.5,0\n1,0,0,-1.5\n", ":2: hoist2 = -1.5 is out of range (allowed: -1 <= hoist2"},
        Case{"0,0,0.5\n", ":1: expected two fields t_s,command or four t_s,command,hoist1,hoist2"},
        Case{"0,0,0,0\n1,0,0,0\n", "no row commands a jog"},
        Case{"0,0,0,0.5\n", ":1: hoist2 = 0.5 on the last row, which ends the script"},
        // A hoist command is a jog (not "no row commands a jog"), but sim.json has no hoists.
        Case{"t_s,command,hoist1,hoist2\n0,0\n0.5,0,0.5,0\n1,0,0,0\n",
             ":3: hoist1,hoist2 = 0.5,0: hoist commands, but the drives file"}}) {
    const Script s("bad.csv", c.text);
    const auto r = run_process({kCli, "jog", kPresets + "/paper-simulation.json", "--drives",
                                kDrives + "/sim.json", "--script", s.path()},
                               20000);
    EXPECT_EQ(r.exit_code, 2) << c.text << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("connecting"), std::string::npos) << "checked before connecting";
  }
}

// A megabyte line is named by its start, not echoed whole.
TEST(JogCli, ABadLongLineIsEchoedShort) {
  for (const std::string& text :
       {"0," + std::string(1000000, '7') + "x\n", std::string(1000000, 'a') + "\n"}) {
    const Script s("long.csv", text);
    const auto r = run_process({kCli, "jog", kPresets + "/paper-simulation.json", "--drives",
                                kDrives + "/sim.json", "--script", s.path()},
                               20000);
    EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
    EXPECT_LT(r.err.size(), 400u) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find(":1: "), std::string::npos) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find("…"), std::string::npos) << r.err.substr(0, 300);
  }
}

// A press shorter than the player's 50 ms heartbeat is still a press: the run starts, the
// release follows, and the jog ends completed instead of waiting forever for a first jog.
TEST(JogCli, APressShorterThanTheHeartbeatStillJogsAndEnds) {
  const Script s("short-press.csv", "0,0\n0.5,0.3\n0.502,0\n2,0\n");
  int rc = 0;
  const json j = jog(s.path(), false, &rc);
  EXPECT_TRUE(j.value("completed", false)) << j.dump();
  EXPECT_GT(j.value("travel_m", 0.0), 0.0) << j.dump();
}

// A run log row's cells: the events column is quoted and has commas of its own.
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (const char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += ch;
    }
  }
  return cells;
}

// The run log's column `name`: its first value, its value at t_s = `mid` (the last row up to
// then) and its last, over the rows that have it.
struct LogColumn {
  double first = NAN, mid = NAN, last = NAN;
};
LogColumn log_column(const std::string& path, const std::string& name, double mid) {
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  const std::vector<std::string> names = csv_cells(header);
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name << " in " << header;
  const auto k = static_cast<std::size_t>(it - names.begin());
  LogColumn c;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    if (k >= cells.size() || cells[k].empty()) continue;
    const double v = std::stod(cells[k]);
    if (std::isnan(c.first)) c.first = v;
    if (std::stod(cells[0]) <= mid) c.mid = v;
    c.last = v;
  }
  return c;
}

// Issue 23: the script's hoist columns on dualcrane-drivesim --hoists (drivesim-hoists.json:
// each hoist's jog speed its max_speed_m_s 0.5 m/s, 0.5 m/s^2). Both hooks raised at 0.5 for
// 1 s: 0.25 m/s, reached in 0.5 s, and a linear ramp's time in and out cancel, so each rope
// shortens by 0.25 m, at rest 0.5 s after the release. The press lasts 1 s to within the CLI's
// 50 ms repetition and the 20 ms cycle (a late release on a loaded machine: some more), so
// +-0.03 m (120 ms at 0.25 m/s). Then crane 1's hook alone the same way: its rope 0.25 m
// shorter again, crane 2's unchanged. One run (each costs the CLI's swing period of watching
// before it moves), unshaped: the ZVD's 4 s on these 10 m ropes would dominate the test's time
// (the shaped one-hook jog is HoistJog's, in simulated time). The first row jogs the trolleys
// too (0.1 of 3 m/s, reached in 0.15 s at 2 m/s^2): 0.3 m, +-0.04 m on the same timing.
TEST(JogCli, TheScriptsHoistColumnsJogTheSimulatorsHoists) {
  Background sim({kSim, "--listen", "127.0.0.1:0", "--quiet", "--hoists"}, "unit ids 1 and 2",
                 5000);
  ASSERT_TRUE(sim.ok()) << sim.log();
  const int port = sim_port(sim.log());
  ASSERT_GT(port, 0) << sim.log();
  const std::string drives = drivesim_drives_file(
      temp_path("jog", "hoists.json"), port, [](json& d) { outcome_margins(d); },
      "drivesim-hoists.json");
  const std::string log = temp_path("jog", "hoist-log.csv");
  const Script s(
      "hoist-script.csv",
      "t_s,command,hoist1,hoist2\n0,0.1,0.5,0.5\n1,0,0,0\n2,0,0.5,0\n3,0,0,0\n4,0,0,0\n");
  const auto r = run_process({kCli, "jog", kPresets + "/tandem-hoisting.json", "--drives", drives,
                              "--script", s.path(), "--log", log, "--unshaped", "--json"},
                             30000);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const json j = json::parse(r.out.empty() ? "{}" : r.out);
  EXPECT_TRUE(j.value("completed", false)) << r.out;
  EXPECT_NEAR(j.value("travel_m", NAN), 0.3, 0.04) << r.out;
  // At rest between the presses: 1.5 s after the start, before the second at 2 s.
  const double between = 1.8;
  const LogColumn l1 = log_column(log, "l1_meas_m", between);
  const LogColumn l2 = log_column(log, "l2_meas_m", between);
  EXPECT_NEAR(l1.first - l1.mid, 0.25, 0.03) << "both hooks raised";
  EXPECT_NEAR(l2.first - l2.mid, 0.25, 0.03) << "both hooks raised";
  EXPECT_NEAR(l1.mid - l1.last, 0.25, 0.03) << "crane 1's hook raised alone";
  EXPECT_NEAR(l2.mid - l2.last, 0.0, 0.001) << "crane 2's hook not jogged";
  EXPECT_EQ(sim.stop(SIGTERM), 0);
  ::unlink(drives.c_str());
  ::unlink(log.c_str());
}

}  // namespace
