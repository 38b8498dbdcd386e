// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace dualcrane::detail {

template <std::size_t N>
using OdeVec = std::array<double, N>;

// Dormand-Prince 5(4) tableau. Rationals, so the constants are exact to rounding; the 5th-order
// solution is propagated (local extrapolation) and its 7th stage is the next step's first (FSAL).
struct DormandPrince54 {
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5;
  static constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  static constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  static constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                          a54 = -212.0 / 729;
  static constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                          a64 = 49.0 / 176, a65 = -5103.0 / 18656;
  static constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                          b6 = 11.0 / 84;
  // b - b_hat, where b_hat is the embedded 4th-order solution.
  static constexpr double e1 = b1 - 5179.0 / 57600, e3 = b3 - 7571.0 / 16695, e4 = b4 - 393.0 / 640,
                          e5 = b5 + 92097.0 / 339200, e6 = b6 - 187.0 / 2100, e7 = -1.0 / 40;
  static constexpr int order = 5;
};

struct OdeControl {
  double fixed_step = 0;  // > 0: take steps of exactly this size (convergence studies)
  double min_step = 1e-12;
  double max_step = std::numeric_limits<double>::infinity();
  // Gustafsson-style PI step control, exponents as in Hairer & Wanner's DOPRI5.
  double safety = 0.9, beta = 0.04, grow_max = 5.0, shrink_min = 0.2;
};

enum class OdeStatus { Ok, RhsFailed, StepUnderflow };

struct OdeStats {
  std::size_t rhs_evaluations = 0, accepted = 0, rejected = 0;
  double t_reached = 0;  // end of the last accepted step
};

