// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <memory>
#include <vector>

#include "dualcrane/hoist.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/trajectory.hpp"

// Shaping that follows the ropes (docs/model.md, "Shaping while hoisting"). While a hoist
// changes the ropes the swing's frequency omega(t) changes with them; a shaper designed for one
// period puts its impulses at fixed times, which no longer sit half a swing apart. The swing's
// accumulated phase Phi(t) = integral of omega dt is what a classical shaper's impulses are
// spaced in (omega t_i): a time-warped shaper keeps that spacing in Phi instead of in t.
namespace dualcrane {

// Phi(t) for a crane whose ropes follow a schedule, at the crane's spacing: omega from the
// period `model` gives for the crane with the ropes of each instant, tabulated on a grid over the
// hoisting and interpolated as a cubic Hermite curve (value and rate at each node), whose
// integral is Phi. Constant outside the hoisting: Phi is linear there. Phi(ropes.start()) = 0.
class SwingPhase {
 public:
  // Throws InputError when the model gives no period for the crane at some instant.
  SwingPhase(const CraneParams& crane, const RopeSchedule& ropes, PeriodModel model);

  double omega(double t) const;        // [rad/s]
  double omega_rate(double t) const;   // d omega / dt [rad/s^2]
  double phase(double t) const;        // [rad]
  double time_at(double phase) const;  // the inverse of phase() (Phi is strictly increasing)
  // Steps of the node grid [s]: the Hermite curve's error falls as its fourth power.
  static constexpr double kNodeStep = 0.02;

 private:
  double t0_ = 0, t1_ = 0, h_ = kNodeStep;  // the hoisting's span and the grid step
  double w_start_ = 0, w_end_ = 0, phase_end_ = 0;
  std::vector<double> w_, m_, phi_;  // at the nodes t0_ + k h_
  std::size_t segment(double t) const;
};

// The reference shaped by `shaper` with its impulses at phases 2 pi t_i / period_s, period_s
// being the period the shaper was designed for (or, for a custom sequence, the one it is judged
// against): xs(t) = sum_i A_i x(tau_i(t)), Phi(tau_i(t)) = Phi(t) - 2 pi t_i / period_s. With
// ropes that do not change this is make_shaped(); the velocity and acceleration include the
// warp's own rates (tau_i' = omega(t) / omega(tau_i)).
TrajectoryPtr make_phase_shaped(TrajectoryPtr base, const Shaper& shaper, double period_s,
                                std::shared_ptr<const SwingPhase> phase);

}  // namespace dualcrane
