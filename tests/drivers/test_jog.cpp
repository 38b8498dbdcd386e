// SPDX-License-Identifier: GPL-3.0-or-later
// The real-time shaped jog and the operator's shaped Stop, on the simulated drives with the
// simulated payload behind them (its swing sensors the only measure of the swing), stepped in
// simulated time. Every figure compared is measured against the same operation unshaped, or
// against the drives' own limits and positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core_rig.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/swing_meter.hpp"

namespace dualcrane::drivers {
namespace {

using cia402::State;
using test::CoreRig;

// Paper crane, sensors on both ropes, a 0.5 m/s jog at up to 0.5 m/s^2.
DrivesConfig jog_config() {
  auto c = test::sim_config();
  for (auto& d : c.drives) {
    d.sensor = SwingSensor{};
    d.limits.max_acceleration_m_s2 = 0.5;
    d.limits.jog_speed_m_s = 0.5;
  }
  return c;
}

Shaper designed(ShaperType t) {
  // The crane behind the simulated drives: the paper's, at their 6 m spacing.
  return t == ShaperType::Unshaped ? Shaper{}
                                   : design_shaper(t, compute_periods(CraneParams{}).linearized_s);
}

// The rig's drives armed on the simulated crane, the jog shaped by `t`'s shaper for it.
void arm_with_shaper(CoreRig& rig, ShaperType t) {
  rig.bind_crane();
  rig.core->set_shaper(designed(t));
  rig.connect_and_arm();
}

struct Row {
  double t, c;
};

// Plays `script` (command from t on) from now, repeating the command every 0.1 s as a held
// key's heartbeat would, up to and including `end` s.
void play(CoreRig& rig, const std::vector<Row>& script, double end, const JogOptions& opt = {}) {
  const double t0 = rig.now;
  for (int k = 0; k * 0.1 <= end + 1e-9; ++k) {
    const double t = k * 0.1;
    double c = 0;
    for (const Row& r : script) {
      if (t + 1e-9 >= r.t) c = r.c;
    }
    if (rig.snapshot().state == ControllerState::Jogging ||
        (rig.snapshot().state == ControllerState::Armed && c != 0)) {
      rig.jog(c, opt);
    }
    rig.run_for(t0 + t + 0.1 - rig.now);
  }
}

// Accelerate to 60 %, cruise, full speed, down to 30 %, release; then the load is watched at
// rest for 12 s (the run's hold) so the residual covers several periods.
const std::vector<Row> kScript = {{0, 0.6}, {4, 1.0}, {7, 0.3}, {10, 0.0}};

RunSummary scripted_jog(ShaperType type) {
  CoreRig rig(jog_config());
  arm_with_shaper(rig, type);
  rig.run_for(0.5);
  play(rig, kScript, 10.0, JogOptions{12.0});
  rig.run_until([&] { return !rig.runs.empty(); }, 30);
  EXPECT_EQ(rig.runs.size(), 1u);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed) << rig.snapshot().stop_message;
  EXPECT_FALSE(rig.snapshot().stop_latched);
  return rig.runs.empty() ? RunSummary{} : rig.runs.back();
}

TEST(Jog, ScriptedShapedJogLeavesAFractionOfTheUnshapedSwing) {
  const RunSummary shaped = scripted_jog(ShaperType::ZV);
  const RunSummary unshaped = scripted_jog(ShaperType::Unshaped);
  ASSERT_TRUE(shaped.completed) << shaped.stop_message;
  ASSERT_TRUE(unshaped.completed) << unshaped.stop_message;
  ASSERT_TRUE(shaped.residual_swing_deg && unshaped.residual_swing_deg);
  RecordProperty("residual_shaped_deg", std::to_string(*shaped.residual_swing_deg));
  RecordProperty("residual_unshaped_deg", std::to_string(*unshaped.residual_swing_deg));
  RecordProperty("max_shaped_deg", std::to_string(*shaped.max_swing_deg));
  RecordProperty("max_unshaped_deg", std::to_string(*unshaped.max_swing_deg));
  EXPECT_GT(*unshaped.residual_swing_deg, 0.2) << "the unshaped jog does swing the load";
  EXPECT_LE(*shaped.residual_swing_deg, 0.15 * *unshaped.residual_swing_deg);
  EXPECT_GE(shaped.residual_window_s, 10.0) << "observed over more than two periods";
  // Both travel what the script asks: 0.5 m/s x (4 x 0.6 + 3 x 1 + 3 x 0.3) s, within the
  // ramps' rounding (the shaper delays, it neither adds nor removes distance).
  const double asked = 0.5 * (4 * 0.6 + 3 * 1.0 + 3 * 0.3);
  EXPECT_NEAR(shaped.travel_m, asked, 0.1 * asked);
  EXPECT_NEAR(shaped.travel_m, unshaped.travel_m, 0.01);
}

// A shaped move at cruise, stopped by the operator: shaped, then the quick stop at rest that
// latches; the swing afterwards measured by the sensors for 12 s.
struct StopFigures {
  double residual_deg = 0;
  double rest_error_m = 0;
  double max_speed = 0, max_accel = 0;
  RunSummary run;
};
StopFigures stop_mid_move(ShaperType type) {
  auto cfg = jog_config();
  CoreRig rig(cfg);
  arm_with_shaper(rig, type);
  rig.run_for(0.5);
  const Shaper move_shaper = designed(ShaperType::ZV);
  const double x1 = rig.status(0).position_m;
  rig.start(make_tandem_plan(make_shaped(test::trapezoid(8.0, 0.5, 0.5), move_shaper), x1, 6.0,
                             CraneParams{}));
  rig.run_for(9.0);  // accelerated (1 s + the shaper) and cruising
  EXPECT_EQ(rig.snapshot().state, ControllerState::Running);
  const std::size_t sent_before = rig.sent.size();
  rig.stop(StopReason::OperatorStop, "operator stop");
  StopFigures f;
  const Snapshot at_stop = rig.snapshot();
  EXPECT_EQ(at_stop.state, ControllerState::Decelerating);
  EXPECT_TRUE(at_stop.stop_latched);
  std::array<double, 2> predicted{};
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(at_stop.drives[i].predicted_rest_m);
    predicted[i] = at_stop.drives[i].predicted_rest_m.value_or(NAN);
  }
  rig.run_until([&] { return !rig.runs.empty(); }, 30);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Stopped);
  f.run = rig.runs.empty() ? RunSummary{} : rig.runs.back();
  // The setpoints of the stop against the drives' limits.
  std::array<double, 2> last_v{NAN, NAN};
  for (std::size_t k = sent_before; k < rig.sent.size(); ++k) {
    const auto& q = rig.sent[k];
    if (q.kind != RequestKind::WriteSetpoint) continue;
    const auto i = static_cast<std::size_t>(q.drive);
    f.max_speed = std::max(f.max_speed, std::fabs(q.velocity_m_s));
    if (std::isfinite(last_v[i])) {
      f.max_accel =
          std::max(f.max_accel, std::fabs(q.velocity_m_s - last_v[i]) / cfg.cycle_period_s());
    }
    last_v[i] = q.velocity_m_s;
  }
  // The swing left behind, from the sensor readings the controller polls while stopped.
  SwingMeter m;
  for (double t = 0; t < 12; t += cfg.cycle_period_s()) {
    rig.run_for(cfg.cycle_period_s());
    const auto s = rig.snapshot();
    if (s.drives[0].theta_meas_deg) m.add(t, *s.drives[0].theta_meas_deg, false);
  }
  f.residual_deg = m.residual_swing_deg();
  for (int i = 0; i < 2; ++i) {
    f.rest_error_m = std::max(f.rest_error_m, std::fabs(rig.status(i).position_m -
                                                        predicted[static_cast<std::size_t>(i)]));
    EXPECT_LT(std::fabs(rig.status(i).velocity_m_s), 1e-6);
  }
  return f;
}

