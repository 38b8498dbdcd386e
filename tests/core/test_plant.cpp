// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core_support.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/hoist.hpp"
#include "dualcrane/linkage.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/plant.hpp"
#include "dualcrane/simulation.hpp"
#include "test_motions.hpp"

namespace dualcrane {
namespace {

using testing::ExponentialMove;

constexpr double kPi = std::numbers::pi;

// resources/presets/paper-simulation.json: the crane is CraneParams' defaults, the move
// x(t) = 10 (1 - exp(-0.08 t^2)).
constexpr double kAlpha = 10, kBeta = 0.08;

// Feeds the plant the two trolleys' positions and velocities sampled every `dt` (as a drive
// would report them) and returns theta1 at every `every`-th sample, from t = 0.
std::vector<double> drive_plant(PayloadPlant& plant, const Trajectory& m1, const Trajectory& m2,
                                double spacing, double duration, double dt, int every) {
  std::vector<double> th{plant.state().theta1};
  const auto n = static_cast<long>(std::llround(duration / dt));
  for (long k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    plant.advance(t, m1.position(t), m1.velocity(t), spacing + m2.position(t), m2.velocity(t));
    if (k % every == 0) th.push_back(plant.state().theta1);
  }
  return th;
}

// The reference: simulate() with a tolerance far below the comparison's.
SimResult reference(const CraneParams& p, const Trajectory& m1, const Trajectory& m2,
                    double duration) {
  SimOptions o;
  o.duration = duration;
  o.output_step = 0.01;
  o.tolerance = 1e-11;
  return simulate(p, m1, m2, o);
}

double max_difference_deg(const std::vector<double>& th, const SimResult& r) {
  EXPECT_EQ(th.size(), r.samples.size());
  double e = 0;
  for (std::size_t i = 0; i < std::min(th.size(), r.samples.size()); ++i) {
    e = std::max(e, std::abs(th[i] - r.samples[i].theta1));
  }
  return e * kDegPerRad;
}

TEST(PayloadPlant, DrivenByThePapersMoveItSwingsAsSimulateDoes) {
  const CraneParams p;
  const ExponentialMove move(kAlpha, kBeta);
  PayloadPlant plant(p, 0.0, 0.0, p.trolley_spacing);
  const auto th = drive_plant(plant, move, move, p.trolley_spacing, 40, 0.0005, 20);
  const SimResult ref = reference(p, move, move, 40);
  // The move swings the load by degrees, so a match to 1e-4 deg is a match of the dynamics.
  ASSERT_GT(ref.metrics.theta1_max * kDegPerRad, 1.0);
  const double e = max_difference_deg(th, ref);
  std::cout << "paper move, 40 s: max |theta1 plant - simulate| = " << e << " deg\n";
  EXPECT_LT(e, 1e-4);
  // At rest after the move the equilibrium is the static one at the (unchanged) spacing.
  EXPECT_NEAR(plant.state().theta1_eq, ref.equilibrium.theta1, 1e-15);
}

// Unequal hoisting under a trapezoid travel (rope 1 10 -> 7 m, rope 2 10 -> 8 m, from 1 s): the
// plant fed the ropes' lengths and rates each 0.5 ms, as hoist drives would report them, swings
// as simulate_hoisting() does, the rest angle and the tensions following the ropes.
TEST(PayloadPlant, HoistsUnderTheTrolleysSwingItAsSimulateHoistingDoes) {
  const CraneParams p;
  HoistSpec h;
  h.rope_lengths_to = {7.0, 8.0};
  h.start = 1.0;
  const RopeSchedule ropes = RopeSchedule::make(p, h);
  MoveSpec m;
  m.profile = MoveProfile::Trapezoid;
  m.distance = 10;
  m.max_velocity = 1;
  m.max_acceleration = 0.5;
  const TrajectoryPtr move = make_trajectory(m);
  PayloadPlant plant(p, 0.0, 0.0, p.trolley_spacing);
  std::vector<double> th{plant.state().theta1};
  for (long k = 1; k <= 60000; ++k) {
    const double t = static_cast<double>(k) * 0.0005;
    const RopeKinematics r1 = ropes.rope(0, t), r2 = ropes.rope(1, t);
    plant.advance(t, move->position(t), move->velocity(t), p.trolley_spacing + move->position(t),
                  move->velocity(t), RopeMotion{r1.l, r1.l_dot, r2.l, r2.l_dot});
    if (k % 20 == 0) th.push_back(plant.state().theta1);
  }
  SimOptions o;
  o.duration = 30;
  o.output_step = 0.01;
  o.tolerance = 1e-11;
  const SimResult ref = simulate_hoisting(p, *move, *move, ropes, o);
  ASSERT_GT(ref.metrics.theta1_max * kDegPerRad, 1.0);
  const double e = max_difference_deg(th, ref);
  std::cout << "hoisting 10 -> 7 / 8 m under a 10 m travel: max |theta1 plant - simulate| = " << e
            << " deg\n";
  EXPECT_LT(e, 1e-3);
  EXPECT_DOUBLE_EQ(plant.state().l1, 7.0);
  EXPECT_DOUBLE_EQ(plant.state().l2, 8.0);
  EXPECT_NEAR(plant.state().theta1_eq, ref.final_rest.theta1, 1e-12);
  EXPECT_NEAR(plant.state().tension1, ref.samples.back().tension1, 1e-3 * p.payload_mass);
}

TEST(PayloadPlant, TwoDifferentTrolleyMotionsSwingAsSimulateDoes) {
  const CraneParams p;
  const ExponentialMove first(kAlpha, kBeta);
  const ExponentialMove lagging(kAlpha, kBeta, {{0.2, 1.0}});
  const ExponentialMove farther(kAlpha + 0.3, kBeta);
  for (const Trajectory* second :
       {static_cast<const Trajectory*>(&lagging), static_cast<const Trajectory*>(&farther)}) {
    PayloadPlant plant(p, 0.0, 0.0, p.trolley_spacing);
    const auto th = drive_plant(plant, first, *second, p.trolley_spacing, 40, 0.0005, 20);
    const SimResult ref = reference(p, first, *second, 40);
    const double e = max_difference_deg(th, ref);
    std::cout << (second == &lagging ? "trolley 2 lags 0.2 s" : "spacing grows 0.3 m")
              << ": max |theta1 plant - simulate| = " << e << " deg\n";
    EXPECT_LT(e, 1e-4);
    // theta2, theta3 are the closed loop at the final spacing.
    const auto& s = plant.state();
    const Angles q{s.theta1, s.theta2, s.theta3};
    EXPECT_LT(Linkage::residual(p, s.x1, s.x2, q), 1e-12);
    const double d = s.x2 - s.x1;
    EXPECT_NEAR(s.theta1_eq, std::asin((d - 2 * p.attachment_half_span) / (2 * p.rope_length)),
                1e-12);
  }
}

// Peaks of theta1 - theta1_eq (parabola through a sample maximum and its neighbours).
struct Peak {
  double t, value;
};
std::vector<Peak> peaks(const std::vector<double>& t, const std::vector<double>& e) {
  std::vector<Peak> out;
  for (std::size_t i = 1; i + 1 < e.size(); ++i) {
    if (e[i] > e[i - 1] && e[i] >= e[i + 1] && e[i] > 0) {
      const double h = t[i] - t[i - 1];
      const double d1 = 0.5 * (e[i + 1] - e[i - 1]), d2 = e[i + 1] - 2 * e[i] + e[i - 1];
      const double s = -d1 / d2;
      out.push_back({t[i] + s * h, e[i] + 0.5 * d1 * s});
    }
  }
  return out;
}

TEST(PayloadPlant, DampedFreeSwingDecaysWithTheGivenDampingRatioAtTheLinearisedPeriod) {
  const CraneParams p;
  PlantOptions o;
  o.swing_damping = 0.02;
  PayloadPlant damped(p, 0.0, 0.0, p.trolley_spacing, o);
  const double period = compute_periods(p).linearized_s;
  EXPECT_NEAR(damped.natural_frequency(), 2 * kPi / period, 1e-12);
  // A short push: 0.1 m/s^2 for 0.5 s and back to rest, then 12 periods of free swing.
  const double dt = 0.002;
  std::vector<double> t, e;
  double x = 0, v = 0;
  for (long k = 1; static_cast<double>(k) * dt <= 12 * period; ++k) {
    const double tk = static_cast<double>(k) * dt;
    const double acc = tk <= 0.5 + 1e-12 ? 0.1 : (tk <= 1.0 + 1e-12 ? -0.1 : 0.0);
    x += v * dt + 0.5 * acc * dt * dt;
    v += acc * dt;
    damped.advance(tk, x, v, p.trolley_spacing + x, v);
    t.push_back(tk);
    e.push_back(damped.state().theta1 - damped.state().theta1_eq);
  }
  const std::vector<Peak> pk = peaks(t, e);
  ASSERT_GE(pk.size(), 10u);
  const auto n = static_cast<double>(pk.size() - 1);
  const double delta = std::log(pk.front().value / pk.back().value) / n;
  const double zeta = delta / std::sqrt(4 * kPi * kPi + delta * delta);
  const double measured = (pk.back().t - pk.front().t) / n;
  std::cout << "free swing, zeta = 0.02: amplitude " << pk.front().value * kDegPerRad
            << " deg, log decrement gives zeta = " << zeta << ", period " << measured
            << " s (linearised " << period << " s)\n";
  EXPECT_NEAR(zeta, 0.02, 0.05 * 0.02);
  EXPECT_NEAR(measured, period, 0.002 * period);
}

// Swing amplitude of theta1 after the trolleys stop dead from speed v. The stop's impulse acts on
// the trolleys only, so the payload's generalised momentum m (dP/dtheta1 . P_dot) +
// J (dtheta3/dtheta1) theta3_dot is the same just before (theta1' = 0, P' = v x) and just after
// (trolleys still): theta1' = m (dPx/dtheta1) v / I, I = m |dP/dtheta1|^2 + J (dtheta3/dtheta1)^2,
// which the swing turns into an amplitude theta1' / omega_n. The loop's geometry at the
// equilibrium is differentiated numerically here; for parallel ropes it is the simple
// pendulum's v / (omega_n l) = v omega_n / g.
double stall_amplitude(const CraneParams& p, double v, double omega_n) {
  const Linkage link(p);
  const double eq = Linkage::equilibrium(p).theta1, h = 1e-6;
  const Angles up = *link.solve(0, p.trolley_spacing, eq + h);
  const Angles down = *link.solve(0, p.trolley_spacing, eq - h);
  const Point pu = payload_centre(p, 0, p.trolley_spacing, up);
  const Point pd = payload_centre(p, 0, p.trolley_spacing, down);
  const double px = (pu.x - pd.x) / (2 * h), py = (pu.y - pd.y) / (2 * h);
  const double g3 = (up.theta3 - down.theta3) / (2 * h);
  const double inertia = p.payload_mass * (px * px + py * py) + p.payload_inertia * g3 * g3;
  return p.payload_mass * std::abs(px) * v / (inertia * omega_n);
}

TEST(PayloadPlant, AStallSwingsTheLoadAsTheStoppedMomentumDictates) {
  // Parallel ropes (a simple pendulum), the paper's simulation crane and its laboratory crane
  // (diverging ropes, the lever of theta1 on the payload differs from l there).
  CraneParams parallel;
  parallel.trolley_spacing = 2 * parallel.attachment_half_span;
  CraneParams turning;
  turning.payload_inertia = 700;
  CraneParams lab = testing::paper_experiment();
  lab.payload_mass = 1.5;
  lab.trolley_masses = {7, 7};
  for (const CraneParams& p : {parallel, CraneParams{}, turning, lab}) {
    PayloadPlant plant(p, 0.0, 0.0, p.trolley_spacing);
    const double wn = plant.natural_frequency();
    const double period = 2 * kPi / wn;
    const double v = 1.0;
    // Up to speed with a constant acceleration for exactly one period, which leaves no swing.
    const double dt = 0.0005;
    double x = 0, vel = 0, t = 0;
    auto step = [&](double acc) {
      t += dt;
      x += vel * dt + 0.5 * acc * dt * dt;
      vel += acc * dt;
      plant.advance(t, x, vel, p.trolley_spacing + x, vel);
      return std::abs(plant.state().theta1 - plant.state().theta1_eq);
    };
    const auto ramp = static_cast<long>(std::llround(period / dt));
    for (long k = 0; k < ramp; ++k) step(v / (static_cast<double>(ramp) * dt));
    double before = 0;
    for (long k = 0; k < ramp; ++k) before = std::max(before, step(0));
    // Stall: to standstill within one substep, then watch one and a half periods.
    step(-vel / dt);
    ASSERT_EQ(vel, 0.0);
    double after = 0;
    for (long k = 0; k < 3 * ramp / 2; ++k) after = std::max(after, step(0));
    const double estimate = stall_amplitude(p, v, wn);
    std::cout << "stall at 1 m/s, D = " << p.trolley_spacing << " m, J = " << p.payload_inertia
              << ": amplitude " << after * kDegPerRad << " deg, momentum estimate "
              << estimate * kDegPerRad
              << " deg, v omega_n / g = " << v * wn / p.gravity * kDegPerRad
              << " deg (swing before the stall " << before * kDegPerRad << " deg)\n";
    EXPECT_LT(before, 0.02 * estimate);
    EXPECT_NEAR(after, estimate, 0.1 * estimate);
    if (p.trolley_spacing == 2 * p.attachment_half_span) {
      EXPECT_NEAR(after, v * wn / p.gravity, 0.1 * v * wn / p.gravity);
    }
  }
}

TEST(PayloadPlant, AtRestItStaysAtTheStaticEquilibrium) {
  const CraneParams p;
  PayloadPlant plant(p, 5.0, 2.0, 2.0 + p.trolley_spacing);
  const double eq =
      std::asin((p.trolley_spacing - 2 * p.attachment_half_span) / (2 * p.rope_length));
  EXPECT_NEAR(plant.state().theta1, eq, 1e-15);
  EXPECT_NEAR(plant.state().theta2, -eq, 1e-12);
  EXPECT_NEAR(plant.state().theta3, 0, 1e-12);
  // Level payload hanging still: each rope carries m g / (2 cos theta1).
  const double tension = p.payload_mass * p.gravity / (2 * std::cos(eq));
  EXPECT_NEAR(plant.state().tension1, tension, 1e-9 * tension);
  EXPECT_NEAR(plant.state().tension2, tension, 1e-9 * tension);
  double drift = 0;
  for (long k = 1; k <= 60000; ++k) {
    plant.advance(5.0 + 0.01 * static_cast<double>(k), 2.0, 0.0, 2.0 + p.trolley_spacing, 0.0);
    drift = std::max(drift, std::abs(plant.state().theta1 - eq));
  }
  EXPECT_DOUBLE_EQ(plant.state().t, 605.0);
  EXPECT_LT(drift, 1e-9);
  EXPECT_NEAR(plant.state().tension1, tension, 1e-9 * tension);
}

TEST(PayloadPlant, TimeThatDoesNotAdvanceChangesNothing) {
  const CraneParams p;
  PayloadPlant plant(p, 0.0, 0.0, p.trolley_spacing);
  plant.advance(1.0, 0.5, 1.0, p.trolley_spacing + 0.5, 1.0);
  const PlantState s = plant.state();
  plant.advance(1.0, 3.0, 0.0, p.trolley_spacing + 3.0, 0.0);
  plant.advance(0.5, 3.0, 0.0, p.trolley_spacing + 3.0, 0.0);
  EXPECT_EQ(plant.state().x1, s.x1);
  EXPECT_EQ(plant.state().v1, s.v1);
  EXPECT_EQ(plant.state().theta1, s.theta1);
  EXPECT_EQ(plant.state().theta1_dot, s.theta1_dot);
}

TEST(PayloadPlant, InvalidOptionsAreInputErrorsNamingTheField) {
  const CraneParams p;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    double damping, step;
    std::string field, value;
  };
  for (const Case& c :
       {Case{-0.01, 0.0005, "plant.swing_damping", "-0.01"},
        Case{0.51, 0.0005, "plant.swing_damping", "0.51"},
        Case{nan, 0.0005, "plant.swing_damping", "nan"}, Case{0.0, 0.0, "plant.max_step", "= 0 s"},
        Case{0.0, 0.011, "plant.max_step", "0.011"}, Case{0.0, -1, "plant.max_step", "-1"}}) {
    PlantOptions o;
    o.swing_damping = c.damping;
    o.max_step = c.step;
    try {
      PayloadPlant plant(p, 0.0, 0.0, p.trolley_spacing, o);
      ADD_FAILURE() << c.field << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), c.field);
      const std::string msg = e.what();
      EXPECT_NE(msg.find(c.field), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.value), std::string::npos) << msg;
      EXPECT_NE(msg.find("allowed"), std::string::npos) << msg;
    }
  }
  // The edges of the ranges are allowed.
  PlantOptions edge;
  edge.swing_damping = kMaxSwingDamping;
  edge.max_step = kMaxPlantStep;
  EXPECT_NO_THROW(PayloadPlant(p, 0.0, 0.0, p.trolley_spacing, edge));
  // Invalid crane parameters are the crane's InputError.
  CraneParams bad = p;
  bad.rope_length = -1;
  EXPECT_THROW(PayloadPlant(bad, 0.0, 0.0, 6.0), InputError);
}

