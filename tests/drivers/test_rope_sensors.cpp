// SPDX-License-Identifier: GPL-3.0-or-later
// Rope length sensors (a hoist encoder per crane, the hoists run by someone else): the drives
// file reads them, the gate holds a start to the plan's ropes and the payload's tilt, a move
// stops when a hoist moves under it, and a jog's shaper follows the measured ropes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core_rig.hpp"
#include "dualcrane/hoist.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"

namespace dualcrane::drivers {
namespace {

using test::CoreRig;

constexpr double kDegPerRadHere = 57.29577951308232;

// The simulated pair with a rope length sensor on both (the simulator's register 22).
DrivesConfig rope_config(double tolerance_m = 0.1, std::optional<double> tilt_deg = {}) {
  DrivesConfig c = test::sim_config();
  for (DriveConfig& d : c.drives) {
    d.rope_sensor = PositionSensor{};
    d.rope_sensor->field.address = kRopeLengthRegister;
  }
  c.rope_length_tolerance_m = tolerance_m;
  c.tilt_limit_deg = tilt_deg;
  return c;
}

LiveState at_rest_on(double l1, double l2) {
  LiveState live;
  live.position_m = {0.0, 6.0};
  live.rope_length_m = {l1, l2};
  return live;
}

TEST(RopeSensors, TheDrivesFileReadsThemWithOffsetAndSign) {
  const std::string text = R"({"rope_length_tolerance_m": 0.2, "tilt_limit_deg": 3,
    "drives": [
      {"name": "t1", "transport": "tcp", "rope_length_sensor": {"unit_id": 5, "address": 40, "scale": 0.001,
                                            "offset_m": 25, "direction": -1}},
      {"name": "t2", "transport": "tcp", "port": 1503, "unit_id": 2, "rope_length_sensor": {"address": 22, "scale": 1e-6}}]})";
  const DrivesConfig c = parse_drives_config(text);
  ASSERT_TRUE(c.drives[0].rope_sensor && c.drives[1].rope_sensor);
  EXPECT_EQ(c.drives[0].rope_sensor_unit(), 5);
  EXPECT_EQ(c.drives[1].rope_sensor_unit(), 2);
  EXPECT_EQ(c.rope_length_tolerance_m, 0.2);
  EXPECT_EQ(c.tilt_limit_deg, 3.0);
  // raw 15000 counts of 1 mm with the sign turned and 25 m offset: 10 m of rope.
  const std::uint16_t regs[2] = {0, 15000};
  EXPECT_DOUBLE_EQ(c.drives[0].rope_sensor->position(regs), 10.0);
  const DrivesConfig back = parse_drives_config(to_json_text(c));
  EXPECT_EQ(back.drives[0].rope_sensor->offset_m, 25);
  EXPECT_EQ(back.drives[0].rope_sensor->direction, -1);
  EXPECT_EQ(back.drives[1].rope_sensor->field.address, 22);
}

TEST(RopeSensors, ATiltLimitWithoutBothSensorsIsRefused) {
  DrivesConfig c = rope_config(0.1, 3.0);
  c.drives[1].rope_sensor.reset();
  const auto issues = validate(c);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().field, "tilt_limit_deg");
  try {
    (void)parse_drives_config(to_json_text(c));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "tilt_limit_deg") << e.what();
  }
}

TEST(RopeSensors, TheGateHoldsAStartToThePlansRopes) {
  const DrivesConfig cfg = rope_config(0.1);
  const MotionPlan plan = make_tandem_plan(test::trapezoid(2.0, 1.0, 0.5), 0.0, 6.0, CraneParams{});
  EXPECT_TRUE(check_ropes_now(cfg, CraneParams{}, at_rest_on(10.05, 9.95)).empty());
  const auto v = check_live(cfg, plan, at_rest_on(10.0, 9.2));
  const auto it = std::find_if(
      v.begin(), v.end(), [](const Violation& x) { return x.kind == ViolationKind::RopeLength; });
  ASSERT_NE(it, v.end());
  EXPECT_EQ(it->drive, 1);
  EXPECT_EQ(it->field, "rope_length_tolerance_m");
  EXPECT_DOUBLE_EQ(it->value, 9.2);
  EXPECT_NE(it->message.find("9.200 m"), std::string::npos) << it->message;
  // A calibration move is what finds the rope: it is not held to the case's.
  MotionPlan cal = plan;
  cal.purpose = MotionPurpose::Calibration;
  for (const Violation& x : check_live(cfg, cal, at_rest_on(10.0, 9.2)))
    EXPECT_NE(x.kind, ViolationKind::RopeLength) << x.message;
}

