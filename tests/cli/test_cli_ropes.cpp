// SPDX-License-Identifier: GPL-3.0-or-later
// Each crane with its own rope through the CLI (issue 23): period and simulate on unequal ropes,
// the refused double statement, and the paper's presets printing what they printed before.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

using clitest::preset;
using clitest::run_cli;
using nlohmann::json;

namespace {

// The paper-simulation preset with `ropes` in place of its "rope_length": 10.
std::string preset_with_ropes(const std::string& ropes, const std::string& name) {
  std::string text = clitest::read_file(preset("paper-simulation.json"));
  const std::string one = "\"rope_length\": 10";
  text.replace(text.find(one), one.size(), ropes);
  const std::string path = clitest::temp_path(name);
  clitest::write_file(path, text);
  return path;
}

json json_of(const clitest::Run& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

// Exact: what the CLI printed for the preset before each crane had its own rope (commit
// 29e03ab); JSON numbers are printed to round-trip, so equal text is equal bits.
void expect_exact(const json& j, const std::map<std::string, double>& before) {
  for (const auto& [key, value] : before) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j[key].get<double>(), value) << key;
  }
}

}  // namespace

TEST(CliRopes, PeriodGivesTheTiltedRest) {
  const std::string path = preset_with_ropes("\"rope_lengths\": [10, 9]", "ropes.json");
  const json j = json_of(run_cli({"period", path, "--json"}));
  // The independent reference for l1 = 10 m, l2 = 9 m, D = 6 m.
  EXPECT_NEAR(j["theta1_eq_deg"].get<double>(), 17.03, 0.005);
  EXPECT_NEAR(j["theta2_eq_deg"].get<double>(), -7.50, 0.005);
  EXPECT_NEAR(j["theta3_eq_deg"].get<double>(), -18.61, 0.005);
  // Shorter ropes on average swing faster than the equal 10 m ropes (4.038 s).
  const double lin = j["linearized_s"].get<double>();
  EXPECT_GT(lin, 3.0);
  EXPECT_LT(lin, 4.038);
  EXPECT_NE(j["formula16_note"].get<std::string>().find("equal ropes"), std::string::npos);
}

TEST(CliRopes, SimulateRunsUnequalRopes) {
  const std::string path = preset_with_ropes("\"rope_lengths\": [10, 9]", "ropes_sim.json");
  const json j = json_of(run_cli({"simulate", path, "--json"}));
  EXPECT_LE(j["constraint_residual_max"].get<double>(), 1e-12);
  EXPECT_NEAR(j["theta1_eq_deg"].get<double>(), 17.03, 0.005);
  EXPECT_GT(j["theta1_max_deg"].get<double>(), 0.5);  // the move swings the load
  EXPECT_EQ(j["slack_rope"].get<bool>(), false);
}

