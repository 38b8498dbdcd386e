// SPDX-License-Identifier: GPL-3.0-or-later
// Custom impulse sequences in the config, and the robust design over an uncertainty box: the
// designed sequence is judged by independent full simulations, not by the designer's figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <numbers>

#include "core_support.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/robust_design.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane {
namespace {

using testing::error_of;

using testing::paper;

std::string with_shaper(const std::string& shaper_json) {
  return R"({
  "crane": { "rope_length": 10, "attachment_half_span": 1, "com_offset": 1, "trolley_spacing": 6,
             "payload_mass": 1000, "payload_inertia": 0, "trolley_masses": [500, 500],
             "gravity": 9.8 },
  "move": { "profile": "exponential", "alpha": 10, "beta": 0.08 },
  "shaper": )" +
         shaper_json +
         R"(,
  "simulation": { "duration": 40, "output_step": 0.01 } })";
}

TEST(CustomShaper, AcceptsAValidSequenceAndKeepsItOutOfTheClassicalTable) {
  const Shaper s = custom_shaper({0, 1.5, 3.25}, {0.25, 0.5, 0.25});
  EXPECT_EQ(s.type, ShaperType::Custom);
  ASSERT_EQ(s.impulses.size(), 3u);
  EXPECT_EQ(s.impulses[2].time, 3.25);
  EXPECT_EQ(shaper_type_from_string("custom"), ShaperType::Custom);
  EXPECT_EQ(std::string(to_string(ShaperType::Custom)), "custom");
  for (ShaperType t : all_shaper_types()) EXPECT_NE(t, ShaperType::Custom);
  EXPECT_EQ(error_of([] { design_shaper(ShaperType::Custom, 4); }).field, "shaper.type");
}

TEST(CustomShaper, EveryRuleNamesTheElementTheValueAndTheRange) {
  struct Bad {
    std::vector<double> t, a;
    std::string field, text;
  };
  const std::vector<Bad> bad = {
      {{}, {}, "shaper.times", "allowed: 1 to 32"},
      {std::vector<double>(33, 0), std::vector<double>(33, 1.0 / 33), "shaper.times",
       "allowed: 1 to 32"},
      {{0.1, 2}, {0.5, 0.5}, "shaper.times[0]", "shaper.times[0] = 0.1 s"},
      {{0, 2, 2}, {0.3, 0.3, 0.4}, "shaper.times[2]", "shaper.times[2] = 2 s is out of range"},
      {{0, 2, 1}, {0.3, 0.3, 0.4}, "shaper.times[2]", "2 < value <= 600 s"},
      {{0, 601}, {0.5, 0.5}, "shaper.times[1]", "shaper.times[1] = 601 s"},
      {{0, NAN}, {0.5, 0.5}, "shaper.times[1]", "shaper.times[1] = nan"},
      {{0, INFINITY}, {0.5, 0.5}, "shaper.times[1]", "shaper.times[1] = inf"},
      {{0, 2}, {0.5}, "shaper.amplitudes", "shaper.amplitudes has 1 values"},
      {{0, 2}, {1.5, -0.5}, "shaper.amplitudes[0]", "shaper.amplitudes[0] = 1.5 is out of range"},
      {{0, 2}, {0.5, 0}, "shaper.amplitudes[1]", "shaper.amplitudes[1] = 0"},
      {{0, 2}, {0.5, 0.5 + 2e-9}, "shaper.amplitudes", "sum to 1.000000002"},
  };
  for (const auto& b : bad) {
    const auto [field, msg] = error_of([&] { custom_shaper(b.t, b.a); });
    EXPECT_EQ(field, b.field) << msg;
    EXPECT_NE(msg.find(b.text), std::string::npos) << msg;
  }
  // Within the tolerance of 1e-9 the sum is 1.
  EXPECT_NO_THROW(custom_shaper({0, 2}, {0.5, 0.5 + 5e-10}));
  // The parts a front end words itself (the studio, in its language): value, unit, bare range.
  try {
    custom_shaper({0, 2, 1}, {0.3, 0.3, 0.4});
    ADD_FAILURE() << "accepted descending times";
  } catch (const InputError& e) {
    EXPECT_EQ(e.value(), 1);
    EXPECT_EQ(e.unit(), "s");
    EXPECT_EQ(e.allowed(), "2 < value <= 600 s");
  }
  try {
    custom_shaper({0, 2}, {0.5, 0.6});
    ADD_FAILURE() << "accepted amplitudes summing to 1.1";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "shaper.amplitudes");
    EXPECT_NEAR(e.value(), 1.1, 1e-15);
    EXPECT_EQ(e.allowed(), "|value - 1| <= 1e-09");
  }
}

