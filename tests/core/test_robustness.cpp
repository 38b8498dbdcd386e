// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>

#include "core_support.hpp"
#include "dualcrane/robustness.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane {
namespace {

using testing::paper;

void expect_same_metrics(const SimMetrics& a, const SimMetrics& b) {
  EXPECT_EQ(a.theta1_max, b.theta1_max);
  EXPECT_EQ(a.theta1_res, b.theta1_res);
  EXPECT_EQ(a.theta3_max, b.theta3_max);
  EXPECT_EQ(a.theta3_res, b.theta3_res);
  EXPECT_EQ(a.move_end, b.move_end);
  EXPECT_EQ(a.tension_min, b.tension_min);
  EXPECT_EQ(a.tension_max, b.tension_max);
  EXPECT_EQ(a.slack_rope, b.slack_rope);
}

using testing::field_of;

TEST(Robustness, OneDimensionalSweepAtTheNominalValueIsARunCase) {
  const Config base = paper();
  const SweepResult r = sweep(base, {"crane.trolley_spacing", 4, 8, 5}, std::nullopt);
  ASSERT_EQ(r.points.size(), 5u);
  EXPECT_FALSE(r.cancelled);
  const SweepPoint& nominal = r.points[2];
  EXPECT_EQ(nominal.value1, 6.0);
  ASSERT_TRUE(nominal.ok) << nominal.error;
  const CaseResult c = run_case(base);
  EXPECT_EQ(nominal.design_period_s, c.design_period_s);
  expect_same_metrics(nominal.metrics, c.sim.metrics);

  // Off nominal, the design stays frozen at the unswept plant: the same as a run_case with
  // that design written out (paper Table 2 is the point D = 4.5 m of such a sweep).
  const SweepResult t2 = sweep(base, {"crane.trolley_spacing", 4.5, 4.5, 1}, std::nullopt);
  Config mismatched = base;
  mismatched.design = base.crane;
  mismatched.crane.trolley_spacing = 4.5;
  const CaseResult m = run_case(mismatched);
  ASSERT_TRUE(t2.points[0].ok) << t2.points[0].error;
  EXPECT_EQ(t2.points[0].design_period_s, c.design_period_s);
  expect_same_metrics(t2.points[0].metrics, m.sim.metrics);
  // A design point the plant no longer matches leaves more swing than the matched one.
  EXPECT_GT(t2.points[0].metrics.theta1_res, nominal.metrics.theta1_res);
}

TEST(Robustness, TwoDimensionalMapIsRowMajor) {
  const SweepAxis a1{"crane.rope_length", 9, 11, 3}, a2{"crane.trolley_spacing", 5, 7, 4};
  const SweepResult r = sweep(paper(), a1, a2, {}, nullptr, 2);
  ASSERT_EQ(r.points.size(), 12u);
  ASSERT_TRUE(r.axis2.has_value());
  EXPECT_EQ(r.axis1.param, "crane.rope_length");
  for (int i1 = 0; i1 < 3; ++i1) {
    for (int i2 = 0; i2 < 4; ++i2) {
      const SweepPoint& p = r.points[static_cast<std::size_t>(i1 * 4 + i2)];
      EXPECT_EQ(p.value1, a1.value(i1));
      EXPECT_EQ(p.value2, a2.value(i2));
      EXPECT_TRUE(p.ok) << p.error;
    }
  }
  // Same map on one thread: the pool changes only the order of work, not the answers.
  const SweepResult one = sweep(paper(), a1, a2, {}, nullptr, 1);
  for (std::size_t i = 0; i < 12; ++i)
    expect_same_metrics(one.points[i].metrics, r.points[i].metrics);
}

TEST(Robustness, ProgressIsSerialisedAndReachesTotal) {
  std::vector<std::size_t> seen;
  std::size_t total_seen = 0;
  const SweepResult r = sweep(
      paper(), {"crane.rope_length", 8, 12, 7}, std::nullopt,
      [&](std::size_t done, std::size_t total) {
        seen.push_back(done);  // unguarded on purpose: the sweep serialises the calls
        total_seen = total;
      },
      nullptr, 2);
  ASSERT_EQ(seen.size(), 7u);
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], i + 1);
  EXPECT_EQ(total_seen, 7u);
  EXPECT_FALSE(r.cancelled);
}

TEST(Robustness, CancelStopsEarly) {
  std::atomic<bool> cancel{false};
  std::atomic<std::size_t> calls{0};
  const SweepResult r = sweep(
      paper(), {"crane.rope_length", 8, 12, 40}, std::nullopt,
      [&](std::size_t done, std::size_t) {
        ++calls;
        if (done >= 3) cancel = true;
      },
      &cancel, 2);
  EXPECT_TRUE(r.cancelled);
  ASSERT_EQ(r.points.size(), 40u);
  std::size_t computed = 0;
  for (const auto& p : r.points) {
    if (p.ok) ++computed;
    if (!p.ok) {
      EXPECT_NE(p.error.find("cancelled"), std::string::npos) << p.error;
    }
  }
  // At most one point per worker was in flight when the flag was raised.
  EXPECT_LE(computed, 5u);
  EXPECT_EQ(calls.load(), computed);
  EXPECT_EQ(r.points[39].value1, 12.0);
}

TEST(Robustness, UnreachablePointsAreRecordedNotFatal) {
  // Two 10 m ropes holding points 2 m apart reach only D < 22 m.
  const SweepResult r = sweep(paper(), {"crane.trolley_spacing", 6, 26, 3}, std::nullopt);
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_TRUE(r.points[0].ok);
  EXPECT_TRUE(r.points[1].ok) << r.points[1].error;  // 16 m
  EXPECT_FALSE(r.points[2].ok);
  EXPECT_NE(r.points[2].error.find("crane.trolley_spacing"), std::string::npos)
      << r.points[2].error;
}

TEST(Robustness, DesignSweepsRedesignAtEveryPoint) {
  const SweepResult r = sweep(paper(), {"design.trolley_spacing", 4, 8, 3}, std::nullopt);
  ASSERT_EQ(r.points.size(), 3u);
  for (const auto& p : r.points) ASSERT_TRUE(p.ok) << p.error;
  // The design period follows the swept design values while the plant stays at D = 6 m.
  EXPECT_NE(r.points[0].design_period_s, r.points[2].design_period_s);
  Config c = paper();
  c.design = c.crane;
  c.design->trolley_spacing = 4;
  double t = 0;
  design_for(c, &t);
  EXPECT_EQ(r.points[0].design_period_s, t);
  // At the plant's own value the design matches and the swing is the nominal run's.
  expect_same_metrics(r.points[1].metrics, run_case(paper()).sim.metrics);
}

TEST(Robustness, BadAxesAreInputErrors) {
  EXPECT_EQ(field_of([] {
              sweep(paper(), {"crane.bogus", 1, 2, 3}, std::nullopt);
            }),
            "sweep.param");
  EXPECT_EQ(field_of([] {
              sweep(paper(), {"crane.rope_length", 1, 2, 0}, std::nullopt);
            }),
            "sweep.steps");
  EXPECT_EQ(field_of([] {
              sweep(paper(), {"crane.rope_length", std::nan(""), 2, 3}, std::nullopt);
            }),
            "sweep.from");
  EXPECT_EQ(
      field_of([] {
        sweep(paper(), {"crane.rope_length", 9, 11, 2}, SweepAxis{"crane.rope_length", 9, 11, 2});
      }),
      "sweep.param2");
}

}  // namespace
}  // namespace dualcrane
