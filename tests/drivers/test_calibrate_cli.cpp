// SPDX-License-Identifier: GPL-3.0-or-later
// Commissioning against dualcrane-drivesim standing in for a crane that is not what the config
// says (rope 10.7 m where the config has 10 m, a damped swing, a noisy sensor): calibrate
// identifies the real plant, and its shaper leaves far less swing than the config's; a run's
// measured swing is what the model replays from the run's own record.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "cli_suite.hpp"

using namespace dualcrane::drivers::test;
using nlohmann::json;

namespace {

// The shipped drivesim file on this test's port, with margins for a loaded machine (outcomes
// are tested here, not timing).
std::string drives_file(int port) {
  return drivesim_drives_file(temp_path("calibrate-test", "drives.json"), port, outcome_margins);
}

// The paper's crane (the config believes 10 m) with a short, brisk move shaped by ZV, which
// a wrong period hurts most.
std::string short_zv_config() {
  return trapezoid_config(temp_path("calibrate-test", "config.json"), "paper-simulation.json", 2.0,
                          1.0, 1.0, [](json& c) { c["shaper"]["type"] = "zv"; });
}

// A fresh crane, hanging still: each run starts from rest (a load still swinging from the
// previous run would be measured as this one's swing).
Background mismatched_crane(const std::string& noise_deg, const std::string& damping) {
  return Background({kSim, "--listen", "127.0.0.1:0", "--quiet", "--set", "crane.rope_length=10.7",
                     "--swing-damping", damping, "--sensor-noise-deg", noise_deg, "--seed", "5"},
                    "unit ids 1 and 2", 5000);
}

double linearised_period(const std::string& config, const std::string& set) {
  const auto r = run_process({kCli, "period", config, "--set", set, "--json"}, 30000);
  return json::parse(r.out).at("linearized_s").get<double>();
}

json run_json(const std::string& config, const std::string& drives, const std::string& log) {
  const auto r = run_process(
      {kCli, "run", config, "--drives", drives, "--hold", "20", "--log", log, "--json"}, 120000);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return json::parse(r.out);
}

TEST(Calibrate, IdentifiesTheRealCraneAndItsShaperLeavesFarLessSwing) {
  const auto config = short_zv_config();
  // The config's own shaper on the real crane, measured by the swing sensors.
  json before;
  {
    Background sim = mismatched_crane("0.05", "0.01");
    ASSERT_TRUE(sim.ok()) << sim.log();
    before = run_json(config, drives_file(sim_port(sim.log())),
                      temp_path("calibrate-test", "before.csv"));
    EXPECT_EQ(sim.stop(SIGTERM), 0);
  }
  ASSERT_TRUE(before.at("residual_swing_deg").is_number()) << before.dump();
  const double residual_before = before.at("residual_swing_deg").get<double>();
  EXPECT_GT(residual_before, 0.2) << "the mismatch should leave a visible swing";

  Background sim = mismatched_crane("0.05", "0.01");
  ASSERT_TRUE(sim.ok()) << sim.log();
  const auto drives = drives_file(sim_port(sim.log()));
  const auto written = temp_path("calibrate-test", "calibrated.json");
  const auto cal_log = temp_path("calibrate-test", "calibrate.csv");
  const auto r = run_process({kCli, "calibrate", config, "--drives", drives, "--record", "30",
                              "--log", cal_log, "--write", written, "--json"},
                             180000);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json j = json::parse(r.out);
  const json& id = j.at("identified");
  for (const char* k : {"period_s", "period_uncertainty_s", "damping", "damping_uncertainty",
                        "amplitude_deg", "fit_rms_deg", "samples", "window_s"}) {
    EXPECT_TRUE(id.contains(k)) << k;
  }
  // The truth: the exact linearised period of the 10.7 m crane, damping 0.01.
  const double truth = linearised_period(config, "crane.rope_length=10.7");
  EXPECT_NEAR(id.at("natural_period_s").get<double>(), truth, 0.005 * truth);
  EXPECT_NEAR(id.at("damping").get<double>(), 0.01, 0.005);
  EXPECT_NEAR(id.at("rope_length_m").get<double>(), 10.7, 0.1);
  EXPECT_GE(id.at("amplitude_deg").get<double>(), 1.0) << "the test move excites >= 1 deg";
  // The test move's own result: the crane as it is swings with its own period, which its
  // residual is fitted at; the prediction is the config's 10 m crane's.
  const json& measured = j.at("measured");
  ASSERT_TRUE(measured.at("residual_swing_deg").is_number()) << r.out;
  EXPECT_NEAR(measured.at("fitted_period_s").get<double>(), truth, 0.01 * truth);
  EXPECT_LT(j.at("predicted").at("fitted_period_s").get<double>(), 0.98 * truth);
  ASSERT_EQ(j.at("shapers").size(), 9u);
  for (const auto& s : j.at("shapers")) {
    for (const char* k : {"type", "residual_deg", "worst_residual_deg", "delay_s"}) {
      EXPECT_TRUE(s.contains(k)) << k << " in " << s.dump();
    }
  }
  ASSERT_TRUE(j.at("recommended").is_string()) << j.dump();
  const json cfg = json::parse(std::ifstream(written));
  EXPECT_EQ(cfg.at("shaper").at("type"), j.at("recommended"));
  EXPECT_NEAR(cfg.at("design").at("rope_length").get<double>(),
              id.at("rope_length_m").get<double>(), 1e-9);

  EXPECT_EQ(sim.stop(SIGTERM), 0);

  // The same move with the calibrated design, on the same crane at rest again, leaves at least
  // 5x less measured swing.
  Background again = mismatched_crane("0.05", "0.01");
  ASSERT_TRUE(again.ok()) << again.log();
  const json after = run_json(written, drives_file(sim_port(again.log())),
                              temp_path("calibrate-test", "after.csv"));
  const double residual_after = after.at("residual_swing_deg").get<double>();
  EXPECT_LE(5 * residual_after, residual_before)
      << "before " << residual_before << " deg, after " << residual_after << " deg";
  EXPECT_EQ(again.stop(SIGTERM), 0);
  for (const auto& f : {drives, config, written, cal_log, temp_path("calibrate-test", "before.csv"),
                        temp_path("calibrate-test", "after.csv")}) {
    ::unlink(f.c_str());
  }
}

// A CSV file's numeric columns by header name (an empty or non-numeric cell is NaN; quoted
// cells may hold commas).
std::map<std::string, std::vector<double>> read_columns(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (char c : l) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        cells.emplace_back();
      } else {
        cells.back() += c;
      }
    }
    return cells;
  };
  std::map<std::string, std::vector<double>> cols;
  if (!std::getline(in, line)) return cols;
  const auto names = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    for (std::size_t k = 0; k < names.size(); ++k) {
      char* end = nullptr;
      const char* c = k < cells.size() ? cells[k].c_str() : "";
      double v = std::strtod(c, &end);
      if (end == c) v = std::nan("");
      cols[names[k]].push_back(v);
    }
  }
  return cols;
}

