// SPDX-License-Identifier: GPL-3.0-or-later
// dualcrane run: executes the shaped move on the two trolley drives named in a drives file.
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "cmd_run_session.hpp"
#include "common.hpp"
#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/drivers/motion_target.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/scenario.hpp"
#include "run_result_report.hpp"

namespace dualcrane::cli {
namespace {

using namespace std::chrono_literals;
namespace drv = dualcrane::drivers;
using Clock = std::chrono::steady_clock;

struct RunArgs {
  ConfigOptions config;
  std::string drives;
  std::string log;
  bool dry_run = false;
  std::optional<double> x1;
  std::optional<double> to;  // trolley 1's absolute target
  std::string return_log;    // --return: back to where the run in this log started
  bool settle = false;
  double hold_s = 0;
};

// Where --to / --return send trolley 1 (none: the config's relative move). Checked against
// the travel at the config's spacing before anything is connected; the plan checks it again
// from the spacing the trolleys have.
std::optional<double> target_x1(const RunArgs& a, const drv::DrivesConfig& d, double spacing) {
  if (a.to) {
    drv::require_x1_target(d, *a.to, spacing, "--to");
    return a.to;
  }
  if (a.return_log.empty()) return std::nullopt;
  const RunRecord r = read_run_record(a.return_log, "--return");
  if (!r.has_motion() || r.x1.empty() || !std::isfinite(r.x1.front()))
    throw InputError("--return", "--return " + a.return_log +
                                     ": the log has no x1_act_m column (a run log of dualcrane "
                                     "run or the studio has one)");
  drv::require_x1_target(d, r.x1.front(), spacing, "--return");
  return r.x1.front();
}

nlohmann::json settle_json(const drv::SettlePlan& p) {
  return {{"measured_amplitude_deg", p.swing.amplitude_deg},
          {"fit_rms_deg", p.swing.fit_rms_deg},
          {"amplitude_at_start_deg", p.design.initial_amplitude_deg},
          {"distance_m", p.design.distance_m},
          {"delay_s", p.design.delay_s},
          {"move_s", p.design.move_s},
          {"predicted_residual_deg", p.design.predicted_residual_deg},
          {"amplitude_sigma_deg", p.swing.amplitude_sigma_deg},
          {"predicted_residual_bound_deg", predicted_residual_bound_deg(p.swing, p.design)}};
}

nlohmann::json summary_json(bool completed, const std::string& reason, const drv::RunSummary& s,
                            const std::string& log) {
  return {{"completed", completed},
          {"stop_reason", completed ? nlohmann::json(nullptr) : nlohmann::json(reason)},
          {"stop_message", s.stop_message},
          {"max_tracking_error_m", s.max_tracking_error_m},
          {"max_spacing_error_m", s.max_spacing_error_m},
          {"cycles", s.cycles},
          {"late_cycles", s.late_cycles},
          {"max_swing_deg", opt_json(s.max_swing_deg)},
          {"residual_swing_deg", opt_json(s.residual_swing_deg)},
          {"residual_window_s", s.residual_window_s},
          {"log", log.empty() ? nlohmann::json(nullptr) : nlohmann::json(log)},
          {"measured", result_json(s.measured)}};
}

// --settle needs a swing sensor to measure with and drives to measure on.
void require_settle_possible(const RunArgs& a, const drv::DrivesConfig& drives) {
  if (!a.settle) return;
  if (!drives.drives[0].sensor)
    throw InputError("--settle", "--settle measures the swing: " + a.drives +
                                     " has no swing sensor on " + drives.drives[0].name +
                                     " (drives[0].sensor)");
  if (a.dry_run)
    throw InputError("--settle",
                     "--settle plans from the swing measured on the drives; "
                     "--dry-run connects to nothing");
}

void print_shaper_and_drives(const Config& c, const Shaper& shaper, double design_period,
                             const drv::DrivesConfig& drives) {
  std::printf("shaper %s %s, %zu impulses, adds %.3f s\n", to_string(shaper.type),
              shaper_period_text(c, design_period, reference_period(c)).c_str(),
              shaper.impulses.size(), shaper.duration());
  std::printf("drives: %s (%s), %s (%s), cycle %.0f ms\n", drives.drives[0].name.c_str(),
              drv::to_string(drives.drives[0].transport), drives.drives[1].name.c_str(),
              drv::to_string(drives.drives[1].transport), drives.cycle_period_ms);
}

// --dry-run: the plan from where the trolleys are taken to stand and the limit check's
// verdict; nothing is connected. Returns the exit code (2 when the plan is refused).
int report_dry_run(const RunArgs& a, const drv::DrivesConfig& drives, const drv::MotionPlan& plan,
                   const std::optional<double>& target, double spacing, const Shaper& shaper,
                   double design_period) {
  const auto v = drv::check_plan(drives, plan);
  if (a.config.json) {
    drv::RunSummary none;
    auto j = summary_json(false, "dry_run", none, "");
    j["dry_run"] = true;
    j["plan_ok"] = v.empty();
    j["plan"] = {{"x1_start_m", plan.start_m[0]},
                 {"x2_start_m", plan.start_m[1]},
                 {"spacing_m", spacing},
                 {"duration_s", plan.duration_s()},
                 {"distance_m", plan.displacement[0]->final_position()},
                 {"target_x1_m", target ? nlohmann::json(*target) : nlohmann::json(nullptr)},
                 {"shaper", to_string(shaper.type)},
                 {"design_period_s", design_period}};
    j["violations"] = violations_json(v);
    j["predicted"] = result_json(v.empty() ? predicted_result(drives, plan) : std::nullopt);
    print_json(j);
  } else {
    std::printf("plan (dry run, nothing is sent):\n%s\n", plan.describe().c_str());
    if (!a.x1 && drives.drives[0].transport != drv::Transport::Sim) {
      std::printf("x1 start assumed %.3f m; the real run starts from where trolley 1 stands\n",
                  plan.start_m[0]);
    }
    if (v.empty()) {
      std::printf(
          "limit check: OK (travel, speed and acceleration within the drives' limits, no slack "
          "rope, hook loads within rating)\n");
    } else {
      std::printf("limit check: REFUSED, %zu violation%s:\n", v.size(), v.size() == 1 ? "" : "s");
      for (const auto& x : v) std::printf("  %s\n", x.message.c_str());
    }
  }
  return v.empty() ? kOk : kBadInput;
}

// The predicted residual as a bound: the model's own figure (often 1e-6 deg) is far finer than
// the fit it starts from, and would promise what the measurement cannot. Damping, the period's
// error and the drives' tracking are not in it (on drivesim they leave ~10 % of the swing).
void print_settle(const drv::SettlePlan& settled) {
  std::printf(
      "settle: measured swing %s +- %s deg (fit RMS %s deg); move %s m in %s s after %s s, "
      "predicted residual < %s deg (the fit's resolution; the model's errors not included)\n",
      figure_text(settled.swing.amplitude_deg, 3).c_str(),
      figure_text(settled.swing.amplitude_sigma_deg, 2).c_str(),
      figure_text(settled.swing.fit_rms_deg, 2).c_str(),
      figure_text(settled.design.distance_m, 4).c_str(),
      figure_text(settled.design.move_s, 3).c_str(), figure_text(settled.design.delay_s, 3).c_str(),
      figure_text(predicted_residual_bound_deg(settled.swing, settled.design), 2).c_str());
}

// How the run ended, as JSON or text, with what the plan predicted beside what was measured.
// Returns the exit code: the run's own when it ended before the move's end (said on stderr
// already), 0 completed, 3 stopped.
int report_run(const RunOutcome& o, const std::optional<drv::SettlePlan>& settled,
               const drv::DrivesConfig& drives, bool json) {
  if (settled && !json) print_settle(*settled);
  const drv::RunSummary& s = o.summary;
  if (!o.run_finished || !o.violations.empty()) {
    // Ended before the move's own end (refused, interrupted, link lost, standstill not
    // confirmed): said on stderr already.
    if (json) {
      drv::RunSummary none;
      none.stop_message = o.message;
      auto j = summary_json(false, o.reason, none, "");
      j["predicted"] = nullptr;
      if (!o.violations.empty()) j["violations"] = violations_json(o.violations);
      if (settled) j["settle"] = settle_json(*settled);
      print_json(j);
    }
    return o.exit_code;
  }
  const std::string reason = drv::to_string(s.stop_reason);
  const std::optional<RunResult> predicted = predicted_result(drives, o.plan);
  if (json) {
    auto j = summary_json(s.completed, reason, s, s.log_path);
    j["predicted"] = result_json(predicted);
    if (settled) j["settle"] = settle_json(*settled);
    print_json(j);
  } else {
    if (s.completed) {
      std::printf(
          "completed: %llu cycles (%llu late), max tracking error %.2f mm, max spacing "
          "error %.2f mm\n",
          static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(s.late_cycles),
          s.max_tracking_error_m * 1e3, s.max_spacing_error_m * 1e3);
    } else {
      std::printf("STOPPED (%s): %s\n", reason.c_str(), s.stop_message.c_str());
      std::printf(
          "after %llu cycles (%llu late), max tracking error %.2f mm, max spacing error "
          "%.2f mm\n",
          static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(s.late_cycles),
          s.max_tracking_error_m * 1e3, s.max_spacing_error_m * 1e3);
    }
    print_result(predicted, s.measured);
    print_swing_and_log(s);
  }
  std::fflush(stdout);
  if (!s.completed) std::fprintf(stderr, "dualcrane run: stopped: %s\n", s.stop_message.c_str());
  return s.completed ? kOk : kStoppedByFault;
}

// The case's move as the trolleys and hoists follow it: shaped by `shaper`; with move.hoist
// planned as `simulate` plans it (the shaping follows the ropes, each hoist's reference shaped
// when they change unequally), so the drives run the move that was predicted.
struct MoveToRun {
  TrajectoryPtr shaped;
  std::optional<RopeSchedule> ropes;
};
MoveToRun move_to_run(const Config& c, const Shaper& shaper) {
  if (!c.move.hoist) return {make_shaped(make_trajectory(c.move), shaper), std::nullopt};
  CaseResult r = run_case(c);
  return {std::move(r.shaped), std::move(r.ropes)};
}

void run_command(const RunArgs& a, Context& ctx) {
  ignore_broken_pipes();
  require_different_files("--log", a.log, "--return", a.return_log,
                          "the run log would overwrite the record --return goes back by");
  require_valid_hold(a.hold_s, "--hold");
  const Config c = load_with_overrides(a.config);
  const drv::DrivesConfig drives = drv::load_drives_config(a.drives);
  double design_period = 0;
  const Shaper shaper = design_for(c, &design_period);
  const MoveToRun mv = move_to_run(c, shaper);
  const double spacing = c.crane.trolley_spacing;
  const bool json = a.config.json;
  const std::optional<double> target = target_x1(a, drives, spacing);
  require_settle_possible(a, drives);
  // The plan from where the trolleys stand (from[0] = x1, from[1] = x2).
  const auto make_plan = [&](const std::array<double, 2>& from) {
    auto plan = target ? drv::plan_to_target(from, *target, c.move, shaper, c.crane)
                       : drv::make_tandem_plan(mv.shaped, a.x1 ? *a.x1 : from[0], spacing, c.crane);
    plan.hold_s = a.hold_s;
    // The gate refuses it unless the drives file has hoist drives, which then hoist with it.
    if (!target) {
      plan.hoist = c.move.hoist;
      plan.ropes = mv.ropes;
    }
    if (!a.return_log.empty()) plan.purpose = drv::MotionPurpose::Return;
    return plan;
  };

  if (!json) print_shaper_and_drives(c, shaper, design_period, drives);
  if (a.dry_run) {
    ctx.exit_code = report_dry_run(a, drives, make_plan(drv::where_trolleys_stand(drives, spacing)),
                                   target, spacing, shaper, design_period);
    return;
  }

  RunRequest req;
  req.drives = drives;
  req.inputs = {a.config.path, a.drives};
  if (!a.return_log.empty()) req.inputs.push_back(a.return_log);
  req.log = a.log;
  req.print_plan = !json;
  req.progress = !json;
  // Simulated drives hang the config's crane (dualcrane-drivesim takes its own --plant).
  req.options.sim_plant.emplace();
  req.options.sim_plant->crane = c.crane;
  req.options.shaper = shaper;  // an operator Stop mid-move decelerates through it
  req.options.crane = c.crane;  // ... no harder than each crane's hook load allows
  req.make_plan = [&](const drv::Snapshot& s0) {
    return make_plan({s0.drives[0].actual_position_m, s0.drives[1].actual_position_m});
  };
  std::optional<drv::SettlePlan> settled;
  if (a.settle) {
    // 1.5 swing periods of readings at the trolleys' spacing, and a cycle to spare.
    req.observe_s = 1.5 * compute_periods(c.crane).linearized_s + 2 * drives.cycle_period_s();
    req.make_swing_plan = [&](const drv::Snapshot& s, const SwingReadings& r) {
      const std::array<double, 2> at{s.drives[0].actual_position_m, s.drives[1].actual_position_m};
      settled = drv::plan_settle(drives, c.crane, at, r.t_s, r.theta1_deg, r.next_cycle_s);
      settled->plan.hold_s = a.hold_s;
      return settled->plan;
    };
  }
  const RunOutcome o = perform_run(req);
  ctx.exit_code = report_run(o, settled, drives, json);
}

constexpr const char* kShippedDrivesFiles =
    "Drives files shipped in resources/drives/ (installed in /usr/share/dualcrane/drives/):\n"
    "  sim.json           the built-in simulated drives, no hardware\n"
    "  drivesim-tcp.json  dualcrane-drivesim over Modbus TCP on 127.0.0.1:1502\n"
    "  drivesim-rtu.json  dualcrane-drivesim over Modbus RTU on /tmp/dualcrane-master (a socat\n"
    "                     pty pair), 115200 8E1, 50 ms cycle\n"
    "  drivesim-rope-sensors.json\n"
    "                     drivesim-tcp.json with each crane's hoist encoder read as its rope\n"
    "                     length (the gate and the tilt limit; drivesim --hoist-to L1 L2)\n"
    "  drivesim-hoists.json\n"
    "                     drivesim-tcp.json with each crane's hoist as a drive of its own\n"
    "                     (units 3 and 4, \"role\": \"hoist\"; drivesim --hoists)\n"
    "  drivesim-cia402_pv.json, drivesim-abb_drives.json, drivesim-profidrive_tel1.json\n"
    "                     dualcrane-drivesim --profile P over TCP: speed-reference drives (the\n"
    "                     drivesim flags they need are in each file's \"comment\")\n"
    "  example-acs880-tcp.json, example-g120-rtu.json\n"
    "                     real converters: two ACS880 on Modbus/TCP, two G120 on one RTU line\n"
    "                     (edit the addresses; what to set on the drives is in the comments)\n\n"
    "After any stop the drives stay latched (quick stop active): `dualcrane reset --drives FILE`\n"
    "clears the latch once both drives confirm it.";

}  // namespace

void add_run_command(CLI::App& app, Context& ctx) {
  const auto [cmd, a] = add_command(
      app, ctx, "run",
      "Execute the shaped move on both trolley drives (Modbus TCP/RTU or the built-in "
      "simulator). Arms both, checks every limit before sending anything, and quick-stops both "
      "on any fault. Exit 0 completed, 2 bad input or plan refused, 3 stopped by a fault.",
      run_command);
  add_config_options(cmd, a->config);
  cmd->add_option("--drives", a->drives,
                  "Drives file (JSON): transport, address or device, unit ids, register map, "
                  "limits; the shipped ones are listed below")
      ->required();
  cmd->add_flag("--dry-run", a->dry_run,
                "Validate and print the plan and the limit-check verdict; connect to nothing");
  cmd->add_option("--log", a->log,
                  "Run log CSV, one row per cycle, flushed every cycle. Checked and created "
                  "before anything is connected; never an input file, a device, FIFO or "
                  "folder. A write error during the move stops both (log_failed)");
  auto* x1 = cmd->add_option("--x1", a->x1,
                             "Trolley 1 start position [m] (default: where it stands; for "
                             "--dry-run the simulated start or 0)");
  auto* to = cmd->add_option(
      "--to", a->to,
      "Absolute target of trolley 1 [m]: the config's move profile over the distance from where "
      "the trolleys stand, both trolleys together (the spacing they have is kept). Refused "
      "(exit 2) outside the travel of either trolley");
  auto* ret = cmd->add_option(
      "--return", a->return_log,
      "Back to where the run recorded in this run log started (its first x1_act_m), as --to");
  auto* settle = cmd->add_flag(
      "--settle", a->settle,
      "Settle a swinging load: measure the swing (trolley 1's sensor, 1.5 periods, trolleys "
      "still), then one short move of both that cancels it (needs drives[0].sensor)");
  to->excludes(x1);
  ret->excludes(x1)->excludes(to);
  settle->excludes(x1)->excludes(to)->excludes(ret);
  cmd->add_option("--hold", a->hold_s,
                  "After the move, hold both trolleys still under control this long [s], 0 to "
                  "600, still logging every cycle: the residual swing is fitted over it (half a "
                  "swing period at least; a few periods for a figure to trust)");
  cmd->footer(std::string(kShippedDrivesFiles) + "\n\n" + kStopSignalsHelp);
}

}  // namespace dualcrane::cli
