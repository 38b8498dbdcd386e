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

#include "calibrate_record.hpp"
#include "calibrate_verify.hpp"
#include "cmd_run_session.hpp"
#include "common.hpp"
#include "drive_lags_report.hpp"
#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/drivers/calibration.hpp"
#include "dualcrane/drivers/calibration_lags.hpp"
#include "dualcrane/drivers/verification.hpp"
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
  std::string record_out, record_pdf, crane_name;
  std::string language = "en";
  bool verify = false;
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
  RecordFit fit;  // the record's view of it, with the plot's samples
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

// The config's shaper options with the identified damping: the shapers are ranked, and the
// calibrated config designs them, for the swing's own decay (a negative fitted damping, noise
// on an undamped swing, is none).
Config with_identified_damping(const Config& c, const SwingIdentification& id) {
  Config d = c;
  d.shaper.damping = std::max(0.0, id.damping);
  return d;
}

// The calibrated config: design = the identified plant, the recommended shaper for it.
Config calibrated_config(const Config& c, const Calibration& cal) {
  Config w = with_identified_damping(c, cal.id);
  w.design = cal.plant;
  if (cal.rank.recommended) w.shaper.type = *cal.rank.recommended;
  return w;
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
  cal.fit = record_fit(cal.id, rec, c.crane);
  cal.plant = c.crane;
  cal.plant.rope_length = cal.fit.rope_length_m;
  cal.lags = drv::identify_drive_lags(rec, drives);
  ShaperRankOptions ro;
  ro.threshold_deg = a.threshold_deg;
  ro.drive_lag = drv::ranking_lags(cal.lags, drives);
  cal.drive_model = ro.drive_lag[0] || ro.drive_lag[1];
  cal.rank =
      rank_shapers(with_identified_damping(c, cal.id), cal.plant, cal.id.period_uncertainty_s, ro);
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

// Every output the record and the verification write, checked before anything moves: none
// over an input, none over another.
void check_record_outputs(const CalibrateArgs& a, const std::string& log) {
  const std::vector<std::string> inputs{a.config.path, a.drives};
  require_record_language(a.language);
  const std::pair<const char*, const std::string*> outs[] = {{"--record-out", &a.record_out},
                                                             {"--record-pdf", &a.record_pdf},
                                                             {"--write", &a.write},
                                                             {"--log", &log}};
  for (std::size_t i = 0; i < std::size(outs); ++i)
    for (std::size_t k = i + 1; k < std::size(outs); ++k)
      require_different_files(outs[i].first, *outs[i].second, outs[k].first, *outs[k].second,
                              "two outputs of one calibration");
  if (!a.record_out.empty()) check_output_file(a.record_out, OutputFile{"--record-out", inputs});
  if (!a.record_pdf.empty()) {
    require_record_pdf();
    check_output_file(a.record_pdf, OutputFile{"--record-pdf", inputs});
  }
  if (!a.verify) return;
  for (const char* which : {"before", "after"}) {
    const std::string v = verification_log(log, which);
    for (const auto& [flag, path] : outs)
      require_different_files("--verify", v, flag, *path, "a verification log would overwrite it");
  }
}

CommissioningRecord make_record(const CalibrateArgs& a, const Config& c, const Calibration& cal) {
  CommissioningRecord r;
  r.identity = record_identity(a.config.path, a.drives, a.crane_name);
  const MoveSpec m = cal.move.value_or(MoveSpec{});
  r.test_move = {m.distance, m.max_velocity, m.max_acceleration, cal.record_s, cal.log};
  r.fit = cal.fit;
  r.ranking = record_ranking(cal.rank);
  r.applied = applied_changes(c, calibrated_config(c, cal));
  r.written = a.write.empty() || !cal.rank.recommended ? "" : a.write;
  return r;
}

// --verify: the old config's move and the calibrated one's, measured on the crane. Returns
// the exit code (0 both completed).
int verify(const CalibrateArgs& a, const Config& c, const drv::DrivesConfig& drives,
           const Calibration& cal, std::optional<RecordVerification>& out) {
  VerifyRequest v;
  v.old_config = c;
  v.new_config = calibrated_config(c, cal);
  v.identified = cal.plant;
  v.drives = drives;
  v.inputs = {a.config.path, a.drives};
  v.log_before = verification_log(cal.log, "before");
  v.log_after = verification_log(cal.log, "after");
  v.case_name = std::filesystem::path(a.config.path).filename().string();
  v.hold_s = drivers::verification_hold_s(cal.plant);
  v.quiet = a.config.json;
  const VerifyOutcome o = run_verification(v);
  if (!o.failed.empty()) {
    std::fprintf(stderr, "dualcrane calibrate: verification: %s did not complete\n",
                 o.failed.c_str());
    return o.exit_code;
  }
  out = o.verification;
  return kOk;
}

nlohmann::json verification_json(const std::optional<RecordVerification>& v) {
  if (!v) return nullptr;
  const auto run = [](const VerificationRun& r) {
    return nlohmann::json{{"shaper", r.shaper},
                          {"residual_swing_deg", opt_json(r.residual_deg)},
                          {"residual_sigma_deg", r.residual_sigma_deg},
                          {"peak_swing_deg", opt_json(r.peak_swing_deg)},
                          {"log", r.log}};
  };
  return {{"distance_m", v->distance_m},
          {"hold_s", v->hold_s},
          {"before", run(v->before)},
          {"after", run(v->after)}};
}

void print_verification(const RecordVerification& v) {
  const auto res = [](const VerificationRun& r) {
    return r.residual_deg ? figure_text(*r.residual_deg, 3) + " deg" : std::string("none");
  };
  std::printf(
      "\nverification (%s m, residual fitted over %s s of hold):\n  before  %-12s %s  (%s)\n"
      "  after   %-12s %s  (%s)\n",
      figure_text(v.distance_m, 4).c_str(), figure_text(v.hold_s, 3).c_str(),
      v.before.shaper.c_str(), res(v.before).c_str(), v.before.log.c_str(), v.after.shaper.c_str(),
      res(v.after).c_str(), v.after.log.c_str());
}

// The record's JSON and PDF, after everything it holds was found (nothing is written when a
// step before failed).
void write_record(const CalibrateArgs& a, const CommissioningRecord& r) {
  const std::vector<std::string> inputs{a.config.path, a.drives};
  if (!a.record_out.empty())
    save_commissioning_record(a.record_out, r, OutputFile{"--record-out", inputs});
  if (!a.record_pdf.empty()) write_record_pdf(r, a.record_pdf, a.language, inputs);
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
  check_record_outputs(a, cal.log);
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
  if (!a.write.empty() && cal.rank.recommended) save_config(a.write, calibrated_config(c, cal));
  // The test move's own result, as `run` reports one: predicted (the config's crane) beside
  // measured (the crane as it is), before the calibration says why they differ.
  const std::optional<RunResult> predicted = predicted_result(drives, o.plan);
  if (!json) {
    print_result(predicted, o.summary.measured);
    print_calibration(a, c, cal);
  }
  CommissioningRecord record = make_record(a, c, cal);
  ctx.exit_code = a.verify ? verify(a, c, drives, cal, record.verification) : kOk;
  if (ctx.exit_code == kOk) write_record(a, record);
  if (json) {
    auto j = calibration_json(a, cal);
    j["measured"] = result_json(o.summary.measured);
    j["predicted"] = result_json(predicted);
    j["verification"] = verification_json(record.verification);
    j["record"] = a.record_out.empty() || ctx.exit_code ? nlohmann::json(nullptr)
                                                        : nlohmann::json(a.record_out);
    j["record_pdf"] = a.record_pdf.empty() || ctx.exit_code ? nlohmann::json(nullptr)
                                                            : nlohmann::json(a.record_pdf);
    print_json(j);
  } else {
    if (record.verification) print_verification(*record.verification);
    if (ctx.exit_code == kOk && !a.record_out.empty())
      std::printf("commissioning record: %s\n", a.record_out.c_str());
    if (ctx.exit_code == kOk && !a.record_pdf.empty())
      std::printf("commissioning record (PDF): %s\n", a.record_pdf.c_str());
  }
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
  cmd->add_option("--record-out", a->record_out,
                  "Write the commissioning record (JSON): identity, test move, fit, shaper table, "
                  "recommendation, what the calibrated config changes and, with --verify, the "
                  "measured residual before and after (atomically; never over an input)")
      ->type_name("REC.json");
  cmd->add_option("--record-pdf", a->record_pdf,
                  "The same record as an A4 PDF (builds with Qt), in --language")
      ->type_name("REC.pdf");
  cmd->add_option("--language", a->language, "The record PDF's language: en or zh_CN")
      ->type_name("CODE");
  cmd->add_option("--crane-name", a->crane_name, "The crane's name, printed on the record")
      ->type_name("NAME");
  cmd->add_flag("--verify", a->verify,
                "After identifying: the config's move run twice, each from rest (settle moves) "
                "and held still after it so its residual is measured, once with the config as "
                "given and once as calibrated; logs <log>-verify-before.csv and -after.csv");
  cmd->footer(kStopSignalsHelp);
}

}  // namespace dualcrane::cli