// l1 = 10 m, l2 = 9 m at D = 6 m: the payload hangs tilted by 18.61 deg (the issue's reference).
TEST(RopeSensors, TheTiltIsTheLoopClosedOnTheMeasuredRopes) {
  const auto tilt = rest_tilt_rad(CraneParams{}, at_rest_on(10.0, 9.0));
  ASSERT_TRUE(tilt);
  EXPECT_NEAR(std::fabs(*tilt) * kDegPerRadHere, 18.61, 0.01);
  EXPECT_NEAR(*rest_tilt_rad(CraneParams{}, at_rest_on(10.0, 10.0)), 0.0, 1e-12);
  CraneParams level_plan;
  const auto v = check_ropes_now(rope_config(2.0, 5.0), level_plan, at_rest_on(10.0, 9.0));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::Tilt);
  EXPECT_EQ(v[0].field, "tilt_limit_deg");
}

TEST(RopeSensors, APlanThatHoistsDuringTheMoveIsRefused) {
  MotionPlan plan = make_tandem_plan(test::trapezoid(2.0, 1.0, 0.5), 0.0, 6.0, CraneParams{});
  EXPECT_FALSE(check_hoisting(plan));
  plan.hoist = HoistSpec{};
  const auto v = check_plan(rope_config(), plan);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.back().kind, ViolationKind::Hoisting);
  EXPECT_EQ(v.back().field, "move.hoist");
}

// The simulated crane's hoist encoders (register 22) read its real ropes, 10.7 m where the case
// says 10 m: the start is refused, naming both ropes; the case with 10.7 m ropes starts.
TEST(RopeSensors, TheSimulatorsRopesHoldAStartToTheCase) {
  CoreRig rig(rope_config(0.1));
  SimPlant plant;
  plant.crane.rope_length = 10.7;
  rig.bind_crane(plant);
  rig.connect_and_arm();
  rig.run_for(0.5);
  ASSERT_TRUE(rig.snapshot().drives[0].rope_length_m);
  EXPECT_NEAR(*rig.snapshot().drives[0].rope_length_m, 10.7, 1e-6);
  const MotionPlan plan = make_tandem_plan(test::trapezoid(2.0, 1.0, 0.5), 0.0, 6.0, CraneParams{});
  const auto refused = rig.core->start_verdict(admit(rig.cfg, plan));
  ASSERT_EQ(refused.violations.size(), 2u);
  EXPECT_EQ(refused.violations[0].kind, ViolationKind::RopeLength);
  CraneParams real;
  real.rope_length = 10.7;
  EXPECT_TRUE(rig.core
                  ->start_verdict(admit(
                      rig.cfg, make_tandem_plan(test::trapezoid(2.0, 1.0, 0.5), 0.0, 6.0, real)))
                  .ok());
}

// Hoists someone else runs on the simulated crane (drivesim --hoist-to): the encoders read the
// ropes as the hoists' profile has them, and the payload tilting past the limit as rope 2 goes
// down stops both trolleys, armed at rest.
TEST(RopeSensors, TheSimulatedCranesHoistsAreReadAsTheyGo) {
  CoreRig rig(rope_config(5.0, 3.0));
  SimPlant plant;
  HoistSpec h;
  h.rope_lengths_to = {10.0, 8.0};
  h.speed = 0.2;
  h.acceleration = 0.2;
  h.start = 2.0;
  plant.hoist = h;
  rig.bind_crane(plant);
  rig.core->set_crane(CraneParams{}, JogLoadLimit{});
  rig.connect_and_arm();
  const double t0 = rig.now;
  const RopeSchedule ropes = RopeSchedule::make(CraneParams{}, h);
  rig.run_for(4.0);
  const auto& d = rig.snapshot().drives;
  ASSERT_TRUE(d[1].rope_length_m);
  // The plant starts at the drives' first time, a few cycles before the arm ended (t0): the
  // reading is the hoist's profile within 0.1 s at 0.2 m/s.
  EXPECT_NEAR(*d[0].rope_length_m, 10.0, 1e-6);
  EXPECT_NEAR(*d[1].rope_length_m, ropes.rope(1, rig.now - t0).l, 0.2 * 0.1);
  EXPECT_LT(*d[1].rope_length_m, 9.9);
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().stop_latched; }, 20));
  EXPECT_NE(rig.snapshot().stop_message.find("tilt_limit_deg = 3"), std::string::npos)
      << rig.snapshot().stop_message;
  const auto tilt = rest_tilt_rad(CraneParams{}, rig.core->live_state());
  ASSERT_TRUE(tilt);
  EXPECT_GT(std::fabs(*tilt) * kDegPerRadHere, 3.0);
}

