// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core_support.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/trajectory.hpp"

namespace dualcrane {
namespace {

bool near_breakpoint(const Trajectory& tr, double t, double margin) {
  for (double b : tr.breakpoints())
    if (std::abs(t - b) < margin) return true;
  return false;
}

// Central differences of position/velocity must agree with the analytic velocity/acceleration
// wherever the motion is smooth (away from its breakpoints).
void expect_consistent_derivatives(const Trajectory& tr, double scale_v, double scale_a) {
  const double h = 1e-5, end = tr.duration() * 1.1 + 1;
  int checked = 0;
  for (double t = -0.5; t < end; t += end / 997) {
    if (near_breakpoint(tr, t, 3 * h)) continue;
    const double dv = (tr.position(t + h) - tr.position(t - h)) / (2 * h);
    const double da = (tr.velocity(t + h) - tr.velocity(t - h)) / (2 * h);
    ASSERT_NEAR(dv, tr.velocity(t), 1e-6 * scale_v) << tr.describe() << " t=" << t;
    ASSERT_NEAR(da, tr.acceleration(t), 1e-5 * scale_a) << tr.describe() << " t=" << t;
    ++checked;
  }
  EXPECT_GT(checked, 900);
}

// Position and velocity never jump, even at the corners where acceleration does: across 2e they
// change by no more than 2e times the largest speed / acceleration.
void expect_continuous(const Trajectory& tr, double max_v, double max_a) {
  for (double b : tr.breakpoints()) {
    const double e = 1e-9;
    EXPECT_NEAR(tr.position(b - e), tr.position(b + e), 2.5 * e * max_v + 1e-14) << "t=" << b;
    EXPECT_NEAR(tr.velocity(b - e), tr.velocity(b + e), 2.5 * e * max_a + 1e-14) << "t=" << b;
  }
}

struct Limits {
  double v, a, j;
};

// Sampled envelope: speed, acceleration and (away from corners) jerk inside the limits, with a
// monotone approach for rest-to-rest moves.
void expect_within_limits(const Trajectory& tr, const Limits& lim) {
  const double h = 1e-6;
  const double sign = tr.final_position() < 0 ? -1 : 1;
  for (double t = 0; t <= tr.duration(); t += tr.duration() / 4999) {
    EXPECT_LE(std::abs(tr.velocity(t)), lim.v * (1 + 1e-12)) << "t=" << t;
    EXPECT_LE(std::abs(tr.acceleration(t)), lim.a * (1 + 1e-12)) << "t=" << t;
    EXPECT_GE(sign * tr.velocity(t), -1e-12) << "t=" << t;
    if (lim.j > 0 && !near_breakpoint(tr, t, 3 * h)) {
      const double jerk = (tr.acceleration(t + h) - tr.acceleration(t - h)) / (2 * h);
      EXPECT_LE(std::abs(jerk), lim.j * (1 + 1e-6)) << "t=" << t;
    }
  }
}

void expect_at_rest_after(const Trajectory& tr, double distance) {
  for (double t : {tr.duration(), tr.duration() + 0.5, tr.duration() + 100}) {
    EXPECT_NEAR(tr.position(t), distance, 1e-12 * std::abs(distance));
    EXPECT_EQ(tr.velocity(t), 0.0);
    EXPECT_EQ(tr.acceleration(t), 0.0);
  }
  EXPECT_DOUBLE_EQ(tr.final_position(), distance);
  for (double t : {-1.0, -1e-9}) {
    EXPECT_EQ(tr.position(t), 0.0);
    EXPECT_EQ(tr.velocity(t), 0.0);
  }
}

using testing::field_of;

TEST(TrajectoryExponential, MatchesClosedFormAndSettlesWithinOneMicrometre) {
  const double alpha = 10, beta = 0.08;
  auto tr = make_exponential(alpha, beta);
  EXPECT_DOUBLE_EQ(tr->final_position(), alpha);
  const double T = tr->duration();
  // Definition of duration(): within 1 um of the end, and not long before that.
  EXPECT_NEAR(std::abs(alpha - tr->position(T)), 1e-6, 1e-9);
  EXPECT_GT(std::abs(alpha - tr->position(0.99 * T)), 1e-6);
  // Velocity peak of alpha(1 - exp(-beta t^2)) at t = 1/sqrt(2 beta): alpha sqrt(2 beta/e).
  const double tp = 1 / std::sqrt(2 * beta);
  EXPECT_NEAR(tr->velocity(tp), alpha * std::sqrt(2 * beta / std::exp(1.0)), 1e-12);
  EXPECT_NEAR(tr->acceleration(tp), 0.0, 1e-12);
  EXPECT_NEAR(tr->acceleration(0), 2 * alpha * beta, 1e-15);
  const std::span<const double> bp = tr->breakpoints();
  EXPECT_EQ(std::vector<double>(bp.begin(), bp.end()), std::vector<double>{0.0});
  expect_consistent_derivatives(*tr, 2.0, 2.0);
}

TEST(TrajectoryExponential, StoppedAfterIsWhereTheDecayingSpeedFallsBelowTheLimit) {
  for (auto [alpha, beta] : {std::pair{10.0, 0.08}, {-1.7, 0.2}, {0.5, 3.0}}) {
    auto tr = make_exponential(alpha, beta);
    const double peak = std::abs(alpha) * std::sqrt(2 * beta / std::exp(1.0));
    for (double v : {0.1 * peak, 1e-3, 1e-4}) {
      SCOPED_TRACE(tr->describe() + " v=" + std::to_string(v));
      const double t = tr->stopped_after(v);
      // The root of 2 |alpha| beta t exp(-beta t^2) = v on the decaying side, to its margin
      // (1e-9 in t, which moves the speed by 2 beta t^2 times as much).
      EXPECT_GT(t, 1 / std::sqrt(2 * beta));
      EXPECT_NEAR(2 * std::abs(alpha) * beta * t * std::exp(-beta * t * t), v, 1e-7 * v);
      EXPECT_GT(std::abs(tr->velocity(t * (1 - 1e-6))), v);
      for (double u = t; u < tr->duration() + 5; u += 1e-3) ASSERT_LE(std::abs(tr->velocity(u)), v);
    }
    // Never faster than the limit: stopped from the start; a limit too small to be reached
    // before the 1 um end: that end, where the motion counts as complete.
    EXPECT_EQ(tr->stopped_after(1.01 * peak), 0.0);
    EXPECT_GT(std::abs(tr->velocity(tr->duration())), 1e-9);
    EXPECT_EQ(tr->stopped_after(1e-9), tr->duration());
  }
}

TEST(TrajectoryExponential, BackwardsIsTheMirrorImage) {
  auto fwd = make_exponential(1.7, 0.2), back = make_exponential(-1.7, 0.2);
  EXPECT_DOUBLE_EQ(fwd->duration(), back->duration());
  for (double t : {0.0, 0.3, 1.0, 2.5, 9.0}) {
    EXPECT_DOUBLE_EQ(back->position(t), -fwd->position(t));
    EXPECT_DOUBLE_EQ(back->velocity(t), -fwd->velocity(t));
    EXPECT_DOUBLE_EQ(back->acceleration(t), -fwd->acceleration(t));
  }
}

TEST(TrajectoryExponential, RejectsBadParametersNamingThem) {
  EXPECT_EQ(field_of([] { make_exponential(0, 0.08); }), "move.alpha");
  EXPECT_EQ(field_of([] { make_exponential(NAN, 0.08); }), "move.alpha");
  EXPECT_EQ(field_of([] { make_exponential(10, 0); }), "move.beta");
  EXPECT_EQ(field_of([] { make_exponential(10, -1); }), "move.beta");
  EXPECT_EQ(field_of([] { make_exponential(10, INFINITY); }), "move.beta");
  try {
    make_exponential(10, -1);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("move.beta"), std::string::npos) << m;
    EXPECT_NE(m.find("-1"), std::string::npos) << m;
    EXPECT_NE(m.find("(allowed: 0 < value <= 10 1/s^2)"), std::string::npos) << m;
  }
}

TEST(TrajectoryTrapezoid, CruisingMoveHasTheTextbookTiming) {
  const double L = 8, V = 0.8, A = 0.4;
  auto tr = make_trapezoid(L, V, A);
  // Ramps of V/A each and a cruise covering the rest: T = L/V + V/A.
  EXPECT_NEAR(tr->duration(), L / V + V / A, 1e-12);
  const auto bp = tr->breakpoints();
  ASSERT_EQ(bp.size(), 4u);
  EXPECT_NEAR(bp[1], V / A, 1e-12);
  EXPECT_NEAR(bp[2], L / V, 1e-12);
  EXPECT_NEAR(tr->velocity(tr->duration() / 2), V, 1e-12);
  expect_at_rest_after(*tr, L);
  expect_within_limits(*tr, {V, A, 0});
  expect_continuous(*tr, V, A);
  expect_consistent_derivatives(*tr, V, A);
}

TEST(TrajectoryTrapezoid, ShortMoveIsTriangular) {
  const double L = 0.5, V = 0.8, A = 0.4;  // L < V^2/A
  auto tr = make_trapezoid(L, V, A);
  EXPECT_NEAR(tr->duration(), 2 * std::sqrt(L / A), 1e-12);
  EXPECT_EQ(tr->breakpoints().size(), 3u);
  EXPECT_NEAR(tr->velocity(tr->duration() / 2 - 1e-12), std::sqrt(L * A), 1e-9);
  expect_at_rest_after(*tr, L);
  expect_within_limits(*tr, {V, A, 0});
  expect_continuous(*tr, V, A);
}

TEST(TrajectoryTrapezoid, ExactlyReachingVmaxHasNoCruise) {
  auto tr = make_trapezoid(1.6, 0.8, 0.4);  // L = V^2/A
  EXPECT_EQ(tr->breakpoints().size(), 3u);
  expect_at_rest_after(*tr, 1.6);
}

TEST(TrajectoryTrapezoid, BackwardsIsTheMirrorImage) {
  auto fwd = make_trapezoid(8, 0.8, 0.4), back = make_trapezoid(-8, 0.8, 0.4);
  expect_at_rest_after(*back, -8);
  for (double t = 0; t < 13; t += 0.37) {
    EXPECT_DOUBLE_EQ(back->position(t), -fwd->position(t));
    EXPECT_DOUBLE_EQ(back->velocity(t), -fwd->velocity(t));
  }
  expect_within_limits(*back, {0.8, 0.4, 0});
}

TEST(TrajectoryTrapezoid, RejectsBadParametersNamingThem) {
  EXPECT_EQ(field_of([] { make_trapezoid(0, 0.8, 0.4); }), "move.distance");
  EXPECT_EQ(field_of([] { make_trapezoid(INFINITY, 0.8, 0.4); }), "move.distance");
  EXPECT_EQ(field_of([] { make_trapezoid(8, 0, 0.4); }), "move.max_velocity");
  EXPECT_EQ(field_of([] { make_trapezoid(8, -1, 0.4); }), "move.max_velocity");
  EXPECT_EQ(field_of([] { make_trapezoid(8, 0.8, 0); }), "move.max_acceleration");
  EXPECT_EQ(field_of([] { make_trapezoid(8, 0.8, NAN); }), "move.max_acceleration");
}

TEST(TrajectoryScurve, FullSevenSegmentMoveHasTheTextbookTiming) {
  const double L = 8, V = 0.8, A = 0.4, J = 1;
  auto tr = make_scurve(L, V, A, J);
  // Each ramp lasts V/A + A/J and covers V (V/A + A/J)/2; the cruise covers the rest.
  EXPECT_NEAR(tr->duration(), L / V + V / A + A / J, 1e-12);
  EXPECT_EQ(tr->breakpoints().size(), 8u);
  expect_at_rest_after(*tr, L);
  expect_within_limits(*tr, {V, A, J});
  expect_continuous(*tr, V, A);
  // Acceleration is continuous too for a jerk-limited move.
  for (double b : tr->breakpoints())
    EXPECT_NEAR(tr->acceleration(b - 1e-9), tr->acceleration(b + 1e-9), 1e-8);
  expect_consistent_derivatives(*tr, V, A);
  EXPECT_NEAR(tr->velocity(tr->duration() / 2), V, 1e-12);
}

TEST(TrajectoryScurve, AccelerationLimitNotReached) {
  const double L = 8, V = 0.1, A = 0.4, J = 1;  // V J < A^2: pure jerk ramps of sqrt(V/J)
  auto tr = make_scurve(L, V, A, J);
  EXPECT_NEAR(tr->duration(), L / V + 2 * std::sqrt(V / J), 1e-10);
  EXPECT_EQ(tr->breakpoints().size(), 6u);
  expect_at_rest_after(*tr, L);
  expect_within_limits(*tr, {V, A, J});
  expect_continuous(*tr, V, A);
  expect_consistent_derivatives(*tr, V, A);
}

TEST(TrajectoryScurve, ShortMovesNeverCruiseAndStillRespectTheLimits) {
  for (double L : {1e-3, 0.05, 0.3, 0.7, 1.0}) {
    auto tr = make_scurve(L, 0.8, 0.4, 1);
    SCOPED_TRACE(tr->describe());
    expect_at_rest_after(*tr, L);
    expect_within_limits(*tr, {0.8, 0.4, 1});
    expect_continuous(*tr, 0.8, 0.4);
    expect_consistent_derivatives(*tr, 0.8, 0.4);
    // Without a cruise the speed peaks only at mid-move.
    const double vmid = tr->velocity(tr->duration() / 2);
    for (double t = 0; t < tr->duration(); t += tr->duration() / 101)
      EXPECT_LE(tr->velocity(t), vmid + 1e-12);
  }
}

TEST(TrajectoryScurve, BackwardsIsTheMirrorImage) {
  auto fwd = make_scurve(3, 0.8, 0.4, 1), back = make_scurve(-3, 0.8, 0.4, 1);
  expect_at_rest_after(*back, -3);
  for (double t = 0; t < 12; t += 0.37) {
    EXPECT_DOUBLE_EQ(back->position(t), -fwd->position(t));
    EXPECT_DOUBLE_EQ(back->acceleration(t), -fwd->acceleration(t));
  }
}

TEST(TrajectoryScurve, RejectsBadParametersNamingThem) {
  EXPECT_EQ(field_of([] { make_scurve(0, 0.8, 0.4, 1); }), "move.distance");
  EXPECT_EQ(field_of([] { make_scurve(8, -0.8, 0.4, 1); }), "move.max_velocity");
  EXPECT_EQ(field_of([] { make_scurve(8, 0.8, 0, 1); }), "move.max_acceleration");
  EXPECT_EQ(field_of([] { make_scurve(8, 0.8, 0.4, 0); }), "move.max_jerk");
  EXPECT_EQ(field_of([] { make_scurve(8, 0.8, 0.4, NAN); }), "move.max_jerk");
}

// A profile that names its breakpoints in any order, repeats included.
class Listed final : public Trajectory {
 public:
  explicit Listed(std::vector<double> times) { set_breakpoints(std::move(times)); }
  double position(double) const override { return 0; }
  double velocity(double) const override { return 0; }
  double acceleration(double) const override { return 0; }
  double duration() const override { return 3; }
  double final_position() const override { return 0; }
  std::string describe() const override { return "listed"; }
};

TEST(Trajectory, BreakpointsAreKeptAscendingAndEachOnce) {
  const Listed tr({2.5, 0, 1, 2.5, 1, -0.5});
  const std::span<const double> bp = tr.breakpoints();
  EXPECT_EQ(std::vector<double>(bp.begin(), bp.end()), (std::vector<double>{-0.5, 0, 1, 2.5}));
  // A span of the profile's own data: the same storage every time it is asked.
  EXPECT_EQ(tr.breakpoints().data(), bp.data());
}

TEST(Trajectory, ABreakpointThatIsNotFiniteIsAProfilesBug) {
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(Listed({0, bad, 1}), std::invalid_argument) << bad;
  }
}

