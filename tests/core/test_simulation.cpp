// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core_support.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/linkage.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/simulation.hpp"
#include "dualcrane/trajectory.hpp"
#include "test_motions.hpp"

namespace dualcrane {
namespace {

using testing::paper_experiment;

using testing::AtRest;
using testing::CosineMove;
using testing::ExponentialMove;
using testing::Mirrored;

constexpr double kPi = std::numbers::pi;

SimOptions options(double duration, double step = 0.01) {
  SimOptions o;
  o.duration = duration;
  o.output_step = step;
  return o;
}

// `move` run on both trolleys with `o` at a tolerance of 1e-13: the exact solution the error
// tests measure against.
SimResult reference_run(const CraneParams& p, const Trajectory& move, SimOptions o) {
  o.tolerance = 1e-13;
  return simulate(p, move, move, o);
}

double max_theta1_difference(const SimResult& a, const SimResult& b) {
  EXPECT_EQ(a.samples.size(), b.samples.size());
  double e = 0;
  for (std::size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i) {
    e = std::max(e, std::abs(a.samples[i].theta1 - b.samples[i].theta1));
  }
  return e;
}

// Mean period from upward zero crossings of theta1 - theta1d, located by linear interpolation
// (accurate to O(dt^3) at a crossing, where the swing has no curvature).
double measured_period(const SimResult& r) {
  std::vector<double> up;
  const double eq = r.equilibrium.theta1;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const double f0 = r.samples[i - 1].theta1 - eq, f1 = r.samples[i].theta1 - eq;
    if (f0 < 0 && f1 >= 0) {
      up.push_back(r.samples[i - 1].t + (r.samples[i].t - r.samples[i - 1].t) * (-f0) / (f1 - f0));
    }
  }
  EXPECT_GE(up.size(), 5u);
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

TEST(Simulation, AtRestThePayloadHangsStillWithTheStaticTensions) {
  CraneParams parallel;
  parallel.trolley_spacing = 2;  // tensions need the moment equation here
  CraneParams diverging;
  diverging.trolley_spacing = 0.8;
  CraneParams turning;
  turning.payload_inertia = 700;
  const AtRest rest;
  for (const CraneParams& p : {CraneParams{}, parallel, diverging, turning, paper_experiment()}) {
    const SimResult r = simulate(p, rest, rest, options(20));
    const double th = r.equilibrium.theta1;
    const double T = p.payload_mass * p.gravity / (2 * std::cos(th));
    ASSERT_EQ(r.samples.size(), 2001u);
    for (const SimSample& s : r.samples) {
      EXPECT_NEAR(s.theta1, th, 1e-12);
      EXPECT_NEAR(s.theta2, -th, 1e-12);
      EXPECT_NEAR(s.theta3, 0.0, 1e-12);
      EXPECT_NEAR(s.tension1, T, 1e-9 * T);
      EXPECT_NEAR(s.tension2, T, 1e-9 * T);
      EXPECT_NEAR(s.force1, -T * std::sin(th), 1e-9 * T);  // drives hold the ropes' pull
      EXPECT_NEAR(s.force2, T * std::sin(th), 1e-9 * T);
      EXPECT_NEAR(s.payload_y, p.rope_length * std::cos(th) + p.com_offset, 1e-12);
    }
    EXPECT_LE(r.metrics.theta1_max, 1e-12);
    EXPECT_EQ(r.metrics.move_end, 0.0);
    EXPECT_FALSE(r.metrics.slack_rope);
    EXPECT_NEAR(r.metrics.tension_min, T, 1e-9 * T);
  }
}

TEST(Simulation, FreeSwingConservesEnergy) {
  const AtRest rest;
  for (double J : {0.0, 400.0}) {
    for (double b : {1.0, 0.0, -1.0}) {
      CraneParams p;
      p.payload_inertia = J;
      p.com_offset = b;
      // The swing's energy, from the linkage alone: the potential rise at the release angle.
      const Angles eq = Linkage::equilibrium(p);
      const auto released = Linkage(p).solve(0, p.trolley_spacing, eq.theta1 + 5 * kRadPerDeg);
      ASSERT_TRUE(released);
      const double swing = p.payload_mass * p.gravity *
                           (payload_centre(p, 0, p.trolley_spacing, eq).y -
                            payload_centre(p, 0, p.trolley_spacing, *released).y);
      const double mgl = p.payload_mass * p.gravity * p.rope_length;
      for (double tol : {SimOptions{}.tolerance, 1e-11}) {
        SimOptions o = options(60);
        o.tolerance = tol;
        const SimResult r = simulate_from(p, rest, rest, 5 * kRadPerDeg, 0.0, o);
        EXPECT_NEAR(r.metrics.theta1_max, 5 * kRadPerDeg,
                    1e-9);  // a real swing, not a still payload
        // The integrator does not conserve energy by construction; its drift is its error.
        const double drift = r.metrics.energy_drift * mgl / swing;
        EXPECT_LE(drift, tol * 1e3) << "J=" << J << " b=" << b << " tol=" << tol;
        EXPECT_LE(r.metrics.residual_max, 1e-12);
      }
    }
  }
}

TEST(Simulation, SmallSwingPeriodIsTheLinearisedPeriod) {
  CraneParams turning;
  turning.payload_inertia = 0.3 * turning.payload_mass;
  CraneParams diverging;
  diverging.trolley_spacing = 0.8;
  CraneParams high_centre;  // centre of mass above A1A2, 0.3 m inside the stable range
  high_centre.com_offset = -2.7557 + 0.3;
  const AtRest rest;
  for (const CraneParams& p :
       {CraneParams{}, paper_experiment(), turning, diverging, high_centre}) {
    const Periods ps = compute_periods(p);
    SimOptions o = options(12 * ps.linearized_s, ps.linearized_s / 2000);
    o.tolerance = 1e-11;
    const SimResult r = simulate_from(p, rest, rest, 1e-4, 0.0, o);
    EXPECT_NEAR(measured_period(r), ps.linearized_s, 1e-6 * ps.linearized_s)
        << "D=" << p.trolley_spacing << " b=" << p.com_offset << " J=" << p.payload_inertia;
  }
  // ...and that is where eq. 16, an approximation, visibly parts from the dynamics.
  const Periods ps = compute_periods(CraneParams{});
  SimOptions o = options(12 * ps.linearized_s, 0.002);
  const SimResult r = simulate_from(CraneParams{}, rest, rest, 1e-4, 0.0, o);
  EXPECT_GT(ps.formula16_s / measured_period(r) - 1, 0.03);
}

TEST(Simulation, ParallelRopesSwingLikeASimplePendulum) {
  CraneParams p;
  p.trolley_spacing = 2;  // D = 2a
  p.com_offset = 1.5;
  p.payload_inertia = 800;
  const AtRest rest;
  const double t0 = 2 * kPi * std::sqrt(p.rope_length / p.gravity);
  for (double amp : {1e-4, 0.2}) {
    SimOptions o = options(12 * t0, 0.002);
    o.tolerance = 1e-11;
    const SimResult r = simulate_from(p, rest, rest, amp, 0.0, o);
    // The large-amplitude series of the simple pendulum, T0 (1 + A^2/16 + 11 A^4/3072).
    const double expected = t0 * (1 + amp * amp / 16 + 11 * std::pow(amp, 4) / 3072);
    EXPECT_NEAR(measured_period(r), expected, 1e-6 * t0) << amp;
    for (const SimSample& s : r.samples) {
      ASSERT_NEAR(s.theta3, 0.0, 1e-12);  // the payload translates without turning
      ASSERT_NEAR(s.theta2, s.theta1, 1e-12);
    }
  }
}

TEST(Simulation, MirroredMotionGivesTheMirroredSwing) {
  // Reflecting x -> -x swaps the trolleys: (theta1, theta2, theta3) -> (-theta2, -theta1,
  // -theta3) and T1 <-> T2. Only the equilibrium itself is symmetric, theta2 = -theta1.
  const CraneParams p;
  const ExponentialMove move(10, 0.08);
  const Mirrored back(move);
  SimOptions o = options(30);
  o.tolerance = 1e-11;
  const SimResult a = simulate(p, move, move, o);
  const SimResult b = simulate(p, back, back, o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_NEAR(a.samples.front().theta2, -a.samples.front().theta1, 1e-15);
  double asym = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const SimSample &sa = a.samples[i], &sb = b.samples[i];
    ASSERT_NEAR(sb.theta1, -sa.theta2, 1e-8) << sa.t;
    ASSERT_NEAR(sb.theta2, -sa.theta1, 1e-8) << sa.t;
    ASSERT_NEAR(sb.theta3, -sa.theta3, 1e-8) << sa.t;
    ASSERT_NEAR(sb.tension1, sa.tension2, 1e-4) << sa.t;
    asym = std::max(asym, std::abs(sa.theta1 + sa.theta2));
  }
  EXPECT_GT(asym, 10 * kRadPerDeg);  // the move does break theta2 = -theta1
}

TEST(Simulation, ConstraintsHoldOverALongRunWithDifferentTrolleyVelocities) {
  const CraneParams p;
  const CosineMove first(8, 10), second(6, 7);  // spacing goes 6 m -> 4 m, not uniformly
  const SimResult r = simulate(p, first, second, options(60));
  double worst = 0;
  for (const SimSample& s : r.samples) worst = std::max(worst, s.residual);
  std::cout << "[ residual ] different velocities, 60 s: max constraint residual "
            << r.metrics.residual_max << " m (samples " << worst << " m)\n";
  RecordProperty("residual_max_m", std::to_string(r.metrics.residual_max));
  EXPECT_LE(r.metrics.residual_max, 1e-9);
  EXPECT_LE(worst, 1e-9);
  EXPECT_NEAR(r.samples.back().x2 - r.samples.back().x1, 4.0, 1e-12);
  EXPECT_GT(r.metrics.theta3_max, 5 * kRadPerDeg);  // unequal motions really tilt the payload
}

// Newton-Euler for the payload checked against motion differentiated from the samples alone.
TEST(Simulation, TensionsAndDriveForcesObeyNewtonEulerAlongTheMotion) {
  CraneParams p;
  p.payload_inertia = 600;
  const CosineMove first(8, 10), second(6, 7);
  SimOptions o = options(15, 1e-3);
  o.tolerance = 1e-12;
  const SimResult r = simulate(p, first, second, o);
  const double dt = o.output_step, m = p.payload_mass, mg = m * p.gravity;
  const double l = p.rope_length, a = p.attachment_half_span, b = p.com_offset;
  int checked = 0;
  for (std::size_t i = 1; i + 1 < r.samples.size(); ++i) {
    const SimSample &sm = r.samples[i - 1], &s = r.samples[i], &sp = r.samples[i + 1];
    // Accelerations jump at the breakpoints, where a central difference means nothing.
    bool near_jump = false;
    for (double tb : {0.0, 7.0, 10.0}) near_jump = near_jump || std::abs(s.t - tb) < 3 * dt;
    if (near_jump) continue;
    const double pxx = (sp.payload_x - 2 * s.payload_x + sm.payload_x) / (dt * dt);
    const double pyy = (sp.payload_y - 2 * s.payload_y + sm.payload_y) / (dt * dt);
    const double t3dd = (sp.theta3 - 2 * s.theta3 + sm.theta3) / (dt * dt);
    const double s1 = std::sin(s.theta1), c1 = std::cos(s.theta1);
    const double s2 = std::sin(s.theta2), c2 = std::cos(s.theta2);
    EXPECT_NEAR(m * pxx, -s.tension1 * s1 - s.tension2 * s2, 1e-5 * mg) << s.t;
    EXPECT_NEAR(m * (pyy - p.gravity), -s.tension1 * c1 - s.tension2 * c2, 1e-5 * mg) << s.t;
    // Moment about the centre of mass of the rope forces -T_i u_i acting at A_i.
    const double a1x = s.x1 + l * s1 - s.payload_x, a1y = l * c1 - s.payload_y;
    const double a2x = s.x2 + l * s2 - s.payload_x, a2y = l * c2 - s.payload_y;
    const double torque = -s.tension1 * (a1x * c1 - a1y * s1) - s.tension2 * (a2x * c2 - a2y * s2);
    EXPECT_NEAR(p.payload_inertia * t3dd, torque, 1e-5 * mg * std::hypot(a, b)) << s.t;
    // The two drives push trolleys and payload along the rail together.
    EXPECT_NEAR(s.force1 + s.force2,
                p.trolley_masses[0] * s.a1 + p.trolley_masses[1] * s.a2 + m * pxx, 1e-5 * mg)
        << s.t;
    ++checked;
  }
  EXPECT_GT(checked, 14000);
}

// The previous core's Dormand-Prince 5(4) pair.
TEST(Simulation, FixedStepsConvergeAtFifthOrder) {
  const CraneParams p;
  const ExponentialMove move(10, 0.08);
  const SimResult exact = reference_run(p, move, options(20));
  std::vector<double> err;
  for (double h : {0.08, 0.04, 0.02}) {
    SimOptions o = options(20);
    o.method = OdeMethod::DormandPrince54;
    o.fixed_step = h;
    err.push_back(max_theta1_difference(simulate(p, move, move, o), exact));
  }
  for (std::size_t i = 0; i + 1 < err.size(); ++i) {
    const double order = std::log2(err[i] / err[i + 1]);
    EXPECT_GT(order, 4.6) << i;
    EXPECT_LT(order, 5.4) << i;
  }
}

// The default Verner 6(5) pair: at least 6th order (near 7 at these steps, as in test_ode).
TEST(Simulation, FixedStepsOfTheDefaultPairConvergeAtSixthOrder) {
  const CraneParams p;
  const ExponentialMove move(10, 0.08);
  SimOptions ref = options(20);
  ref.method = OdeMethod::DormandPrince54;  // a reference that shares no coefficient
  const SimResult exact = reference_run(p, move, ref);
  std::vector<double> err;
  for (double h : {0.32, 0.16, 0.08}) {
    SimOptions o = options(20);
    o.fixed_step = h;
    err.push_back(max_theta1_difference(simulate(p, move, move, o), exact));
  }
  for (std::size_t i = 0; i + 1 < err.size(); ++i) {
    const double order = std::log2(err[i] / err[i + 1]);
    EXPECT_GT(order, 5.6) << i << ": " << err[i] << " " << err[i + 1];
    EXPECT_LT(order, 7.6) << i << ": " << err[i] << " " << err[i + 1];
  }
}

TEST(Simulation, ErrorFallsInProportionToTheTolerance) {
  const CraneParams p;
  const ExponentialMove move(10, 0.08);
  const SimResult exact = reference_run(p, move, options(40));
  double previous = 0;
  for (double tol : {1e-6, 1e-7, 1e-8, 1e-9}) {
    SimOptions o = options(40);
    o.tolerance = tol;
    const double e = max_theta1_difference(simulate(p, move, move, o), exact);
    if (previous > 0) {
      EXPECT_GT(previous / e, 5.0) << tol;
      EXPECT_LT(previous / e, 20.0) << tol;
    }
    previous = e;
  }
}

TEST(Simulation, DefaultToleranceIsAccurateTo1e6Radian) {
  const CraneParams p;
  const double T = compute_periods(p).linearized_s;
  const ExponentialMove unshaped(10, 0.08);
  const ExponentialMove zvd(10, 0.08, {{0, 0.25}, {T / 2, 0.5}, {T, 0.25}});
  for (const Trajectory* move :
       {static_cast<const Trajectory*>(&unshaped), static_cast<const Trajectory*>(&zvd)}) {
    const double e = max_theta1_difference(simulate(p, *move, *move, options(40)),
                                           reference_run(p, *move, options(40)));
    std::cout << "[ accuracy ] default tolerance " << SimOptions{}.tolerance
              << ": max |theta1 - reference| = " << e << " rad\n";
    EXPECT_LE(e, 1e-6);
  }
}

// The library's motions, seen only through the Trajectory functions a profile must define: the
// default stopped_after() (duration()), so the run scans for the end of the motion from there.
class Forwarding final : public Trajectory {
 public:
  explicit Forwarding(TrajectoryPtr t) : t_(std::move(t)) {
    set_breakpoints({t_->breakpoints().begin(), t_->breakpoints().end()});
  }
  double position(double t) const override { return t_->position(t); }
  double velocity(double t) const override { return t_->velocity(t); }
  double acceleration(double t) const override { return t_->acceleration(t); }
  Kinematics state(double t) const override { return t_->state(t); }
  double duration() const override { return t_->duration(); }
  double final_position() const override { return t_->final_position(); }
  std::string describe() const override { return t_->describe(); }

