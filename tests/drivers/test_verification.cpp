// SPDX-License-Identifier: GPL-3.0-or-later
// The verification moves of a calibration, shared by `dualcrane calibrate --verify` and the
// studio's Calibrate page: the config's move toward the room, held for the residual.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(Verification, RestIsBelowThreeHundredthsOfADegree) {
  EXPECT_DOUBLE_EQ(kRestSwingDeg, 0.03);
}

}  // namespace
}  // namespace dualcrane::drivers
