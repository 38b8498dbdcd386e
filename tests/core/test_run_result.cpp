// SPDX-License-Identifier: GPL-3.0-or-later
// A run's result (run_result.hpp): measured from readings whose swing is known, and predicted
// by the model, checked against the model's own metrics and against the shaper's physics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dualcrane/angles.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/run_result.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/simulation.hpp"

namespace dualcrane {
namespace {

// A load at rest, swinging 2 deg while the trolleys move for 8 s, then 0.3 deg about another
// angle with a period 10 % longer than the model's, 0.02 deg of sensor noise, hook loads
// peaking at 40 kN on crane 2.
RunTrace known_swing_trace(double model_period) {
  RunTrace tr;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  const double w_move = 2 * std::numbers::pi / model_period;
  const double w_rest = 2 * std::numbers::pi / (1.1 * model_period);
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * 0.01;
    const bool moving = t > 2 && t <= 10;
    double th = 11.5;
    if (moving) th += 2 * std::sin(w_move * (t - 2));
    if (t > 10) th += -0.8 + 0.3 * std::cos(w_rest * (t - 10) + 0.4);
    const double hook2 = 35e3 + (moving ? 5e3 * std::sin(w_move * (t - 2)) : 0.0);
    tr.add(t, th + noise(rng), std::nan(""), hook2, moving ? 0.5 : 0.0);
  }
  return tr;
}

TEST(RunResult, MeasuresTheSwingAndHookLoadsTheReadingsHold) {
  ResultOptions o;
  o.period_s = 6.3;
  o.hold_s = 15;
  o.rating.rated_loads = std::array<double, 2>{50e3, 50e3};
  const RunResult r = measure_run(known_swing_trace(6.3), o);
  ASSERT_TRUE(r.peak_swing_deg && r.residual_swing_deg);
  EXPECT_NEAR(*r.peak_swing_deg, 2.0, 0.1);  // noise adds a few sigma to the peak
  EXPECT_NEAR(r.motion_end_s, 10.0, 1e-9);
  // The fit follows the crane's own period, so the amplitude is not lost to a wrong one.
  EXPECT_NEAR(r.fitted_period_s, 1.1 * 6.3, 0.05);
  EXPECT_NEAR(*r.residual_swing_deg, 0.3, 0.01);
  EXPECT_LT(r.residual_sigma_deg, 0.005);
  EXPECT_NEAR(r.hold_s, 15.0, 0.02);
  EXPECT_FALSE(r.hook_peak_n[0]) << "no register on crane 1";
  ASSERT_TRUE(r.hook_peak_n[1]);
  EXPECT_NEAR(*r.hook_peak_n[1], 40e3, 1);
  ASSERT_TRUE(r.hook_limit_n[1]);
  EXPECT_NEAR(*r.hook_limit_n[1], 40e3, 1e-6);  // 50 kN x 0.8
}

TEST(RunResult, NoResidualWithoutHalfAPeriodOfHold) {
  ResultOptions o;
  o.period_s = 6.3;
  o.hold_s = 3;  // under half a period: no amplitude can be told from it
  RunTrace tr = known_swing_trace(6.3);
  const RunResult r = measure_run(tr, o);
  EXPECT_TRUE(r.peak_swing_deg);
  EXPECT_FALSE(r.residual_swing_deg);
  EXPECT_FALSE(measure_run(RunTrace{}, o).peak_swing_deg);
}

TEST(RunResult, HoldRangeNamesTheFieldValueAndRange) {
  EXPECT_FALSE(hold_problem(0, "--hold"));
  EXPECT_FALSE(hold_problem(kMaxResultHold_s, "--hold"));
  const auto why = hold_problem(601, "--hold");
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("--hold 601 s"), std::string::npos) << *why;
  EXPECT_NE(why->find("0 <= value <= 600 s"), std::string::npos) << *why;
  EXPECT_TRUE(hold_problem(-1, "--hold"));
  EXPECT_TRUE(hold_problem(std::nan(""), "--hold"));
  EXPECT_THROW(require_valid_hold(1e9, "hold"), InputError);
}

// The prediction's residual is the model's own residual swing index (theta1res: the free swing
// of an undamped model keeps its amplitude), its peak the model's theta1max; a ZVD shaper for
// the crane's period leaves a small fraction of the unshaped swing.
TEST(RunResult, PredictionAgreesWithTheModelsMetricsAndTheShaper) {
  const CraneParams p;
  const double period = compute_periods(p).linearized_s;
  const TrajectoryPtr base = make_trapezoid(3.0, 0.5, 0.5);
  ResultOptions o;
  o.period_s = period;
  o.hold_s = 3 * period;
  const RunResult unshaped = predict_run(p, *base, *base, o);
  SimOptions so;
  so.duration = base->duration() + o.hold_s;
  const SimMetrics m = simulate(p, *base, *base, so).metrics;
  ASSERT_TRUE(unshaped.residual_swing_deg && unshaped.peak_swing_deg);
  // A 4 deg swing of the linkage is not quite a sinusoid about theta1d (it swings further to
  // one side): the fitted fundamental is within a few percent of the largest excursion.
  EXPECT_NEAR(*unshaped.residual_swing_deg, m.theta1_res * kDegPerRad,
              0.03 * m.theta1_res * kDegPerRad);
  EXPECT_NEAR(*unshaped.peak_swing_deg, m.theta1_max * kDegPerRad, 1e-3);
  EXPECT_GT(*unshaped.residual_swing_deg, 0.5);
  EXPECT_TRUE(unshaped.hook_peak_n[0] && unshaped.hook_peak_n[1]);
  const TrajectoryPtr zvd = make_shaped(base, design_shaper(ShaperType::ZVD, period));
  const RunResult shaped = predict_run(p, *zvd, *zvd, o);
  ASSERT_TRUE(shaped.residual_swing_deg);
  EXPECT_LT(*shaped.residual_swing_deg, 0.05 * *unshaped.residual_swing_deg);
  RecordProperty("unshaped_residual_deg", std::to_string(*unshaped.residual_swing_deg));
  // A gentle move's small swing is a sinusoid: the fit is the model's index.
  const TrajectoryPtr gentle = make_trapezoid(1.0, 0.2, 0.1);
  so.duration = gentle->duration() + o.hold_s;
  const SimMetrics mg = simulate(p, *gentle, *gentle, so).metrics;
  const RunResult small = predict_run(p, *gentle, *gentle, o);
  ASSERT_TRUE(small.residual_swing_deg);
  EXPECT_NEAR(*small.residual_swing_deg, mg.theta1_res * kDegPerRad,
              0.005 * mg.theta1_res * kDegPerRad);
  RecordProperty("zvd_residual_deg", std::to_string(*shaped.residual_swing_deg));
}

}  // namespace
}  // namespace dualcrane
