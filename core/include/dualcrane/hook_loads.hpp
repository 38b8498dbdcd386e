// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/hoist.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"

// Each crane's hook load over a move, as the full model predicts it, against the crane's limit
// (rated load x tandem derating, see CraneRating). The hook load is the rope's tension: what
// the hoist carries, its vertical part on the girder and its horizontal part on the trolley.
namespace dualcrane {

// The swing the payload has when the move starts: theta1 off its static equilibrium [rad] and
// its rate [rad/s]. Zero: hanging still (every planned move from rest).
struct SwingStart {
  double dtheta1 = 0;
  double theta1_dot = 0;
};

struct HookLoadSeries {
  std::vector<double> t_s;                     // from the move's start
  std::array<std::vector<double>, 2> load;     // rope tension of crane 1, crane 2 [N]
  std::array<std::optional<double>, 2> limit;  // rated load x derating [N]; none when unrated
  CraneRating rating;                          // the limits' origin, for messages
};

// Simulates the payload (p.trolley_spacing = the trolleys' spacing at the start) under
// x1(t) = x1_start + x1_traj(t), x2(t) = x2_start + x2_traj(t) from `start` for duration_s,
// sampled every step_s (the tensions oscillate with the swing, at most a few Hz: 10 ms
// resolves their peaks to a fraction of a percent). Throws InputError for invalid parameters,
// std::runtime_error when the linkage cannot assemble during the move.
HookLoadSeries predict_hook_loads(const CraneParams& p, const Trajectory& x1_traj,
                                  const Trajectory& x2_traj, double duration_s,
                                  const SwingStart& start = {}, double step_s = 0.01);
// The same for a move that hoists, from rest: the ropes on `ropes` (simulate_hoisting; unequal
// ropes split the payload unequally, and a hoist's acceleration loads its rope).
HookLoadSeries predict_hook_loads(const CraneParams& p, const Trajectory& x1_traj,
                                  const Trajectory& x2_traj, const RopeSchedule& ropes,
                                  double duration_s, double step_s = 0.01);

// Crane i's (0 or 1) utilisation: its peak hook load over its limit, peak_n / (rated load x
// derating), above 1 over the limit; none when unrated. The one rule of the lift plan and the
// studio's comparison table.
std::optional<double> hook_utilisation(const CraneRating& r, double peak_n, int i);
// The same rule for a peak and a limit known apart (a run's measured result): peak / limit,
// none when either is unknown or the limit is not positive.
std::optional<double> hook_utilisation(std::optional<double> peak_n, std::optional<double> limit_n);

// The worst instant of one crane whose hook load exceeds its limit.
struct HookLoadExcess {
  int crane = 0;        // 0 or 1
  double at_s = 0;      // when in the move
  double load = 0;      // predicted hook load there [N]
  double limit = 0;     // rated load x derating [N]
  double margin = 0;    // limit - load [N], negative
  std::string field;    // "crane.rated_loads.0"
  std::string message;  // "crane 1: predicted hook load ... exceeds ... by ..."
};

// One entry per crane over its limit (at its worst instant); empty when both are within their
// limits or the crane is unrated.
std::vector<HookLoadExcess> hook_load_excesses(const HookLoadSeries& s);

}  // namespace dualcrane
