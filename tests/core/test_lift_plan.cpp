// SPDX-License-Identifier: GPL-3.0-or-later
// The lift plan's numbers against the physics they come from: the statics of the payload at rest
// against the simulated rope tensions (predict_hook_loads), the dynamic peaks against the
// hook-load prediction of the same shaped move, and the margin rules' verdicts.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core_support.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/lift_plan.hpp"
#include "dualcrane/linkage.hpp"
#include "dualcrane/scenario.hpp"
#include "test_motions.hpp"

namespace dualcrane {
namespace {

using testing::AtRest;

Config rated_paper() {
  Config c = testing::paper();
  c.crane.rating.rated_loads = std::array<double, 2>{6876.0, 6876.0};
  return c;
}

// Hanging still, the statics carry m g between the two ropes and match the tensions the full
// model holds at rest: the paper's crane, a narrower spacing and unequal ropes (a tilted rest).
TEST(LiftPlan, StaticSharesAreTheRestTensionsOfTheSimulation) {
  std::vector<CraneParams> cases(3);
  cases[1].trolley_spacing = 4.5;
  set_rope_lengths(cases[2], 10.0, 9.0);
  for (const CraneParams& p : cases) {
    const auto T = static_rope_tensions(p);
    const AtRest still;
    const HookLoadSeries s = predict_hook_loads(p, still, still, 1.0);
    const double mg = p.payload_mass * p.gravity;
    for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(T[i], s.load[i].back(), 1e-6 * mg) << i;
    const Angles q = Linkage::equilibrium(p);
    EXPECT_NEAR(T[0] * std::cos(q.theta1) + T[1] * std::cos(q.theta2), mg, 1e-9 * mg);
  }
  // Equal ropes: each m g / (2 cos theta), theta = asin((D - 2a) / 2l), 5001.02 N.
  const auto T = static_rope_tensions(CraneParams{});
  EXPECT_NEAR(T[0], 9800 / (2 * std::cos(std::asin(0.2))), 1e-6);
  EXPECT_NEAR(T[1], T[0], 1e-9);
}

TEST(LiftPlan, PaperCaseSharesPeaksAndUtilisation) {
  const Config c = rated_paper();
  const LiftPlan plan = plan_lift(c);
  // The same shaped move through the hook-load prediction.
  const Shaper shaper = design_for(c);
  const TrajectoryPtr shaped = make_shaped(make_trajectory(c.move), shaper);
  const HookLoadSeries s = predict_hook_loads(c.crane, *shaped, *shaped, c.simulation.duration);
  for (std::size_t i = 0; i < 2; ++i) {
    const CranePlan& cp = plan.cranes[i];
    const double peak = *std::max_element(s.load[i].begin(), s.load[i].end());
    EXPECT_NEAR(cp.dynamic_peak_n, peak, 1e-3) << i;
    EXPECT_NEAR(cp.static_share_n, s.load[i].front(), 1e-3) << i;
    EXPECT_GT(cp.dynamic_peak_n, cp.static_share_n);
    EXPECT_DOUBLE_EQ(cp.utilisation, cp.dynamic_peak_n / (6876.0 * 0.8));
    EXPECT_EQ(cp.pass, cp.utilisation <= 1.0);
  }
  EXPECT_EQ(plan.shaper.type, ShaperType::ZVD);
  EXPECT_NEAR(plan.move_distance_m, 10.0, 1e-5);
  EXPECT_NEAR(plan.rest_angles_deg[0], std::asin(0.2) * 180 / std::numbers::pi, 1e-9);
  EXPECT_FALSE(plan.sensitivity.empty());
  EXPECT_EQ(plan.series.t_s.size(), plan.series.load_n[1].size());
}

// The studio's comparison runs each shaper metrics-only (no samples): its per-crane peaks are the
// plan's, and hook_utilisation() is the plan's utilisation. Unrated, there is none.
TEST(LiftPlan, MetricsOnlyPeaksGiveThePlansUtilisation) {
  Config c = rated_paper();
  const LiftPlan plan = plan_lift(c);
  c.simulation.record_samples = false;
  const CaseResult r = run_case(c);
  for (int i = 0; i < 2; ++i) {
    const CranePlan& cp = plan.cranes[static_cast<std::size_t>(i)];
    const double peak = r.sim.metrics.hook_load_max[static_cast<std::size_t>(i)];
    EXPECT_NEAR(peak, cp.dynamic_peak_n, 1e-6 * cp.dynamic_peak_n) << i;
    const auto u = hook_utilisation(c.crane.rating, peak, i);
    ASSERT_TRUE(u.has_value());
    EXPECT_NEAR(*u, cp.utilisation, 1e-6) << i;
    EXPECT_DOUBLE_EQ(*u, peak / (6876.0 * 0.8));
  }
  EXPECT_DOUBLE_EQ(r.sim.metrics.tension_max,
                   std::max(r.sim.metrics.hook_load_max[0], r.sim.metrics.hook_load_max[1]));
  // The paper's ZVD move overloads both at derating 0.8 (docs/cli.md: 1.029 and 1.047).
  EXPECT_GT(plan.cranes[0].utilisation, 1.0);
  EXPECT_GT(plan.cranes[1].utilisation, plan.cranes[0].utilisation);
  EXPECT_FALSE(hook_utilisation(CraneRating{}, 5000.0, 0).has_value());
  EXPECT_FALSE(hook_utilisation(c.crane.rating, 5000.0, 2).has_value());
}

// "share + 20 %": the rating must be 1.2 x the peak; a derating of 1 makes the utilisation the
// peak over the rating.
TEST(LiftPlan, TheShareRuleAsksForTheMarginOverThePeak) {
  Config c = rated_paper();
  MarginRule rule{MarginKind::SharePlus, 0.20};
  LiftPlan plan = plan_lift(c, rule);
  const double peak = plan.cranes[0].dynamic_peak_n;
  EXPECT_DOUBLE_EQ(plan.cranes[0].required_rating_n, 1.2 * peak);
  EXPECT_EQ(plan.cranes[0].pass, 6876.0 >= 1.2 * peak);
  c.crane.rating.rated_loads = std::array<double, 2>{1.2 * peak - 1, 1.2 * peak + 1};
  plan = plan_lift(c, rule);
  EXPECT_FALSE(plan.cranes[0].pass);
  EXPECT_FALSE(plan.pass);
}

// The map's worst point is what the case gives there with the shaper designed for the
// nominal plant (the config's design frozen at it).
TEST(LiftPlan, TheRobustnessMapsWorstPointIsThatPlantsRun) {
  const Config c = rated_paper();
  const LiftPlan plan = plan_lift(c, {}, {0.05, 0.3});
  const RobustnessMap& m = plan.robustness;
  ASSERT_TRUE(m.available);
  ASSERT_EQ(m.theta1_res_deg.size(), static_cast<std::size_t>(kMapSteps * kMapSteps));
  EXPECT_DOUBLE_EQ(m.rope_range_m[0], 9.5);
  EXPECT_DOUBLE_EQ(m.spacing_range_m[1], 6.3);
  EXPECT_GE(m.worst_theta1_res_deg, plan.metrics.theta1_res * 180 / std::numbers::pi);
  Config worst = c;
  worst.design = c.crane;
  worst.crane.rope_length = m.worst_theta1_res_at[0];
  worst.crane.trolley_spacing = m.worst_theta1_res_at[1];
  const CaseResult r = run_case(worst);
  EXPECT_NEAR(r.sim.metrics.theta1_res * 180 / std::numbers::pi, m.worst_theta1_res_deg, 1e-6);
  EXPECT_GE(m.worst_hook_load_n,
            std::max(plan.cranes[0].dynamic_peak_n, plan.cranes[1].dynamic_peak_n) - 1e-6);
}

TEST(LiftPlan, BadInputNamesTheField) {
  const auto e = testing::error_of([] { plan_lift(testing::paper()); });
  EXPECT_EQ(e.field, "crane.rated_loads");
  const auto m = testing::error_of([] { plan_lift(rated_paper(), {MarginKind::SharePlus, 1.5}); });
  EXPECT_EQ(m.field, "margin_rule.share_margin");
  EXPECT_TRUE(testing::contains(m.message, "1.5")) << m.message;
  EXPECT_TRUE(testing::contains(m.message, "<= 1")) << m.message;
  EXPECT_EQ(testing::field_of([] { margin_kind_from_string("20%"); }), "margin_rule");
  EXPECT_EQ(testing::field_of([] {
              plan_lift(rated_paper(), {}, {0.0, 0.3});
            }),
            "uncertainty.rope_fraction");
  EXPECT_EQ(testing::field_of([] {
              plan_lift(rated_paper(), {}, {0.05, 2.5});
            }),
            "uncertainty.spacing_m");
}

}  // namespace
}  // namespace dualcrane
