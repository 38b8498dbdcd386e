// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "dualcrane/hoist.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/plant.hpp"
#include "dualcrane/realtime_shaper.hpp"

namespace dualcrane {
namespace {

constexpr double kDt = 0.02;
constexpr double kRad2Deg = 180.0 / 3.14159265358979323846;

// The ramp a held command makes from rest at t = 0, and its integral, in closed form.
double ramp_v(double tau, double v, double a) {
  return tau <= 0 ? 0.0 : std::min(a * tau, v);
}
double ramp_x(double tau, double v, double a) {
  if (tau <= 0) return 0;
  const double T = v / a;
  return tau <= T ? 0.5 * a * tau * tau : 0.5 * v * T + v * (tau - T);
}

std::vector<Shaper> every_shaper() {
  std::vector<Shaper> out{Shaper{}};
  for (ShaperType t : all_shaper_types()) out.push_back(design_shaper(t, 4.04));
  out.push_back(custom_shaper({0.0, 0.37, 1.13, 2.9}, {0.1, 0.4, 0.3, 0.2}));
  return out;
}

// A step of the command: the shaped speed is the staircase sum_i A_i ramp(t - t_i) of the
// ramp, and its position the same sum of the ramp's integral, at every cycle (impulse times
// off the cycle grid included), for every shaper.
TEST(RealtimeShaper, StepCommandIsTheShapersStaircaseConvolvedWithTheRamp) {
  const double v = 0.5, a = 0.5;  // the ramp ends on a cycle (1 s): linear between samples
  for (const Shaper& s : every_shaper()) {
    RampLimiter ramp(v, a);
    RealtimeShaper rt(s, kDt);
    rt.reset(0, 0);
    double worst_v = 0, worst_x = 0;
    for (int k = 1; k * kDt < s.duration() + 3; ++k) {
      const double t = k * kDt;
      rt.step(t, ramp.step(1.0, kDt));
      // The reference starts ramping at the first cycle after the command: t0 = 0.
      double ev = 0, ex = 0;
      for (const Impulse& p : s.impulses) {
        ev += p.amplitude * ramp_v(t - p.time, v, a);
        ex += p.amplitude * ramp_x(t - p.time, v, a);
      }
      worst_v = std::max(worst_v, std::fabs(rt.velocity() - ev));
      worst_x = std::max(worst_x, std::fabs(rt.position() - ex));
    }
    EXPECT_LT(worst_v, 1e-9) << to_string(s.type);
    EXPECT_LT(worst_x, 1e-9) << to_string(s.type);
    EXPECT_NEAR(rt.velocity(), v, 1e-12) << to_string(s.type) << " cruises at the command";
  }
}

// Random commands (reversals, partial presses, releases): the shaped speed never exceeds the
// speed limit and changes by no more than the acceleration limit allows, for every shaper.
TEST(RealtimeShaper, ShapedSetpointStaysWithinSpeedAndAccelerationLimits) {
  const double v = 0.8, a = 0.6;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> cmd(-1.2, 1.2);
  for (const Shaper& s : every_shaper()) {
    RampLimiter ramp(v, a);
    RealtimeShaper rt(s, kDt);
    rt.reset(0, 0);
    double c = 0, prev = 0, max_v = 0, max_a = 0;
    for (int k = 1; k < 3000; ++k) {
      if (k % 97 == 0) c = cmd(rng);
      if (k % 401 == 0) c = 0;
      rt.step(k * kDt, ramp.step(c, kDt));
      max_v = std::max(max_v, std::fabs(rt.velocity()));
      max_a = std::max(max_a, std::fabs(rt.velocity() - prev) / kDt);
      prev = rt.velocity();
    }
    EXPECT_LE(max_v, v * (1 + 1e-12)) << to_string(s.type);
    EXPECT_LE(max_a, a * (1 + 1e-9)) << to_string(s.type);
    EXPECT_GT(max_a, 0.2 * a) << to_string(s.type) << ": the test did accelerate";
  }
}

// "Where it will stop": predicted at the release, met exactly when the reference then ramps
// to 0 and the shaper has run out. From the reference's position the rest lies the ramp's
// continuous v^2 / 2a further (within one cycle's travel): the shaper delays, it adds no
// distance of its own to the reference's.
TEST(RealtimeShaper, RestPositionPredictedAtReleaseIsWhereItStops) {
  const double v = 0.7, a = 0.45;
  for (const Shaper& s : every_shaper()) {
    for (const double c : {1.0, -0.63, 0.31}) {
      RampLimiter ramp(v, a);
      RealtimeShaper rt(s, kDt);
      rt.reset(0, 0);
      int k = 1;
      for (; k * kDt < 3.3; ++k) rt.step(k * kDt, ramp.step(c, kDt));
      const double predicted = rt.rest_position(ramp, kDt);
      // Asked one cycle ahead, before stepping, the same answer.
      RampLimiter ahead = ramp;
      RealtimeShaper one_more = rt;
      const double v_next = ahead.step(c, kDt);
      const double asked = one_more.rest_position_after(k * kDt, v_next, ahead, kDt);
      one_more.step(k * kDt, v_next);
      EXPECT_NEAR(asked, one_more.rest_position(ahead, kDt), 1e-12);
      const double ref_at_release = rt.reference_position();
      EXPECT_FALSE(rt.at_rest());
      for (; !rt.at_rest() && k < 100000; ++k) rt.step(k * kDt, ramp.step(0, kDt));
      ASSERT_TRUE(rt.at_rest());
      EXPECT_NEAR(rt.position(), predicted, 1e-9) << to_string(s.type) << " c = " << c;
      EXPECT_EQ(rt.velocity(), 0.0);
      // Against the continuous ramp from the speed held at the release.
      const double vr = std::fabs(c) * v;
      const double continuous = std::copysign(vr * vr / (2 * a), c);
      EXPECT_NEAR(predicted - ref_at_release, continuous, vr * kDt) << to_string(s.type);
    }
  }
}

// The shaped stop of a move: from a reference that has stood at v0, the output starts at v0
// (no jump in speed) and the position integral starts at 0.
TEST(RealtimeShaper, ResetFromAMovingReferenceContinuesItsSpeed) {
  const Shaper zvd = design_shaper(ShaperType::ZVD, 4.04);
  RampLimiter ramp(1.0, 0.5);
  ramp.reset(0.6);
  RealtimeShaper rt(zvd, kDt);
  rt.reset(10.0, 0.6);
  EXPECT_EQ(rt.velocity(), 0.6);
  EXPECT_EQ(rt.position(), 0.0);
  const double predicted = rt.rest_position(ramp, kDt);
  rt.step(10.0 + kDt, ramp.step(0, kDt));
  // Over one cycle the oldest taps still see 0.6: x grows by about v0 dt.
  EXPECT_NEAR(rt.position(), 0.6 * kDt, 0.5 * kDt * kDt);
  for (int k = 2; !rt.at_rest(); ++k) rt.step(10.0 + k * kDt, ramp.step(0, kDt));
  EXPECT_NEAR(rt.position(), predicted, 1e-9);
  // Continuous: v0 * (sum A_i t_i) added by the shaper, plus the ramp's v0^2 / 2a.
  double mean_t = 0;
  for (const Impulse& p : zvd.impulses) mean_t += p.amplitude * p.time;
  EXPECT_NEAR(rt.position(), 0.6 * mean_t + 0.36 / 1.0, 0.6 * kDt);
}

// The linear pendulum behind the tandem (PayloadPlant at small swing): a jog started and held
// with a ZV shaper designed for the plant's exact linearised period leaves the load still
// while cruising and after the release; the same jog unshaped leaves it swinging.
struct JogSwing {
  double cruise_deg = 0, residual_deg = 0;
};
JogSwing jog_swing(const Shaper& s) {
  const CraneParams p;
  PayloadPlant plant(p, 0, 0, p.trolley_spacing);
  RampLimiter ramp(0.4, 0.4);
  RealtimeShaper rt(s, kDt);
  rt.reset(0, 0);
  JogSwing out;
  const double release = 14.0;
  for (int k = 1; k * kDt < 40; ++k) {
    const double t = k * kDt;
    rt.step(t, ramp.step(t < release ? 1.0 : 0.0, kDt));
    plant.advance(t, rt.position(), rt.velocity(), p.trolley_spacing + rt.position(),
                  rt.velocity());
    const double swing = std::fabs(plant.state().theta1 - plant.state().theta1_eq) * kRad2Deg;
    if (t > 6 && t < release) out.cruise_deg = std::max(out.cruise_deg, swing);
    if (t > release + 1 + s.duration() + 1) out.residual_deg = std::max(out.residual_deg, swing);
  }
  return out;
}

TEST(RealtimeShaper, ZvShapedJogOnThePendulumLeavesNoSwing) {
  const double T = compute_periods(CraneParams{}).linearized_s;
  const JogSwing shaped = jog_swing(design_shaper(ShaperType::ZV, T));
  const JogSwing unshaped = jog_swing(Shaper{});
  RecordProperty("cruise_shaped_deg", std::to_string(shaped.cruise_deg));
  RecordProperty("cruise_unshaped_deg", std::to_string(unshaped.cruise_deg));
  RecordProperty("residual_shaped_deg", std::to_string(shaped.residual_deg));
  RecordProperty("residual_unshaped_deg", std::to_string(unshaped.residual_deg));
  EXPECT_GT(unshaped.cruise_deg, 0.1) << "the unshaped start does swing the load";
  EXPECT_LT(shaped.cruise_deg, 0.03 * unshaped.cruise_deg);
  EXPECT_GT(unshaped.residual_deg, 0.1);
  EXPECT_LT(shaped.residual_deg, 0.03 * unshaped.residual_deg);
}

// A constant phase rate r is the shaper whose impulses come t_i / r apart: the same output at
// every cycle, for every shaper (the design's clock only rescales the impulse times).
TEST(RealtimeShaper, ConstantPhaseRateIsTheShaperWithItsTimesScaled) {
  for (const double r : {0.5, 0.8, 1.7}) {
    for (const Shaper& s : every_shaper()) {
      Shaper scaled = s;
      for (Impulse& p : scaled.impulses) p.time /= r;
      RealtimeShaper warped(s, kDt), plain(scaled, kDt);
      warped.reset(0, 0, r);
      RampLimiter ramp(1.0, 0.5);
      for (int k = 1; k <= 800; ++k) {
        const double t = k * kDt;
        const double v = ramp.step(t < 5 ? 1.0 : -0.3, kDt);
        ASSERT_NEAR(warped.step(t, v, r), plain.step(t, v), 1e-12) << "r " << r << " t " << t;
        ASSERT_NEAR(warped.position(), plain.position(), 1e-9) << "r " << r << " t " << t;
      }
      EXPECT_EQ(warped.at_rest(), plain.at_rest());
    }
  }
}

// A jog while both hoists lift the load from 10 m to 6 m: the swing's period falls from 6.3 s
// to 4.9 s under the jog. The ZVD designed for the 10 m ropes, run on the design's clock at the
// live period's rate (the controller's jog), against the same ZVD on the wall clock; both
// simulated on the full model with the ropes moving (simulate_hoisting).
double hoisting_jog_residual_deg(bool follow_ropes) {
  const CraneParams p;  // the paper's simulation crane, 10 m ropes
  HoistSpec h;
  h.rope_lengths_to = {6.0, 6.0};
  h.speed = 0.4;
  h.acceleration = 0.4;
  h.start = 1.0;
  const RopeSchedule ropes = RopeSchedule::make(p, h);
  const double T0 = compute_periods(p).linearized_s;
  RealtimeShaper rt(design_shaper(ShaperType::ZVD, T0), kDt);
  RampLimiter ramp(1.0, 0.5);
  std::vector<double> t{0}, x{0}, v{0};
  for (int k = 1; k <= 1200; ++k) {
    const double now = k * kDt;
    const double rate =
        follow_ropes ? T0 / compute_periods(crane_at(p, ropes, now)).linearized_s : 1.0;
    rt.step(now, ramp.step(now < 8 ? 1.0 : 0.0, kDt), rate);
    t.push_back(now);
    x.push_back(rt.position());
    v.push_back(rt.velocity());
  }
  const TrajectoryPtr traj = make_sampled(t, x, v);
  return simulate_hoisting(p, *traj, *traj, ropes).metrics.theta1_res * kRad2Deg;
}

TEST(RealtimeShaper, JogWhileHoistingFollowsTheLiveRopes) {
  const double fixed = hoisting_jog_residual_deg(false);
  const double follows = hoisting_jog_residual_deg(true);
  RecordProperty("residual_fixed_period_deg", std::to_string(fixed));
  RecordProperty("residual_following_deg", std::to_string(follows));
  EXPECT_GT(fixed, 0.05) << "the 10 m design on 6 m ropes leaves swing";
  EXPECT_LT(follows, 0.2 * fixed);
}

TEST(RealtimeShaper, RefusesWhatCannotBeShaped) {
  Shaper none;
  none.impulses.clear();
  EXPECT_THROW(RealtimeShaper(none, kDt), std::invalid_argument);
  EXPECT_THROW(RealtimeShaper(Shaper{}, 0.0), std::invalid_argument);
  EXPECT_THROW(RampLimiter(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(RampLimiter(1.0, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace dualcrane
