// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/params.hpp"
#include "dualcrane/simulation.hpp"
#include "dualcrane/trajectory.hpp"

// Hoisting during a move: each crane's rope changes its length on a prescribed profile, as the
// trolleys' positions do (docs/model.md, "Hoisting"). The ropes' motion enters the dynamics as a
// rheonomic constraint; everything that simulates a move takes it.
namespace dualcrane {

// JSON move.hoist: both ropes from the crane's lengths to `rope_lengths_to`, each on its own
// trapezoid (or S-curve) with the same speed and acceleration limits, starting `start` seconds
// into the move. Ranges in hoist_param_table().
struct HoistSpec {
  std::array<double, 2> rope_lengths_to{10.0, 10.0};  // [m] crane 1, crane 2
  double speed = 0.4;                                 // [m/s]
  double acceleration = 0.4;                          // [m/s^2]
  double jerk = 1.0;                                  // [m/s^3], S-curve only
  double start = 0.0;                                 // [s] after the move starts
  bool scurve = false;                                // the ropes' profile: S-curve, else trapezoid
  bool operator==(const HoistSpec&) const = default;
};

// The hoist's numbers, keys as in the "move.hoist" object: "rope_lengths_to.0" and ".1" (the
// rope_length row's range), "speed", "acceleration", "jerk", "start".
const std::vector<ParamInfo>& hoist_param_table();
// Every problem of the spec for this crane, fields "<prefix>hoist.*". A target equal to the
// rope's length is no hoisting of that rope, which is allowed.
std::vector<ValidationIssue> validate(const HoistSpec& h, const std::string& prefix = "move.");

// One rope's length, rate and acceleration at an instant.
struct RopeKinematics {
  double l = 0, l_dot = 0, l_ddot = 0;
};

// The two ropes' lengths over time: l_i(t) = from_i + d_i(t), d_i a displacement Trajectory in
// the move's time (0 before the hoist starts). Cheap to copy.
class RopeSchedule {
 public:
  RopeSchedule() = default;  // fixed ropes of length 0: not for use; see fixed() / make()
  // Ropes that keep the crane's lengths.
  static RopeSchedule fixed(const CraneParams& p);
  // The spec's profiles from the crane's lengths. Throws InputError("move.hoist.*").
  static RopeSchedule make(const CraneParams& p, const HoistSpec& h);
  // Each rope's own displacement in the move's time (e.g. shaped), from the crane's lengths;
  // null keeps a rope's length. `start`: nothing moves before it.
  static RopeSchedule of(const CraneParams& p, TrajectoryPtr d1, TrajectoryPtr d2, double start);

  RopeKinematics rope(int i, double t) const;
  std::array<double, 2> lengths(double t) const { return {rope(0, t).l, rope(1, t).l}; }
  std::array<double, 2> from() const { return from_; }
  std::array<double, 2> to() const;
  double start() const { return start_; }
  double end() const;  // when both ropes have their final lengths
  bool moves() const { return d_[0] || d_[1]; }
  // The ropes change unequally: their difference swings the payload by itself.
  bool unequal() const;
  double max_speed(double t) const;
  // Where a rope's acceleration jumps (ascending).
  std::vector<double> breakpoints() const;
  const TrajectoryPtr& displacement(int i) const { return d_[static_cast<std::size_t>(i)]; }

 private:
  std::array<double, 2> from_{};
  std::array<TrajectoryPtr, 2> d_{};  // null: the rope keeps its length
  double start_ = 0;
};

// `base` starting `delay` seconds late: base(t - delay). delay >= 0.
TrajectoryPtr make_delayed(TrajectoryPtr base, double delay);

// The crane with the ropes of `ropes` at time t (rope lengths set; the rest unchanged).
CraneParams crane_at(const CraneParams& p, const RopeSchedule& ropes, double t);
// Where the payload hangs at rest on the ropes of time t, at p's spacing: what a swing while
// hoisting is measured about (the rest angle moves with the ropes, and that is no swing).
Angles rest_at(const CraneParams& p, const RopeSchedule& ropes, double t);

// The nonlinear simulation of a move with hoisting: the trolleys as simulate() takes them, the
// ropes on `ropes`. Every output instant is evaluated (MetricSampling does not apply). Metrics:
// theta1_max, theta3_max about the rest configuration of the ropes at that instant; theta1_res,
// theta3_res about the final rest, from the last instant a trolley or a rope moves faster than
// kStoppedSpeed; energy_drift = max |E - E0 - W| / (m g max l), W the work of both ropes' tensions
// on the payload (hoists and trolleys alike), so it holds during the move too. With fixed ropes
// it is simulate()'s model (not its optimised core). Throws as simulate() does.
SimResult simulate_hoisting(const CraneParams& p, const Trajectory& x1_traj,
                            const Trajectory& x2_traj, const RopeSchedule& ropes,
                            const SimOptions& opt = {});

}  // namespace dualcrane
