// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core_support.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/identify.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/simulation.hpp"
#include "test_motions.hpp"

namespace dualcrane {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The synthetic truth: y = offset + A exp(-zeta w t) cos(wd t + phase) + white noise.
struct Truth {
  double period_s = 6.3;  // damped
  double zeta = 0.01;
  double amplitude_deg = 1.0;
  double offset_deg = 11.0;
  double phase = 0.7;
  double noise_deg = 0.05;
  double wd() const { return 2 * kPi / period_s; }
  double w() const { return wd() / std::sqrt(1 - zeta * zeta); }
  double clean(double t) const {
    return offset_deg + amplitude_deg * std::exp(-zeta * w() * t) * std::cos(wd() * t + phase);
  }
};

struct Record {
  std::vector<double> t, y;
};

Record synthetic(const Truth& tr, unsigned seed, double duration = 60, double rate_hz = 100) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> noise(0.0, tr.noise_deg);
  Record r;
  const auto n = static_cast<std::size_t>(std::lround(duration * rate_hz));
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    r.t.push_back(t);
    r.y.push_back(tr.clean(t) + noise(gen));
  }
  return r;
}

// Expects an InputError whose message contains `part`.
template <class F>
void expect_refused(F&& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no InputError, expected one mentioning \"" << part << "\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Identify, RecoversANoisyDampedSwingWithHonestUncertainties) {
  const Truth tr;
  const double tn = 2 * kPi / tr.w();
  std::vector<double> periods;
  double sigma_sum = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Record rec = synthetic(tr, seed);
    const SwingIdentification id = identify_swing(rec.t, rec.y);
    EXPECT_NEAR(id.period_s, tr.period_s, 1e-3 * tr.period_s) << seed;
    EXPECT_NEAR(id.natural_period_s, tn, 1e-3 * tn) << seed;
    EXPECT_NEAR(id.damping, tr.zeta, 0.003) << seed;
    // The standard errors cover the truth...
    EXPECT_LT(std::abs(id.period_s - tr.period_s), 3 * id.period_uncertainty_s) << seed;
    EXPECT_LT(std::abs(id.damping - tr.zeta), 3 * id.damping_uncertainty) << seed;
    EXPECT_NEAR(id.amplitude_deg, tr.amplitude_deg, 0.02) << seed;
    EXPECT_NEAR(id.offset_deg, tr.offset_deg, 0.01) << seed;
    // ...the residual is the noise, not an unfitted swing...
    EXPECT_NEAR(id.fit_rms_deg, tr.noise_deg, 0.05 * tr.noise_deg) << seed;
    EXPECT_EQ(id.samples, rec.t.size());
    EXPECT_EQ(id.skipped_rows, 0u);
    // ...and the cross-check agrees within its cruder reach.
    EXPECT_NEAR(id.crossing_period_s, tr.period_s, 0.01 * tr.period_s) << seed;
    EXPECT_NEAR(id.crossing_damping, tr.zeta, 0.005) << seed;
    EXPECT_FALSE(id.estimates_disagree) << seed;
    EXPECT_TRUE(id.warnings.empty()) << seed;
    EXPECT_EQ(id.window_start_s, 0.0);
    EXPECT_EQ(id.window_end_s, 60.0);
    double worst = 0;
    for (double t = 0; t <= 60; t += 0.37)
      worst = std::max(worst, std::abs(id.fitted(t) - tr.clean(t)));
    EXPECT_LT(worst, 0.01) << seed;
    periods.push_back(id.period_s);
    sigma_sum += id.period_uncertainty_s;
  }
  // The uncertainty is not merely large enough: it matches the seeds' scatter (within the
  // factor a 20-sample standard deviation can be off by).
  double mean = 0, var = 0;
  for (double p : periods) mean += p / 20;
  for (double p : periods) var += (p - mean) * (p - mean) / 19;
  const double ratio = std::sqrt(var) / (sigma_sum / 20);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 1.6);
}

TEST(Identify, RowsWithoutReadingAreSkippedUpToAFifth) {
  const Truth tr;
  Record rec = synthetic(tr, 3);
  for (std::size_t k = 0; k < rec.y.size(); k += 7) rec.y[k] = kNaN;  // 14 %
  const SwingIdentification id = identify_swing(rec.t, rec.y);
  EXPECT_NEAR(id.period_s, tr.period_s, 1e-3 * tr.period_s);
  EXPECT_EQ(id.skipped_rows, (rec.y.size() + 6) / 7);
  EXPECT_EQ(id.samples + id.skipped_rows, rec.y.size());
  ASSERT_EQ(id.warnings.size(), 1u);
  EXPECT_NE(id.warnings[0].find("skipped"), std::string::npos);
  ASSERT_EQ(id.cautions.size(), 1u);
  EXPECT_EQ(id.cautions[0].kind, SwingCaution::SkippedRows);
  EXPECT_EQ(id.cautions[0].value, static_cast<double>(id.skipped_rows));

  for (std::size_t k = 0; k < rec.y.size(); k += 4) rec.y[k] = kNaN;  // 14 % + 25 % - overlap
  expect_refused([&] { identify_swing(rec.t, rec.y); }, "no angle reading");
  std::fill(rec.y.begin(), rec.y.end(), kNaN);
  expect_refused([&] { identify_swing(rec.t, rec.y); }, "no angle reading");
}

