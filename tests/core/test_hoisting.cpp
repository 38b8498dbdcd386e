// SPDX-License-Identifier: GPL-3.0-or-later
// Hoisting during the move (dualcrane/hoist.hpp, rope_phase.hpp, rope_shaping.hpp): the model
// against an independent one and against its own energy balance, the swing's phase, and the
// shaping that follows the ropes against the targets of issue 23.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "dualcrane/angles.hpp"
#include "dualcrane/config.hpp"
#include "dualcrane/hoist.hpp"
#include "dualcrane/robustness.hpp"
#include "dualcrane/rope_phase.hpp"
#include "dualcrane/rope_shaping.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane {
namespace {

// The paper-simulation crane (a = b = 1, m = 1000 kg, J = 0, D = 6 m), the trolleys 10 m on a
// 1 m/s, 0.5 m/s^2 trapezoid, both ropes at 0.4 m/s, 0.4 m/s^2 from 1 s into the travel.
struct Lift {
  double l1_from, l2_from, l1_to, l2_to;
};
CraneParams lift_crane(const Lift& c) {
  CraneParams p;
  p.trolley_spacing = 6;
  set_rope_lengths(p, c.l1_from, c.l2_from);
  return p;
}
HoistSpec lift_hoist(const Lift& c) {
  HoistSpec h;
  h.rope_lengths_to = {c.l1_to, c.l2_to};
  h.speed = 0.4;
  h.acceleration = 0.4;
  h.start = 1;
  return h;
}
SimOptions lift_sim() {
  SimOptions o;
  o.duration = 40;
  o.output_step = 0.01;
  return o;
}
TrajectoryPtr travel() {
  return make_trapezoid(10, 1, 0.5);
}

double residual_deg(const CraneParams& p, const Trajectory& x, const RopeSchedule& ropes) {
  return simulate_hoisting(p, x, x, ropes, lift_sim()).metrics.theta1_res * kDegPerRad;
}

double period_at(const CraneParams& p, double l1, double l2) {
  CraneParams q = p;
  set_rope_lengths(q, l1, l2);
  return compute_periods(q).linearized_s;
}

// Residual theta1 swing of the issue's independent model, printed to two decimals: unshaped,
// ZVD for the start length, for the end length, for the mean length.
struct Reference {
  Lift lift;
  double unshaped, zvd_start, zvd_end, zvd_mean;
};

TEST(Hoisting, MatchesAnIndependentModelToItsPrintedDigits) {
  for (const Reference& r : {Reference{{10, 10, 6, 6}, 4.43, 0.51, 1.88, 0.57},
                             Reference{{6, 6, 10, 10}, 3.07, 1.31, 0.52, 0.38}}) {
    const CraneParams p = lift_crane(r.lift);
    const RopeSchedule ropes = RopeSchedule::make(p, lift_hoist(r.lift));
    const std::string name = std::to_string(r.lift.l1_from) + "->" + std::to_string(r.lift.l1_to);
    EXPECT_NEAR(residual_deg(p, *travel(), ropes), r.unshaped, 0.006) << name;
    const double mean = 0.5 * (r.lift.l1_from + r.lift.l1_to);
    const std::pair<double, double> zvds[] = {
        {r.lift.l1_from, r.zvd_start}, {r.lift.l1_to, r.zvd_end}, {mean, r.zvd_mean}};
    for (const auto& [l, expected] : zvds) {
      const auto x = make_shaped(travel(), design_shaper(ShaperType::ZVD, period_at(p, l, l)));
      EXPECT_NEAR(residual_deg(p, *x, ropes), expected, 0.006) << name << ", ZVD for " << l;
    }
  }
}

// The work-energy theorem on the payload: E - E0 equals the work of the ropes' tensions, the
// hoists' and the trolleys' alike, at every output instant. A missing or wrong l' term in the
// reduced dynamics breaks it by orders of magnitude more than the integrator's error.
TEST(Hoisting, TheRopesWorkBalancesThePayloadsEnergy) {
  for (const Lift& c : {Lift{10, 10, 6, 6}, Lift{6, 6, 10, 10}, Lift{10, 10, 7, 8}}) {
    const CraneParams p = lift_crane(c);
    const RopeSchedule ropes = RopeSchedule::make(p, lift_hoist(c));
    const SimResult r = simulate_hoisting(p, *travel(), *travel(), ropes, lift_sim());
    EXPECT_LT(r.metrics.energy_drift, 1e-9);
    EXPECT_LT(r.metrics.residual_max, 1e-12);
    EXPECT_NEAR(r.samples.back().l1, c.l1_to, 1e-12);
    EXPECT_NEAR(r.samples.back().l2, c.l2_to, 1e-12);
  }
}

// By symmetry, equal ropes hoisting together at rest keep the payload level in the rest of the
// lengths of each instant: the l' terms move it along its equilibria without swinging it.
// Unequal hoisting tilts the payload and swings it.
TEST(Hoisting, EqualHoistingAloneSwingsNothingAndUnequalHoistingDoes) {
  const auto still = make_stationary();
  const CraneParams p = lift_crane({10, 10, 6, 6});
  const SimResult equal = simulate_hoisting(
      p, *still, *still, RopeSchedule::make(p, lift_hoist({10, 10, 6, 6})), lift_sim());
  EXPECT_LT(equal.metrics.theta1_max, 1e-9);
  EXPECT_NEAR(equal.final_rest.theta1 * kDegPerRad, 19.47, 0.01);
  EXPECT_NEAR(equal.equilibrium.theta1 * kDegPerRad, 11.54, 0.01);
  const SimResult unequal = simulate_hoisting(
      p, *still, *still, RopeSchedule::make(p, lift_hoist({10, 10, 7, 8})), lift_sim());
  EXPECT_GT(unequal.metrics.theta1_res * kDegPerRad, 0.1);
  EXPECT_LT(unequal.metrics.energy_drift, 1e-9);
}

TEST(Hoisting, FixedRopesAreTheFixedRopeModel) {
  const CraneParams p = lift_crane({10, 9, 10, 9});
  const SimResult a =
      simulate_hoisting(p, *travel(), *travel(), RopeSchedule::fixed(p), lift_sim());
  const SimResult b = simulate(p, *travel(), *travel(), lift_sim());
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    worst = std::max(worst, std::abs(a.samples[i].theta1 - b.samples[i].theta1));
  EXPECT_LT(worst, 1e-6);  // both within the integrator's tolerance of the truth
  EXPECT_NEAR(a.metrics.theta1_res, b.metrics.theta1_res, 1e-6);
}

TEST(SwingPhase, IsTheIntegralOfTheFrequencyOfTheRopesAtEachInstant) {
  const CraneParams p = lift_crane({10, 10, 6, 6});
  const RopeSchedule ropes = RopeSchedule::make(p, lift_hoist({10, 10, 6, 6}));
  const SwingPhase phase(p, ropes, PeriodModel::Linearized);
  for (double t : {0.5, 1.0, 2.37, 5.0, 8.91, 11.0, 20.0}) {
    const auto l = ropes.lengths(t);
    EXPECT_NEAR(phase.omega(t), kTwoPi / period_at(p, l[0], l[1]), 1e-6 * phase.omega(t)) << t;
    EXPECT_NEAR(phase.phase(phase.time_at(phase.phase(t))), phase.phase(t), 1e-12) << t;
  }
  // Simpson's rule on the exact frequency over the hoisting, 2000 panels.
  const double t0 = ropes.start(), t1 = ropes.end();
  const int n = 2000;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = t0 + (t1 - t0) * k / n;
    const auto l = ropes.lengths(t);
    sum += (k == 0 || k == n ? 1 : k % 2 ? 4 : 2) * kTwoPi / period_at(p, l[0], l[1]);
  }
  EXPECT_NEAR(phase.phase(t1) - phase.phase(t0), sum * (t1 - t0) / (3 * n), 1e-6);
}

