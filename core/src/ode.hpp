// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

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

// Verner's "most efficient" 6(5) pair (RKV65.IIIXb, J. H. Verner, Numer. Algorithms 53, 2010;
// coefficients from his published tables). Nine stages, the 6th-order solution propagated and
// its last stage evaluated at the step's end (FSAL, so 8 right-hand sides per accepted step). Its
// 5th-order error estimate grows as h^6, as does the error of the quintic Hermite dense output
// below, so the step control that bounds one bounds the other.
struct Verner65 {
  static constexpr int stages = 9;  // the last is the FSAL stage at the step's end
  static constexpr std::array<double, stages> c{
      0, 3.0 / 50, 1439.0 / 15000, 1439.0 / 10000, 4973.0 / 10000, 389.0 / 400, 1999.0 / 2000,
      1, 1};
  // a[i][j], j < i: stage i's combination of the stages before it (row 8 is b).
  static constexpr std::array<std::array<double, stages>, stages - 1> a{{
      {},
      {.6e-1},
      {.1923996296296296296296296296296296296296e-1, .7669337037037037037037037037037037037037e-1},
      {.35975e-1, 0, .107925},
      {1.318683415233148260919747276431735612861, 0, -5.042058063628562225427761634715637693344,
       4.220674648395413964508014358283902080483},
      {-41.87259166432751461803757780644346812905, 0, 159.4325621631374917700365669070346830453,
       -122.1192135650100309202516203389242140663, 5.531743066200053768252631238332999150076},
      {-54.43015693531650433250642051294142461271, 0, 207.0672513650184644273657173866509835987,
       -158.6108137845899991828742424365058599469, 6.991816585950242321992597280791793907096,
       -.1859723106220323397765171799549294623692e-1},
      {-54.66374178728197680241215648050386959351, 0, 207.9528062553893734515824816699834244238,
       -159.2889574744995071508959805871426654216, 7.018743740796944434698170760964252490817,
       -.1833878590504572306472782005141738268361e-1,
       -.5119484997882099077875432497245168395840e-3},
  }};
  // 6th-order weights (on stages 0..7) and those of the embedded 5th-order solution (0..8).
  static constexpr std::array<double, stages> b{.3438957868357036009278820124728322386520e-1,
                                                0,
                                                0,
                                                .2582624555633503404659558098586120858767,
                                                .4209371189673537150642551514069801967032,
                                                4.405396469669310170148836816197095664891,
                                                -176.4831190242986576151740942499002125029,
                                                172.3641334014150730294022582711902413315,
                                                0};
  static constexpr std::array<double, stages> b_hat{.4909967648382489730906854927971225836479e-1,
                                                    0,
                                                    0,
                                                    .2251112229516524153401395320539875329485,
                                                    .4694682253029562039431948525047387412553,
                                                    .8065792249988867707634161808995217981443,
                                                    0,
                                                    -.6071194891777959797672951465256217122488,
                                                    .5686113944047569241147603178766138153594e-1};
  static constexpr int order = 6;
};

struct OdeControl {
  double fixed_step = 0;  // > 0: take steps of exactly this size (convergence studies)
  double min_step = 1e-12;
  double max_step = std::numeric_limits<double>::infinity();
  // Gustafsson-style PI step control, exponents as in Hairer & Wanner's DOPRI5.
  double safety = 0.9, beta = 0.04, grow_max = 5.0, shrink_min = 0.2;
};

// Stopped: on_step asked to end the integration after the step it saw (y, f are that step's end).
enum class OdeStatus { Ok, RhsFailed, StepUnderflow, Stopped };

struct OdeStats {
  std::size_t rhs_evaluations = 0, accepted = 0, rejected = 0;
  double t_reached = 0;  // end of the last accepted step
};

