// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/settle.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/simulation.hpp"

namespace dualcrane {
namespace {

using cplx = std::complex<double>;
// Below this the load counts as still: a sensor's resolution, not a swing.
constexpr double kMinSwingDeg = 0.005;
// The residual a settle can promise: the prediction plus this many standard errors of the fit
// (a Rayleigh tail: the fit's error exceeds 3 of them in exp(-4.5) = 1.1 % of fits).
constexpr double kBoundSigmas = 3;
// The move uses at most this share of the limits it is given (the plan check then has slack).
constexpr double kLimitShare = 0.9;

// The swing as one complex number z = dtheta + i theta_dot / w: the free swing turns it,
// z(t) = z(t0) exp(-i w (t - t0)), and |z| is its amplitude.
cplx to_z(const SwingStart& s, double w) {
  return {s.dtheta1, s.theta1_dot / w};
}

// The swing state after a simulation, referred back to t = 0 of its run (undone rotation).
cplx residual_at_zero(const SimResult& r, double w) {
  const SimSample& e = r.samples.back();
  return cplx(e.theta1 - r.equilibrium.theta1, e.theta1_dot / w) * std::polar(1.0, w * e.t);
}

TrajectoryPtr bang_bang(double d, double tau) {
  // Triangular velocity: +a for tau/2, -a for tau/2; the cruise limit is never reached.
  const double a = 4 * std::fabs(d) / (tau * tau);
  return make_trapezoid(d, 1.5 * 2 * std::fabs(d) / tau, a);
}

TrajectoryPtr delayed(TrajectoryPtr t, double delay) {
  Shaper s;
  s.type = ShaperType::Custom;
  s.impulses = {{delay, 1.0}};
  return make_shaped(std::move(t), s);
}

SimResult run(const CraneParams& p, const Trajectory& t, const SwingStart& s, double duration) {
  SimOptions o;
  o.duration = duration;
  o.output_step = 0.01;
  return simulate_from(p, t, t, s.dtheta1, s.theta1_dot, o);
}

// The delay (in [0, period)) at which a move of response c = d g lands on -z: c exp(i w t) = -z.
double phase_delay(cplx target, cplx c, double w) {
  double ph = std::arg(-target / c);
  if (ph < 0) ph += kTwoPi;
  return ph / w;
}

// The standard error of the fitted amplitude sqrt(A^2 + B^2): the residuals' variance (N - 3
// degrees of freedom) times the larger diagonal element of (M^-1) of cos and sin, from the
// cofactors of the normal matrix M (determinant D). For readings evenly spaced over whole
// periods both elements are 2 / N: RMS / sqrt(N / 2). Of a still load's noise alone, white and
// Gaussian, the fitted amplitude is Rayleigh distributed: it exceeds k of these with a
// probability of exp(-k^2 / 2), 3.7e-6 for k = 5 (kMeasurableSigmas).
double amplitude_sigma(const double M[3][3], double D, double residual_sq, std::size_t n) {
  const double m11 = (M[0][0] * M[2][2] - M[0][2] * M[2][0]) / D;
  const double m22 = (M[0][0] * M[1][1] - M[0][1] * M[1][0]) / D;
  const double var = residual_sq / static_cast<double>(n - 3);
  return std::sqrt(var * std::max(m11, m22));
}

}  // namespace

SwingStart SwingEstimate::at(double t_s) const {
  const cplx z = to_z(state, omega) * std::polar(1.0, -omega * (t_s - t_ref_s));
  return {z.real(), z.imag() * omega};
}

SwingEstimate estimate_swing(const std::vector<double>& t_s, const std::vector<double>& theta1_deg,
                             double period_s, double window_s) {
  if (t_s.size() != theta1_deg.size() || t_s.empty() || !(period_s > 0) ||
      !std::isfinite(period_s) || !(window_s > 0) || !std::isfinite(window_s))
    throw InputError("swing", "swing readings: no readings, or a bad period or window");
  SwingEstimate e;
  e.omega = kTwoPi / period_s;
  e.t_ref_s = t_s.back();
  // Normal equations of [1, cos, sin] (3 x 3), solved by Cramer's rule: the window spans at
  // least half a period, so the columns are far from dependent.
  double M[3][3] = {}, r[3] = {};
  double first = NAN, last = NAN;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (t_s[k] < e.t_ref_s - window_s || !std::isfinite(theta1_deg[k])) continue;
    if (!std::isfinite(t_s[k])) throw InputError("swing", "swing readings: a time is not finite");
    const double ph = e.omega * (t_s[k] - e.t_ref_s);
    const double f[3] = {1.0, std::cos(ph), std::sin(ph)};
    for (int i = 0; i < 3; ++i) {
      r[i] += f[i] * theta1_deg[k];
      for (int j = 0; j < 3; ++j) M[i][j] += f[i] * f[j];
    }
    if (!std::isfinite(first)) first = t_s[k];
    last = t_s[k];
    ++e.samples;
  }
  if (e.samples < 8 || !(last - first >= 0.5 * period_s))
    throw InputError("swing", "swing readings: " + std::to_string(e.samples) + " readings over " +
                                  figure_text(std::isfinite(last) ? last - first : 0.0, 3) +
                                  " s (allowed: at least 8 readings over half a swing period, " +
                                  figure_text(0.5 * period_s, 3) + " s)");
  const auto det3 = [](const double A[3][3]) {
    return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
           A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
           A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  };
  const double D = det3(M);
  double x[3];
  for (int c = 0; c < 3; ++c) {
    double A[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A[i][j] = j == c ? r[i] : M[i][j];
    x[c] = det3(A) / D;
  }
  e.offset_deg = x[0];
  // At t_ref the phase is 0: theta - c = A, rate = w B.
  e.state = {x[1] * kRadPerDeg, e.omega * x[2] * kRadPerDeg};
  e.amplitude_deg = std::hypot(x[1], x[2]);
  double sq = 0;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (t_s[k] < e.t_ref_s - window_s || !std::isfinite(theta1_deg[k])) continue;
    const double ph = e.omega * (t_s[k] - e.t_ref_s);
    const double y = x[0] + x[1] * std::cos(ph) + x[2] * std::sin(ph);
    sq += (theta1_deg[k] - y) * (theta1_deg[k] - y);
  }
  e.fit_rms_deg = std::sqrt(sq / static_cast<double>(e.samples));
  e.amplitude_sigma_deg = amplitude_sigma(M, D, sq, e.samples);
  return e;
}

