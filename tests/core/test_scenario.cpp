// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "core_support.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane {
namespace {

using testing::paper;

// A small trapezoid move: linear regime (swing ~1e-2 rad), and the trolleys are exactly at rest
// afterwards, so the residual swing is a pure free oscillation of the one linkage mode.
Config small_move(ShaperType type, double vtol = 0.05) {
  Config c = paper();
  c.move.profile = MoveProfile::Trapezoid;
  c.move.distance = 0.1;
  c.move.max_velocity = 0.05;
  c.move.max_acceleration = 0.05;
  c.shaper.type = type;
  c.shaper.vtol = vtol;
  return c;
}

using testing::field_of;

// The case's boundary validates the crane once and passes the checked value down: the periods
// of the plant and the design and the simulation once validated it again each (issue 9: "stop
// re-validating the same parameters five times down one call path").
TEST(Scenario, ACaseValidatesItsParametersOnce) {
  const Config plain = paper();
  auto before = detail::crane_validations();
  (void)run_case(plain);
  EXPECT_EQ(detail::crane_validations() - before, 1u) << "plant only";

  Config separate = paper();
  separate.design = separate.crane;
  separate.design->rope_length *= 1.05;
  before = detail::crane_validations();
  (void)run_case(separate);
  EXPECT_EQ(detail::crane_validations() - before, 2u) << "plant and design, once each";

  // Already checked: not again.
  const Checked<Config> checked = check(separate);
  before = detail::crane_validations();
  const CaseResult r = run_case(checked);
  EXPECT_EQ(detail::crane_validations() - before, 0u);
  // And the same case as the unchecked path computes.
  EXPECT_EQ(r.sim.metrics.theta1_res, run_case(separate).sim.metrics.theta1_res);
}

// What check() refuses, run_case refuses the same way: the checked path skips no rule.
TEST(Scenario, CheckRefusesWhatRunCaseRefuses) {
  Config bad = paper();
  bad.crane.rope_length = -1;
  EXPECT_EQ(field_of([&] { (void)check(bad); }), "crane.rope_length");
  EXPECT_EQ(field_of([&] { (void)run_case(bad); }), "crane.rope_length");
}

TEST(Scenario, PaperCaseDesignsFromThePlantAndShapesBothTrolleys) {
  const Config c = paper();
  const CaseResult r = run_case(c);
  EXPECT_EQ(r.design_period_s, r.plant_periods.linearized_s);
  EXPECT_EQ(r.design_periods.linearized_s, r.plant_periods.linearized_s);
  const Shaper expect = design_shaper(ShaperType::ZVD, r.design_period_s);
  ASSERT_EQ(r.shaper.impulses.size(), expect.impulses.size());
  for (std::size_t i = 0; i < expect.impulses.size(); ++i)
    EXPECT_EQ(r.shaper.impulses[i].time, expect.impulses[i].time);
  EXPECT_NEAR(r.shaped->final_position(), 10, 1e-12);
  EXPECT_NEAR(r.shaped->duration(), r.reference->duration() + r.design_period_s, 1e-12);
  ASSERT_FALSE(r.sim.samples.empty());
  // x2 = D + shaped displacement: the spacing never changes.
  for (const auto& s : r.sim.samples) EXPECT_NEAR(s.x2 - s.x1, c.crane.trolley_spacing, 1e-12);
  const auto& last = r.sim.samples.back();
  EXPECT_NEAR(last.x1, 10, 1e-5);

  double period = 0;
  const Shaper preview = design_for(c, &period);
  EXPECT_EQ(period, r.design_period_s);
  EXPECT_EQ(preview.impulses.size(), r.shaper.impulses.size());
}

TEST(Scenario, ShapingCutsThePaperCasesResidualSwing) {
  Config c = paper();
  c.shaper.type = ShaperType::Unshaped;
  const CaseResult un = run_case(c);
  ASSERT_EQ(un.shaper.impulses.size(), 1u);
  c.shaper.type = ShaperType::ZVD;
  const CaseResult zvd = run_case(c);
  EXPECT_GT(un.sim.metrics.theta1_res, 0.05);  // several degrees
  EXPECT_LT(zvd.sim.metrics.theta1_res, 0.05 * un.sim.metrics.theta1_res);
  EXPECT_LT(zvd.sim.metrics.theta1_max, un.sim.metrics.theta1_max);
}

// Linear superposition: the residual oscillation after a shaped move is the unshaped one times
// the shaper's residual vibration V at the plant's true frequency (undamped plant). Checks the
// period, the shaper, the convolution and the simulation against each other.
TEST(Scenario, ResidualSwingRatioEqualsTheShapersVibrationAtThePlantFrequency) {
  const CaseResult un = run_case(small_move(ShaperType::Unshaped));
  const double base = un.sim.metrics.theta1_res;
  ASSERT_GT(base, 1e-3);
  const double omega = 2 * std::numbers::pi / un.plant_periods.linearized_s;
  struct Case {
    Config c;
    const char* what;
  };
  std::vector<Case> cases = {{small_move(ShaperType::ZV), "zv"},
                             {small_move(ShaperType::ZVD), "zvd"},
                             {small_move(ShaperType::EI, 0.10), "ei 10%"},
                             {small_move(ShaperType::EI2, 0.10), "ei2 10%"},
                             {small_move(ShaperType::ThreeEqual), "three_equal"},
                             {small_move(ShaperType::MZV), "mzv"}};
  // Designed for the wrong spacing: V is then off the design frequency (paper Table 2's idea).
  for (ShaperType t : {ShaperType::ZVD, ShaperType::ThreeEqual, ShaperType::EI}) {
    Config c = small_move(t, 0.10);
    c.design = c.crane;
    c.design->trolley_spacing = 4.5;
    cases.push_back({c, "mismatched"});
  }
  for (const auto& k : cases) {
    const CaseResult r = run_case(k.c);
    const double expect = residual_vibration(r.shaper, omega, 0.0);
    SCOPED_TRACE(std::string(k.what) + " " + to_string(k.c.shaper.type) +
                 " V=" + std::to_string(expect));
    EXPECT_NEAR(r.sim.metrics.theta1_res / base, expect, 2e-3);
  }
}

TEST(Scenario, ValidatesEverythingFirstNamingTheField) {
  struct Case {
    const char* field;
    void (*spoil)(Config&);
  };
  for (const Case& k : {
           Case{"crane.rope_length", [](Config& c) { c.crane.rope_length = -1; }},
           Case{"move.beta", [](Config& c) { c.move.beta = 0; }},
           Case{"shaper.damping", [](Config& c) { c.shaper.damping = 1.5; }},
           Case{"simulation.output_step", [](Config& c) { c.simulation.output_step = 0; }},
           // The run must outlast the shaped move, or there is no residual swing to measure.
           Case{"simulation.duration", [](Config& c) { c.simulation.duration = 15; }},
       }) {
    Config c = paper();
    k.spoil(c);
    EXPECT_EQ(field_of([&] { run_case(c); }), k.field);
  }
  Config c = paper();
  c.design = c.crane;
  c.design->trolley_spacing = 40;
  EXPECT_EQ(field_of([&] { run_case(c); }), "design.trolley_spacing");
  EXPECT_EQ(field_of([&] { design_for(c); }), "design.trolley_spacing");
}

TEST(Scenario, Formula16OutsideItsValidityCannotDesignAShaper) {
  Config c = paper();
  c.crane.trolley_spacing = 18;  // (d - a) b / a exceeds sqrt(l^2 - (d - a)^2)
  c.shaper.period_model = PeriodModel::Formula16;
  const Periods p = compute_periods(c.crane);
  ASSERT_FALSE(p.formula16_valid);
  EXPECT_EQ(field_of([&] { design_for(c); }), "shaper.period_model");
  c.shaper.period_model = PeriodModel::Linearized;
  EXPECT_NO_THROW(design_for(c));
}

// A custom sequence (e.g. from `dualcrane design`) is designed for no period of the case, so its
// design period stays 0; it is judged against the case's own period instead: the one
// shaper.period_model gives for the design crane when there is one, else the plant's, which is
// also what a classical shaper of the same case is designed for.
TEST(Scenario, ACustomSequenceIsJudgedAgainstTheCasesOwnPeriod) {
  Config c = paper();
  c.shaper.type = ShaperType::Custom;
  c.shaper.times = {0, 2.1};
  c.shaper.amplitudes = {0.5, 0.5};
  c.shaper.period_model = PeriodModel::SinglePendulum;
  CaseResult r = run_case(c);
  EXPECT_EQ(r.design_period_s, 0.0);
  // 2 pi sqrt(l / g), from the plant's rope length (no design section).
  const double pendulum = 2 * std::numbers::pi * std::sqrt(c.crane.rope_length / c.crane.gravity);
  EXPECT_NEAR(r.reference_period_s, pendulum, 1e-12);
  EXPECT_EQ(reference_period(c), r.reference_period_s);

  // The design crane's, when the config has one: a 5 % longer rope, a sqrt(1.05) longer period.
  c.design = c.crane;
  c.design->rope_length *= 1.05;
  r = run_case(c);
  EXPECT_NEAR(r.reference_period_s, pendulum * std::sqrt(1.05), 1e-12);
  EXPECT_EQ(r.design_period_s, 0.0);

  // The exact model: the period a ZVD of the same case is designed for.
  c.shaper.period_model = PeriodModel::Linearized;
  r = run_case(c);
  EXPECT_EQ(r.reference_period_s, period(*c.design, PeriodModel::Linearized));
  Config zvd = c;
  zvd.shaper.type = ShaperType::ZVD;
  const CaseResult rz = run_case(zvd);
  EXPECT_EQ(rz.design_period_s, r.reference_period_s);
  EXPECT_EQ(rz.reference_period_s, rz.design_period_s);
}

// Eq. 16 outside its validity gives a custom sequence nothing to be judged against (0), and
// refuses nothing: the sequence needs no period to be simulated.
TEST(Scenario, ACustomSequenceWithoutAReferencePeriodStillRuns) {
  Config c = paper();
  c.crane.trolley_spacing = 18;
  c.shaper.period_model = PeriodModel::Formula16;
  c.shaper.type = ShaperType::Custom;
  c.shaper.times = {0, 2.1};
  c.shaper.amplitudes = {0.5, 0.5};
  ASSERT_FALSE(compute_periods(c.crane).formula16_valid);
  EXPECT_EQ(reference_period(c), 0.0);
  EXPECT_EQ(field_of([&] {
              c.shaper.type = ShaperType::ZVD;
              reference_period(c);
            }),
            "shaper.period_model");
}

}  // namespace
}  // namespace dualcrane