namespace ode_detail {

// One trial step of size hs from (t, y, f = f(t, y)) to tn = t + hs, the pair's own way: fills
// ynew, fnew = f(tn, ynew) and err = max_i |err_i| / tol_i. Returns false where rhs did.
template <std::size_t N, class Stage>
bool attempt(DormandPrince54, Stage&& stage, double t, double hs, double tn, const OdeVec<N>& y,
             const OdeVec<N>& f, const OdeVec<N>& tol, OdeVec<N>& ynew, OdeVec<N>& fnew,
             double& err) {
  using T = DormandPrince54;
  OdeVec<N> k2, k3, k4, k5, k6, ys;
  auto at = [&](double c, auto&& combine, OdeVec<N>& k) {
    for (std::size_t i = 0; i < N; ++i) ys[i] = y[i] + hs * combine(i);
    return stage(t + c * hs, ys, k);
  };
  const bool ok =
      at(
          T::c2, [&](std::size_t i) { return T::a21 * f[i]; }, k2) &&
      at(
          T::c3, [&](std::size_t i) { return T::a31 * f[i] + T::a32 * k2[i]; }, k3) &&
      at(
          T::c4, [&](std::size_t i) { return T::a41 * f[i] + T::a42 * k2[i] + T::a43 * k3[i]; },
          k4) &&
      at(
          T::c5,
          [&](std::size_t i) {
            return T::a51 * f[i] + T::a52 * k2[i] + T::a53 * k3[i] + T::a54 * k4[i];
          },
          k5) &&
      at(
          1.0,
          [&](std::size_t i) {
            return T::a61 * f[i] + T::a62 * k2[i] + T::a63 * k3[i] + T::a64 * k4[i] +
                   T::a65 * k5[i];
          },
          k6);
  if (!ok) return false;
  for (std::size_t i = 0; i < N; ++i) {
    ynew[i] =
        y[i] + hs * (T::b1 * f[i] + T::b3 * k3[i] + T::b4 * k4[i] + T::b5 * k5[i] + T::b6 * k6[i]);
  }
  // The FSAL stage is evaluated at the step's end time itself, so t1 is hit exactly.
  if (!stage(tn, ynew, fnew)) return false;
  err = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const double e = hs * (T::e1 * f[i] + T::e3 * k3[i] + T::e4 * k4[i] + T::e5 * k5[i] +
                           T::e6 * k6[i] + T::e7 * fnew[i]);
    err = std::max(err, std::abs(e) / tol[i]);
  }
  return true;
}

template <std::size_t N, class Stage>
bool attempt(Verner65, Stage&& stage, double t, double hs, double tn, const OdeVec<N>& y,
             const OdeVec<N>& f, const OdeVec<N>& tol, OdeVec<N>& ynew, OdeVec<N>& fnew,
             double& err) {
  using T = Verner65;
  constexpr std::size_t S = T::stages;
  std::array<OdeVec<N>, S> k;
  k[0] = f;
  OdeVec<N> ys;
  // Each stage waits for the one before it: its term is added last, already scaled by hs, so
  // that only a multiply and an add separate one stage's result from the next stage's input.
  for (std::size_t s = 1; s + 1 < S; ++s) {
    for (std::size_t i = 0; i < N; ++i) {
      double sum = 0;
      for (std::size_t j = 0; j + 1 < s; ++j) sum += T::a[s][j] * k[j][i];
      ys[i] = (y[i] + hs * sum) + (hs * T::a[s][s - 1]) * k[s - 1][i];
    }
    if (!stage(t + T::c[s] * hs, ys, k[s])) return false;
  }
  for (std::size_t i = 0; i < N; ++i) {
    double sum = 0;
    for (std::size_t j = 0; j + 2 < S; ++j) sum += T::b[j] * k[j][i];
    ynew[i] = (y[i] + hs * sum) + (hs * T::b[S - 2]) * k[S - 2][i];
  }
  if (!stage(tn, ynew, fnew)) return false;
  k[S - 1] = fnew;
  err = 0;
  for (std::size_t i = 0; i < N; ++i) {
    double e = 0;
    for (std::size_t j = 0; j < S; ++j) e += (T::b[j] - T::b_hat[j]) * k[j][i];
    err = std::max(err, std::abs(hs * e) / tol[i]);
  }
  return true;
}

}  // namespace ode_detail

