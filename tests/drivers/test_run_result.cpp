// SPDX-License-Identifier: GPL-3.0-or-later
// A run's measured result beside its plan's prediction, on the simulated drives with the
// simulated crane behind them, stepped in simulated time. The simulator is the model, so on
// the configured crane the two agree; on a crane whose ropes are longer than the config says
// they must not, and the measured swing has the longer ropes' period.
#include <gtest/gtest.h>

#include <cmath>

#include "core_rig.hpp"
#include "dualcrane/drivers/plan_result.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"

namespace dualcrane::drivers {
namespace {

using test::CoreRig;

// Both trolleys with swing sensors and hook-load registers.
DrivesConfig result_config() {
  auto c = test::sim_config();
  for (auto& d : c.drives) {
    d.sensor = SwingSensor{};
    d.hook_load = HookLoadSensor{};
  }
  return c;
}

struct Outcome {
  RunSummary run;
  std::optional<RunResult> predicted;
  double period_s = 0;  // the config's crane's
};

// A 3 m move at 0.5 m/s and 0.5 m/s^2 shaped by `type` for the config's (paper) crane, held
// three periods after; the simulated crane is `truth`.
Outcome measured_move(ShaperType type, const CraneParams& truth, double noise_deg = 0.02) {
  CoreRig rig(result_config());
  SimPlant plant;
  plant.crane = truth;
  plant.sensor_noise_deg = noise_deg;
  rig.bind_crane(plant);
  rig.connect_and_arm();
  const CraneParams config;
  Outcome o;
  o.period_s = compute_periods(config).linearized_s;
  const Shaper s = type == ShaperType::Unshaped ? Shaper{} : design_shaper(type, o.period_s);
  MotionPlan plan = rig.tandem();
  const TrajectoryPtr traj = make_shaped(make_trapezoid(3.0, 0.5, 0.5), s);
  plan.displacement = {traj, traj};
  plan.crane = config;
  plan.hold_s = 3 * o.period_s;
  o.predicted = predict_plan_result(rig.cfg, plan);
  const auto run = rig.run(plan, 60);
  EXPECT_TRUE(run && run->completed) << (run ? run->stop_message : "no outcome");
  if (run) o.run = *run;
  return o;
}

void record(const char* name, const Outcome& o) {
  const auto deg = [](const std::optional<double>& v) { return std::to_string(v.value_or(NAN)); };
  testing::Test::RecordProperty(std::string(name) + "_predicted_residual_deg",
                                deg(o.predicted->residual_swing_deg));
  testing::Test::RecordProperty(std::string(name) + "_measured_residual_deg",
                                deg(o.run.measured->residual_swing_deg));
  testing::Test::RecordProperty(std::string(name) + "_predicted_peak_deg",
                                deg(o.predicted->peak_swing_deg));
  testing::Test::RecordProperty(std::string(name) + "_measured_peak_deg",
                                deg(o.run.measured->peak_swing_deg));
}

TEST(RunResult, UnshapedMoveMeasuresTheSwingTheModelPredicts) {
  const Outcome o = measured_move(ShaperType::Unshaped, CraneParams{});
  ASSERT_TRUE(o.predicted && o.run.measured);
  record("unshaped", o);
  const RunResult& m = *o.run.measured;
  const RunResult& p = *o.predicted;
  ASSERT_TRUE(m.residual_swing_deg && p.residual_swing_deg && m.peak_swing_deg);
  EXPECT_GT(*p.residual_swing_deg, 0.5) << "the unshaped move swings the load";
  EXPECT_NEAR(*m.residual_swing_deg, *p.residual_swing_deg, 0.05 * *p.residual_swing_deg);
  EXPECT_NEAR(*m.peak_swing_deg, *p.peak_swing_deg, 0.05 * *p.peak_swing_deg);
  EXPECT_NEAR(m.hold_s, 3 * o.period_s, 0.5);
  EXPECT_NEAR(m.fitted_period_s, o.period_s, 0.02 * o.period_s);
  // Both hook loads were read, and agree with the model's tensions.
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(m.hook_peak_n[i] && p.hook_peak_n[i]);
    EXPECT_NEAR(*m.hook_peak_n[i], *p.hook_peak_n[i], 0.02 * *p.hook_peak_n[i]);
  }
  // The controller's own swing meter (peak-to-peak, no model) sees the same residual.
  ASSERT_TRUE(o.run.residual_swing_deg);
  EXPECT_NEAR(*o.run.residual_swing_deg, *m.residual_swing_deg, 0.1 * *m.residual_swing_deg);
}

TEST(RunResult, ZvdMoveMeasuresAFractionOfTheUnshapedResidual) {
  const Outcome shaped = measured_move(ShaperType::ZVD, CraneParams{});
  const Outcome unshaped = measured_move(ShaperType::Unshaped, CraneParams{});
  ASSERT_TRUE(shaped.run.measured && unshaped.run.measured && shaped.predicted);
  record("zvd", shaped);
  ASSERT_TRUE(shaped.run.measured->residual_swing_deg && unshaped.run.measured->residual_swing_deg);
  EXPECT_LT(*shaped.run.measured->residual_swing_deg,
            0.1 * *unshaped.run.measured->residual_swing_deg);
  EXPECT_LT(*shaped.predicted->residual_swing_deg,
            0.05 * *unshaped.run.measured->residual_swing_deg);
}

// The crane's ropes are 10.7 m, the config's 10 m: the ZV shaper designed for 10 m leaves a
// residual its prediction does not have, swinging with the 10.7 m crane's period.
TEST(RunResult, LongerRopesMeasureAResidualThePredictionDoesNotHave) {
  CraneParams truth;
  truth.rope_length = 10.7;
  const Outcome o = measured_move(ShaperType::ZV, truth);
  ASSERT_TRUE(o.predicted && o.run.measured);
  record("rope10_7", o);
  const RunResult& m = *o.run.measured;
  ASSERT_TRUE(m.residual_swing_deg && o.predicted->residual_swing_deg);
  EXPECT_GT(*m.residual_swing_deg, 3 * *o.predicted->residual_swing_deg + 0.02);
  EXPECT_GT(*m.residual_swing_deg, 5 * m.residual_sigma_deg) << "measurable, not noise";
  const double truth_period = compute_periods(truth).linearized_s;
  RecordProperty("rope10_7_fitted_period_s", std::to_string(m.fitted_period_s));
  EXPECT_NEAR(m.fitted_period_s, truth_period, 0.02 * truth_period);
}

// A jog's run has no plan to predict from, but it is measured all the same.
TEST(RunResult, AJogRunIsMeasuredOverItsRest) {
  CoreRig rig(result_config());
  rig.bind_crane();
  rig.core->set_crane(CraneParams{}, JogLoadLimit{});
  rig.connect_and_arm();
  const double period = compute_periods(CraneParams{}).linearized_s;
  rig.jog(1.0, JogOptions{3 * period});
  for (int k = 0; k < 20; ++k) {
    rig.run_for(0.1);
    rig.jog(1.0, JogOptions{3 * period});
  }
  rig.jog(0.0);
  rig.run_until([&] { return !rig.runs.empty(); }, 60);
  ASSERT_FALSE(rig.runs.empty());
  const auto& m = rig.runs.back().measured;
  ASSERT_TRUE(m && m->residual_swing_deg && m->peak_swing_deg);
  EXPECT_GT(*m->residual_swing_deg, 0.1);
  EXPECT_GE(m->hold_s, 2.5 * period);
}

}  // namespace
}  // namespace dualcrane::drivers