 private:
  TrajectoryPtr t_;
};

TEST(Simulation, ATighterStoppedBoundFindsTheSameEndOfTheMotion) {
  const CraneParams p;
  const double period = compute_periods(p).linearized_s;
  for (ShaperType type : {ShaperType::Unshaped, ShaperType::ZVD, ShaperType::EI}) {
    const TrajectoryPtr move = make_shaped(make_exponential(10, 0.08), design_shaper(type, period));
    const Forwarding plain(move);
    ASSERT_LT(move->stopped_after(kStoppedSpeed), move->duration() - 2) << move->describe();
    SimOptions o = options(40);
    o.record_samples = false;
    const SimMetrics a = simulate(p, *move, *move, o).metrics;
    const SimMetrics b = simulate(p, plain, plain, o).metrics;
    EXPECT_EQ(a.move_end, b.move_end) << move->describe();
    EXPECT_EQ(a.theta1_res, b.theta1_res) << move->describe();
    EXPECT_EQ(a.theta3_res, b.theta3_res) << move->describe();
    EXPECT_EQ(a.theta1_max, b.theta1_max) << move->describe();
  }
}

TEST(Simulation, MetricsAreTheSameWithAndWithoutSamples) {
  const CraneParams p;
  const CosineMove first(8, 10), second(6, 7);
  SimOptions rec = options(30);
  SimOptions fast = rec;
  fast.record_samples = false;
  fast.repeat_free_swing = false;  // the same integration (test_sim_metrics tests the repetition)
  const SimResult a = simulate(p, first, second, rec);
  const SimResult b = simulate(p, first, second, fast);
  EXPECT_TRUE(b.samples.empty());
  EXPECT_EQ(a.metrics.theta1_max, b.metrics.theta1_max);
  EXPECT_EQ(a.metrics.theta1_res, b.metrics.theta1_res);
  EXPECT_EQ(a.metrics.theta3_max, b.metrics.theta3_max);
  EXPECT_EQ(a.metrics.theta3_res, b.metrics.theta3_res);
  EXPECT_EQ(a.metrics.tension_min, b.metrics.tension_min);
  EXPECT_EQ(a.metrics.tension_max, b.metrics.tension_max);
  EXPECT_EQ(a.metrics.move_end, b.metrics.move_end);
  EXPECT_EQ(a.metrics.residual_max, b.metrics.residual_max);
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);