TEST(Jog, ShapedStopMidMoveLeavesAFractionOfAnUnshapedRampStopsSwing) {
  const StopFigures shaped = stop_mid_move(ShaperType::ZV);
  const StopFigures ramp = stop_mid_move(ShaperType::Unshaped);
  RecordProperty("residual_shaped_deg", std::to_string(shaped.residual_deg));
  RecordProperty("residual_ramp_deg", std::to_string(ramp.residual_deg));
  RecordProperty("rest_error_mm", std::to_string(shaped.rest_error_m * 1e3));
  RecordProperty("max_speed_m_s", std::to_string(shaped.max_speed));
  RecordProperty("max_accel_m_s2", std::to_string(shaped.max_accel));
  for (const auto* f : {&shaped, &ramp}) {
    EXPECT_FALSE(f->run.completed);
    EXPECT_EQ(f->run.stop_reason, StopReason::OperatorStop);
  }
  EXPECT_GT(ramp.residual_deg, 0.2) << "a plain ramp stop does swing the load";
  EXPECT_LE(shaped.residual_deg, 0.2 * ramp.residual_deg);
  const auto lim = jog_config().drives[0].limits;
  EXPECT_LE(shaped.max_speed, lim.max_speed_m_s);
  EXPECT_LE(shaped.max_accel, lim.max_acceleration_m_s2 * (1 + 1e-9));
  EXPECT_GT(shaped.max_accel, 0.05) << "it did decelerate";
  // Where the snapshot said, within the drives' position resolution and tracking.
  EXPECT_LT(shaped.rest_error_m, 0.002);
}