// Integrates y' = f(t, y) from t0 to t1 (no breakpoint inside: the caller splits there) with the
// pair `Method`. `rhs(t, y, f)` returns false where f is undefined; the step is then retried
// smaller, so a trial stage that strays outside the system's domain does not end the run. The
// error of each step is max_i |err_i| / tol_i. On entry f = f(t0, y) and h is the step to try; on
// exit y, f belong to t1 and h is the step to try next. `on_step(ta, ya, fa, tb, yb, fb)` sees
// every accepted step, for dense output; if it returns a bool, false ends the integration at tb
// (OdeStatus::Stopped, stats.t_reached = tb).
template <class Method, std::size_t N, class Rhs, class OnStep>
OdeStatus integrate_rk(Rhs&& rhs, double t0, double t1, OdeVec<N>& y, OdeVec<N>& f, double& h,
                       const OdeVec<N>& tol, const OdeControl& ctl, OnStep&& on_step,
                       OdeStats& stats) {
  constexpr double alpha = 1.0 / Method::order;
  const double beta = ctl.beta;
  double t = t0;
  double err_old = 1e-4;
  bool rejected_last = false;
  if (ctl.fixed_step > 0) h = ctl.fixed_step;
  stats.t_reached = t0;
  OdeVec<N> ynew, fnew;
  auto stage = [&](double ts, const OdeVec<N>& ys, OdeVec<N>& k) {
    ++stats.rhs_evaluations;
    return rhs(ts, ys, k);
  };
  while (t < t1) {
    h = std::min(h, ctl.max_step);
    const double remaining = t1 - t;
    // Stretch by a hair rather than leave a sliver step that would cost a full step.
    const bool last = h >= remaining * (1 - 1e-9);
    const double hs = last ? remaining : h;
    const double tn = last ? t1 : t + hs;
    double err = 0;
    bool ok = ode_detail::attempt<N>(Method{}, stage, t, hs, tn, y, f, tol, ynew, fnew, err);
    ok = ok && std::isfinite(err);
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
      bool go_on = true;
      if constexpr (std::is_same_v<decltype(on_step(t, y, f, tn, ynew, fnew)), bool>) {
        go_on = on_step(t, y, f, tn, ynew, fnew);
      } else {
        on_step(t, y, f, tn, ynew, fnew);
      }
      t = tn;
      stats.t_reached = tn;
      y = ynew;
      f = fnew;
      if (!go_on) return OdeStatus::Stopped;
      if (ctl.fixed_step > 0) continue;
      const double e = std::max(err, 1e-10);
      double fac = ctl.safety * std::pow(e, -(alpha - 0.75 * beta)) * std::pow(err_old, beta);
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

template <std::size_t N, class Rhs, class OnStep>
OdeStatus integrate_dp54(Rhs&& rhs, double t0, double t1, OdeVec<N>& y, OdeVec<N>& f, double& h,
                         const OdeVec<N>& tol, const OdeControl& ctl, OnStep&& on_step,
                         OdeStats& stats) {
  return integrate_rk<DormandPrince54, N>(rhs, t0, t1, y, f, h, tol, ctl, on_step, stats);
}

template <std::size_t N, class Rhs, class OnStep>
OdeStatus integrate_verner65(Rhs&& rhs, double t0, double t1, OdeVec<N>& y, OdeVec<N>& f, double& h,
                             const OdeVec<N>& tol, const OdeControl& ctl, OnStep&& on_step,
                             OdeStats& stats) {
  return integrate_rk<Verner65, N>(rhs, t0, t1, y, f, h, tol, ctl, on_step, stats);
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
