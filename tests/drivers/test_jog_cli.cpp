// SPDX-License-Identifier: GPL-3.0-or-later
// Black-box: `dualcrane jog` on the built-in simulated drives (resources/drives/sim.json) with
// the config's crane behind them; the script's bad rows are bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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
        Case{"0,0\n5,1\n", ":2: command = 1 on the last row"}}) {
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

}  // namespace
