// SPDX-License-Identifier: GPL-3.0-or-later
// The integrator is internal to the core, so this reaches into core/src for it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../../core/src/ode.hpp"

namespace dualcrane::detail {
namespace {

TEST(DormandPrince, TableauSatisfiesTheQuadratureOrderConditions) {
  using T = DormandPrince54;
  const double c[] = {0, T::c2, T::c3, T::c4, T::c5, 1, 1};
  const double b[] = {T::b1, 0, T::b3, T::b4, T::b5, T::b6, 0};
  const double e[] = {T::e1, 0, T::e3, T::e4, T::e5, T::e6, T::e7};
  for (int k = 0; k < 5; ++k) {
    double sb = 0, se = 0;
    for (int i = 0; i < 7; ++i) {
      sb += b[i] * std::pow(c[i], k);
      se += e[i] * std::pow(c[i], k);
    }
    EXPECT_NEAR(sb, 1.0 / (k + 1), 1e-15) << k;  // 5th-order weights integrate c^k exactly
    if (k < 4) {
      EXPECT_NEAR(se, 0.0, 1e-15) << k;  // so do the 4th-order ones, up to c^3...
    }
  }
  double se4 = 0;
  for (int i = 0; i < 7; ++i) se4 += e[i] * std::pow(c[i], 4);
  EXPECT_GT(std::abs(se4), 1e-5);  // ...but not c^4: the estimate sees the h^5 term
}

// y'' = -y from (1, 0) over 10 s in fixed steps h: the error against (cos t, -sin t), and the
// run's statistics in `st`.
template <class Method>
double oscillator_error(double h, OdeStats& st) {
  auto rhs = [](double, const OdeVec<2>& y, OdeVec<2>& f) {
    f = {y[1], -y[0]};
    return true;
  };
  OdeVec<2> y{1, 0}, f{0, -1};
  double hh = h;
  OdeControl ctl;
  ctl.fixed_step = h;
  auto none = [](double, const OdeVec<2>&, const OdeVec<2>&, double, const OdeVec<2>&,
                 const OdeVec<2>&) {};
  EXPECT_EQ((integrate_rk<Method, 2>(rhs, 0, 10, y, f, hh, {1, 1}, ctl, none, st)), OdeStatus::Ok);
  return std::hypot(y[0] - std::cos(10.0), y[1] + std::sin(10.0));
}

TEST(DormandPrince, HarmonicOscillatorConvergesAtFifthOrderWithFixedSteps) {
  std::vector<double> err;
  for (double h : {0.2, 0.1, 0.05}) {
    OdeStats st;
    err.push_back(oscillator_error<DormandPrince54>(h, st));
  }
  EXPECT_NEAR(std::log2(err[0] / err[1]), 5.0, 0.3);
  EXPECT_NEAR(std::log2(err[1] / err[2]), 5.0, 0.3);
}

TEST(DormandPrince, AdaptiveStepsTileTheIntervalAndLandOnItsEnd) {
  auto rhs = [](double t, const OdeVec<1>& y, OdeVec<1>& f) {
    f = {std::cos(t) * y[0]};
    return true;
  };
  OdeVec<1> y{1}, f{1};
  double h = 0.3, last = 0;
  int steps = 0;
  OdeStats st;
  auto check = [&](double t0, const OdeVec<1>&, const OdeVec<1>&, double t1, const OdeVec<1>&,
                   const OdeVec<1>&) {
    EXPECT_EQ(t0, last);
    last = t1;
    ++steps;
  };
  ASSERT_EQ(integrate_dp54<1>(rhs, 0, 7.3, y, f, h, {1e-10}, OdeControl{}, check, st),
            OdeStatus::Ok);
  EXPECT_EQ(last, 7.3);
  EXPECT_GT(steps, 10);
  EXPECT_NEAR(y[0], std::exp(std::sin(7.3)), 1e-8);
}

// f is undefined beyond t = 1: steps reaching past it are retried smaller until they cannot.
// `integrate` is one of the integrators, called as integrate_dp54<1> is.
template <class Integrate>
void expect_undefined_rhs_shrinks_the_step_then_gives_up(Integrate integrate) {
  auto rhs = [](double t, const OdeVec<1>&, OdeVec<1>& f) {
    f = {1};
    return t <= 1;
  };
  OdeVec<1> y{0}, f{1};
  double h = 0.5;
  OdeStats st;
  auto none = [](double, const OdeVec<1>&, const OdeVec<1>&, double, const OdeVec<1>&,
                 const OdeVec<1>&) {};
  EXPECT_EQ(integrate(rhs, 0.0, 2.0, y, f, h, OdeVec<1>{1e-8}, OdeControl{}, none, st),
            OdeStatus::RhsFailed);
  EXPECT_NEAR(y[0], 1.0, 1e-9);  // it got as close to the edge as the step floor allows
}

TEST(DormandPrince, UndefinedRightHandSideShrinksTheStepThenGivesUp) {
  expect_undefined_rhs_shrinks_the_step_then_gives_up(
      [](auto&&... args) { return integrate_dp54<1>(args...); });
}

TEST(Verner65, TableauIsConsistentAndSatisfiesTheQuadratureOrderConditions) {
  using T = Verner65;
  // Each stage's weights sum to its node (so a stage sees t + c h), the FSAL stage's being the
  // 6th-order weights at c = 1.
  for (std::size_t i = 1; i + 1 < T::stages; ++i) {
    double sum = 0;
    for (double w : T::a[i]) sum += w;
    EXPECT_NEAR(sum, T::c[i], 1e-13) << i;  // weights up to ~200: rounding of ~1e-14
  }
  EXPECT_EQ(T::c[T::stages - 1], 1.0);
  for (int k = 0; k < 7; ++k) {
    double sb = 0, sh = 0;
    for (std::size_t i = 0; i < T::stages; ++i) {
      sb += T::b[i] * std::pow(T::c[i], k);
      sh += T::b_hat[i] * std::pow(T::c[i], k);
    }
    if (k < 6) {
      EXPECT_NEAR(sb, 1.0 / (k + 1), 1e-13) << k;  // 6th-order weights integrate c^k exactly
    }
    if (k < 5) {
      EXPECT_NEAR(sh, 1.0 / (k + 1), 1e-13) << k;  // the embedded 5th-order ones up to c^4
    }
    if (k == 6) {
      // Not 7th order, though close to it (8e-7): rates near 7 at moderate steps below.
      EXPECT_GT(std::abs(sb - 1.0 / 7), 1e-7);
      EXPECT_LT(std::abs(sb - 1.0 / 7), 1e-5);
    }
  }
}

// y' = cos(t) y, y = exp(sin t): time-dependent, so wrong nodes c would show.
template <class Method>
double fixed_step_error(double h) {
  auto rhs = [](double t, const OdeVec<1>& y, OdeVec<1>& f) {
    f = {std::cos(t) * y[0]};
    return true;
  };
  OdeVec<1> y{1}, f{1};
  double hh = h;
  OdeControl ctl;
  ctl.fixed_step = h;
  OdeStats st;
  auto none = [](double, const OdeVec<1>&, const OdeVec<1>&, double, const OdeVec<1>&,
                 const OdeVec<1>&) {};
  EXPECT_EQ((integrate_rk<Method, 1>(rhs, 0, 8, y, f, hh, {1}, ctl, none, st)), OdeStatus::Ok);
  return std::abs(y[0] - std::exp(std::sin(8.0)));
}

// At least 6th order. The measured rate is near 7 at these steps, where the 7th-order terms,
// whose quadrature error is small in this pair (see above), still dominate; a 5th-order pair
// shows 5.
TEST(Verner65, NonAutonomousProblemConvergesAtSixthOrderWithFixedSteps) {
  const double e1 = fixed_step_error<Verner65>(0.4), e2 = fixed_step_error<Verner65>(0.2),
               e3 = fixed_step_error<Verner65>(0.1);
  EXPECT_GT(std::log2(e1 / e2), 5.7);
  EXPECT_LT(std::log2(e1 / e2), 7.4);
  EXPECT_GT(std::log2(e2 / e3), 5.7);
  EXPECT_LT(std::log2(e2 / e3), 7.4);
  // The same check of the 5(4) pair's order on this problem, so the test can tell them apart.
  const double d1 = fixed_step_error<DormandPrince54>(0.2),
               d2 = fixed_step_error<DormandPrince54>(0.1);
  EXPECT_NEAR(std::log2(d1 / d2), 5.0, 0.4);
}

TEST(Verner65, HarmonicOscillatorConvergesAtSixthOrderWithFixedSteps) {
  std::vector<double> err;
  for (double h : {0.8, 0.4, 0.2}) {
    OdeStats st;
    err.push_back(oscillator_error<Verner65>(h, st));
    EXPECT_EQ(st.rhs_evaluations, 8 * st.accepted);  // FSAL: 8 new stages per step
  }
  for (std::size_t i = 0; i + 1 < err.size(); ++i) {
    EXPECT_GT(std::log2(err[i] / err[i + 1]), 5.7) << i;
    EXPECT_LT(std::log2(err[i] / err[i + 1]), 7.4) << i;
  }
}

TEST(Verner65, AdaptiveStepsTileTheIntervalAndMeetTheTolerance) {
  auto rhs = [](double t, const OdeVec<1>& y, OdeVec<1>& f) {
    f = {std::cos(t) * y[0]};
    return true;
  };
  auto run = [&](auto method, OdeStats& st) {
    OdeVec<1> y{1}, f{1};
    double h = 0.3, last = 0;
    auto check = [&](double t0, const OdeVec<1>&, const OdeVec<1>&, double t1, const OdeVec<1>&,
                     const OdeVec<1>&) {
      EXPECT_EQ(t0, last);
      last = t1;
    };
    EXPECT_EQ(
        (integrate_rk<decltype(method), 1>(rhs, 0, 7.3, y, f, h, {1e-10}, OdeControl{}, check, st)),
        OdeStatus::Ok);
    EXPECT_EQ(last, 7.3);
    return std::abs(y[0] - std::exp(std::sin(7.3)));
  };
  // At one tolerance the 6(5) pair's error estimate (5th order) is as cautious as the 5(4)
  // pair's: similar step counts, a smaller actual error. Its gain is a looser tolerance for the
  // same accuracy (docs/performance.md).
  OdeStats v, d;
  const double ev = run(Verner65{}, v), ed = run(DormandPrince54{}, d);
  EXPECT_LT(ev, 1e-8);
  EXPECT_LT(ed, 1e-8);
  EXPECT_LT(ev, ed);
  EXPECT_GT(v.accepted, 5u);
}

TEST(Verner65, UndefinedRightHandSideShrinksTheStepThenGivesUp) {
  expect_undefined_rhs_shrinks_the_step_then_gives_up(
      [](auto&&... args) { return integrate_verner65<1>(args...); });
}

TEST(QuinticHermite, ReproducesQuinticsExactly) {
  auto q = [](double t) { return 1 - 2 * t + 0.5 * t * t + 3 * std::pow(t, 3) - std::pow(t, 5); };
  auto v = [](double t) { return -2 + t + 9 * t * t - 5 * std::pow(t, 4); };
  auto a = [](double t) { return 1 + 18 * t - 20 * std::pow(t, 3); };
  const double t0 = 0.3, t1 = 1.1, h = t1 - t0;
  const QuinticHermite H(q(t0), v(t0), a(t0), q(t1), v(t1), a(t1), h);
  for (double s = 0; s <= 1.0; s += 0.125) {
    EXPECT_NEAR(H.position(s), q(t0 + s * h), 1e-13) << s;
    EXPECT_NEAR(H.velocity(s), v(t0 + s * h), 1e-12) << s;
  }
}

}  // namespace
}  // namespace dualcrane::detail
