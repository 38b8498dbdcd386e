// SPDX-License-Identifier: GPL-3.0-or-later
// The crane behind the simulated drives: the swing the drives' actual motion gives the payload,
// the sensor registers that serve it, and the controller that records and supervises it. In
// simulated time throughout; the expected swings come from the physics, not from the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "core_rig.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/linkage.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"

namespace dualcrane::drivers {
namespace {

using cia402::State;
using test::CoreRig;

void enable(DriveModel& m, double t) {
  m.write_control(t, cia402::kShutdown);
  m.write_control(t, cia402::kSwitchOn);
  m.write_control(t, cia402::kEnableOperation);
}

// Registers `address`.. of `m` at `t` as one int32 angle [rad] in the default map's order.
double read_angle(DriveModel& m, double t, std::uint16_t address) {
  std::vector<std::uint16_t> regs;
  EXPECT_EQ(m.read_registers(t, address, 2, regs), 0) << "register " << address;
  const RegisterField f{address, 32, true, WordOrder::HighFirst, kSwingSensorScale};
  return regs.size() == 2 ? f.decode(regs.data()) : NAN;
}

struct Pair {
  std::array<std::shared_ptr<DriveModel>, 2> m;
  std::shared_ptr<SimulatedCrane> crane;
};

// Two drives 6 m apart under the paper's crane (or `plant`), both enabled at t = 0.
Pair make_pair(SimPlant plant = {}) {
  Pair p;
  for (int i = 0; i < 2; ++i) {
    SimDriveParams sp;
    sp.initial_position_m = i == 0 ? 0.0 : 6.0;
    sp.max_speed_m_s = 4;
    sp.max_acceleration_m_s2 = 4;
    sp.quick_stop_deceleration_m_s2 = 3;
    p.m[static_cast<std::size_t>(i)] = std::make_shared<DriveModel>(sp);
  }
  p.crane = SimulatedCrane::bind(plant, p.m[0], p.m[1]);
  for (auto& m : p.m) enable(*m, 0);
  return p;
}

CraneParams paper_crane_at(double spacing) {
  CraneParams c;
  c.trolley_spacing = spacing;
  return c;
}

// How far the payload's centre moves sideways per radian of theta1 at rest, from the core's
// linkage geometry (the loop closed by Linkage::solve, the centre by payload_centre).
double centre_shift_per_theta1(const CraneParams& p) {
  const Linkage link(p);
  const double eq = Linkage::equilibrium(p).theta1, h = 1e-5;
  const auto at = [&](double th) {
    const auto q = link.solve(0.0, p.trolley_spacing, th);
    EXPECT_TRUE(q);
    return payload_centre(p, 0.0, p.trolley_spacing, *q).x;
  };
  return (at(eq + h) - at(eq - h)) / (2 * h);
}

// How a stop for a limit leaves the drives: both quick-stopped and out of operation, the stop
// latched, so that arming is refused until a fault reset.
void expect_both_quick_stopped_and_latched(CoreRig& rig) {
  for (int i = 0; i < 2; ++i) {
    EXPECT_NE(rig.status(i).state, State::OperationEnabled);
    EXPECT_TRUE(rig.models[static_cast<std::size_t>(i)]->counters().last_quick_stop_t);
  }
  EXPECT_TRUE(rig.snapshot().stop_latched);
  EXPECT_FALSE(rig.wait(rig.arm()).ok);
}

// A quick stop from 1 m/s: seen from the trolleys, the payload's centre is thrown forward at
// v and swings on its path at the crane's linearised frequency, so it reaches v / omega_n
// (the small-angle v omega_n / g of the equivalent pendulum g / omega_n^2, times its length),
// times sinc(omega_n T / 2) for the stop's ramp of T = v / deceleration. The rope angle
// moves by that over dx_P/dtheta1 (7.8 m for the paper's crane, not the 10 m rope: the payload
// tilts as the four-bar loop swings). The trolleys reach 1 m/s on a ramp lasting exactly one
// swing period, which leaves (in the linear model) no swing before the stop.
TEST(SimulatedCrane, QuickStopFromOneMetrePerSecondSwingsAsThePhysicsSays) {
  auto p = make_pair();
  const double period = compute_periods(paper_crane_at(6.0)).linearized_s;
  const double omega = 2 * std::numbers::pi / period;
  const double v = 1.0, g = CraneParams{}.gravity, decel = 3.0;
  double t = 0, x = 0;
  const double dt = 0.01;
  const double t_cruise_end = period + 2.0;
  for (; t < t_cruise_end - 1e-9;) {
    t += dt;
    const double vt = std::min(v, v * t / period);
    x += vt * dt;
    for (int i = 0; i < 2; ++i)
      p.m[static_cast<std::size_t>(i)]->write_setpoint(t, x + 6.0 * i, vt);
  }
  // Steady at 1 m/s: the rope hangs at its equilibrium (the ramp left no swing to speak of).
  const double eq1 = Linkage::equilibrium(paper_crane_at(6.0)).theta1;
  const double before = read_angle(*p.m[0], t, kSwingAngleRegister) - eq1;
  EXPECT_LT(std::fabs(before), 0.05 * v * omega / g) << "swing left by the ramp";
  for (auto& m : p.m) m->write_control(t, cia402::kQuickStop);
  std::array<double, 2> lo{1e9, 1e9}, hi{-1e9, -1e9};
  const double t_stop = t;
  for (; t < t_stop + 2.5 * period; t += dt) {
    for (std::size_t i = 0; i < 2; ++i) {
      const double a = read_angle(*p.m[i], t, kSwingAngleRegister);
      lo[i] = std::min(lo[i], a);
      hi[i] = std::max(hi[i], a);
    }
  }
  EXPECT_NEAR(p.m[0]->status(t).velocity_m_s, 0.0, 1e-9);
  const double ramp = v / decel;
  const double arg = omega * ramp / 2;
  const double pendulum = v * omega / g * std::sin(arg) / arg;  // equivalent pendulum [rad]
  const double expected =
      pendulum * (g / (omega * omega)) / centre_shift_per_theta1(paper_crane_at(6.0));
  RecordProperty("estimate_deg", std::to_string(expected / kRadPerDeg));
  for (std::size_t i = 0; i < 2; ++i) {
    const double amplitude = (hi[i] - lo[i]) / 2;
    RecordProperty("rope" + std::to_string(i + 1) + "_amplitude_deg",
                   std::to_string(amplitude / kRadPerDeg));
    EXPECT_NEAR(amplitude, expected, 0.15 * expected)
        << "rope " << i + 1 << ": " << amplitude / kRadPerDeg << " deg, estimate "
        << expected / kRadPerDeg;
  }
  // The load swings forward, past the trolleys' direction of travel: theta1 grows first.
  EXPECT_GT(hi[0] - eq1, 0.5 * expected);
}

TEST(SimulatedCrane, RegistersDecodeToThePlantWithTheBias) {
  SimPlant plant;
  plant.sensor_bias_deg = 0.5;
  auto p = make_pair(plant);
  // Some motion first, so the three angles are not all at rest.
  for (double t = 0.01; t < 2.0; t += 0.01) {
    for (int i = 0; i < 2; ++i)
      p.m[static_cast<std::size_t>(i)]->write_setpoint(t, 0.5 * t + 6.0 * i, 0.5);
  }
  const double t = 2.0;
  std::vector<std::uint16_t> regs1, regs2;
  ASSERT_EQ(p.m[0]->read_registers(t, 12, 4, regs1), 0);
  ASSERT_EQ(p.m[1]->read_registers(t, 12, 4, regs2), 0);
  const PlantState s = p.crane->state(t);
  const RegisterField f{0, 32, true, WordOrder::HighFirst, kSwingSensorScale};
  const double bias = 0.5 * kRadPerDeg;
  EXPECT_NEAR(f.decode(&regs1[0]), s.theta1 + bias, 1e-6);
  EXPECT_NEAR(f.decode(&regs2[0]), s.theta2 + bias, 1e-6);
  EXPECT_NEAR(f.decode(&regs1[2]), s.theta3 + bias, 1e-6);
  EXPECT_NEAR(f.decode(&regs2[2]), s.theta3 + bias, 1e-6);
  // Rope 2 leans the other way at rest: theta2 near -theta1, not near theta1.
  EXPECT_LT(s.theta2, 0.0);
  EXPECT_GT(s.theta1, 0.0);
  EXPECT_GT(std::fabs(s.theta1 - Linkage::equilibrium(paper_crane_at(6.0)).theta1), 1e-4)
      << "the move swung the load";
}

// Hoist drives (issue 23): the plant starts on the ropes their positions give through the
// mapping, and a rope follows its hoist's actual motion; the trolleys' units serve it at
// register 22 and the payload tilts as one rope shortens.
TEST(SimulatedCrane, TheRopesFollowTheHoistDrivesThroughTheirMapping) {
  auto p = make_pair();
  SimHoistDrives h;
  // rope = -position + 12: the hoists start at position 2 for the paper's 10 m ropes.
  h.rope = {RopeMapping{12.0, -1}, RopeMapping{12.0, -1}};
  for (std::size_t k = 0; k < 2; ++k) {
    SimDriveParams sp;
    sp.initial_position_m = 2.0;
    sp.max_speed_m_s = 1;
    sp.max_acceleration_m_s2 = 1;
    h.models[k] = std::make_shared<DriveModel>(sp);
  }
  p.crane = SimulatedCrane::bind(SimPlant{}, p.m[0], p.m[1], h);
  for (auto& m : p.m) enable(*m, 0);
  for (auto& m : h.models) enable(*m, 0);
  const auto rope_register = [](DriveModel& m, double t) {
    std::vector<std::uint16_t> regs;
    EXPECT_EQ(m.read_registers(t, kRopeLengthRegister, 2, regs), 0);
    const RegisterField f{kRopeLengthRegister, 32, true, WordOrder::HighFirst, 1e-6};
    return regs.size() == 2 ? f.decode(regs.data()) : NAN;
  };
  EXPECT_NEAR(rope_register(*p.m[0], 0.01), 10.0, 1e-6);
  const double tilt0 = p.crane->state(0.01).theta3;
  // Hoist 1 goes 2 -> 3 m at 0.2 m/s: its rope 10 -> 9 m; hoist 2 holds.
  double t = 0.01;
  for (; t < 8.0; t += 0.01) {
    const double x = std::min(3.0, 2.0 + 0.2 * t);
    h.models[0]->write_setpoint(t, x, x < 3.0 ? 0.2 : 0.0);
    h.models[1]->write_setpoint(t, 2.0, 0.0);
    p.m[0]->write_setpoint(t, 0.0, 0.0);
    p.m[1]->write_setpoint(t, 6.0, 0.0);
  }
  const double x3 = h.models[0]->status(t).position_m;
  EXPECT_NEAR(x3, 3.0, 1e-3);
  const PlantState s = p.crane->state(t);
  EXPECT_NEAR(s.l1, 12.0 - x3, 1e-9);
  EXPECT_NEAR(s.l2, 10.0, 1e-9);
  EXPECT_NEAR(rope_register(*p.m[0], t), s.l1, 1e-6);
  EXPECT_NEAR(rope_register(*p.m[1], t), 10.0, 1e-6);
  EXPECT_GT(std::fabs(s.theta3 - tilt0), 1e-3) << "unequal ropes tilt the payload";
  // Hoists someone else runs and hoist drives are one rope twice.
  SimPlant other;
  other.hoist = HoistSpec{};
  auto q = make_pair();
  EXPECT_THROW(SimulatedCrane::bind(other, q.m[0], q.m[1], h), std::invalid_argument);
}

TEST(SimulatedCrane, SensorNoiseHasItsSigmaAndTheSeedRepeatsIt) {
  SimPlant plant;
  plant.sensor_noise_deg = 0.05;
  plant.seed = 7;
  auto p = make_pair(plant);
  const double truth = p.crane->state(1.0).theta1;
  std::vector<double> reads;
  for (int k = 0; k < 2000; ++k) reads.push_back(read_angle(*p.m[0], 1.0, kSwingAngleRegister));
  const double mean =
      std::accumulate(reads.begin(), reads.end(), 0.0) / static_cast<double>(reads.size());
  double var = 0;
  for (double r : reads) var += (r - mean) * (r - mean);
  const double sd = std::sqrt(var / static_cast<double>(reads.size() - 1));
  const double sigma = 0.05 * kRadPerDeg;
  EXPECT_NEAR(sd, sigma, 0.2 * sigma);
  EXPECT_NEAR(mean, truth, 4 * sigma / std::sqrt(2000.0));
  // The same seed, the same noise.
  auto q = make_pair(plant);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(read_angle(*q.m[0], 1.0, kSwingAngleRegister), reads[static_cast<std::size_t>(k)]);
  }
}

TEST(SimulatedCrane, WithoutACraneTheSwingRegistersAreUnmapped) {
  DriveModel m;
  std::vector<std::uint16_t> regs;
  EXPECT_EQ(m.read_registers(0, 12, 2, regs), 0x02);
  EXPECT_EQ(m.read_registers(0, 14, 2, regs), 0x02);
  EXPECT_EQ(m.read_registers(0, kHookLoadRegister, 2, regs), 0x02);
  EXPECT_EQ(m.read_registers(0, 1, 10, regs), 0);
}

// Hanging still, the two ropes share the weight: 2 T cos(theta_eq) = m g, the ropes at
// +-theta_eq from the vertical (asin((D - 2a) / 2l) = 11.54 deg at 6 m): 5001 N each.
TEST(SimulatedCrane, TheHookLoadRegistersServeEachRopesTension) {
  auto p = make_pair();
  const CraneParams c = paper_crane_at(6.0);
  const double eq = Linkage::equilibrium(c).theta1;
  const double expected = c.payload_mass * c.gravity / (2 * std::cos(eq));
  const RegisterField f{kHookLoadRegister, 32, true, WordOrder::HighFirst, kHookLoadScale};
  for (const auto& m : p.m) {
    std::vector<std::uint16_t> regs;
    ASSERT_EQ(m->read_registers(1.0, kHookLoadRegister, 2, regs), 0);
    EXPECT_NEAR(f.decode(regs.data()), expected, kHookLoadScale);
  }
  EXPECT_NEAR(expected, 5001, 1);
}

TEST(SimulatedCrane, ACraneThatCannotHangThereAnswersDeviceFailure) {
  // 2a + 2l = 22 m: trolleys 30 m apart cannot hold the payload at all.
  SimDriveParams a, b;
  b.initial_position_m = 30;
  auto m1 = std::make_shared<DriveModel>(a), m2 = std::make_shared<DriveModel>(b);
  auto crane = SimulatedCrane::bind({}, m1, m2);
  std::vector<std::uint16_t> regs;
  EXPECT_EQ(m1->read_registers(0.1, 12, 2, regs), 0x04);
  EXPECT_NE(crane->error().find("x2 = 30 m"), std::string::npos) << crane->error();
  // The drives themselves go on working.
  EXPECT_EQ(m1->read_registers(0.1, 1, 10, regs), 0);
}

TEST(SimulatedCrane, BadPlantValuesNameTheField) {
  SimPlant p;
  p.sensor_noise_deg = -1;
  try {
    require_valid(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "sensor_noise_deg");
    EXPECT_NE(std::string(e.what()).find("allowed"), std::string::npos) << e.what();
  }
  p = {};
  p.options.swing_damping = 0.9;
  EXPECT_THROW(require_valid(p), InputError);
}

// ---- the controller reading the sensors ----------------------------------------------------

DrivesConfig sensor_config() {
  auto c = test::sim_config();
  for (auto& d : c.drives) d.sensor = SwingSensor{};
  return c;
}

TEST(SimulatedCrane, ARunLogsBothMeasuredAnglesEveryCycle) {
  CoreRig rig(sensor_config());
  rig.bind_crane();
  rig.connect_and_arm();
  const auto s = rig.run(rig.tandem(1.0, 0.5, 0.5));
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->completed) << s->stop_message;
  ASSERT_GT(rig.rows.size(), 50u);
  const double eq1 = Linkage::equilibrium(paper_crane_at(6.0)).theta1 / kRadPerDeg;
  double swing = 0;
  for (const auto& r : rig.rows) {
    ASSERT_TRUE(r.theta_meas_deg[0] && r.theta_meas_deg[1]) << "cycle " << r.cycle;
    swing = std::max(swing, std::fabs(*r.theta_meas_deg[0] - eq1));
    // Rope 2 mirrors rope 1 about the vertical at rest, and swings with it.
    EXPECT_NEAR(*r.theta_meas_deg[1], -eq1 + (*r.theta_meas_deg[0] - eq1), 0.5) << r.cycle;
  }
  // At rest on the first row, a swing during the move: about v omega / g for 0.5 m/s.
  EXPECT_NEAR(*rig.rows.front().theta_meas_deg[0], eq1, 0.05);
  const double omega = 2 * std::numbers::pi / compute_periods(paper_crane_at(6.0)).linearized_s;
  EXPECT_GT(swing, 0.3 * 0.5 * omega / 9.8 / kRadPerDeg);
  ASSERT_TRUE(rig.snapshot().drives[0].theta_meas_deg);
}