TEST(Jog, TowardATravelLimitComesToRestBeforeIt) {
  auto cfg = jog_config();
  cfg.drives[0].limits.travel_max_m = 3.0;  // trolley 1 starts at 0, trolley 2 at 6
  CoreRig rig(cfg);
  arm_with_shaper(rig, ShaperType::ZVD);
  double max_x = 0;
  bool held_back = false;
  for (double t = 0; t < 20; t += 0.05) {
    rig.jog(1.0);  // the operator holds the key all along
    rig.run_for(0.05);
    max_x = std::max(max_x, rig.status(0).position_m);
    held_back = held_back || rig.snapshot().jog_at_travel_limit;
  }
  RecordProperty("stopped_short_mm", std::to_string((3.0 - max_x) * 1e3));
  EXPECT_TRUE(held_back);
  // The setpoints stop at the limit; the drive's servo settles onto it within microns.
  EXPECT_LE(rig.snapshot().drives[0].commanded_position_m, 3.0);
  EXPECT_LE(max_x, 3.0 + 1e-4);
  EXPECT_GT(max_x, 2.9) << "it used the room up to the limit";
  EXPECT_EQ(rig.snapshot().state, ControllerState::Jogging) << "the key is still held";
  EXPECT_LT(std::fabs(rig.status(0).velocity_m_s), cfg.standstill_speed_m_s);
  EXPECT_LT(std::fabs(rig.status(1).velocity_m_s), cfg.standstill_speed_m_s);
  EXPECT_NEAR(rig.status(1).position_m - rig.status(0).position_m, 6.0, 1e-3);
  // Away from the limit it jogs again.
  for (double t = 0; t < 1; t += 0.05) {
    rig.jog(-1.0);
    rig.run_for(0.05);
  }
  EXPECT_LT(rig.status(0).velocity_m_s, -0.01);
}

TEST(Jog, ReleaseStopsBothAndReturnsToArmedUnlatched) {
  CoreRig rig(jog_config());
  arm_with_shaper(rig, ShaperType::ZV);
  play(rig, {{0, -0.8}, {3, 0}}, 3.0);                        // the release is the last row played
  EXPECT_EQ(rig.snapshot().state, ControllerState::Jogging);  // decelerating, shaped
  rig.run_until([&] { return rig.snapshot().state == ControllerState::Armed; }, 10);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  EXPECT_FALSE(rig.snapshot().stop_latched);
  ASSERT_EQ(rig.runs.size(), 1u);
  EXPECT_TRUE(rig.runs[0].completed)
      << to_string(rig.runs[0].stop_reason) << ": " << rig.runs[0].stop_message;
  rig.run_for(0.5);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::fabs(rig.status(i).velocity_m_s), 1e-6);
    EXPECT_EQ(rig.status(i).state, State::OperationEnabled);
  }
  EXPECT_LT(rig.status(0).position_m, -0.5) << "it jogged backwards";
  // Armed: a move or another jog may follow.
  EXPECT_TRUE(allowed(rig.snapshot().state, false, Command::Start).ok);
  EXPECT_TRUE(rig.jog(0.5).ok);
}

