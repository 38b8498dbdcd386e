// SPDX-License-Identifier: GPL-3.0-or-later
// The verification moves of a calibration, shared by `dualcrane calibrate --verify` and the
// studio's Calibrate page: the config's move toward the room, held for the residual.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dualcrane/drivers/verification.hpp"
#include "dualcrane/periods.hpp"

namespace dualcrane::drivers {
namespace {

TEST(Verification, TheConfigsMoveTowardTheSideWithMoreRoomHeldForTheResidual) {
  const Config c;  // the paper's crane and its exponential move (alpha)
  const DrivesConfig d = default_sim_config(c.crane.trolley_spacing);
  const double D = c.crane.trolley_spacing;
  const double hold = verification_hold_s(c.crane);
  // Near the start of the travel: forward; near its end: backward. The same length both ways.
  for (const double x1 : {0.0, 15.0}) {
    const VerificationMove v = verification_plan(c, d, {x1, x1 + D}, hold);
    EXPECT_NEAR(std::abs(v.distance_m), std::abs(c.move.alpha), 1e-12);
    EXPECT_EQ(v.distance_m > 0, x1 == 0.0);
    const double end = v.plan.motion_end_s();
    EXPECT_NEAR(v.plan.commanded_position(0, end), x1 + v.distance_m, 1e-6);
    EXPECT_NEAR(v.plan.commanded_position(1, end), x1 + D + v.distance_m, 1e-6);
    EXPECT_DOUBLE_EQ(v.plan.hold_s, hold);
    ASSERT_TRUE(v.plan.crane.has_value());
    EXPECT_EQ(*v.plan.crane, c.crane);
  }
}

TEST(Verification, ATrapezoidRunsItsDistance) {
  Config c;
  c.move.profile = MoveProfile::Trapezoid;
  c.move.distance = -3.0;  // the length counts, the room decides the way
  const DrivesConfig d = default_sim_config(c.crane.trolley_spacing);
  const VerificationMove v = verification_plan(c, d, {2.0, 2.0 + c.crane.trolley_spacing}, 6.0);
  EXPECT_DOUBLE_EQ(v.distance_m, 3.0);
}

TEST(Verification, TheHoldIsTwoPeriodsAndAtLeastFiveSeconds) {
  CraneParams p;
  EXPECT_NEAR(verification_hold_s(p), 2 * compute_periods(p).linearized_s, 1e-12);
  EXPECT_GT(verification_hold_s(p), 5.0);
  p.rope_length = 1.0;  // a short rope swings faster than 2.5 s
  p.trolley_spacing = 2.0;
  EXPECT_DOUBLE_EQ(verification_hold_s(p), 5.0);
}

// Trolley 1's readings of a free swing of `amp_deg` about 11 deg at the crane's own period,
// 50 Hz for `span_s`, with Gaussian sensor noise of `noise_deg`.
struct Readings {
  std::vector<double> t_s, theta_deg;
};
Readings swing_readings(const CraneParams& p, double amp_deg, double noise_deg, double span_s) {
  const double w = 2 * std::acos(-1.0) / compute_periods(p).linearized_s;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, noise_deg);
  Readings r;
  for (double t = 0; t <= span_s; t += 0.02) {
    r.t_s.push_back(100 + t);
    r.theta_deg.push_back(11 + amp_deg * std::cos(w * t + 0.4) + (noise_deg > 0 ? noise(rng) : 0));
  }
  return r;
}

// Rest as the settle's fit sees it: the swing's amplitude found, rest below kRestSwingDeg or
// within the sensor's noise, and no verdict before 1.5 periods of readings.
TEST(Verification, RestIsJudgedByTheSettlesFitOfTheReadings) {
  const CraneParams p;
  const std::array<double, 2> at{0.0, p.trolley_spacing};
  const double period = compute_periods(p).linearized_s;
  const auto check = [&](double amp, double noise, double span) {
    const Readings r = swing_readings(p, amp, noise, span);
    return rest_check(p, at, r.t_s, r.theta_deg);
  };
  const auto swinging = check(0.5, 0.0, 2 * period);
  ASSERT_TRUE(swinging);
  EXPECT_NEAR(swinging->amplitude_deg, 0.5, 1e-3);
  EXPECT_FALSE(swinging->at_rest);
  const auto small = check(0.02, 0.0, 2 * period);
  ASSERT_TRUE(small);
  EXPECT_NEAR(small->amplitude_deg, 0.02, 1e-4);
  EXPECT_TRUE(small->at_rest);
  // 0.05 deg of swing is a swing on a quiet sensor, and noise under a 0.2 deg sigma one.
  EXPECT_FALSE(check(0.05, 0.001, 2 * period)->at_rest);
  EXPECT_TRUE(check(0.05, 0.2, 2 * period)->at_rest);
  EXPECT_FALSE(check(0.5, 0.0, 1.2 * period).has_value());  // not a window's worth yet
}

}  // namespace
}  // namespace dualcrane::drivers