TEST(SimulatedCrane, WithoutSensorsTheLogCellsStayEmpty) {
  CoreRig rig(test::sim_config());
  rig.bind_crane();
  rig.connect_and_arm();
  const auto s = rig.run(rig.tandem());
  ASSERT_TRUE(s && s->completed);
  ASSERT_FALSE(rig.rows.empty());
  EXPECT_FALSE(rig.rows.front().theta_meas_deg[0]);
  EXPECT_FALSE(rig.snapshot().drives[1].theta_meas_deg);
}

TEST(SimulatedCrane, SwingBeyondTheLimitStopsBothAndLatches) {
  auto cfg = sensor_config();
  // The 0.5 m/s move swings the load by about 3 deg; the static lean of 11.5 deg is no swing.
  cfg.swing_limit_deg = 1.0;
  CoreRig rig(cfg);
  rig.bind_crane();
  rig.connect_and_arm();
  rig.run_for(0.5);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed) << rig.snapshot().stop_message;
  const auto s = rig.run(rig.tandem(1.0, 0.5, 0.5));
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->completed);
  EXPECT_EQ(s->stop_reason, StopReason::SwingLimit) << s->stop_message;
  EXPECT_NE(s->stop_message.find("swing_limit_deg = 1 deg"), std::string::npos) << s->stop_message;
  EXPECT_EQ(std::string(to_string(s->stop_reason)), "swing_limit");
  expect_both_quick_stopped_and_latched(rig);
}