// A hoist that moves under a running move leaves its shaper and its hook-load verdict behind:
// both trolleys come to a shaped stop, latched, and no setpoint moves after it.
TEST(RopeSensors, AHoistMovingUnderAMoveStopsBoth) {
  CoreRig rig(rope_config(0.1));
  rig.bind_crane();
  rig.rope_reading[0] = [](double) { return 10.0; };
  rig.rope_reading[1] = [&](double now) { return now < 3.0 ? 10.0 : 10.0 - 0.2 * (now - 3.0); };
  rig.connect_and_arm();
  rig.run_for(0.5);
  rig.start(make_tandem_plan(test::trapezoid(6.0, 1.0, 0.5), 0.0, 6.0, CraneParams{}));
  ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 30));
  const RunSummary& s = rig.runs.back();
  EXPECT_FALSE(s.completed);
  EXPECT_EQ(s.stop_reason, StopReason::RopeChanged) << s.stop_message;
  EXPECT_NE(s.stop_message.find("trolley2: the rope measures 9.89"), std::string::npos)
      << s.stop_message;
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 30));
  EXPECT_TRUE(rig.snapshot().stop_latched);
  for (const auto& d : rig.snapshot().drives) EXPECT_NEAR(d.actual_velocity_m_s, 0.0, 1e-3);
  // The log has each rope's reading.
  ASSERT_FALSE(rig.rows.empty());
  EXPECT_DOUBLE_EQ(*rig.rows.front().rope_length_m[1], 10.0);
}

TEST(RopeSensors, APayloadTiltingBeyondItsLimitStopsBoth) {
  CoreRig rig(rope_config(1.0, 2.0));
  rig.bind_crane();
  rig.rope_reading[0] = [](double) { return 10.0; };
  rig.rope_reading[1] = [&](double now) { return now < 3.0 ? 10.0 : 10.0 - 0.1 * (now - 3.0); };
  rig.connect_and_arm();
  rig.run_for(0.5);
  rig.start(make_tandem_plan(test::trapezoid(8.0, 1.0, 0.5), 0.0, 6.0, CraneParams{}));
  ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 30));
  EXPECT_EQ(rig.runs.back().stop_reason, StopReason::TiltLimit) << rig.runs.back().stop_message;
  EXPECT_NE(rig.runs.back().stop_message.find("tilt_limit_deg = 2"), std::string::npos)
      << rig.runs.back().stop_message;
  EXPECT_TRUE(rig.snapshot().stop_latched);
}

// A jog while the hoists lift the load 10 -> 6 m (someone else's hoists; their encoders read
// the ropes live): the jog's setpoints, simulated on the full model with those ropes, leave a
// fraction of the swing the same jog leaves with the shaper on the wall clock (no sensors).
double jog_under_hoisting_residual_deg(bool sensors) {
  const CraneParams crane;
  HoistSpec h;
  h.rope_lengths_to = {6.0, 6.0};
  h.start = 1.0;
  const RopeSchedule ropes = RopeSchedule::make(crane, h);
  DrivesConfig cfg = sensors ? rope_config(5.0) : test::sim_config();
  for (auto& d : cfg.drives) {
    d.limits.max_acceleration_m_s2 = 0.5;
    d.limits.jog_speed_m_s = 0.8;
  }
  CoreRig rig(cfg);
  double t_jog = 0;
  for (int i = 0; i < 2; ++i)
    rig.rope_reading[static_cast<std::size_t>(i)] = [&, i](double now) {
      return ropes.rope(i, now - t_jog).l;
    };
  rig.core->set_shaper(design_shaper(ShaperType::ZVD, compute_periods(crane).linearized_s));
  rig.core->set_crane(crane, JogLoadLimit{});
  rig.connect_and_arm();
  rig.run_for(0.5);
  t_jog = rig.now;
  for (int k = 0; k < 80; ++k) {  // the key held 8 s, its heartbeat every 0.1 s
    rig.jog(1.0);
    rig.run_for(0.1);
  }
  rig.jog(0.0);
  rig.run_until([&] { return !rig.runs.empty(); }, 30);
  std::vector<double> t, x, v;
  for (const LogRow& r : rig.rows) {
    const double tt = r.t_s;
    if (!t.empty() && tt <= t.back()) continue;
    t.push_back(tt);
    x.push_back(r.cmd_m[0] - rig.rows.front().cmd_m[0]);
    v.push_back(r.cmd_v_m_s[0]);
  }
  EXPECT_GT(t.size(), 100u);
  t.push_back(t.back() + 30);
  x.push_back(x.back());
  v.push_back(0);
  const TrajectoryPtr traj = make_sampled(t, x, v);
  return simulate_hoisting(crane, *traj, *traj, ropes).metrics.theta1_res * kDegPerRadHere;
}

TEST(RopeSensors, AJogsShaperFollowsTheMeasuredRopes) {
  const double fixed = jog_under_hoisting_residual_deg(false);
  const double follows = jog_under_hoisting_residual_deg(true);
  RecordProperty("residual_fixed_deg", std::to_string(fixed));
  RecordProperty("residual_following_deg", std::to_string(follows));
  std::cout << "[ jog 10 -> 6 m ] residual " << follows << " deg following the ropes, " << fixed
            << " deg on the wall clock\n";
  EXPECT_GT(fixed, 0.05);
  EXPECT_LT(follows, 0.3 * fixed);
}

}  // namespace
}  // namespace dualcrane::drivers
