// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "dualcrane/drivers/motion_plan.hpp"
#include "test_support.hpp"

using namespace dualcrane::drivers;
using dualcrane::Trajectory;
using dualcrane::TrajectoryPtr;
using test::trapezoid;

namespace {

// Smooth except for an acceleration spike narrower than the 1 ms sampling, placed between two
// samples and announced as a breakpoint: only the breakpoint check can see it.
class Spike final : public Trajectory {
 public:
  Spike() { set_breakpoints({0.5005}); }
  double position(double) const override { return 0; }
  double velocity(double) const override { return 0; }
  double acceleration(double t) const override { return (t > 0.50045 && t < 0.50055) ? 50.0 : 0.0; }
  double duration() const override { return 1.0; }
  double final_position() const override { return 0; }
  std::string describe() const override { return "spike"; }
};

bool has_field(const std::vector<Violation>& v, const std::string& f) {
  for (const auto& x : v) {
    if (x.field == f) return true;
  }
  return false;
}

}  // namespace

TEST(MotionPlan, WithinLimitsPasses) {
  const auto cfg = test::sim_config();
  const auto plan = make_tandem_plan(trapezoid(2.0, 1.0, 0.5), 0.0, 6.0);
  EXPECT_TRUE(check_plan(cfg, plan).empty());
  EXPECT_DOUBLE_EQ(plan.commanded_position(1, 100.0), 8.0);
  EXPECT_DOUBLE_EQ(plan.commanded_position(0, -1.0), 0.0);
}

TEST(MotionPlan, SpeedAccelerationAndTravelViolationsNameTheLimit) {
  auto cfg = test::sim_config();
  cfg.drives[1].limits.max_speed_m_s = 0.8;
  cfg.drives[0].limits.max_acceleration_m_s2 = 0.4;
  cfg.drives[1].limits.travel_max_m = 7.5;
  const auto plan = make_tandem_plan(trapezoid(2.0, 1.0, 0.5), 0.0, 6.0);
  const auto v = check_plan(cfg, plan);
  ASSERT_TRUE(has_field(v, "drives[1].limits.max_speed_m_s"));
  EXPECT_TRUE(has_field(v, "drives[0].limits.max_acceleration_m_s2"));
  EXPECT_TRUE(has_field(v, "drives[1].limits.travel_max_m"));
  EXPECT_FALSE(has_field(v, "drives[0].limits.max_speed_m_s"));
  for (const auto& x : v) {
    if (x.field == "drives[1].limits.max_speed_m_s") {
      EXPECT_DOUBLE_EQ(x.value, 1.0);
      EXPECT_DOUBLE_EQ(x.limit, 0.8);
      EXPECT_NE(x.message.find("trolley2"), std::string::npos) << x.message;
      EXPECT_NE(x.message.find("|v| <= 0.8 m/s"), std::string::npos) << x.message;
    }
    if (x.field == "drives[1].limits.travel_max_m") {
      EXPECT_DOUBLE_EQ(x.value, 8.0);  // the worst excursion, not the first one
    }
  }
}

TEST(MotionPlan, BreakpointsAreChecked) {
  const auto cfg = test::sim_config();
  MotionPlan p;
  p.displacement = {std::make_shared<Spike>(), test::trapezoid(0.1, 0.1, 0.1)};
  p.start_m = {0, 6};
  p.nominal_spacing_m = 6;
  const auto v = check_plan(cfg, p);
  ASSERT_TRUE(has_field(v, "drives[0].limits.max_acceleration_m_s2"));
}

TEST(MotionPlan, StartSpacingAndCollision) {
  const auto cfg = test::sim_config();
  auto p = make_tandem_plan(trapezoid(1.0, 0.5, 0.5), 0.0, 6.0);
  p.start_m[1] = 6.2;  // 0.2 m off D with a 0.05 m spacing limit
  EXPECT_TRUE(has_field(check_plan(cfg, p), "spacing_error_limit_m"));
  MotionPlan crash;
  crash.displacement = {trapezoid(3.0, 1.0, 1.0),
                        dualcrane::TrajectoryPtr(trapezoid(0.1, 0.1, 0.1))};
  crash.start_m = {0, 2};
  crash.nominal_spacing_m = 2;
  auto c2 = cfg;
  c2.drives[1].limits.travel_min_m = -1;
  EXPECT_TRUE(has_field(check_plan(c2, crash), "plan"));
}

TEST(MotionPlan, MissingTrajectoryAndStartCheck) {
  const auto cfg = test::sim_config();
  MotionPlan p;
  p.displacement = {trapezoid(1, 1, 1), nullptr};
  EXPECT_TRUE(has_field(check_plan(cfg, p), "plan"));
  const auto ok = make_tandem_plan(trapezoid(1.0, 0.5, 0.5), 0.0, 6.0);
  EXPECT_TRUE(check_start(cfg, ok, {0.01, 6.0}).empty());
  const auto far = check_start(cfg, ok, {0.0, 6.3});
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].drive, 1);
  EXPECT_EQ(far[0].field, "drives[1].limits.tracking_error_limit_m");
}