TEST(CustomShaper, ConfigParsesRoundTripsAndRunsTheGivenImpulses) {
  const Config c = parse_config(with_shaper(
      R"({ "type": "custom", "times": [0, 2.019, 4.0381], "amplitudes": [0.25, 0.5, 0.25] })"));
  EXPECT_EQ(c.shaper.type, ShaperType::Custom);
  const Config back = parse_config(to_json_text(c));
  EXPECT_EQ(back.shaper.type, ShaperType::Custom);
  EXPECT_EQ(back.shaper.times, c.shaper.times);
  EXPECT_EQ(back.shaper.amplitudes, c.shaper.amplitudes);
  // A file without impulses keeps the four-key shaper form.
  EXPECT_EQ(to_json_text(paper()).find("times"), std::string::npos);

  const Shaper s = design_for(c);
  ASSERT_EQ(s.impulses.size(), 3u);
  EXPECT_EQ(s.impulses[1].time, 2.019);
  EXPECT_EQ(s.impulses[1].amplitude, 0.5);
  // These are the ZVD impulses of the exact period (4.0381 s): the run must match ZVD's.
  Config zvd = paper();
  zvd.shaper.type = ShaperType::ZVD;
  zvd.simulation.record_samples = false;
  Config custom = c;
  custom.simulation.record_samples = false;
  const double a = run_case(custom).sim.metrics.theta1_res;
  const double b = run_case(zvd).sim.metrics.theta1_res;
  EXPECT_NEAR(a, b, 0.02 * b + 1e-5);
  EXPECT_LT(a * kDegPerRad, 0.05);
}

TEST(CustomShaper, BadImpulsesInAFileAreReportedForTheirField) {
  const auto [f1, m1] = error_of([] {
    parse_config(with_shaper(R"({ "type": "custom", "times": [0, 2], "amplitudes": [0.5, 0.6] })"));
  });
  EXPECT_EQ(f1, "shaper.amplitudes");
  EXPECT_NE(m1.find("sum to 1.1"), std::string::npos) << m1;
  const auto [f2, m2] = error_of([] { parse_config(with_shaper(R"({ "type": "custom" })")); });
  EXPECT_EQ(f2, "shaper.times");
  const auto [f3, m3] = error_of([] {
    parse_config(
        with_shaper(R"({ "type": "custom", "times": [0, "2"], "amplitudes": [0.5, 0.5] })"));
  });
  EXPECT_EQ(f3, "shaper.times[1]");
  EXPECT_NE(m3.find("must be a number"), std::string::npos) << m3;
  // Kept impulses are checked also under another type, so they never come back broken.
  const auto [f4, m4] = error_of(
      [] { parse_config(with_shaper(R"({ "type": "zvd", "times": [1], "amplitudes": [1] })")); });
  EXPECT_EQ(f4, "shaper.times[0]");
}

TEST(Uncertainty, ParsesPercentAndAbsoluteWidths) {
  const CraneParams p;
  const Uncertainty a = parse_uncertainty("crane.rope_length=±5%", p);
  EXPECT_EQ(a.key, "rope_length");
  EXPECT_DOUBLE_EQ(a.lo, 9.5);
  EXPECT_DOUBLE_EQ(a.hi, 10.5);
  const Uncertainty b = parse_uncertainty("crane.trolley_spacing=+-0.3", p);
  EXPECT_DOUBLE_EQ(b.lo, 5.7);
  EXPECT_DOUBLE_EQ(b.hi, 6.3);
}

// Core names the input by the caller's word for it (the CLI passes "--uncertainty"), its own
// "uncertainty" when given none.
TEST(Uncertainty, BadSpecsNameTheInputAndTheSpec) {
  const CraneParams p;
  for (const std::string spec :
       {"crane.nope=±5%", "crane.rope_length=±abc", "crane.rope_length=±0", "crane.rope_length=±-1",
        "crane.rope_length=5%", "rope_length=±5%", "crane.rope_length", "crane.rope_length=±200%",
        "crane.rope_length=±1e400"}) {
    const auto [field, msg] = error_of([&] { parse_uncertainty(spec, p, "--uncertainty"); });
    EXPECT_EQ(field, "--uncertainty") << spec;
    EXPECT_NE(msg.find("--uncertainty " + spec.substr(0, 12)), std::string::npos) << msg;
    EXPECT_EQ(error_of([&] { parse_uncertainty(spec, p); }).field, "uncertainty");
  }
  // Each end inside its range, but a corner the geometry cannot assemble (|D - 2a| >= 2l).
  const Config c = paper();
  // rope_length 1.5 m: 2 l = 3 m < D - 2a = 4 m.
  const std::vector<Uncertainty> box = {parse_uncertainty("crane.rope_length=±85%", c.crane)};
  const auto [field, msg] = error_of([&] { design_robust_shaper(c, box); });
  EXPECT_EQ(field, "uncertainty");
  EXPECT_NE(msg.find("crane.rope_length=1.5..18.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rope_length = 1.5"), std::string::npos) << msg;
}