// The issue's targets: ZVD following the ropes leaves <= 0.05 deg in both directions, >= 7x
// below the best fixed-period ZVD and >= 60x below unshaped, in at most 10 % more move time than
// that ZVD. The issue's own phase-following ZVD (untrimmed) left 0.12 and 0.05 deg: "warp" is
// that method and must agree.
struct Target {
  Lift lift;
  double warp_reference_deg;  // NaN: none given
};

TEST(Hoisting, ShapingThatFollowsTheRopesMeetsTheTargets) {
  const Target cases[] = {{{10, 10, 6, 6}, 0.12},
                          {{6, 6, 10, 10}, 0.05},
                          {{10, 10, 7, 8}, std::nan("")},
                          {{8, 10, 10, 8}, std::nan("")},
                          {{12, 12, 9, 9}, std::nan("")}};
  for (const Target& c : cases) {
    const CraneParams p = lift_crane(c.lift);
    const HoistSpec h = lift_hoist(c.lift);
    const RopeSchedule ropes = RopeSchedule::make(p, h);
    const double unshaped = residual_deg(p, *travel(), ropes);
    double best_fixed = 1e9, best_fixed_end = 0;
    for (double l : {c.lift.l1_from, c.lift.l1_to, 0.5 * (c.lift.l1_from + c.lift.l1_to)}) {
      const double T = period_at(p, l, l + (c.lift.l2_from - c.lift.l1_from));
      const HoistingMove mv =
          plan_hoisting_move(p, p, travel(), design_shaper(ShaperType::ZVD, T), T, h,
                             RopeScheduleMode::Fixed, PeriodModel::Linearized, lift_sim());
      const SimResult r = simulate_hoisting(p, *mv.trolleys, *mv.trolleys, mv.ropes, lift_sim());
      if (r.metrics.theta1_res * kDegPerRad < best_fixed) {
        best_fixed = r.metrics.theta1_res * kDegPerRad;
        best_fixed_end = r.metrics.move_end;
      }
    }
    const double T0 = compute_periods(p).linearized_s;
    const Shaper zvd = design_shaper(ShaperType::ZVD, T0);
    const std::string name = "l " + std::to_string(c.lift.l1_from) + "/" +
                             std::to_string(c.lift.l2_from) + " -> " +
                             std::to_string(c.lift.l1_to) + "/" + std::to_string(c.lift.l2_to);
    for (RopeScheduleMode mode : {RopeScheduleMode::Warp, RopeScheduleMode::Phase}) {
      const HoistingMove mv =
          plan_hoisting_move(p, p, travel(), zvd, T0, h, mode, PeriodModel::Linearized, lift_sim());
      const SimResult r = simulate_hoisting(p, *mv.trolleys, *mv.trolleys, mv.ropes, lift_sim());
      const double res = r.metrics.theta1_res * kDegPerRad;
      RecordProperty(name + " " + to_string(mode) + " residual_deg", std::to_string(res));
      if (mode == RopeScheduleMode::Warp) {
        if (!std::isnan(c.warp_reference_deg)) {
          EXPECT_NEAR(res, c.warp_reference_deg, 0.006) << name;
        }
        continue;
      }
      EXPECT_LE(res, 0.05) << name;
      EXPECT_LE(res * 7, best_fixed) << name;
      EXPECT_LE(res * 60, unshaped) << name;
      EXPECT_LE(r.metrics.move_end, 1.10 * best_fixed_end) << name;
      EXPECT_LT(r.metrics.energy_drift, 1e-6) << name;
    }
  }
}

