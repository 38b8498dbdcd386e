// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <vector>

#include "dualcrane/hook_loads.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"

// Settling a swinging load with one short move of both trolleys whose own swing is equal and
// opposite to the one measured (a sway-cancelling move started from the current swing state,
// cf. Newman, Hong & Vaughan 2018). The trolleys stand still while the swing is measured.
namespace dualcrane {

// The free swing of theta1 fitted to recent readings: theta(t) = c + A cos(w (t - t_ref)) +
// B sin(w (t - t_ref)), w = 2 pi / period, linear least squares (the period is the model's,
// so only the amplitude, phase and the angle the rope settles at, c, are fitted: the sensor's
// bias and the equilibrium angle both go into c).
struct SwingEstimate {
  double t_ref_s = 0;  // the time the state refers to (the last reading used)
  double omega = 0;    // [rad/s]
  SwingStart state;    // theta1 - c and its rate at t_ref [rad, rad/s]
  double amplitude_deg = 0;
  double offset_deg = 0;  // c
  double fit_rms_deg = 0;
  // The standard error of the fitted amplitude from the residuals (cf. require_measurable):
  // RMS / sqrt(N / 2) for N evenly spaced readings over whole periods.
  double amplitude_sigma_deg = 0;
  std::size_t samples = 0;
  // The state at time t, the swing carried on undamped from t_ref.
  SwingStart at(double t_s) const;
};

// Fits the readings (t_s strictly increasing, NaN = no reading) of the last window_s seconds.
// Throws InputError("swing") for fewer than 8 readings in the window, a window shorter than
// half a period, or non-finite input.
SwingEstimate estimate_swing(const std::vector<double>& t_s, const std::vector<double>& theta1_deg,
                             double period_s, double window_s);

struct SettleDesign;

// A fitted amplitude counts as a swing when it is at least this many standard errors
// (amplitude_sigma_deg): see require_measurable.
inline constexpr double kMeasurableSigmas = 5;

// Throws InputError("settle") naming the fitted amplitude, the fit RMS and the threshold when
// the amplitude is not kMeasurableSigmas x amplitude_sigma_deg or more: readings of a still load
// fit a "swing" of noise alone, and a move that cancels it would set the load swinging.
void require_measurable(const SwingEstimate& e);

// What the settle can promise is left of the swing: the model's prediction from the fitted
// swing, plus 3 standard errors of the fit (the true swing is within that of the fitted one in
// 99 % of fits). The model's own errors (damping, period) come on top.
double predicted_residual_bound_deg(const SwingEstimate& e, const SettleDesign& d);

struct SettleLimits {
  double max_speed_m_s = 0;  // of the move (both trolleys)
  double max_acceleration_m_s2 = 0;
  double min_displacement_m = 0;  // travel available from where the trolleys stand
  double max_displacement_m = 0;
};

struct SettleDesign {
  TrajectoryPtr displacement;         // of both trolleys from the plan's start, the delay included
  double delay_s = 0;                 // standing still until the move starts (phase)
  double move_s = 0;                  // the move's own duration
  double distance_m = 0;              // signed
  double initial_amplitude_deg = 0;   // of the swing at the plan's start
  double predicted_residual_deg = 0;  // after the move, full model from `start`
};

// Designs the move for the crane `p` (trolley_spacing = the trolleys' spacing now) and the
// swing `start` at the plan's start: a triangular velocity profile of duration tau (half a
// swing period, longer when the speed or acceleration limit needs it) and distance d, delayed
// so that its swing cancels the one there is. d and the delay come from the linear response of
// the full model to the same move (simulated), then are refined twice against full nonlinear
// simulations from `start`. Of the two directions the one that starts sooner and fits the
// travel is chosen. Throws InputError("settle") when the load does not swing measurably
// (< 0.005 deg), or no move within the limits and travel cancels it.
SettleDesign design_settle(const CraneParams& p, const SwingStart& start, const SettleLimits& lim);

}  // namespace dualcrane