TEST(Identify, AnExplicitWindowLeavesOutWhatIsNotFreeSwing) {
  const Truth tr;
  Record rec = synthetic(tr, 5, 80);
  // The first 20 s are a move: the angle ramps far off the swing.
  for (std::size_t k = 0; rec.t[k] < 20; ++k) rec.y[k] = 11 + 0.5 * rec.t[k];
  IdentifyOptions o;
  o.window_start_s = 20;
  const SwingIdentification id = identify_swing(rec.t, rec.y, o);
  EXPECT_NEAR(id.period_s, tr.period_s, 1e-3 * tr.period_s);
  EXPECT_NEAR(id.damping, tr.zeta, 0.003);
  EXPECT_EQ(id.window_start_s, 20.0);
  // The amplitude is the one at the window's start.
  EXPECT_NEAR(id.amplitude_deg, tr.amplitude_deg * std::exp(-tr.zeta * tr.w() * 20), 0.02);
  o.window_start_s = -1;
  expect_refused([&] { identify_swing(rec.t, rec.y, o); }, "window = -1 s is out of range");
  o.window_start_s = 30;
  o.window_end_s = 30;
  expect_refused([&] { identify_swing(rec.t, rec.y, o); }, "is empty");
}

TEST(Identify, SensorSpikesMakeTheCrossCheckDisagree) {
  // Five one-sample spikes of +3 deg in negative half cycles: each adds a pair of crossings,
  // which the crossing count cannot tell from swing, while the least-squares fit barely moves.
  const Truth tr;
  Record rec = synthetic(tr, 1);
  int spikes = 0;
  for (std::size_t k = 0; k < rec.y.size() && spikes < 5; k += 397) {
    if (tr.clean(rec.t[k]) - tr.offset_deg < -0.5) {
      rec.y[k] += 3;
      ++spikes;
    }
  }
  ASSERT_EQ(spikes, 5);
  const SwingIdentification id = identify_swing(rec.t, rec.y);
  EXPECT_NEAR(id.period_s, tr.period_s, 2e-3 * tr.period_s);
  EXPECT_LT(id.crossing_period_s, 0.9 * tr.period_s);
  EXPECT_TRUE(id.estimates_disagree);
  ASSERT_FALSE(id.warnings.empty());
  EXPECT_NE(id.warnings.back().find("differ by"), std::string::npos) << id.warnings.back();
  ASSERT_EQ(id.cautions.size(), id.warnings.size());
  EXPECT_EQ(id.cautions.back().kind, SwingCaution::PeriodsDisagree);
  EXPECT_NEAR(id.cautions.back().value,
              100 * std::abs(id.period_s - id.crossing_period_s) / id.period_s, 1e-9);
  // Without the spikes the same record passes clean.
  const SwingIdentification clean = identify_swing(synthetic(tr, 1).t, synthetic(tr, 1).y);
  EXPECT_FALSE(clean.estimates_disagree);
}

TEST(Identify, TwoSwingModesAreNotOneDampedSwing) {
  // Beating of two modes 10 % apart: the fit's residual is motion, far above the (zero) noise.
  Record rec;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k / 100.0;
    rec.t.push_back(t);
    rec.y.push_back(11 + std::cos(2 * kPi * t / 6.3) + 0.5 * std::cos(2 * kPi * t / 5.7 + 1));
  }
  expect_refused([&] { identify_swing(rec.t, rec.y); }, "not one damped swing");
}

TEST(Identify, FreeSwingOfTheModelGivesItsLinearisedPeriod) {
  const testing::AtRest rest;
  for (const double spacing : {6.0, 3.0}) {
    CraneParams p;
    p.trolley_spacing = spacing;
    p.payload_inertia = 300;
    const Periods ps = compute_periods(p);
    SimOptions o;
    o.duration = 10 * ps.linearized_s;
    o.output_step = 0.01;
    const SimResult sim = simulate_from(p, rest, rest, 1 * kRadPerDeg, 0.0, o);
    Record rec;
    for (const SimSample& s : sim.samples) {
      rec.t.push_back(s.t);
      rec.y.push_back(s.theta1 / kRadPerDeg);
    }
    const SwingIdentification id = identify_swing(rec.t, rec.y);
    EXPECT_NEAR(id.natural_period_s, ps.linearized_s, 2e-3 * ps.linearized_s) << spacing;
    EXPECT_NEAR(id.damping, 0.0, 1e-3) << spacing;  // the model has no damping
    EXPECT_NEAR(id.offset_deg, ps.theta1_eq_rad / kRadPerDeg, 0.01) << spacing;
    EXPECT_NEAR(id.amplitude_deg, 1.0, 0.02) << spacing;
    // The inverse: the rope length that explains the period is the model's.
    EXPECT_NEAR(rope_length_for_period(p, id.natural_period_s), p.rope_length, 0.03) << spacing;
  }
}

