// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate_verify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dualcrane/drivers/calibration.hpp"
#include "dualcrane/drivers/motion_target.hpp"
#include "dualcrane/drivers/verification.hpp"
#include "dualcrane/files.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/run_history.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/settle.hpp"

namespace dualcrane::cli {
namespace {

namespace drv = dualcrane::drivers;

constexpr int kMaxSettles = 2;  // the second leaves what the first missed (~1 %)

RunRequest verify_request(const VerifyRequest& v, const std::string& log) {
  RunRequest req;
  req.who = "calibrate";
  req.drives = v.drives;
  req.inputs = v.inputs;
  req.log = log;
  req.print_plan = !v.quiet;
  req.progress = !v.quiet;
  req.options.sim_plant.emplace();
  req.options.sim_plant->crane = v.old_config.crane;
  req.options.crane = v.old_config.crane;
  return req;
}

// One settle move from the swing measured now; false when the swing is already below
// drv::kRestSwingDeg (nothing was moved). Throws what perform_run throws otherwise.
bool settle_once(const VerifyRequest& v, VerifyOutcome& out) {
  RunRequest req = verify_request(v, "");
  req.observe_s = 1.5 * compute_periods(v.identified).linearized_s + 2 * v.drives.cycle_period_s();
  bool still = false;
  req.make_swing_plan = [&](const drv::Snapshot& s, const SwingReadings& rd) {
    const std::array<double, 2> at{s.drives[0].actual_position_m, s.drives[1].actual_position_m};
    // Judged first as the studio judges it: a load at rest is not settled.
    const auto rest = drv::rest_check(v.identified, at, rd.t_s, rd.theta1_deg);
    if (rest && rest->at_rest) {
      still = true;
      throw InputError("settle", "the load is at rest");
    }
    return drv::plan_settle(v.drives, v.identified, at, rd.t_s, rd.theta1_deg, rd.next_cycle_s)
        .plan;
  };
  try {
    const RunOutcome o = perform_run(req);
    if (!o.completed) {
      out.exit_code = o.exit_code == kOk ? kStoppedByFault : o.exit_code;
      out.failed = "the settle move before a verification move (" + o.reason + ")";
    }
  } catch (const InputError&) {
    if (!still) throw;
  }
  return !still;
}

void bring_to_rest(const VerifyRequest& v, VerifyOutcome& out) {
  for (int k = 0; k < kMaxSettles && out.failed.empty(); ++k) {
    if (!settle_once(v, out)) return;
  }
}

// The run's small record beside its log (run_history.hpp), as the studio writes one: the runs
// folder shows it, and its measured residual is the figure the commissioning record quotes.
void write_run_entry(const VerifyRequest& v, const Config& c, const RunOutcome& o,
                     const std::string& motion) {
  RunHistoryEntry e;
  e.log_path = o.summary.log_path;
  RecordIdentity stamp;
  stamp_now(stamp);
  e.date = stamp.date + " " + stamp.time.substr(0, 8);
  e.case_name = v.case_name;
  e.motion = motion;
  e.shaper = to_string(c.shaper.type);
  if (o.summary.measured) {
    e.measured_residual_deg = o.summary.measured->residual_swing_deg;
    e.measured_peak_deg = o.summary.measured->peak_swing_deg;
  }
  e.config = c;
  write_file_atomically(run_record_path(e.log_path), run_record_text(e),
                        OutputFile{"--verify", v.inputs});
}

// One verification move; its measured result, or none when it did not complete.
std::optional<RunResult> verify_move(const VerifyRequest& v, const Config& c,
                                     const std::string& log, const char* motion, VerifyOutcome& out,
                                     VerificationRun& rec, double& distance) {
  RunRequest req = verify_request(v, log);
  req.options.shaper = design_for(c);
  req.make_plan = [&](const drv::Snapshot& s0) {
    const std::array<double, 2> x{s0.drives[0].actual_position_m, s0.drives[1].actual_position_m};
    drv::VerificationMove m = drv::verification_plan(c, v.drives, x, v.hold_s);
    distance = m.distance_m;
    return m.plan;
  };
  const RunOutcome o = perform_run(req);
  if (!o.completed || !o.run_finished) {
    out.exit_code = o.exit_code == kOk ? kStoppedByFault : o.exit_code;
    out.failed = std::string(motion) + " (" + o.reason + ")";
    return std::nullopt;
  }
  write_run_entry(v, c, o, motion);
  rec.shaper = to_string(c.shaper.type);
  rec.log = o.summary.log_path;
  if (o.summary.measured) {
    rec.residual_deg = o.summary.measured->residual_swing_deg;
    rec.residual_sigma_deg = o.summary.measured->residual_sigma_deg;
    rec.peak_swing_deg = o.summary.measured->peak_swing_deg;
  }
  return o.summary.measured;
}

}  // namespace

std::string verification_log(const std::string& calibration_log, const char* which) {
  std::filesystem::path p(calibration_log);
  const std::string stem = p.stem().string();
  return (p.parent_path() / (stem + "-verify-" + which + ".csv")).string();
}

VerifyOutcome run_verification(const VerifyRequest& v) {
  VerifyOutcome out;
  out.verification.hold_s = v.hold_s;
  if (!v.quiet) std::printf("\nverification: the config's move with the old config\n");
  bring_to_rest(v, out);
  if (out.failed.empty())
    out.before = verify_move(v, v.old_config, v.log_before, "Verification move (old config)", out,
                             out.verification.before, out.verification.distance_m);
  if (!v.quiet && out.failed.empty())
    std::printf("\nverification: the same move with the calibrated config\n");
  if (out.failed.empty()) bring_to_rest(v, out);
  double after_distance = 0;  // the same length, toward the side with more room then
  if (out.failed.empty())
    out.after = verify_move(v, v.new_config, v.log_after, "Verification move (calibrated)", out,
                            out.verification.after, after_distance);
  return out;
}

}  // namespace dualcrane::cli