  // ...and they summarise the samples.
  double th1 = 0, th3 = 0, tmin = 1e300, tmax = -1e300;
  for (const SimSample& s : a.samples) {
    th1 = std::max(th1, std::abs(s.theta1 - a.equilibrium.theta1));
    th3 = std::max(th3, std::abs(s.theta3));
    tmin = std::min({tmin, s.tension1, s.tension2});
    tmax = std::max({tmax, s.tension1, s.tension2});
  }
  EXPECT_EQ(a.metrics.theta1_max, th1);
  EXPECT_NEAR(a.metrics.theta3_max, th3, 1e-14);
  EXPECT_EQ(a.metrics.tension_min, tmin);
  EXPECT_EQ(a.metrics.tension_max, tmax);
}

TEST(Simulation, ResidualSwingIsMeasuredFromTheEndOfTheMotion) {
  const CraneParams p;
  const double alpha = 10, beta = 0.08;
  const ExponentialMove move(alpha, beta);
  const SimResult r = simulate(p, move, move, options(40));
  // Last instant with speed 2 alpha beta t exp(-beta t^2) = 1 mm/s, on the decaying side.
  double t = 10;
  for (int i = 0; i < 50; ++i) {
    const double e = std::exp(-beta * t * t);
    const double f = 2 * alpha * beta * t * e - 1e-3;
    const double df = 2 * alpha * beta * e * (1 - 2 * beta * t * t);
    t -= f / df;
  }
  EXPECT_NEAR(r.metrics.move_end, t, 1e-9);
  double res1 = 0, res3 = 0;
  for (const SimSample& s : r.samples) {
    if (s.t < r.metrics.move_end) continue;
    res1 = std::max(res1, std::abs(s.theta1 - r.equilibrium.theta1));
    res3 = std::max(res3, std::abs(s.theta3));
  }
  EXPECT_EQ(r.metrics.theta1_res, res1);
  EXPECT_NEAR(r.metrics.theta3_res, res3, 1e-14);
  EXPECT_GT(r.metrics.theta1_max, r.metrics.theta1_res);

  // A run that ends while the trolleys still move: the end is the last instant.
  const SimResult cut = simulate(p, move, move, options(8));
  EXPECT_NEAR(cut.metrics.move_end, 8.0, 1e-12);
  EXPECT_EQ(cut.metrics.theta1_res, std::abs(cut.samples.back().theta1 - cut.equilibrium.theta1));
}

TEST(Simulation, ViolentMoveSlacksARope) {
  const CraneParams p;
  const CosineMove jerk(10, 1.0);  // peak acceleration 49 m/s^2
  const SimResult r = simulate(p, jerk, jerk, options(10));
  EXPECT_TRUE(r.metrics.slack_rope);
  EXPECT_LE(r.metrics.tension_min, 0.0);
  const ExponentialMove gentle(10, 0.08);
  const SimResult g = simulate(p, gentle, gentle, options(40));
  EXPECT_FALSE(g.metrics.slack_rope);
  EXPECT_GT(g.metrics.tension_min, 0.0);
}

TEST(Simulation, SpacingOutOfReachMidRunIsARuntimeError) {
  const CraneParams p;
  const AtRest still;
  const CosineMove away(20, 10);  // spacing 6 m -> 26 m, but the ropes reach only 22 m
  try {
    simulate(p, still, away, options(20));
    FAIL() << "no error";
  } catch (const InputError& e) {
    FAIL() << "not a bad input but a physical limit: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot assemble"), std::string::npos) << e.what();
  }
}