// Row by row, how far the measured theta1 of a run log is from the model's replay of it beyond
// what the run's own timing allows: a reading shown at row i was taken by the simulated crane
// some time after the previous distinct reading arrived (a reply that came late leaves rows
// repeating the last one), so it may be off by the swing's rate times that window. Returns the
// largest excess over `tol_deg` (<= 0: every row within its bound) and the row.
struct Excess {
  double deg = -1e300;
  double t_s = 0, deviation_deg = 0, window_s = 0;
};
Excess replay_excess(const std::string& log, const std::string& samples, double tol_deg) {
  auto rec = read_columns(log);
  auto model = read_columns(samples);
  const auto& t = rec["t_s"];
  const auto& x1 = rec["x1_act_m"];
  const auto& meas = rec["theta1_meas_deg"];
  // The model at a record time: its samples (every output step) interpolated.
  const auto& mt = model["t_s"];
  const auto at = [&](const std::vector<double>& y, double when) {
    const auto k =
        static_cast<std::size_t>(std::upper_bound(mt.begin(), mt.end(), when) - mt.begin());
    if (k == 0) return y.front();
    if (k >= mt.size()) return y.back();
    const double f = (when - mt[k - 1]) / (mt[k] - mt[k - 1]);
    return y[k - 1] + f * (y[k] - y[k - 1]);
  };
  const auto& th = model["theta1_rad"];
  const auto& rate = model["theta1_dot_radps"];
  EXPECT_GT(mt.size(), 1u) << samples;
  EXPECT_FALSE(meas.empty()) << log;
  Excess worst;
  std::size_t run = 0, prev_run = 0;  // first rows of this reading and of the previous one
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (x1[i] != x1[i - 1] || meas[i] != meas[i - 1]) {
      prev_run = run;
      run = i;
    }
    if (!std::isfinite(meas[i])) continue;
    const double window = t[i] - t[prev_run];
    const double fastest =
        std::max(std::fabs(at(rate, t[i])), std::fabs(at(rate, t[prev_run]))) * 180 / M_PI;
    const double dev = std::fabs(meas[i] - at(th, t[i]) * 180 / M_PI);
    const double excess = dev - (tol_deg + fastest * window);
    if (excess > worst.deg) worst = {excess, t[i], dev, window};
  }
  return worst;
}

