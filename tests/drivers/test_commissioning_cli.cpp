// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning record end to end (issue 24): calibrate --verify against dualcrane-drivesim
// standing in for a crane whose ropes are 10.7 m where the config says 10 m. The record must
// name the real rope, and its before/after residuals must be the ones the two verification
// runs measured: those quoted in each run's record beside its log, and the ones measured again
// here from the logs themselves (read_run_record, measure_run). Its PDF must print them.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_suite.hpp"
#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/run_history.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/run_result.hpp"

using namespace dualcrane::drivers::test;
using nlohmann::json;

namespace {

std::string commissioning_path(const std::string& name) {
  return temp_path("commissioning-test", name);
}

// The residual swing of the run in `log` measured again from the log alone, as the controller
// measures it (run_result.hpp): the config's crane at the spacing the trolleys started with,
// the residual fitted over `hold_s` after the motion.
double residual_from_log(const std::string& log, const dualcrane::CraneParams& config_crane,
                         double hold_s) {
  const dualcrane::RunRecord rec = dualcrane::read_run_record(log);
  EXPECT_TRUE(rec.has_motion() && rec.has_theta1()) << log;
  dualcrane::RunTrace trace;
  const double nan = std::nan("");
  for (std::size_t i = 0; i < rec.rows(); ++i) {
    trace.add(rec.t_s[i], rec.theta1_deg[i], nan, nan,
              std::max(std::fabs(rec.v1[i]), std::fabs(rec.v2[i])));
  }
  dualcrane::CraneParams crane = config_crane;
  crane.trolley_spacing = rec.x2.front() - rec.x1.front();
  dualcrane::ResultOptions opt;
  opt.period_s = dualcrane::compute_periods(crane).linearized_s;
  opt.hold_s = hold_s;
  const auto r = dualcrane::measure_run(trace, opt);
  EXPECT_TRUE(r.residual_swing_deg.has_value()) << log;
  return r.residual_swing_deg.value_or(nan);
}

std::string pdf_text(const std::string& pdf) {
  const std::string txt = pdf + ".txt";
  const auto r = run_process({"/usr/bin/env", "pdftotext", "-layout", pdf, txt}, 30000);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(txt);
  std::stringstream ss;
  ss << in.rdbuf();
  ::unlink(txt.c_str());
  return ss.str();
}

std::string fixed_text(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

TEST(Commissioning, VerifiedCalibrationRecordsTheRealRopeAndTheMeasuredBeforeAndAfter) {
  Background sim({kSim, "--listen", "127.0.0.1:0", "--quiet", "--set", "crane.rope_length=10.7",
                  "--swing-damping", "0.01", "--sensor-noise-deg", "0", "--seed", "5"},
                 "unit ids 1 and 2", 5000);
  ASSERT_TRUE(sim.ok()) << sim.log();
  const auto drives =
      drivesim_drives_file(commissioning_path("drives.json"), sim_port(sim.log()), outcome_margins);
  const auto config = trapezoid_config(commissioning_path("config.json"), "paper-simulation.json",
                                       2.0, 1.0, 1.0, [](json& c) { c["shaper"]["type"] = "zv"; });
  const auto log = commissioning_path("cal.csv");
  const auto rec_json = commissioning_path("rec.json");
  const auto rec_pdf = commissioning_path("rec.pdf");
  const auto r = run_process(
      {kCli, "calibrate", config, "--drives", drives, "--record", "12", "--log", log, "--verify",
       "--record-out", rec_json, "--record-pdf", rec_pdf, "--crane-name", "Bay 3", "--json"},
      240000);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(sim.stop(SIGTERM), 0);
  const json out = json::parse(r.out);
  EXPECT_EQ(out.at("record"), rec_json);

  // The record reads back through the one reader (validated), and names the real rope.
  const dualcrane::CommissioningRecord rec = dualcrane::read_commissioning_record(rec_json);
  EXPECT_NEAR(rec.fit.rope_length_m, 10.7, 0.01 * 10.7);
  EXPECT_EQ(rec.fit.config_rope_length_m, 10.0);
  EXPECT_EQ(rec.identity.crane_name, "Bay 3");
  EXPECT_EQ(rec.ranking.shapers.size(), out.at("shapers").size());
  EXPECT_EQ(rec.ranking.recommended, out.at("recommended").get<std::string>());
  ASSERT_FALSE(rec.applied.empty());
  EXPECT_EQ(rec.applied.front().field, "design.rope_length");
  EXPECT_EQ(*rec.applied.front().new_number, rec.fit.rope_length_m);

  // Before and after: the runs' own figures, from their logs.
  ASSERT_TRUE(rec.verification);
  const auto& v = *rec.verification;
  const dualcrane::CraneParams crane = dualcrane::load_config(config).crane;
  for (const auto* run : {&v.before, &v.after}) {
    ASSERT_TRUE(run->residual_deg) << run->log;
    const json entry = json::parse(std::ifstream(dualcrane::run_record_path(run->log)));
    EXPECT_EQ(entry.at("measured_residual_deg").get<double>(), *run->residual_deg) << run->log;
    EXPECT_NEAR(residual_from_log(run->log, crane, v.hold_s), *run->residual_deg,
                1e-3 + 0.01 * *run->residual_deg)
        << run->log;
  }
  EXPECT_EQ(v.before.shaper, "zv");
  EXPECT_EQ(v.after.shaper, rec.ranking.recommended);
  EXPECT_LT(*v.after.residual_deg, *v.before.residual_deg);
  EXPECT_GT(*v.before.residual_deg, 0.2) << "the 10 m design should leave a visible swing";

  // The PDF prints the identified period and both residuals as the JSON has them.
  const std::string text = pdf_text(rec_pdf);
  EXPECT_NE(text.find(fixed_text(rec.fit.period_s, 4)), std::string::npos) << text;
  EXPECT_NE(text.find(fixed_text(*v.before.residual_deg, 4)), std::string::npos) << text;
  EXPECT_NE(text.find(fixed_text(*v.after.residual_deg, 4)), std::string::npos) << text;
  for (const auto& f :
       {drives, config, log, rec_json, rec_pdf, v.before.log, v.after.log,
        dualcrane::run_record_path(v.before.log), dualcrane::run_record_path(v.after.log)}) {
    ::unlink(f.c_str());
  }
}

// Outputs are checked before anything moves: a record over an input is refused (exit 2) and
// the drives are never connected to.
TEST(Commissioning, ARecordOverAnInputIsRefusedBeforeAnythingMoves) {
  const auto config = trapezoid_config(commissioning_path("config2.json"), "paper-simulation.json",
                                       2.0, 1.0, 1.0, [](json& c) { c["shaper"]["type"] = "zv"; });
  const std::string drives = kDrives + "/sim.json";
  auto r =
      run_process({kCli, "calibrate", config, "--drives", drives, "--record-out", config}, 30000);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--record-out"), std::string::npos) << r.err;
  r = run_process({kCli, "calibrate", config, "--drives", drives, "--record-out",
                   commissioning_path("r.json"), "--language", "fr"},
                  30000);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--language"), std::string::npos) << r.err;
  EXPECT_NE(::access(commissioning_path("r.json").c_str(), F_OK), 0);
  ::unlink(config.c_str());
}

}  // namespace