TEST(SimulatedCrane, AFailedSensorReadIsAMissedReply) {
  auto cfg = sensor_config();
  // Register 20 is nothing the simulator serves: every feedback read fails with exception 02.
  cfg.drives[1].sensor->register_address = 20;
  CoreRig rig(cfg);
  rig.bind_crane();
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  rig.run_for(0.2);
  EXPECT_GE(rig.snapshot().drives[1].missed_replies, cfg.missed_reply_cycles);
  EXPECT_FALSE(rig.wait(rig.arm()).ok);
}

// ---- the hook loads the drives measure --------------------------------------------------

DrivesConfig hook_load_config() {
  auto c = sensor_config();
  for (auto& d : c.drives) d.hook_load = HookLoadSensor{};
  return c;
}

// The prediction at `t` [s into the plan], linear between its samples.
double predicted_at(const HookLoadSeries& s, int crane, double t) {
  const auto& ts = s.t_s;
  const auto& v = s.load[static_cast<std::size_t>(crane)];
  const auto it = std::upper_bound(ts.begin(), ts.end(), t);
  if (it == ts.begin()) return v.front();
  if (it == ts.end()) return v.back();
  const auto k = static_cast<std::size_t>(it - ts.begin());
  const double f = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
  return v[k - 1] + f * (v[k] - v[k - 1]);
}

