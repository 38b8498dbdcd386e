// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane identify on hand-made run logs: a damped swing of known period comes back out, and
// every log it cannot identify is exit 2 with the cause in the message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>

#include "cli_runner.hpp"

using clitest::preset;
using clitest::run_cli;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

// theta(t) = offset + A exp(-zeta w t) cos(wd t) + noise, the damped swing the log records.
struct Swing {
  double natural_period_s = 6.3;
  double zeta = 0.01;
  double amplitude_deg = 1.0;
  double offset_deg = 11.0;
  double noise_deg = 0.05;
  double w() const { return 2 * kPi / natural_period_s; }
  double wd() const { return w() * std::sqrt(1 - zeta * zeta); }
  double damped_period_s() const { return 2 * kPi / wd(); }
  double at(double t) const {
    return offset_deg + amplitude_deg * std::exp(-zeta * w() * t) * std::cos(wd() * t);
  }
};

// A log of `duration` s at 100 Hz. `cell(t, theta)` formats the angle cell (to blank some).
std::string swing_log(const Swing& s, double duration,
                      const std::function<std::string(int, double)>& cell = {}) {
  std::mt19937 gen(7);
  std::normal_distribution<double> noise(0.0, s.noise_deg);
  std::string out = "t_s,theta1_meas_deg\n";
  char buf[64];
  const int n = static_cast<int>(std::lround(duration * 100));
  for (int k = 0; k <= n; ++k) {
    const double t = k / 100.0, theta = s.at(t) + noise(gen);
    std::snprintf(buf, sizeof buf, "%.2f,", t);
    out += buf;
    if (cell) {
      out += cell(k, theta);
    } else {
      std::snprintf(buf, sizeof buf, "%.5f", theta);
      out += buf;
    }
    out += '\n';
  }
  return out;
}

std::string write_log(const std::string& text, const std::string& name = "log.csv") {
  const std::string path = clitest::temp_path(name);
  clitest::write_file(path, text);
  return path;
}

json identify_json(const std::vector<std::string>& args) {
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

void expect_refused(const std::vector<std::string>& args, const std::string& part) {
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliIdentify, DampedSwingComesBackOut) {
  const Swing s;
  const std::string log = write_log(swing_log(s, 60));
  const json j = identify_json({"identify", log, "--json"});
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"period_s", "period_uncertainty_s", "damping",
                                         "damping_uncertainty", "amplitude_deg", "fit_rms_deg",
                                         "samples", "window_s", "natural_period_s",
                                         "crossing_period_s", "warnings"}));
  EXPECT_NEAR(j["period_s"].get<double>(), s.damped_period_s(), 1e-3 * s.damped_period_s());
  EXPECT_NEAR(j["natural_period_s"].get<double>(), s.natural_period_s, 1e-3 * s.natural_period_s);
  EXPECT_LT(std::abs(j["period_s"].get<double>() - s.damped_period_s()),
            3 * j["period_uncertainty_s"].get<double>());
  EXPECT_NEAR(j["damping"].get<double>(), s.zeta, 0.003);
  EXPECT_GT(j["damping_uncertainty"].get<double>(), 0.0);
  EXPECT_NEAR(j["amplitude_deg"].get<double>(), s.amplitude_deg, 0.02);
  EXPECT_NEAR(j["fit_rms_deg"].get<double>(), s.noise_deg, 0.005);
  EXPECT_EQ(j["samples"].get<int>(), 6001);
  EXPECT_EQ(j["window_s"], json::array({0.0, 60.0}));
  EXPECT_NEAR(j["crossing_period_s"].get<double>(), s.damped_period_s(),
              0.01 * s.damped_period_s());
  EXPECT_TRUE(j["warnings"].empty());

  const auto human = run_cli({"identify", log});
  EXPECT_EQ(human.exit_code, 0) << human.err;
  for (const char* part :
       {"period", "damping", "amplitude", "fit rms", "samples", "window", "cross-check"})
    EXPECT_NE(human.out.find(part), std::string::npos) << part << "\n" << human.out;
}

