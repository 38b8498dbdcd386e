// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane calibrate: the commissioning procedure. A short unshaped test move excites the
// swing, the record of the free swing after it gives the crane's real period and damping, the
// record of the move gives each converter's lag (drivers/calibration_lags.hpp), and every
// shaper is ranked on the plant that explains them, through those drives (cf. Klipper's
// SHAPER_CALIBRATE and SEW's "parameter determination from measurement").
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cmd_run_session.hpp"
#include "common.hpp"
#include "drive_lags_report.hpp"
#include "dualcrane/drivers/calibration.hpp"
#include "dualcrane/drivers/calibration_lags.hpp"
#include "dualcrane/identify.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/shaper_ranking.hpp"
#include "identify_json.hpp"
#include "run_result_report.hpp"

namespace dualcrane::cli {
namespace {

namespace drv = dualcrane::drivers;

struct CalibrateArgs {
  ConfigOptions config;
  std::string drives;
  std::string log;
  std::string write;
  std::optional<double> distance;
  std::optional<double> record_s;
  double threshold_deg = 0.1;
  double min_swing_deg = 1.0;
};

// The test move and its distance are the studio's too (drivers/calibration.hpp); here a
// distance that excites too little is a warning on stderr.
double choose_distance(const Config& c, const drv::DrivesConfig& d, const std::array<double, 2>& x,
                       double min_swing_deg) {
  try {
    const drv::TestDistance t = drv::choose_test_distance(c, d, x, min_swing_deg);
    if (!t.reaches_min_swing) {
      std::fprintf(stderr,
                   "dualcrane calibrate: warning: no test move within the travel excites %s deg; "
                   "using %s m (predicted %s deg)\n",
                   number_text(min_swing_deg).c_str(),
                   figure_text(std::abs(t.distance_m), 3).c_str(),
                   figure_text(t.predicted_residual_deg, 3).c_str());
    }
    return t.distance_m;
  } catch (const InputError& e) {
    throw InputError(e.field(), std::string(e.what()) + ", or give --distance");
  }
}

std::string default_log_path() {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path dir = tmp && *tmp ? tmp : "/tmp";
  return (dir / ("dualcrane-calibrate-" + std::to_string(::getpid()) + ".csv")).string();
}

// What a completed calibration found: the test move, the identified swing, the plant that
// explains it and every shaper ranked on that plant.
struct Calibration {
  std::optional<MoveSpec> move;
  double record_s = 0;
  std::string log;
  SwingIdentification id;
  CraneParams plant;
  drv::DriveLagFindings lags;  // each drive's lag, reference to speed
  bool drive_model = false;    // the ranking ran the trolleys through an identified lag
  ShaperRanking rank;
};

// The unshaped test move on both drives, recorded into `cal.log` (perform_run's outcome).
RunOutcome run_test_move(const CalibrateArgs& a, const Config& c, const drv::DrivesConfig& drives,
                         Calibration& cal) {
  RunRequest req;
  req.who = "calibrate";
  req.drives = drives;
  req.inputs = {a.config.path, a.drives};
  req.log = cal.log;
  req.print_plan = !a.config.json;
  req.progress = !a.config.json;
  // Simulated drives hang the config's crane, as `run` does (dualcrane-drivesim has its own).
  req.options.sim_plant.emplace();
  req.options.sim_plant->crane = c.crane;
  req.make_plan = [&](const drv::Snapshot& s0) {
    const std::array<double, 2> x{s0.drives[0].actual_position_m, s0.drives[1].actual_position_m};
    const double dist = a.distance ? *a.distance : choose_distance(c, drives, x, a.min_swing_deg);
    cal.move = drv::test_move(drives, dist);
    if (!a.config.json) {
      std::printf(
          "test move: unshaped trapezoid, %s m at %s m/s, %s m/s^2; then %s s of free "
          "swing recorded\n",
          figure_text(dist, 4).c_str(), figure_text(cal.move->max_velocity, 3).c_str(),
          figure_text(cal.move->max_acceleration, 3).c_str(), figure_text(cal.record_s, 3).c_str());
      std::fflush(stdout);
    }
    return drv::calibration_plan(*cal.move, x, c.crane, cal.record_s);
  };
  return perform_run(req);
}

// The record read back: the swing identified, the rope length that explains its period, each
// speed drive's lag, every shaper ranked on that plant through those drives.
void identify_plant(const CalibrateArgs& a, const Config& c, const drv::DrivesConfig& drives,
                    Calibration& cal) {
  const RunRecord rec = read_run_record(cal.log, "log");
  if (!rec.has_theta1()) {
    throw InputError(
        "--drives", "the run log has no sensor columns: configure a \"sensor\" for each drive in " +
                        a.drives + " (the shipped drivesim files do)");
  }
  cal.id = identify_swing(rec, IdentifyOptions{}, "log");
  cal.plant = c.crane;
  cal.plant.rope_length = rope_length_for_period(c.crane, cal.id.natural_period_s);
  cal.lags = drv::identify_drive_lags(rec, drives);
  ShaperRankOptions ro;
  ro.threshold_deg = a.threshold_deg;
  ro.drive_lag = drv::ranking_lags(cal.lags, drives);
  cal.drive_model = ro.drive_lag[0] || ro.drive_lag[1];
  cal.rank = rank_shapers(c, cal.plant, cal.id.period_uncertainty_s, ro);
  for (const std::string& w : cal.id.warnings)
    std::cerr << "dualcrane calibrate: warning: " << w << "\n";
}

nlohmann::json calibration_json(const CalibrateArgs& a, const Calibration& cal) {
  nlohmann::json j;
  j["completed"] = true;
  j["identified"] = identification_json(cal.id);
  j["identified"]["rope_length_m"] = cal.plant.rope_length;
  auto arr = nlohmann::json::array();
  for (const auto& s : cal.rank.shapers) {
    nlohmann::json r{{"type", to_string(s.type)}, {"ok", s.ok}};
    if (s.ok) {
      r["residual_deg"] = s.residual_deg;
      r["worst_residual_deg"] = s.worst_residual_deg;
      r["delay_s"] = s.delay_s;
    } else {
      r["error"] = s.error;
    }
    arr.push_back(r);
  }
  j["shapers"] = arr;
  j["drives"] = drive_lags_json(cal.lags);
  j["drive_model"] = cal.drive_model;
  const auto& recommended = cal.rank.recommended;
  j["recommended"] =
      recommended ? nlohmann::json(to_string(*recommended)) : nlohmann::json(nullptr);
  j["recommendation"] = cal.rank.recommendation;
  const auto& m = cal.move;
  j["test_move"] = {{"distance_m", m ? m->distance : 0.0},
                    {"max_velocity_m_s", m ? m->max_velocity : 0.0},
                    {"max_acceleration_m_s2", m ? m->max_acceleration : 0.0},
                    {"record_s", cal.record_s}};
  j["log"] = cal.log;
  j["written"] =
      a.write.empty() || !recommended ? nlohmann::json(nullptr) : nlohmann::json(a.write);
  return j;
}

void print_calibration(const CalibrateArgs& a, const Config& c, const Calibration& cal) {
  const ShaperRanking& rank = cal.rank;
  print_identification(cal.id);
  std::printf("plant         rope length %s m explains it (config %s m); period %s s\n",
              figure_text(cal.plant.rope_length, 5).c_str(),
              number_text(c.crane.rope_length).c_str(), figure_text(rank.period_s, 5).c_str());
  print_drive_lags(cal.lags, a.drives);
  std::printf("\nshapers on the identified plant%s, the config's move (worst over %s .. %s s):\n",
              cal.drive_model ? " through the identified drive lags (the drives file's lead)" : "",
              figure_text(rank.period_lo_s, 5).c_str(), figure_text(rank.period_hi_s, 5).c_str());
  std::printf("  %-12s %12s %12s %10s\n", "shaper", "residual", "worst", "delay");
  for (const auto& s : rank.shapers) {
    if (!s.ok) {
      std::printf("  %-12s %s\n", to_string(s.type), s.error.c_str());
      continue;
    }
    const bool rec_row = rank.recommended && *rank.recommended == s.type;
    std::printf("  %-12s %8s deg %8s deg %8s s%s\n", to_string(s.type),
                figure_text(s.residual_deg, 3).c_str(),
                figure_text(s.worst_residual_deg, 3).c_str(), figure_text(s.delay_s, 4).c_str(),
                rec_row ? "  <- recommended" : "");
  }
  std::printf("recommended: %s\n", rank.recommendation.c_str());
  std::printf("run log: %s\n", cal.log.c_str());
  if (!a.write.empty() && rank.recommended) {
    std::printf("wrote %s: design = the identified plant, shaper = %s\n", a.write.c_str(),
                to_string(*rank.recommended));
  }
}

void calibrate_command(const CalibrateArgs& a, Context& ctx) {
  ignore_broken_pipes();
  // The record is read back after the move to identify the crane; --write comes after that.
  require_different_files("--write", a.write, "--log", a.log,
                          "the calibrated config would overwrite the run's record");
  const Config c = load_with_overrides(a.config);
  const drv::DrivesConfig drives = drv::load_drives_config(a.drives);
  const bool json = a.config.json;
  if (!a.write.empty())
    check_output_file(a.write, OutputFile{"--write", {a.config.path, a.drives}});
  Calibration cal;
  cal.log = a.log.empty() ? default_log_path() : a.log;
  // Free swing after the move: enough periods for the fit to separate period from damping.
  cal.record_s = a.record_s ? *a.record_s : drv::calibration_record_s(c.crane);

  const RunOutcome o = run_test_move(a, c, drives, cal);
  if (!o.completed) {
    if (json) {
      print_json({{"completed", false},
                  {"stop_reason", o.reason},
                  {"stop_message", o.message},
                  {"log", cal.log}});
    }
    std::fprintf(stderr,
                 "dualcrane calibrate: the test move did not complete (%s); nothing "
                 "identified\n",
                 o.reason.c_str());
    ctx.exit_code = o.exit_code;
    return;
  }
  identify_plant(a, c, drives, cal);
  if (!a.write.empty() && cal.rank.recommended) {
    Config w = c;
    w.design = cal.plant;
    w.shaper.type = *cal.rank.recommended;
    save_config(a.write, w);
  }
  // The test move's own result, as `run` reports one: predicted (the config's crane) beside
  // measured (the crane as it is), before the calibration says why they differ.
  const std::optional<RunResult> predicted = predicted_result(drives, o.plan);
  if (json) {
    auto j = calibration_json(a, cal);
    j["measured"] = result_json(o.summary.measured);
    j["predicted"] = result_json(predicted);
    print_json(j);
  } else {
    print_result(predicted, o.summary.measured);
    print_calibration(a, c, cal);
  }
  ctx.exit_code = kOk;
}

}  // namespace

void add_calibrate_command(CLI::App& app, Context& ctx) {
  const auto [cmd, a] = add_command(
      app, ctx, "calibrate",
      "Commissioning: an unshaped test move on both drives, the free swing after it recorded by "
      "the swing sensors, the period and damping identified, each converter's lag and dead "
      "time identified from the speed it was sent, and every shaper ranked on the plant that "
      "explains them, through those drives. Exit 0 done, 2 bad input or too little swing, 3 the "
      "move was "
      "stopped.",
      calibrate_command);
  add_config_options(cmd, a->config);
  cmd->add_option("--drives", a->drives, "Drives file with a swing sensor for trolley 1")
      ->required();
  cmd->add_option("--distance", a->distance,
                  "Test move distance [m], signed (default: the shortest that the config's "
                  "model predicts to leave >= 1 deg of swing, toward the side with more room)");
  cmd->add_option("--record", a->record_s,
                  "Free swing recorded after the move [s] (default: 6 periods, at least 30 s)")
      ->check(CLI::Range(5.0, 600.0));
  cmd->add_option("--threshold", a->threshold_deg,
                  "Recommend the shortest shaper whose worst-case residual is within this [deg]")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 10.0));
  cmd->add_option("--log", a->log, "Keep the record here (default: a file in $TMPDIR, printed)");
  cmd->add_option("--write", a->write,
                  "Save the config with design = the identified plant and the recommended "
                  "shaper (atomically; never over an input)");
  cmd->footer(kStopSignalsHelp);
}

}  // namespace dualcrane::cli