// With the sensor noise off, the swing the simulated crane served during a run is what the
// model makes of the run's own record of the trolleys (simulate --replay), row by row within
// what the run's timing allows (replay_excess); the 0.02 deg agreement itself is tested in
// simulated time (ReplayRun, test_replay_run.cpp). A model of the wrong crane (10 m for this
// 10.7 m one) is outside those bounds: the comparison can fail.
TEST(Calibrate, TheMeasuredSwingOfARunIsWhatTheModelReplaysFromItsRecord) {
  // Noise and damping off: the model has neither.
  Background sim = mismatched_crane("0", "0");
  ASSERT_TRUE(sim.ok()) << sim.log();
  const auto drives = drives_file(sim_port(sim.log()));
  const auto config = short_zv_config();
  const auto log = temp_path("calibrate-test", "replay.csv");
  const auto r = run_process(
      {kCli, "run", config, "--drives", drives, "--hold", "5", "--log", log, "--json"}, 120000);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto replayed = [&](const std::string& rope, const std::string& samples) {
    const auto rep = run_process({kCli, "simulate", config, "--set", "crane.rope_length=" + rope,
                                  "--replay", log, "--csv", samples, "--json"},
                                 60000);
    EXPECT_EQ(rep.exit_code, 0) << rep.out << rep.err;
    EXPECT_GT(json::parse(rep.out).at("replay").at("rows").get<int>(), 100);
    return replay_excess(log, samples, 0.02);
  };
  const auto right = replayed("10.7", temp_path("calibrate-test", "right.csv"));
  EXPECT_LE(right.deg, 0) << "at t = " << right.t_s << " s: " << right.deviation_deg
                          << " deg off over a " << right.window_s << " s window\n"
                          << r.out;
  const auto wrong = replayed("10", temp_path("calibrate-test", "wrong.csv"));
  EXPECT_GT(wrong.deg, 0.5) << "a 10 m model of the 10.7 m crane passed";
  EXPECT_EQ(sim.stop(SIGTERM), 0);
  for (const auto& f : {drives, config, log, temp_path("calibrate-test", "right.csv"),
                        temp_path("calibrate-test", "wrong.csv")}) {
    ::unlink(f.c_str());
  }
}

// What calibration cannot work with is refused before or instead of a guess, in words.
TEST(Calibrate, DrivesWithoutSensorsAreRefusedWithWhatToDo) {
  Background sim = mismatched_crane("0", "0");
  ASSERT_TRUE(sim.ok()) << sim.log();
  json d = json::parse(std::ifstream(drives_file(sim_port(sim.log()))));
  for (auto& x : d["drives"]) x.erase("sensor");
  const auto drives = temp_path("calibrate-test", "nosensor.json");
  std::ofstream(drives) << d.dump(2);
  const auto config = short_zv_config();
  const auto r =
      run_process({kCli, "calibrate", config, "--drives", drives, "--record", "6"}, 120000);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("sensor"), std::string::npos) << r.err;
  EXPECT_EQ(sim.stop(SIGTERM), 0);
  for (const auto& f : {drives, config}) ::unlink(f.c_str());
}

}  // namespace