// What the simulated crane serves as each crane's hook load is the rope tension the model
// predicts for the plan: the same quantity, from the trolleys' actual motion instead of the
// commanded one. The two differ by the drives' lag behind their setpoints and by when in the
// cycle the reading is taken, so the bound is the prediction's fastest change times that lag.
TEST(SimulatedCrane, TheMeasuredHookLoadFollowsThePrediction) {
  const auto cfg = hook_load_config();
  CoreRig rig(cfg);
  rig.bind_crane();
  rig.connect_and_arm();
  const MotionPlan plan = rig.tandem(2.0, 1.0, 1.0);
  const HookLoadSeries pred = predict_plan_hook_loads(plan);
  const auto s = rig.run(plan);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->completed) << s->stop_message;
  ASSERT_GT(rig.rows.size(), 100u);
  // The lag: the drive's position loop (time constant 1 / gain; the velocity feed-forward
  // leaves it far less in practice) plus one cycle between the plan's instant and the read.
  const double lag_s = 1.0 / cfg.drives[0].sim.position_gain_per_s + cfg.cycle_period_s();
  for (int c = 0; c < 2; ++c) {
    const auto& v = pred.load[static_cast<std::size_t>(c)];
    double rate = 0, dynamic = 0;
    for (std::size_t k = 1; k < v.size(); ++k) {
      rate = std::max(rate, std::fabs(v[k] - v[k - 1]) / (pred.t_s[k] - pred.t_s[k - 1]));
      dynamic = std::max(dynamic, std::fabs(v[k] - v.front()));
    }
    // The register's resolution on top (half a count).
    const double tolerance = rate * lag_s + 0.5 * kHookLoadScale;
    // The move does load the hooks: a test that could not tell a still load from this one
    // would prove nothing.
    ASSERT_GT(dynamic, 3 * tolerance) << "crane " << c + 1;
    double worst = 0;
    for (const auto& r : rig.rows) {
      ASSERT_TRUE(r.hook_load_n[static_cast<std::size_t>(c)]) << "cycle " << r.cycle;
      worst = std::max(worst, std::fabs(*r.hook_load_n[static_cast<std::size_t>(c)] -
                                        predicted_at(pred, c, r.t_s)));
    }
    EXPECT_LT(worst, tolerance) << "crane " << c + 1;
    std::printf(
        "crane %d: measured vs predicted hook load, max error %.2f N of %.2f N allowed "
        "(dynamic part %.1f N, static %.1f N)\n",
        c + 1, worst, tolerance, dynamic, v.front());
  }
  ASSERT_TRUE(rig.snapshot().drives[1].hook_load_n);
  // Without hook_load registers nothing is read and the cells stay empty.
  CoreRig plain(sensor_config());
  plain.bind_crane();
  plain.connect_and_arm();
  ASSERT_TRUE(plain.run(plain.tandem()));
  ASSERT_FALSE(plain.rows.empty());
  EXPECT_FALSE(plain.rows.front().hook_load_n[0]);
  EXPECT_FALSE(plain.snapshot().drives[0].hook_load_n);
}