TEST(CliIdentify, ConfigGivesTheRopeLengthThatExplainsThePeriod) {
  // The period the model has at l = 10.7 m, from the CLI's own period command...
  const auto p = run_cli(
      {"period", preset("paper-simulation.json"), "--set", "crane.rope_length=10.7", "--json"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  Swing s;
  s.natural_period_s = json::parse(p.out)["linearized_s"].get<double>();
  const std::string log = write_log(swing_log(s, 60));
  // ...is explained by 10.7 m against the preset's 10 m.
  const json j =
      identify_json({"identify", log, "--config", preset("paper-simulation.json"), "--json"});
  EXPECT_NEAR(j["rope_length_m"].get<double>(), 10.7, 0.01);
  const auto human = run_cli({"identify", log, "--config", preset("paper-simulation.json")});
  EXPECT_EQ(human.exit_code, 0) << human.err;
  EXPECT_NE(human.out.find("rope length"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("config: 10.000 m"), std::string::npos) << human.out;
}

TEST(CliIdentify, TheWindowStartsWhenTheTrolleysStop) {
  // Trolleys move at 0.2 m/s for 10 s with the angle held at the swing's first peak (a sensor
  // that saturates, say); then they stand still and the payload swings.
  const Swing s;
  std::string text = "t_s,x1_act_m,x2_act_m,v1_act_m_s,v2_act_m_s,theta1_meas_deg\n";
  char buf[160];
  for (int k = 0; k <= 7000; ++k) {
    const double t = k / 100.0;
    const bool moving = t < 10;
    const double x = moving ? 0.2 * t : 2.0, v = moving ? 0.2 : 0.0;
    const double theta = moving ? s.at(0) : s.at(t - 10);
    std::snprintf(buf, sizeof buf, "%.2f,%.4f,%.4f,%.3f,%.3f,%.5f\n", t, x, x + 6, v, v, theta);
    text += buf;
  }
  const std::string log = write_log(text);
  const json j = identify_json({"identify", log, "--json"});
  EXPECT_NEAR(j["window_s"][0].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(j["period_s"].get<double>(), s.damped_period_s(), 1e-3 * s.damped_period_s());
  // An explicit window reaching into the move is analysed as asked, with a warning.
  const auto r = run_cli({"identify", log, "--window", "9.9:70", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("trolleys move inside the window"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(r.out)["warnings"].size(), 1u);
}

TEST(CliIdentify, NoSwingIsRefused) {
  Swing still;
  still.amplitude_deg = 0;
  expect_refused({"identify", write_log(swing_log(still, 60)), "--json"},
                 "too little swing for the noise");
}

TEST(CliIdentify, LogWithoutSensorColumnIsRefused) {
  expect_refused({"identify", write_log("t_s,x1_act_m\n0,0\n0.01,0\n")},
                 "log has no sensor columns");
}

TEST(CliIdentify, TooManyRowsWithoutReadingAreRefused) {
  const Swing s;
  const std::string log = write_log(swing_log(s, 60, [](int k, double theta) {
    return k % 3 == 0 ? std::string() : std::to_string(theta);  // a third blank
  }));
  expect_refused({"identify", log}, "have no angle reading");
  // A few blanks are skipped with a warning.
  const std::string sparse = write_log(swing_log(s, 60, [](int k, double theta) {
    return k % 20 == 0 ? std::string() : std::to_string(theta);
  }));
  const auto r = run_cli({"identify", sparse, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos);
  EXPECT_EQ(json::parse(r.out)["samples"].get<int>(), 6001 - 301);
}

TEST(CliIdentify, TooShortARecordIsRefused) {
  expect_refused({"identify", write_log(swing_log(Swing{}, 8))},
                 "record at least 10 s of free swing");
}

TEST(CliIdentify, BadWindowAndBadFilesAreRefused) {
  const std::string log = write_log(swing_log(Swing{}, 60));
  expect_refused({"identify", log, "--window", "abc"}, "--window");
  expect_refused({"identify", log, "--window", "10:5"}, "--window");
  expect_refused({"identify", log, "--window", "0:100"}, "--window = 100 s is out of range");
  expect_refused({"identify", clitest::temp_path("missing.csv")}, "missing.csv");
  expect_refused({"identify", write_log("x,y\n1,2\n")}, "no t_s column");
  expect_refused({"identify", log, "--config", clitest::temp_path("missing.json")}, "missing.json");
}

}  // namespace