TEST(CliRopes, BothRopeKeysAreBadInput) {
  const std::string path =
      preset_with_ropes("\"rope_length\": 10, \"rope_lengths\": [10, 9]", "ropes_both.json");
  for (const char* cmd : {"period", "simulate"}) {
    const auto r = run_cli({cmd, path, "--json"});
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_TRUE(clitest::contains(r.err, "crane.rope_lengths")) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(CliRopes, PaperPresetsPrintWhatTheyPrintedBefore) {
  json j = json_of(run_cli({"period", preset("paper-simulation.json"), "--json"}));
  expect_exact(j, {{"formula16_s", 4.182960451551958},
                   {"linearized_s", 4.038068887356677},
                   {"single_pendulum_s", 6.346975625940523},
                   {"theta1_eq_deg", 11.536959032815489}});
  EXPECT_EQ(j["theta2_eq_deg"].get<double>(), -j["theta1_eq_deg"].get<double>());
  EXPECT_EQ(j["theta3_eq_deg"].get<double>(), 0.0);
  j = json_of(run_cli({"period", preset("paper-experiment.json"), "--json"}));
  expect_exact(j, {{"formula16_s", 1.5188336866602785},
                   {"linearized_s", 1.4784650507161325},
                   {"single_pendulum_s", 2.007089923154493},
                   {"theta1_eq_deg", 10.66113239770119}});
  expect_exact(json_of(run_cli({"simulate", preset("paper-simulation.json"), "--json"})),
               {{"constraint_residual_max", 3.552767888909125e-15},
                {"design_period_s", 4.038068887356677},
                {"move_end_s", 14.272266943464627},
                {"rope_tension_max_n", 5759.769458269549},
                {"rope_tension_min_n", 4227.5489080791285},
                {"theta1_eq_deg", 11.536959032815489},
                {"theta1_max_deg", 1.9057408813063363},
                {"theta1_res_deg", 0.006264211202784841},
                {"theta3_max_deg", 3.859985151726216},
                {"theta3_res_deg", 0.012528003335658577}});
  expect_exact(json_of(run_cli({"simulate", preset("paper-experiment.json"), "--json"})),
               {{"constraint_residual_max", 2.636779683484747e-16},
                {"design_period_s", 1.4784650507161325},
                {"move_end_s", 7.495034331303786},
                {"rope_tension_max_n", 8.146547816534094},
                {"rope_tension_min_n", 6.815007347643672},
                {"theta1_eq_deg", 10.66113239770119},
                {"theta1_max_deg", 1.7733166237986935},
                {"theta1_res_deg", 0.011073781422576765},
                {"theta3_max_deg", 2.5450942394536566},
                {"theta3_res_deg", 0.01575814901442866}});
}

// Hoisting during the move (issue 23): the preset's ropes 10 -> 6 m while the trolleys travel.
TEST(CliRopes, SimulateFollowsTheHoistsAndWritesTheRopesColumns) {
  const std::string csv = clitest::temp_path("hoisting.csv");
  const json j =
      json_of(run_cli({"simulate", preset("tandem-hoisting.json"), "--json", "--csv", csv}));
  const json& h = j["hoisting"];
  EXPECT_EQ(h["rope_lengths_to_m"][0].get<double>(), 6);
  EXPECT_EQ(h["rope_schedule"].get<std::string>(), "phase");
  EXPECT_GT(h["trim_simulations"].get<int>(), 0);
  // About the final rest, 19.47 deg at 6 m (11.54 deg at 10 m).
  EXPECT_NEAR(h["theta1_final_rest_deg"].get<double>(), 19.47, 0.01);
  EXPECT_LE(j["theta1_res_deg"].get<double>(), 0.05);
  const std::string text = clitest::read_file(csv);
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_NE(header.find(",l1_m,l2_m,l1_mps,l2_mps,l1_mps2,l2_mps2"), std::string::npos) << header;
  // The last row ends on the 6 m ropes at rest.
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_NE(last.find(",6,6,0,0,0,0"), std::string::npos) << last;
  // The same move with fixed-period shaping leaves several times more.
  const json fixed = json_of(run_cli({"simulate", preset("tandem-hoisting.json"), "--json", "--set",
                                      "shaper.rope_schedule=fixed"}));
  EXPECT_GT(fixed["theta1_res_deg"].get<double>(), 0.4);
}

TEST(CliRopes, ABadHoistIsRefusedWithItsField) {
  const clitest::Run r = run_cli(
      {"simulate", preset("tandem-hoisting.json"), "--set", "move.hoist.rope_lengths_to=[2,2]"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("move.hoist.rope_lengths_to"), std::string::npos) << r.err;
}

// The period along the hoist: the exact one of the ropes at each instant, from the starting
// ropes' to the final ropes' (the issue: 4.04 s at 10 m, 2.14 s at 6 m).
TEST(CliRopes, PeriodFollowsTheHoist) {
  const json j = json_of(run_cli({"period", preset("tandem-hoisting.json"), "--json"}));
  const json& curve = j["hoisting"]["curve"];
  ASSERT_GE(curve.size(), 20u);
  EXPECT_NEAR(curve.front()["linearized_s"].get<double>(), 4.04, 0.005);
  EXPECT_NEAR(curve.back()["linearized_s"].get<double>(), 2.14, 0.005);
  EXPECT_EQ(curve.back()["l1_m"].get<double>(), 6);
  for (std::size_t i = 1; i < curve.size(); ++i)
    EXPECT_LT(curve[i]["linearized_s"].get<double>(), curve[i - 1]["linearized_s"].get<double>());
}