// The payload on the hooks is heavier than the plan's crane says (1300 kg against 1000 kg):
// the plan passes its predicted check, the measured load does not. Held still, the trolleys
// are not stopped for it; once they move, it is a shaped stop of both, latched.
TEST(SimulatedCrane, AMeasuredHookLoadOverRatingStopsBothShapedAndLatches) {
  SimPlant heavy;
  heavy.crane.payload_mass = 1300;
  CoreRig rig(hook_load_config());
  rig.bind_crane(heavy);
  rig.connect_and_arm();
  const double x1 = rig.status(0).position_m, x2 = rig.status(1).position_m;
  CraneParams planned = paper_crane_at(x2 - x1);
  // A gentle move (0.2 m/s^2): its dynamic part stays well below the extra 30 % of weight.
  MotionPlan probe = make_tandem_plan(test::trapezoid(1.0, 0.5, 0.2), x1, x2 - x1, planned);
  const HookLoadSeries pred = predict_plan_hook_loads(probe);
  const double peak = *std::max_element(pred.load[0].begin(), pred.load[0].end());
  // Rated 5 % above the planned peak (derated): the plan is allowed; the heavier load's static
  // 1.3 x m g share is above that limit.
  const double limit = 1.05 * peak;
  ASSERT_GT(1.3 * pred.load[0].front(), limit);
  planned.rating.rated_loads = std::array<double, 2>{limit / 0.8, limit / 0.8};
  planned.rating.tandem_derating = 0.8;
  const MotionPlan plan = make_tandem_plan(test::trapezoid(1.0, 0.5, 0.2), x1, x2 - x1, planned);
  ASSERT_TRUE(check_plan(rig.cfg, plan).empty());
  rig.run_for(0.5);
  ASSERT_TRUE(rig.snapshot().drives[0].hook_load_n);
  EXPECT_GT(*rig.snapshot().drives[0].hook_load_n, limit);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed) << rig.snapshot().stop_message;
  const auto s = rig.run(plan);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->completed);
  EXPECT_EQ(s->stop_reason, StopReason::HookOverload) << s->stop_message;
  EXPECT_EQ(std::string(to_string(s->stop_reason)), "hook_overload");
  for (const char* f : {"trolley1: measured hook load", "exceeds its limit", "crane.rated_loads.0",
                        "crane.tandem_derating = 0.8"}) {
    EXPECT_NE(s->stop_message.find(f), std::string::npos) << f << " in " << s->stop_message;
  }
  EXPECT_TRUE(rig.has_event("shaped stop of both trolleys (hook_overload)"));
  EXPECT_TRUE(rig.has_event("both trolleys at rest after the shaped stop"));
  expect_both_quick_stopped_and_latched(rig);
}