// Integrates y' = f(t, y) from t0 to t1 (no breakpoint inside: the caller splits there).
// `rhs(t, y, f)` returns false where f is undefined; the step is then retried smaller, so a trial
// stage that strays outside the system's domain does not end the run. The error of each step is
// max_i |err_i| / tol_i. On entry f = f(t0, y) and h is the step to try; on exit y, f belong to t1
// and h is the step to try next. `on_step(ta, ya, fa, tb, yb, fb)` sees every accepted step, for
// dense output.
template <std::size_t N, class Rhs, class OnStep>
OdeStatus integrate_dp54(Rhs&& rhs, double t0, double t1, OdeVec<N>& y, OdeVec<N>& f, double& h,
                         const OdeVec<N>& tol, const OdeControl& ctl, OnStep&& on_step,
                         OdeStats& stats) {
  using T = DormandPrince54;
  constexpr double alpha = 1.0 / T::order;
  double t = t0;
  double err_old = 1e-4;
  bool rejected_last = false;
  if (ctl.fixed_step > 0) h = ctl.fixed_step;
  stats.t_reached = t0;
  OdeVec<N> k2, k3, k4, k5, k6, k7, ys, ynew;
  while (t < t1) {
    h = std::min(h, ctl.max_step);
    const double remaining = t1 - t;
    // Stretch by a hair rather than leave a sliver step that would cost a full step.
    const bool last = h >= remaining * (1 - 1e-9);
    const double hs = last ? remaining : h;
    const double tn = last ? t1 : t + hs;

    auto stage = [&](double c, auto&& combine, OdeVec<N>& k) {
      for (std::size_t i = 0; i < N; ++i) ys[i] = y[i] + hs * combine(i);
      ++stats.rhs_evaluations;
      return rhs(t + c * hs, ys, k);
    };
    bool ok =
        stage(
            T::c2, [&](std::size_t i) { return T::a21 * f[i]; }, k2) &&
        stage(
            T::c3, [&](std::size_t i) { return T::a31 * f[i] + T::a32 * k2[i]; }, k3) &&
        stage(
            T::c4, [&](std::size_t i) { return T::a41 * f[i] + T::a42 * k2[i] + T::a43 * k3[i]; },
            k4) &&
        stage(
            T::c5,
            [&](std::size_t i) {
              return T::a51 * f[i] + T::a52 * k2[i] + T::a53 * k3[i] + T::a54 * k4[i];
            },
            k5) &&
        stage(
            1.0,
            [&](std::size_t i) {
              return T::a61 * f[i] + T::a62 * k2[i] + T::a63 * k3[i] + T::a64 * k4[i] +
                     T::a65 * k5[i];
            },
            k6);
    double err = 0;
    if (ok) {
      for (std::size_t i = 0; i < N; ++i) {
        ynew[i] = y[i] + hs * (T::b1 * f[i] + T::b3 * k3[i] + T::b4 * k4[i] + T::b5 * k5[i] +
                               T::b6 * k6[i]);
      }
      ++stats.rhs_evaluations;
      // The FSAL stage is evaluated at the step's end time itself, so t1 is hit exactly.
      ok = rhs(tn, ynew, k7);
      if (ok) {
        for (std::size_t i = 0; i < N; ++i) {
          const double e = hs * (T::e1 * f[i] + T::e3 * k3[i] + T::e4 * k4[i] + T::e5 * k5[i] +
                                 T::e6 * k6[i] + T::e7 * k7[i]);
          err = std::max(err, std::abs(e) / tol[i]);
        }
        ok = std::isfinite(err);
      }
    }
    if (!ok) {
      if (ctl.fixed_step > 0) return OdeStatus::RhsFailed;
      ++stats.rejected;
      h = hs * 0.25;
      rejected_last = true;
      if (h < ctl.min_step) return OdeStatus::RhsFailed;
      continue;
    }
    if (ctl.fixed_step > 0 || err <= 1.0) {
      ++stats.accepted;
      on_step(t, y, f, tn, ynew, k7);
      t = tn;
      stats.t_reached = tn;
      y = ynew;
      f = k7;
      if (ctl.fixed_step > 0) continue;
      const double e = std::max(err, 1e-10);
      double fac =
          ctl.safety * std::pow(e, -(alpha - 0.75 * ctl.beta)) * std::pow(err_old, ctl.beta);
      fac = std::clamp(fac, ctl.shrink_min, ctl.grow_max);
      if (rejected_last) fac = std::min(fac, 1.0);
      // A step shortened to land on t1 says nothing about the step the solution allows.
      h = last ? std::max(h, hs * fac) : hs * fac;
      err_old = std::max(err, 1e-4);
      rejected_last = false;
    } else {
      ++stats.rejected;
      h = hs * std::max(ctl.shrink_min, ctl.safety * std::pow(err, -alpha));
      rejected_last = true;
      if (h < ctl.min_step) return OdeStatus::StepUnderflow;
    }
  }
  return OdeStatus::Ok;
}

// Quintic Hermite interpolation of a second-order system from position, velocity and
// acceleration at both ends of a step: O(h^6) in position, matching the 5th-order method, and
// free because the accelerations are the step's own first and FSAL stages.
struct QuinticHermite {
  double q0, v0, acc0, c3, c4, c5, h;

  QuinticHermite(double qa, double va, double aa, double qb, double vb, double ab, double step)
      : q0(qa), v0(va * step), acc0(0.5 * aa * step * step), h(step) {
    // p(s) = q0 + v0 s + acc0 s^2 + c3 s^3 + c4 s^4 + c5 s^5 on s in [0, 1].
    const double r0 = qb - (qa + v0 + acc0);
    const double r1 = vb * step - (v0 + 2 * acc0);
    const double r2 = ab * step * step - 2 * acc0;
    c3 = 10 * r0 - 4 * r1 + 0.5 * r2;
    c4 = -15 * r0 + 7 * r1 - r2;
    c5 = 6 * r0 - 3 * r1 + 0.5 * r2;
  }
  double position(double s) const {
    return q0 + s * (v0 + s * (acc0 + s * (c3 + s * (c4 + s * c5))));
  }
  double velocity(double s) const {
    return (v0 + s * (2 * acc0 + s * (3 * c3 + s * (4 * c4 + s * 5 * c5)))) / h;
  }
  // d position / ds: the velocity times h, for sign tests without the division.
  double slope(double s) const {
    return v0 + s * (2 * acc0 + s * (3 * c3 + s * (4 * c4 + s * 5 * c5)));
  }
};

}  // namespace dualcrane::detail