TEST(PayloadPlant, NonFiniteInputsAndALinkageOutOfReachAreRefusedInWords) {
  const CraneParams p;
  PayloadPlant plant(p, 0.0, 0.0, p.trolley_spacing);
  plant.advance(0.1, 0.001, 0.02, p.trolley_spacing + 0.001, 0.02);
  const PlantState s = plant.state();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(plant.advance(nan, 0, 0, p.trolley_spacing, 0), std::invalid_argument);
  EXPECT_THROW(plant.advance(0.2, 0, std::numeric_limits<double>::infinity(), 6, 0),
               std::invalid_argument);
  // Trolley 2 30 m away: two 10 m ropes cannot reach.
  try {
    plant.advance(0.2, 0.002, 0.0, 36.0, 0.0);
    ADD_FAILURE() << "an unreachable spacing was accepted";
  } catch (const std::invalid_argument&) {
    ADD_FAILURE() << "wrong exception type";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cannot assemble"), std::string::npos) << msg;
    EXPECT_NE(msg.find("spacing"), std::string::npos) << msg;
  }
  EXPECT_EQ(plant.state().t, s.t);
  EXPECT_EQ(plant.state().x2, s.x2);
  EXPECT_EQ(plant.state().theta1, s.theta1);
  // It goes on from the last good state.
  EXPECT_NO_THROW(plant.advance(0.2, 0.003, 0.0, p.trolley_spacing + 0.003, 0.0));
  // A start the ropes cannot reach is refused too.
  EXPECT_THROW(PayloadPlant(p, 0.0, 0.0, 40.0), std::runtime_error);
}

}  // namespace
}  // namespace dualcrane
