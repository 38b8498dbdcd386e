// SPDX-License-Identifier: GPL-3.0-or-later
// A plan's hold: after the motion the trolleys stay under control and every cycle is logged
// for as long as the plan says, so the swing left behind is on record (calibration).
#include <gtest/gtest.h>

#include <cmath>

#include "core_rig.hpp"

namespace dualcrane::drivers {
namespace {

using test::CoreRig;

TEST(PlanHold, RunCompletesOnlyAfterTheHoldWithEveryCycleLogged) {
  CoreRig rig(test::sim_config());
  rig.connect_and_arm();
  MotionPlan plan = rig.tandem(0.3);
  const double motion = plan.motion_end_s();
  plan.hold_s = 3.0;
  EXPECT_DOUBLE_EQ(plan.duration_s(), motion + 3.0);
  const double t0 = rig.now;
  const auto s = rig.run(plan);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->completed) << s->stop_message;
  EXPECT_GE(rig.now - t0, motion + 3.0);
  ASSERT_FALSE(rig.rows.empty());
  // Rows keep coming through the hold, the trolleys standing at the end of the move.
  const double cycle = rig.cfg.cycle_period_ms * 1e-3;
  const auto last = rig.rows.back();
  EXPECT_GE(last.t_s - rig.rows.front().t_s, motion + 3.0 - 2 * cycle);
  EXPECT_NEAR(last.act_m[0] - rig.rows.front().act_m[0], 0.3, 0.005);
  EXPECT_NEAR(last.cmd_v_m_s[0], 0.0, 1e-12);
}

TEST(PlanHold, ABadHoldIsRefusedBeforeAnythingMoves) {
  const auto cfg = test::sim_config();
  CoreRig rig(cfg);
  for (double bad : {-1.0, std::nan(""), 601.0}) {
    MotionPlan plan = rig.tandem(0.3);
    plan.hold_s = bad;
    const auto v = check_plan(cfg, plan);
    ASSERT_EQ(v.size(), 1u) << bad;
    EXPECT_NE(v[0].message.find("hold after the motion"), std::string::npos) << v[0].message;
    EXPECT_NE(v[0].message.find("allowed: 0 <= value <= 600 s"), std::string::npos);
  }
}

}  // namespace
}  // namespace dualcrane::drivers