void require_measurable(const SwingEstimate& e) {
  const double threshold = kMeasurableSigmas * e.amplitude_sigma_deg;
  if (e.amplitude_deg >= threshold && e.amplitude_deg >= kMinSwingDeg) return;
  const std::string allowed = threshold >= kMinSwingDeg
                                  ? figure_text(kMeasurableSigmas) + " x " +
                                        figure_text(e.amplitude_sigma_deg, 2) + " = " +
                                        figure_text(threshold, 2) + " deg"
                                  : figure_text(kMinSwingDeg) + " deg";
  throw InputError("settle", "the fitted swing " + figure_text(e.amplitude_deg, 3) +
                                 " deg is not well above the sensor's noise (fit RMS " +
                                 figure_text(e.fit_rms_deg, 3) + " deg over " +
                                 std::to_string(e.samples) + " readings: the amplitude is known " +
                                 "to +-" + figure_text(e.amplitude_sigma_deg, 2) +
                                 " deg); a still load is not settled (allowed: an amplitude of " +
                                 "at least " + allowed + ")");
}

double predicted_residual_bound_deg(const SwingEstimate& e, const SettleDesign& d) {
  return d.predicted_residual_deg + kBoundSigmas * e.amplitude_sigma_deg;
}

SettleDesign design_settle(const CraneParams& p, const SwingStart& start, const SettleLimits& lim) {
  require_valid(p);
  const double period = compute_periods(p).linearized_s;
  const double w = kTwoPi / period;
  const cplx z0 = to_z(start, w);
  SettleDesign out;
  out.initial_amplitude_deg = std::abs(z0) / kRadPerDeg;
  if (!(out.initial_amplitude_deg >= kMinSwingDeg))
    throw InputError("settle", "the load swings " + figure_text(out.initial_amplitude_deg, 3) +
                                   " deg: nothing to settle (allowed: at least " +
                                   figure_text(kMinSwingDeg) + " deg)");
  const double v_lim = kLimitShare * lim.max_speed_m_s,
               a_lim = kLimitShare * lim.max_acceleration_m_s2;
  // The swing of a unit move of duration tau, referred to its start: linear in the distance
  // for the small moves that settle a swing.
  constexpr double kUnit = 0.01;  // [m]
  double tau = 0.5 * period;
  cplx g;
  double d_abs = 0;
  for (int tries = 0;; ++tries) {
    g = residual_at_zero(run(p, *bang_bang(kUnit, tau), {}, tau + 0.05), w) / kUnit;
    d_abs = std::abs(z0) / std::abs(g);
    if (4 * d_abs / (tau * tau) <= a_lim && 2 * d_abs / tau <= v_lim) break;
    if (tries == 12)
      throw InputError("settle", "a swing of " + figure_text(out.initial_amplitude_deg, 3) +
                                     " deg needs a settle move of " + figure_text(d_abs, 3) +
                                     " m in " + figure_text(tau, 3) +
                                     " s, beyond the drives' speed and "
                                     "acceleration limits (" +
                                     figure_text(lim.max_speed_m_s) + " m/s, " +
                                     figure_text(lim.max_acceleration_m_s2) + " m/s^2)");
    tau *= 1.25;
  }
  // Both directions: d and -d land on -z0 half a period apart.
  double best_delay = INFINITY, d = 0;
  for (double sign : {1.0, -1.0}) {
    const double dd = sign * d_abs;
    if (dd < lim.min_displacement_m || dd > lim.max_displacement_m) continue;
    const double delay = phase_delay(z0, dd * g, w);
    if (delay < best_delay) {
      best_delay = delay;
      d = dd;
    }
  }
  if (!std::isfinite(best_delay))
    throw InputError("settle", "a settle move of +-" + figure_text(d_abs, 3) +
                                   " m does not fit the travel from where the trolleys stand (" +
                                   figure_text(lim.min_displacement_m, 4) + " m to " +
                                   figure_text(lim.max_displacement_m, 4) + " m)");
  // Refined on the full model: what is left of the swing, referred to t = 0, is taken off the
  // move's own contribution, keeping its direction.
  cplx c = d * g * std::polar(1.0, w * best_delay);  // the move's swing, referred to t = 0
  for (int it = 0;; ++it) {
    const double dd = std::copysign(std::abs(c) / std::abs(g), d);
    const double delay = phase_delay(-c, dd * g, w);  // dd g exp(i w delay) = c
    out.displacement = delayed(bang_bang(dd, tau), delay);
    out.delay_s = delay;
    out.distance_m = dd;
    out.move_s = tau;
    const SimResult r = run(p, *out.displacement, start, delay + tau + 0.05);
    const cplx left = residual_at_zero(r, w);
    out.predicted_residual_deg = std::abs(left) / kRadPerDeg;
    if (it == 3) break;
    c -= left;
  }
  return out;
}

}  // namespace dualcrane
