// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning test move shared by `dualcrane calibrate` and the studio.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dualcrane/drivers/calibration.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/periods.hpp"

namespace dualcrane::drivers {
namespace {

TEST(Calibration, TestMoveRunsAtSixTenthsOfTheSlowerDrive) {
  DrivesConfig d = default_sim_config(6.0);
  d.drives[1].limits.max_speed_m_s = 1.5;
  d.drives[0].limits.max_acceleration_m_s2 = 1.0;
  const MoveSpec m = test_move(d, -3.0);
  EXPECT_EQ(m.profile, MoveProfile::Trapezoid);
  EXPECT_DOUBLE_EQ(m.distance, -3.0);
  EXPECT_NEAR(m.max_velocity, 0.9, 1e-12);
  EXPECT_NEAR(m.max_acceleration, 0.6, 1e-12);
}

TEST(Calibration, ChoosesTheShortestDistanceThatLeavesEnoughSwingTowardTheRoom) {
  const Config c;  // the paper's crane, rope 10 m
  const DrivesConfig d = default_sim_config(c.crane.trolley_spacing);
  // Trolley 1 near its far end: more room backward, so the move goes that way.
  const std::array<double, 2> x{15.0, 15.0 + c.crane.trolley_spacing};
  const TestDistance t = choose_test_distance(c, d, x, 1.0);
  ASSERT_TRUE(t.reaches_min_swing);
  EXPECT_LT(t.distance_m, 0.0);
  EXPECT_GE(t.predicted_residual_deg, 1.0);
  // Within the travel, and the next shorter grid step excites less than 1 deg.
  const TravelRoom room = travel_room(d, x);
  EXPECT_NEAR(room.minus, 16.0, 1e-12);
  EXPECT_LE(-t.distance_m, 0.9 * room.minus + 1e-9);
  const double step = 0.9 * room.minus / 60;
  if (-t.distance_m > step * 1.5) {
    EXPECT_LT(predicted_residual_deg(c, test_move(d, t.distance_m + step)), 1.0);
  }
}

TEST(Calibration, TrolleysAtTheirLimitsAreRefusedNamingTheRoom) {
  const Config c;
  DrivesConfig d = default_sim_config(c.crane.trolley_spacing);
  for (auto& dr : d.drives) {
    dr.limits.travel_min_m = 0;
    dr.limits.travel_max_m = 0.02;
  }
  d.drives[1].limits.travel_min_m = c.crane.trolley_spacing;
  d.drives[1].limits.travel_max_m = c.crane.trolley_spacing + 0.02;
  try {
    choose_test_distance(c, d, {0.0, c.crane.trolley_spacing}, 1.0, "calibrate");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "calibrate");
    EXPECT_NE(std::string(e.what()).find("travel limits"), std::string::npos) << e.what();
  }
}

TEST(Calibration, RecordsSixPeriodsOfFreeSwingAtLeastThirtySeconds) {
  // The tandem's own swing period (the exact linearised one, not a single pendulum's: at 6 m
  // spacing the paper's 10 m crane swings in 4.04 s, so six periods are 24 s and the 30 s
  // floor holds).
  CraneParams crane;
  const double t_paper = compute_periods(crane).linearized_s;
  EXPECT_NEAR(t_paper, 4.038, 0.01);
  EXPECT_DOUBLE_EQ(calibration_record_s(crane), kMinRecordS);
  // Long ropes, ropes nearly parallel: a slow swing, six periods of it.
  crane.rope_length = 40.0;
  crane.trolley_spacing = 2.5;
  const double t_long = compute_periods(crane).linearized_s;
  ASSERT_GT(6 * t_long, kMinRecordS);
  EXPECT_NEAR(calibration_record_s(crane), 6 * t_long, 1e-9);
  crane = CraneParams{};
  const MotionPlan p =
      calibration_plan(test_move(default_sim_config(6.0), 2.0), {1.0, 7.5}, crane, 30.0);
  EXPECT_DOUBLE_EQ(p.hold_s, 30.0);
  EXPECT_NEAR(p.commanded_position(1, 0.0) - p.commanded_position(0, 0.0), 6.5, 1e-9);
  EXPECT_NEAR(p.commanded_position(0, p.duration_s()), 3.0, 1e-6);
}

}  // namespace
}  // namespace dualcrane::drivers