// Why the overload is the shaped stop: from the same instant of the same move, the quick stop
// leaves the payload swinging and the hooks loaded above what the shaped stop leaves.
TEST(SimulatedCrane, AShapedStopLoadsTheHooksLessThanAQuickStop) {
  const auto peak_after_stop = [](StopReason reason) {
    CoreRig rig(hook_load_config());
    rig.bind_crane();
    rig.core->set_shaper(
        design_shaper(ShaperType::ZV, compute_periods(paper_crane_at(6.0)).linearized_s));
    rig.connect_and_arm();
    rig.start(rig.tandem(4.0, 1.5, 1.0));
    rig.run_for(2.0);  // cruising
    EXPECT_EQ(rig.snapshot().state, ControllerState::Running);
    rig.stop(reason, "test");
    // The drives are polled on after the stop: the hook load as the payload swings on.
    double peak = 0;
    for (int k = 0; k < 800; ++k) {
      rig.run_for(0.01);
      if (const auto n = rig.snapshot().drives[0].hook_load_n) peak = std::max(peak, *n);
    }
    EXPECT_EQ(rig.snapshot().state, ControllerState::Stopped);
    return peak;
  };
  const double shaped = peak_after_stop(StopReason::OperatorStop);
  const double quick = peak_after_stop(StopReason::Internal);
  std::printf("peak hook load after the stop: shaped %.1f N, quick %.1f N\n", shaped, quick);
  EXPECT_LT(shaped, quick);
}

}  // namespace
}  // namespace dualcrane::drivers