TEST(Identify, TheFreeSwingStartsWhereTheTrolleysStop) {
  CraneParams p;
  // A 2-m move leaves about 1.3 deg of swing; larger swings are measurably faster (6 deg: -1 %),
  // which is physics, not an identification error.
  const testing::ExponentialMove move(2, 0.08);
  SimOptions o;
  o.duration = 80;
  const SimResult sim = simulate(p, move, move, o);
  RunRecord r;
  r.source = "sim.csv";
  for (const SimSample& s : sim.samples) {
    r.t_s.push_back(s.t);
    r.x1.push_back(s.x1);
    r.x2.push_back(s.x2);
    r.v1.push_back(s.v1);
    r.v2.push_back(s.v2);
    r.theta1_deg.push_back(s.theta1 / kRadPerDeg);
  }
  ASSERT_GT(sim.metrics.theta1_res, 0.5 * kRadPerDeg);  // an unshaped move leaves a swing
  const SwingIdentification id = identify_swing(r);
  EXPECT_NEAR(id.window_start_s, sim.metrics.move_end, 0.011);
  EXPECT_EQ(id.window_end_s, 80.0);
  const double lin = compute_periods(p).linearized_s;
  EXPECT_NEAR(id.natural_period_s, lin, 2e-3 * lin);
  EXPECT_TRUE(id.warnings.empty());

  // A window reaching into the move's end is analysed as asked, with a warning.
  IdentifyOptions early;
  early.window_start_s = sim.metrics.move_end - 0.5;
  const SwingIdentification e = identify_swing(r, early);
  ASSERT_FALSE(e.warnings.empty());
  EXPECT_NE(e.warnings.back().find("trolleys move inside the window"), std::string::npos);
  ASSERT_EQ(e.cautions.size(), e.warnings.size());
  EXPECT_EQ(e.cautions.back().kind, SwingCaution::TrolleysMoveInside);

  // Still moving at the end: no free swing.
  RunRecord moving = r;
  moving.v1.back() = 0.5;
  expect_refused([&] { identify_swing(moving); }, "still move in the last row");
}

TEST(Identify, RefusesWhatCannotBeIdentified) {
  const Truth tr;
  // No swing: a still payload seen through a noisy sensor.
  Truth still = tr;
  still.amplitude_deg = 0;
  const Record flat = synthetic(still, 1);
  expect_refused([&] { identify_swing(flat.t, flat.y); }, "too little swing for the noise");
  // A swing smaller than the noise floor, noise-free: resolution would dominate.
  Truth tiny = tr;
  tiny.amplitude_deg = 0.01;
  tiny.noise_deg = 0;
  const Record small = synthetic(tiny, 1);
  expect_refused([&] { identify_swing(small.t, small.y); }, "too little swing for the noise");
  // Too short: less than one period, then less than 1.5.
  const Record brief = synthetic(tr, 1, 4);
  expect_refused([&] { identify_swing(brief.t, brief.y); }, "record at least");
  const Record shortish = synthetic(tr, 1, 8);
  expect_refused([&] { identify_swing(shortish.t, shortish.y); },
                 "record at least 10 s of free swing");
  // All rows without a reading.
  Record none = synthetic(tr, 1);
  std::fill(none.y.begin(), none.y.end(), kNaN);
  expect_refused([&] { identify_swing(none.t, none.y); }, "have no angle reading");
  // A log without sensor columns.
  RunRecord no_sensor;
  no_sensor.source = "old.csv";
  no_sensor.t_s = none.t;
  expect_refused(
      [&] { identify_swing(no_sensor); },
      "log has no sensor columns (theta1_meas_deg): configure a sensor in the drives file");
}

TEST(RopeLengthForPeriod, InvertsTheLinearisedPeriod) {
  CraneParams truth;
  truth.rope_length = 10.7;
  const double period = compute_periods(truth).linearized_s;
  CraneParams config;  // l = 10 m, same geometry otherwise
  EXPECT_NEAR(rope_length_for_period(config, period), 10.7, 1e-3);
  const CraneParams lab = testing::paper_experiment();
  CraneParams lab_truth = lab;
  lab_truth.rope_length = 1.234;
  EXPECT_NEAR(rope_length_for_period(lab, compute_periods(lab_truth).linearized_s), 1.234, 1e-3);
}

TEST(RopeLengthForPeriod, RefusesAPeriodNoRopeInRangeGives) {
  const CraneParams p;
  expect_refused([&] { rope_length_for_period(p, 1e4); }, "no rope length");
  expect_refused([&] { rope_length_for_period(p, -1); }, "out of range");
}

}  // namespace
}  // namespace dualcrane