TEST(HoistConfig, ReadsWritesAndRefusesWithTheField) {
  const std::string base = R"({"crane": {"rope_length": 10, "attachment_half_span": 1,
    "com_offset": 1, "trolley_spacing": 6, "payload_mass": 1000, "payload_inertia": 0,
    "trolley_masses": [500, 500], "gravity": 9.8},
    "move": {"profile": "trapezoid", "distance": 10, "max_velocity": 1, "max_acceleration": 0.5,
             "hoist": HOIST},
    "simulation": {"duration": 40, "output_step": 0.01}})";
  auto with = [&](const std::string& hoist) {
    std::string t = base;
    t.replace(t.find("HOIST"), 5, hoist);
    return t;
  };
  const Config c = parse_config(with(R"({"rope_lengths_to": [6, 6], "start": 1})"));
  ASSERT_TRUE(c.move.hoist);
  EXPECT_EQ(c.move.hoist->rope_lengths_to[1], 6);
  EXPECT_EQ(c.shaper.rope_schedule, RopeScheduleMode::Phase);
  EXPECT_EQ(parse_config(to_json_text(c)).move.hoist, c.move.hoist);
  struct Bad {
    std::string hoist, field;
  };
  for (const Bad& b :
       {Bad{R"({"rope_lengths_to": [6]})", "move.hoist.rope_lengths_to"},
        Bad{R"({"rope_lengths_to": [6, 6], "speed": 0})", "move.hoist.speed"},
        Bad{R"({"rope_lengths_to": [6, 6], "spede": 1})", "move.hoist"},
        Bad{R"({"rope_lengths_to": [6, 6], "profile": "exp"})", "move.hoist.profile"},
        Bad{R"({"rope_lengths_to": [2, 2]})", "move.hoist.rope_lengths_to"}}) {
    try {
      (void)parse_config(with(b.hoist));
      ADD_FAILURE() << b.hoist << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(b.field), std::string::npos) << e.what();
    }
  }
  const Config run = parse_config(with(R"({"rope_lengths_to": [6, 6], "start": 1})"));
  const CaseResult r = run_case(run);
  ASSERT_TRUE(r.ropes);
  EXPECT_GT(r.trim_simulations, 0);
  EXPECT_LE(r.sim.metrics.theta1_res * kDegPerRad, 0.05);
  // Shortening ropes speed the warped shaper up: run_case slows the reference so that the move
  // the trolleys are sent keeps its 1 m/s and 0.5 m/s^2, and still ends before the best
  // fixed-period ZVD's (16.03 s) with the residual trimmed away.
  ASSERT_TRUE(r.reference_limits);
  EXPECT_LT(r.reference_limits->first, 1.0);
  double v = 0, a = 0;
  for (const SimSample& smp : r.sim.samples) {
    v = std::max(v, std::abs(smp.v1));
    a = std::max(a, std::abs(smp.a1));
  }
  EXPECT_LE(v, 1.0 + 1e-6);
  EXPECT_LE(a, 0.5 + 1e-6);
  EXPECT_LT(r.sim.metrics.move_end, 16.03);
}