TEST(Jog, LostHeartbeatIsAShapedStopOfBoth) {
  auto cfg = jog_config();
  CoreRig rig(cfg);
  arm_with_shaper(rig, ShaperType::ZV);
  play(rig, {{0, 1.0}}, 2.0);
  // The input goes silent with the command held.
  rig.run_for(cfg.jog_heartbeat_ms * 1e-3 + 0.05);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Decelerating);
  EXPECT_TRUE(rig.jog(1.0).ok == false) << "a shaped stop is not resumed";
  rig.run_until([&] { return !rig.runs.empty(); }, 10);
  ASSERT_EQ(rig.runs.size(), 1u);
  EXPECT_FALSE(rig.runs[0].completed);
  EXPECT_EQ(rig.runs[0].stop_reason, StopReason::JogTimeout) << rig.runs[0].stop_message;
  EXPECT_NE(rig.runs[0].stop_message.find("jog_heartbeat_ms = 500"), std::string::npos);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  EXPECT_FALSE(rig.snapshot().stop_latched);
  rig.run_for(0.3);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::fabs(rig.status(i).velocity_m_s), 1e-6);
    EXPECT_FALSE(rig.models[static_cast<std::size_t>(i)]->counters().last_quick_stop_t);
  }
}

TEST(Jog, EStopDuringAJogQuickStopsBothAndLatches) {
  CoreRig rig(jog_config());
  arm_with_shaper(rig, ShaperType::ZV);
  play(rig, {{0, 1.0}}, 3.0);
  ASSERT_GT(rig.status(0).velocity_m_s, 0.3);
  const double t_estop = rig.now;
  rig.stop(StopReason::EStop, "E-STOP button");
  for (int i = 0; i < 2; ++i) {
    const auto qs = rig.models[static_cast<std::size_t>(i)]->counters().last_quick_stop_t;
    ASSERT_TRUE(qs);
    EXPECT_LE(*qs - t_estop, 0.005) << "at once, not shaped";
  }
  rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 5);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Stopped);
  EXPECT_TRUE(rig.snapshot().estop_latched);
  ASSERT_EQ(rig.runs.size(), 1u);
  EXPECT_EQ(rig.runs[0].stop_reason, StopReason::EStop);
  EXPECT_FALSE(rig.jog(0.5).ok);
  EXPECT_FALSE(rig.wait(rig.arm()).ok);
}

TEST(Jog, AFaultDuringTheShapedStopEscalatesToAQuickStop) {
  CoreRig rig(jog_config());
  arm_with_shaper(rig, ShaperType::ZVD);
  play(rig, {{0, 1.0}}, 3.0);
  rig.stop(StopReason::OperatorStop, "operator stop");
  EXPECT_EQ(rig.snapshot().state, ControllerState::Decelerating);
  EXPECT_FALSE(rig.models[0]->counters().last_quick_stop_t);
  rig.run_for(0.3);
  rig.stop(StopReason::LinkLost, "injected");
  EXPECT_EQ(rig.snapshot().state, ControllerState::Stopping);
  EXPECT_TRUE(rig.models[0]->counters().last_quick_stop_t);
  EXPECT_TRUE(rig.models[1]->counters().last_quick_stop_t);
}

// The command reaches the setpoints in the very next cycle (latency <= one cycle).
TEST(Jog, CommandReachesTheSetpointWithinOneCycle) {
  auto cfg = jog_config();
  CoreRig rig(cfg);
  arm_with_shaper(rig, ShaperType::ZV);
  rig.run_for(0.2 + 0.4 * cfg.cycle_period_s());  // a command between two cycles
  const std::size_t before = rig.sent.size();
  ASSERT_TRUE(rig.jog(1.0).ok);
  rig.run_for(cfg.cycle_period_s());
  int moving = 0;
  for (std::size_t k = before; k < rig.sent.size(); ++k) {
    if (rig.sent[k].kind == RequestKind::WriteSetpoint && rig.sent[k].velocity_m_s > 0) ++moving;
  }
  EXPECT_EQ(moving, 2) << "both trolleys' setpoints of the first cycle after the command move";
  const auto s = rig.snapshot();
  EXPECT_EQ(s.drives[0].commanded_velocity_m_s, s.drives[1].commanded_velocity_m_s);
  EXPECT_GT(s.drives[0].commanded_velocity_m_s, 0);
}

TEST(Jog, RefusedWhereTheTableSaysAndForANonNumber) {
  CoreRig rig(jog_config());
  rig.bind_crane();
  EXPECT_FALSE(rig.jog(0.5).ok) << "not connected";
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  const auto p = rig.jog(0.5);
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.why, "not armed; arm first");
  const auto a = rig.wait(rig.arm());
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_FALSE(rig.jog(std::nan("")).ok);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  EXPECT_TRUE(rig.jog(0.0).ok);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed) << "a release moves nothing";
  EXPECT_TRUE(rig.runs.empty());
}

}  // namespace
}  // namespace dualcrane::drivers