TEST(TrajectoryStationary, StaysAtZero) {
  auto tr = make_stationary();
  for (double t : {-1.0, 0.0, 5.0}) {
    EXPECT_EQ(tr->position(t), 0.0);
    EXPECT_EQ(tr->velocity(t), 0.0);
    EXPECT_EQ(tr->acceleration(t), 0.0);
  }
  EXPECT_EQ(tr->duration(), 0.0);
  EXPECT_TRUE(tr->breakpoints().empty());
}

// --- shaped trajectories -------------------------------------------------------------------

TEST(TrajectoryShaped, EndsWhereTheBaseEndsAndLastsLongerByTheShaper) {
  const double T = 4.18;
  for (ShaperType type : all_shaper_types()) {
    const Shaper s = design_shaper(type, T, {0.05, 0.1});
    for (TrajectoryPtr base :
         {make_exponential(10, 0.08), make_trapezoid(-8, 0.8, 0.4), make_scurve(8, 0.8, 0.4, 1)}) {
      auto sh = make_shaped(base, s);
      SCOPED_TRACE(sh->describe());
      EXPECT_NEAR(sh->final_position(), base->final_position(), 1e-12);
      EXPECT_NEAR(sh->duration(), base->duration() + s.duration(), 1e-12);
      EXPECT_NEAR(sh->position(sh->duration() + 1), base->final_position(), 1e-6);
      EXPECT_EQ(sh->position(0), 0.0);
    }
  }
}