// The paper's case with rope +-5 % and spacing +-0.3 m: the designed sequence, simulated here
// on the 7 x 7 grid by independent run_case calls, stays within 0.1 deg, and it is shorter
// than every classical shaper (designed at the nominal plant) that also does, or says so.
TEST(RobustDesign, PaperBoxHoldsOnTheGridAndBeatsTheClassicalShapers) {
  const Config c = paper();
  const std::vector<Uncertainty> box = {parse_uncertainty("crane.rope_length=±5%", c.crane),
                                        parse_uncertainty("crane.trolley_spacing=±0.3", c.crane)};
  RobustDesignOptions opt;
  opt.refine_evaluations = 80;  // coarser than the command's default; the check below is full
  const RobustDesign d = design_robust_shaper(c, box, opt);
  ASSERT_EQ(d.grid_steps, (std::vector<int>{7, 7}));
  const Shaper& s = d.result.shaper;
  EXPECT_EQ(s.type, ShaperType::Custom);
  EXPECT_NO_THROW(custom_shaper(
      [&] {
        std::vector<double> t;
        for (const auto& i : s.impulses) t.push_back(i.time);
        return t;
      }(),
      [&] {
        std::vector<double> a;
        for (const auto& i : s.impulses) a.push_back(i.amplitude);
        return a;
      }()));
  EXPECT_GE(d.period_max_s, d.period_min_s);

  const auto grid = box_grid(c.crane, box, d.grid_steps);
  ASSERT_EQ(grid.size(), 49u);
  const auto worst_on_grid = [&](Config e) {
    e.simulation.record_samples = false;
    e.design = c.crane;
    double worst = 0;
    for (const auto& p : grid) {
      e.crane = p;
      worst = std::max(worst, run_case(e).sim.metrics.theta1_res * kDegPerRad);
    }
    return worst;
  };
  Config custom = c;
  custom.shaper.type = ShaperType::Custom;
  for (const auto& i : s.impulses) {
    custom.shaper.times.push_back(i.time);
    custom.shaper.amplitudes.push_back(i.amplitude);
  }
  const double worst = worst_on_grid(custom);
  EXPECT_LE(worst, opt.max_residual_deg);
  EXPECT_NEAR(worst, d.result.worst_residual_deg, 1e-9);

  // Without shaping the box swings far beyond the limit, so holding it is the shaper's work.
  Config unshaped = c;
  unshaped.shaper.type = ShaperType::Unshaped;
  EXPECT_GT(worst_on_grid(unshaped), 10 * opt.max_residual_deg);

  ASSERT_EQ(d.classical.size(), all_shaper_types().size());
  bool some_classical_holds = false;
  for (ShaperType t : all_shaper_types()) {
    Config e = c;
    e.shaper.type = t;
    const double w = worst_on_grid(e);
    if (w > opt.max_residual_deg) continue;
    some_classical_holds = true;
    const double duration = design_for(e).duration();
    if (d.shorter_than_classical)
      EXPECT_LT(s.duration(), duration) << to_string(t);
    else
      EXPECT_NE(d.note.find("none is shorter"), std::string::npos) << d.note;
  }
  EXPECT_TRUE(some_classical_holds || d.shorter_than_classical);
}

// The progress callback and the cancel flag leave the design as it is: with both (never
// raised) it is the same sequence to the bit; the fractions only grow and end at 1. A raised
// flag stops it with `cancelled` and no result.
TEST(RobustDesign, ProgressAndCancelLeaveTheResultAlone) {
  const Config c = paper();
  const std::vector<Uncertainty> box = {parse_uncertainty("crane.rope_length=±5%", c.crane)};
  RobustDesignOptions opt;
  opt.refine_evaluations = 40;
  const RobustDesign plain = design_robust_shaper(c, box, opt);
  std::vector<double> fractions;
  std::atomic<bool> never{false};
  opt.progress = [&](double f) { fractions.push_back(f); };
  opt.cancel = &never;
  const RobustDesign watched = design_robust_shaper(c, box, opt);
  EXPECT_FALSE(watched.cancelled);
  ASSERT_EQ(watched.result.shaper.impulses.size(), plain.result.shaper.impulses.size());
  for (std::size_t i = 0; i < plain.result.shaper.impulses.size(); ++i) {
    EXPECT_EQ(watched.result.shaper.impulses[i].time, plain.result.shaper.impulses[i].time);
    EXPECT_EQ(watched.result.shaper.impulses[i].amplitude,
              plain.result.shaper.impulses[i].amplitude);
  }
  EXPECT_EQ(watched.result.worst_residual_deg, plain.result.worst_residual_deg);
  EXPECT_EQ(watched.simulations, plain.simulations);
  ASSERT_GT(fractions.size(), 10u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);

  std::atomic<bool> stop{false};
  int calls = 0;
  opt.cancel = &stop;
  opt.progress = [&](double) {
    if (++calls == 3) stop = true;
  };
  const RobustDesign stopped = design_robust_shaper(c, box, opt);
  EXPECT_TRUE(stopped.cancelled);
  EXPECT_TRUE(stopped.classical.empty());
  EXPECT_EQ(stopped.simulations, 0u);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace dualcrane