// A sweep of the plant's rope against the nominal design: the shaping is planned once for the
// nominal ropes (its trim included), so the residual is the trimmed one at the nominal point and
// grows either side; a sweep of the hoist's own speed replans every point and stays trimmed.
TEST(HoistConfig, SweepsHoldTheDesignAndReplanTheHoist) {
  const Config c = load_config(std::string(DUALCRANE_PRESETS_DIR) + "/tandem-hoisting.json");
  const SweepResult ropes = sweep(c, {"crane.rope_length", 9.5, 10.5, 3}, std::nullopt);
  ASSERT_EQ(ropes.points.size(), 3u);
  for (const SweepPoint& pt : ropes.points) ASSERT_TRUE(pt.ok) << pt.error;
  EXPECT_LT(ropes.points[1].metrics.theta1_res * kDegPerRad, 0.005);
  EXPECT_GT(ropes.points[0].metrics.theta1_res * kDegPerRad, 0.1);
  EXPECT_GT(ropes.points[2].metrics.theta1_res * kDegPerRad, 0.1);
  const SweepResult speeds = sweep(c, {"move.hoist.speed", 0.2, 0.6, 3}, std::nullopt);
  for (const SweepPoint& pt : speeds.points) {
    ASSERT_TRUE(pt.ok) << pt.error;
    EXPECT_LT(pt.metrics.theta1_res * kDegPerRad, 0.005) << pt.value1;
  }
}

}  // namespace
}  // namespace dualcrane