TEST(TrajectoryShaped, BreakpointsAreTheBaseCornersShiftedByEveryImpulse) {
  const Shaper s = design_shaper(ShaperType::ZVD, 4.18);
  auto base = make_trapezoid(8, 0.8, 0.4);
  auto sh = make_shaped(base, s);
  const auto bp = sh->breakpoints();
  for (const auto& imp : s.impulses) {
    for (double b : base->breakpoints()) {
      const bool found = std::any_of(
          bp.begin(), bp.end(), [&](double x) { return std::abs(x - (b + imp.time)) < 1e-12; });
      EXPECT_TRUE(found) << b + imp.time;
    }
  }
  EXPECT_TRUE(std::is_sorted(bp.begin(), bp.end()));
  EXPECT_EQ(std::adjacent_find(bp.begin(), bp.end()), bp.end());
  // Between two adjacent breakpoints the shaped acceleration is smooth (here: constant).
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    const double a = bp[i] + 1e-6, b = bp[i + 1] - 1e-6;
    EXPECT_NEAR(sh->acceleration(a), sh->acceleration(b), 1e-12) << bp[i];
  }
}

TEST(TrajectoryShaped, DerivativesAreExactAndMotionContinuousAcrossImpulses) {
  for (ShaperType type :
       {ShaperType::ZVD, ShaperType::EI, ShaperType::ThreeEqual, ShaperType::EI3}) {
    const Shaper s = design_shaper(type, 4.18, {0.02, 0.1});
    for (TrajectoryPtr base :
         {make_exponential(10, 0.08), make_scurve(8, 0.8, 0.4, 1), make_trapezoid(8, 0.8, 0.4)}) {
      auto sh = make_shaped(base, s);
      SCOPED_TRACE(sh->describe());
      expect_consistent_derivatives(*sh, 2.0, 2.0);
      expect_continuous(*sh, 3, 2);
    }
  }
}

