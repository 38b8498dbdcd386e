// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/hoist.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"

// What a finished run did to the payload: the peak swing, the swing it leaves and both hook
// loads against their limits. Measured from the readings a controller recorded, or predicted by
// the model for the same plan; both go through measure_run, so that the one differs from the
// other only by what the crane did differently from the model (issue 24).
namespace dualcrane {

// One row per controller cycle, on the run's clock [s] (t strictly increasing).
struct RunTrace {
  std::vector<double> t_s;
  std::vector<double> theta1_deg;                  // NaN: no reading that cycle
  std::array<std::vector<double>, 2> hook_load_n;  // NaN: no reading (all NaN: no register)
  // The fastest motion of the row: the faster trolley's |v|, or a rope's |l_dot| when faster.
  std::vector<double> speed_m_s;
  // Where rope 1 hangs at rest that row (the ropes and spacing of the row) [deg]; NaN: as at
  // the first row. A hoist moves it, and that is no swing.
  std::vector<double> theta1_rest_deg;
  std::size_t rows() const { return t_s.size(); }
  void clear();
  // Appends one row (NaN for a missing reading).
  void add(double t, double theta1, double hook1, double hook2, double speed,
           double theta1_rest = std::numeric_limits<double>::quiet_NaN());
};

struct RunResult {
  // max |theta1 - the first reading| over the run [deg], less what the rest angle moved since
  // (RunTrace::theta1_rest_deg); none without readings.
  std::optional<double> peak_swing_deg;
  // The free swing's amplitude fitted to the readings of the hold after the motion ends
  // (estimate_swing, the period refined by the fit when the hold covers 1.5 periods and the
  // swing is measurable) [deg]; none when the hold has under half a period of readings.
  std::optional<double> residual_swing_deg;
  double residual_sigma_deg = 0;  // its standard error
  double fitted_period_s = 0;     // the period the residual was fitted with
  double hold_s = 0;              // how long the fitted readings cover [s]
  double motion_end_s = 0;        // the last row a trolley moved faster than standstill
  // Each crane's largest hook load [N] (none without readings), and its limit, rated load x
  // derating (none unrated).
  std::array<std::optional<double>, 2> hook_peak_n{}, hook_limit_n{};
};

struct ResultOptions {
  double period_s = 0;  // the model's swing period at the trolleys' spacing: the fit's start
  // The hold fitted after the motion ends [s]: readings up to motion end + hold_s; 0 = every
  // reading after the motion.
  double hold_s = 0;
  double standstill_m_s = 1e-3;  // a trolley slower than this stands still
  CraneRating rating;            // the hook loads' limits
  // Whether the fit may refine the period (see RunResult::residual_swing_deg). predict_run
  // does not: the model swings at its own period, and what a shaped move leaves of it (the
  // linkage's nonlinear remainder, 1e-4 deg) would pull a refined period anywhere.
  bool refine_period = true;
};

// The hold after a motion [s], 0 <= hold <= kMaxResultHold_s: the one range of a plan's hold,
// the CLI's --hold and the studio's field.
inline constexpr double kMaxResultHold_s = 600;
// "<name> <value> s is out of range (allowed: 0 <= value <= 600 s)", or none when in range.
std::optional<std::string> hold_problem(double hold_s, const std::string& name);
// Throws InputError(field) with hold_problem's sentence, `field` its name.
void require_valid_hold(double hold_s, const std::string& field);

// The result of the run in `trace`. Never throws for readings that are missing or too few:
// the figure is then none.
RunResult measure_run(const RunTrace& trace, const ResultOptions& opt);

// The model's result for a plan: the full nonlinear model of `p` (trolley_spacing = the
// trolleys' spacing at the start) under x1_traj, x2_traj from `start`, sampled every step_s for
// the motion and opt.hold_s after it, then measure_run on its theta1 and rope tensions. Throws
// what simulate throws.
RunResult predict_run(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                      const ResultOptions& opt, const SwingStart& start = {}, double step_s = 0.01);
// The same for a move that hoists, from rest: the ropes on `ropes` (simulate_hoisting), the
// motion lasting until the ropes are done too, the peak swing about the rest angle of each
// instant's ropes. opt.period_s is the swing period on the final ropes.
RunResult predict_run(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                      const RopeSchedule& ropes, const ResultOptions& opt, double step_s = 0.01);

}  // namespace dualcrane
