// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

#include "dualcrane/linkage.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"

namespace dualcrane {

// Where the metrics look. Both give the same maxima of theta1, theta3 and the tensions over the
// output instants (the grid max of a smooth curve sits next to one of its extrema).
enum class MetricSampling {
  // The full model only at the output instants next to an extremum located on the integrator's
  // dense output per step, plus each step's first and last instant: a few per swing, not every
  // one. residual_max and energy_drift are then taken at those instants and at the steps' ends.
  Extrema,
  // The full model at every output instant: the previous core, kept as the reference the
  // benchmarks and tests compare against.
  EveryInstant,
};

// The integrator's Runge-Kutta pair (core/src/ode.hpp). Not a config key: Verner's 6(5) pair
// is the faster at the accuracy the tolerance asks for; Dormand-Prince 5(4) is the previous
// core, kept so the benchmarks and tests can compare the two in one run.
enum class OdeMethod {
  Verner65,         // 6th order, 8 right-hand sides per step
  DormandPrince54,  // 5th order, 6 right-hand sides per step
};

struct SimOptions {
  double duration = 40.0;      // [s]
  double output_step = 0.01;   // [s]; samples at k*output_step
  double tolerance = 2e-7;     // integrator local error tolerance on theta1 [rad]; the default
                               // keeps theta1 within 1e-6 rad over the paper's 40 s move with a
                               // wide margin (docs/performance.md); DormandPrince54, the
                               // previous core, was less accurate at 5e-8
  bool record_samples = true;  // false: metrics only (faster, used by sweeps)
  double fixed_step = 0;       // > 0: fixed integrator step [s] instead of `tolerance` (studies)
  MetricSampling metric_sampling = MetricSampling::Extrema;
  OdeMethod method = OdeMethod::Verner65;
  // Metrics-only Extrema runs: once both trolleys are at rest (after their duration()) the loop
  // is a conservative one-degree-of-freedom system, whose swing repeats with the time between two
  // like turning points of theta1. With this set, the integration ends one such period after the
  // trolleys stop and the rest of the window's metrics come from that period, at the instants the
  // full run would examine, instead of integrating swing after swing (docs/performance.md).
  // false: integrate to `duration` (the previous core; tests that compare integrations).
  bool repeat_free_swing = true;
  // Initial state: at the static equilibrium for spacing D, at rest.
};

// The one range of each SimOptions value, for simulate(), the config's validate() and so for
// every front end (the studio once allowed a 5000 s run that a file then refused):
// 0 < duration <= kMaxSimDuration; 0 < output_step <= duration with at most kMaxSimSamples
// samples (a preview holds every sample of two runs: 1e6 SimSamples are 150 MB each);
// 1e-14 <= tolerance <= 1e-3 rad; fixed_step >= 0 (0 = adaptive). Fields are "simulation.*".
inline constexpr double kMaxSimDuration = 3600;  // [s]
inline constexpr double kMaxSimSamples = 1e6;
std::vector<ValidationIssue> validate(const SimOptions& o);
void require_valid(const SimOptions& o);         // throws InputError for the first issue
Checked<SimOptions> check(const SimOptions& o);  // the checked value (checked.hpp)

struct SimSample {
  double t;
  double x1, x2, v1, v2, a1, a2;  // trolley positions (absolute, x1(0)=0, x2(0)=D), m, m/s, m/s^2
  double theta1, theta2, theta3;  // rad
  double theta1_dot;
  double payload_x, payload_y;  // centre of mass, y down [m]
  double tension1, tension2;    // rope tensions = hook loads [N]
  double force1, force2;        // horizontal drive forces [N]
  double residual;              // max |constraint residual| [m]
  // Each crane's rope [m] with its rate [m/s] and acceleration [m/s^2] (hoisting, hoist.hpp;
  // the crane's fixed lengths otherwise).
  double l1 = 0, l2 = 0, l1_dot = 0, l2_dot = 0, l1_ddot = 0, l2_ddot = 0;
};

// A trolley slower than this stands still: "stopped" as the residual-swing index θ1res uses
// it (docs/cli.md, "What it computes": from the last instant either trolley moves faster than
// 1 mm/s). SimMetrics::move_end and the identification's free-swing window both use it.
inline constexpr double kStoppedSpeed = 1e-3;  // [m/s]

struct SimMetrics {
  double theta1_max = 0;   // max |theta1 - theta1d| [rad]
  double theta1_res = 0;   // same after both trolleys have stopped [rad]
  double theta3_max = 0;   // [rad]
  double theta3_res = 0;   // [rad]
  double move_end = 0;     // last instant either trolley's speed exceeds 1 mm/s [s]
  double tension_min = 0;  // [N]
  double tension_max = 0;  // [N]
  // Each crane's largest hook load (rope tension) [N], crane 1 and 2: with its rating, its
  // utilisation (hook_utilisation()).
  std::array<double, 2> hook_load_max{};
  bool slack_rope = false;  // a tension fell to <= 0
  double residual_max = 0;  // max constraint residual [m]
  double energy_drift = 0;  // only meaningful with trolleys at rest: max |E - E0| / (m g l)
                            // (E = T + V of the payload in trolley 1's frame)
};

struct SimResult {
  Angles equilibrium;
  // The rest the residual swing is judged about: the equilibrium, unless hoisting changed the
  // ropes (simulate_hoisting).
  Angles final_rest;
  std::vector<SimSample> samples;
  SimMetrics metrics;
  std::size_t rhs_evaluations = 0;
  std::size_t instants_evaluated = 0;  // output instants at which the full model was evaluated
  // [s] where the integration ended: the duration, or earlier when the free swing's repetition
  // gave the rest of the window (SimOptions::repeat_free_swing)
  double integrated_to = 0;
};

// Full nonlinear simulation of the payload under prescribed trolley motions:
// x1(t) = x1_traj(t), x2(t) = D + x2_traj(t). Throws InputError for invalid parameters and
// std::runtime_error if the linkage cannot assemble during the run (e.g. spacing out of reach).
// Passing the same Trajectory object for both trolleys (equal motions, the paper's case) lets the
// simulation evaluate it once per instant instead of twice.
SimResult simulate(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                   const SimOptions& opt = {});

// Initial condition variant: starts at theta1 = theta1d + dtheta1 with the trolleys following
// the given motions (used for free-swing / energy tests and period checks).
SimResult simulate_from(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                        double dtheta1, double theta1_dot, const SimOptions& opt = {});

// The same for values already checked (checked.hpp): validated by the caller, not again.
SimResult simulate(const Checked<CraneParams>& p, const Trajectory& x1_traj,
                   const Trajectory& x2_traj, const Checked<SimOptions>& opt);
SimResult simulate_from(const Checked<CraneParams>& p, const Trajectory& x1_traj,
                        const Trajectory& x2_traj, double dtheta1, double theta1_dot,
                        const Checked<SimOptions>& opt);

}  // namespace dualcrane