TEST(TrajectoryShaped, ShapingNeverRaisesTheSpeedOrAccelerationEnvelope) {
  // A convex combination of delayed copies with positive weights cannot exceed the base's
  // limits: the shaped move keeps the drive inside its ratings.
  auto base = make_scurve(8, 0.8, 0.4, 1);
  for (ShaperType type : all_shaper_types()) {
    auto sh = make_shaped(base, design_shaper(type, 4.18));
    SCOPED_TRACE(to_string(type));
    expect_within_limits(*sh, {0.8, 0.4, 1});
  }
}

TEST(TrajectoryShaped, StoppedAfterBoundsTheShapedSpeed) {
  for (ShaperType type : all_shaper_types()) {
    const Shaper s = design_shaper(type, 4.18, {0.05, 0.1});
    for (TrajectoryPtr base :
         {make_exponential(10, 0.08), make_exponential(-3, 0.5), make_trapezoid(8, 0.8, 0.4)}) {
      auto sh = make_shaped(base, s);
      SCOPED_TRACE(sh->describe());
      for (double v : {1e-2, 1e-3}) {
        const double t = sh->stopped_after(v);
        EXPECT_LE(t, sh->duration());
        for (double u = t; u < sh->duration() + 5; u += 1e-3) {
          ASSERT_LE(std::abs(sh->velocity(u)), v) << u;
        }
      }
    }
    // For the asymptotic base the bound is the point: seconds before the 1 um end.
    auto sh = make_shaped(make_exponential(10, 0.08), s);
    EXPECT_LT(sh->stopped_after(1e-3), sh->duration() - 2);
  }
}

TEST(TrajectoryShaped, UnshapedIsTheBaseItself) {
  auto base = make_exponential(10, 0.08);
  auto sh = make_shaped(base, Shaper{});
  for (double t = -1; t < 20; t += 0.31) {
    EXPECT_EQ(sh->position(t), base->position(t));
    EXPECT_EQ(sh->acceleration(t), base->acceleration(t));
  }
  EXPECT_EQ(sh->duration(), base->duration());
}

}  // namespace
}  // namespace dualcrane