TEST(Simulation, BadInputsAreInputErrorsNamingTheField) {
  const AtRest rest;
  auto field_of = [&](const CraneParams& p, const SimOptions& o) -> std::string {
    try {
      simulate(p, rest, rest, o);
    } catch (const InputError& e) {
      return e.field();
    }
    return "";
  };
  CraneParams bad;
  bad.rope_length = -1;
  EXPECT_EQ(field_of(bad, options(1)), "crane.rope_length");
  const CraneParams p;
  EXPECT_EQ(field_of(p, options(0)), "simulation.duration");
  EXPECT_EQ(field_of(p, options(std::nan(""))), "simulation.duration");
  EXPECT_EQ(field_of(p, options(10, 0)), "simulation.output_step");
  SimOptions o = options(10);
  o.tolerance = std::nan("");
  EXPECT_EQ(field_of(p, o), "simulation.tolerance");
  o = options(10);
  o.fixed_step = -1;
  EXPECT_EQ(field_of(p, o), "simulation.fixed_step");
  EXPECT_EQ(field_of(p, options(1)), "");
  // A release angle the ropes cannot reach (sin(theta1) must stay within [-0.067, 0.6]).
  try {
    simulate_from(p, rest, rest, 0.6, 0.0, options(1));
    ADD_FAILURE() << "accepted an unreachable release angle";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "simulation.initial_state");
  }
}

}  // namespace
}  // namespace dualcrane
