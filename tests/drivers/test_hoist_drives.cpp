// SPDX-License-Identifier: GPL-3.0-or-later
// Each crane's hoist as a drive of its own (issue 23): the simulator serves them on units 3 and
// 4 with the crane's ropes following their actual positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <regex>
#include <thread>

#include "core_rig.hpp"
#include "dualcrane/drivers/run_log.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/rope_shaping.hpp"
#include "hoist_rig.hpp"
#include "modbus_probe.hpp"
#include "process.hpp"

namespace dualcrane::drivers {
namespace {

constexpr int kEventuallyMsHoists = 15000;

using cia402::State;
using test::CoreRig;

DrivesConfig hoist_config() {
  return test::hoist_rig_config();
}

// Both ropes from the crane's lengths to `to` [m] at `v` [m/s], `a` [m/s^2], from the start.
HoistSpec hoisting(std::array<double, 2> to, double v, double a) {
  HoistSpec h;
  h.rope_lengths_to = to;
  h.speed = v;
  h.acceleration = a;
  return h;
}

using test::expect_all_four_quick_stopped_and_latched;
using test::quick_stopped;

// Polls `pred` every 20 ms until it holds or `limit_ms` of wall clock pass (a condition, not a
// timing: a slow machine only takes longer).
template <class Pred>
bool eventually(Pred pred, int limit_ms = kEventuallyMsHoists) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(limit_ms);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace

// Arm enables all four and holds the hoists where they stand, their setpoints written every
// cycle beside the trolleys'; the ropes are the hoists' positions through the mapping.
TEST(HoistDrives, ArmEnablesAllFourAndTheHoistsHoldTheRopes) {
  CoreRig rig(hoist_config());
  rig.bind_crane();
  rig.connect_and_arm();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(rig.status(i).state, State::OperationEnabled) << i;
  const auto before = rig.count(RequestKind::WriteSetpoint, 2);
  rig.run_for(0.5);  // 50 cycles of 10 ms
  for (int i = 0; i < 4; ++i)
    EXPECT_GE(rig.count(RequestKind::WriteSetpoint, i) - (i == 2 ? before : 0), 45u) << i;
  const Snapshot s = rig.snapshot();
  ASSERT_EQ(s.hoists.size(), 2u);
  EXPECT_EQ(s.hoists[0].name, "hoist1");
  EXPECT_NEAR(s.hoists[1].commanded_position_m, 2.0, 1e-9);
  ASSERT_TRUE(s.drives[0].rope_length_m && s.drives[1].rope_length_m);
  EXPECT_NEAR(*s.drives[0].rope_length_m, 10.0, 1e-6);
  EXPECT_NEAR(*rig.core->live_state().rope_length_m[1], 10.0, 1e-6);
  EXPECT_NEAR(rig.crane->state(rig.now).l1, 10.0, 1e-6);
}

// Arm needs all four: a hoist taken over at its panel refuses it, naming the hoist, and nothing
// was enabled.
TEST(HoistDrives, ArmNeedsAllFourDrives) {
  CoreRig rig(hoist_config());
  rig.models[3]->set_local_control(true);
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  const auto a = rig.wait(rig.arm());
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find("hoist2"), std::string::npos) << a.message;
  for (int i = 0; i < 4; ++i) EXPECT_NE(rig.status(i).state, State::OperationEnabled) << i;
  // A hoist that never answers holds the arm back until its timeout; then all stand down.
  CoreRig silent(hoist_config());
  ASSERT_TRUE(silent.wait(silent.connect()).ok);
  silent.silent[2] = true;
  const auto b = silent.wait(silent.arm(), 10);
  EXPECT_FALSE(b.ok);
  for (int i = 0; i < 4; ++i) EXPECT_NE(silent.status(i).state, State::OperationEnabled) << i;
}

// A hoist drive's fault during a trolley move stops all four (quick stop) and latches; the run
// names the hoist.
TEST(HoistDrives, AHoistFaultDuringATrolleyMoveStopsAllFourAndLatches) {
  DrivesConfig c = hoist_config();
  c.drive(2).sim.faults.fault_at_s = 1.5;  // from its first enable
  CoreRig rig(c);
  rig.bind_crane();
  rig.connect_and_arm();
  const auto s = rig.run(rig.tandem(3.0, 1.0, 0.5));
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->completed);
  EXPECT_EQ(s->stop_reason, StopReason::DriveFault) << s->stop_message;
  EXPECT_NE(s->stop_message.find("hoist1"), std::string::npos) << s->stop_message;
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 10));
  // The trolleys and the other hoist quick-stopped; the faulted hoist stopped by its fault.
  for (const int i : {0, 1, 3}) EXPECT_TRUE(quick_stopped(rig, i)) << "drive " << i;
  EXPECT_EQ(rig.status(2).state, State::Fault);
  EXPECT_TRUE(rig.snapshot().stop_latched);
  EXPECT_FALSE(rig.wait(rig.arm()).ok);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(rig.status(i).velocity_m_s, 0.0, 1e-3);
}

// Every stop of a move quick-stops the hoists too: an E-STOP at once, the operator's Stop at
// the end of its shaped stop, a hoist's silence (link loss) too.
TEST(HoistDrives, AStopDuringAMoveQuickStopsTheHoistsToo) {
  {
    CoreRig rig(hoist_config());
    rig.bind_crane();
    rig.connect_and_arm();
    rig.start(rig.tandem(3.0, 1.0, 0.5));
    rig.run_for(1.0);
    rig.stop(StopReason::EStop, "test E-STOP");
    const auto qs = rig.cfg.drive(2).drive_profile().word(DriveCommand::QuickStop);
    EXPECT_EQ(rig.count(RequestKind::WriteControl, 2, qs), 1u);
    EXPECT_EQ(rig.count(RequestKind::WriteControl, 3, qs), 1u);
    ASSERT_TRUE(
        rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 10));
    expect_all_four_quick_stopped_and_latched(rig);
  }
  {
    CoreRig rig(hoist_config());
    rig.bind_crane();
    rig.connect_and_arm();
    rig.start(rig.tandem(3.0, 1.0, 0.5));
    rig.run_for(1.0);
    rig.stop();  // the operator's: shaped, then a latched quick stop of all four at rest
    ASSERT_TRUE(
        rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 20));
    expect_all_four_quick_stopped_and_latched(rig);
  }
  {
    CoreRig rig(hoist_config());
    rig.bind_crane();
    rig.connect_and_arm();
    rig.start(rig.tandem(3.0, 1.0, 0.5));
    rig.run_for(1.0);
    rig.silent[3] = true;
    ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 10));
    EXPECT_EQ(rig.runs.back().stop_reason, StopReason::ReplyTimeout)
        << rig.runs.back().stop_message;
    EXPECT_NE(rig.runs.back().stop_message.find("hoist2"), std::string::npos);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(quick_stopped(rig, i)) << "drive " << i;
  }
}

// A fault reset confirms all four; the hoists' ropes are logged as the cranes' (l1/l2_meas_m).
TEST(HoistDrives, AResetConfirmsAllFourAndTheLogHasTheHoistsRopes) {
  CoreRig rig(hoist_config());
  rig.bind_crane();
  rig.connect_and_arm();
  const auto s = rig.run(rig.tandem(0.5, 0.5, 0.5));
  ASSERT_TRUE(s && s->completed) << (s ? s->stop_message : "no outcome");
  ASSERT_FALSE(rig.rows.empty());
  ASSERT_TRUE(rig.rows.back().rope_length_m[0]);
  EXPECT_NEAR(*rig.rows.back().rope_length_m[0], 10.0, 1e-3);
  rig.stop(StopReason::EStop, "test");
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 10));
  const auto reset = rig.wait(rig.fault_reset());
  EXPECT_TRUE(reset.ok) << reset.message;
  EXPECT_GE(rig.count(RequestKind::WriteControl, 3,
                      rig.cfg.drive(3).drive_profile().word(DriveCommand::FaultReset)),
            1u);
  EXPECT_TRUE(rig.wait(rig.arm()).ok);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(rig.status(i).state, State::OperationEnabled) << i;
}

// A move that hoists (the case's move.hoist) on hoist drives: each cycle writes both trolleys'
// and both hoists' setpoints, the hoists' following each rope's profile through the mapping,
// and the ropes end at their targets.
TEST(HoistDrives, APlannedMoveWithHoistingStreamsAllFourAndTheRopesEndAtTheirTargets) {
  CoreRig rig(hoist_config());
  rig.bind_crane();
  rig.connect_and_arm();
  MotionPlan plan = rig.tandem(3.0, 1.0, 0.5);
  HoistSpec h = hoisting({9.0, 8.5}, 0.3, 0.3);
  h.start = 0.5;
  plan.hoist = h;
  const CheckedPlan checked = admit(rig.cfg, plan);
  ASSERT_TRUE(checked.ok()) << checked.violations().front().message;
  const RopeSchedule ropes = *plan.hoist_ropes();
  ASSERT_GT(ropes.end(), 1.0);
  const std::size_t sent_before = rig.sent.size();
  const auto s = rig.run(plan);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->completed) << s->stop_message;
  EXPECT_GE(s->duration_s, ropes.end());
  // Per cycle of the move, one setpoint to each of the four (the cycle's writes in order).
  std::array<std::vector<double>, 4> x;
  for (std::size_t k = sent_before; k < rig.sent.size(); ++k) {
    const DriveRequest& q = rig.sent[k];
    if (q.kind == RequestKind::WriteSetpoint)
      x[static_cast<std::size_t>(q.drive)].push_back(q.position_m);
  }
  const double cycles = s->duration_s / rig.cfg.cycle_period_s();
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_GE(static_cast<double>(x[i].size()), cycles - 2) << "drive " << i;
    EXPECT_EQ(x[i].size(), x[0].size()) << "drive " << i;
  }
  // Hoist 1: rope 10 -> 9 m is position 2 -> 3 m (rope = 12 - position); hoist 2 to 3.5 m.
  EXPECT_NEAR(x[2].front(), 2.0, 1e-9);
  EXPECT_NEAR(x[2].back(), 3.0, 1e-9);
  EXPECT_NEAR(x[3].back(), 3.5, 1e-9);
  const Snapshot snap = rig.snapshot();
  ASSERT_TRUE(snap.drives[0].rope_length_m && snap.drives[1].rope_length_m);
  EXPECT_NEAR(*snap.drives[0].rope_length_m, 9.0, 5e-3);
  EXPECT_NEAR(*snap.drives[1].rope_length_m, 8.5, 5e-3);
  EXPECT_NEAR(rig.crane->state(rig.now).l1, 9.0, 5e-3);
  EXPECT_NEAR(rig.crane->state(rig.now).l2, 8.5, 5e-3);
  // Armed again, the hoists hold the new ropes.
  EXPECT_EQ(snap.state, ControllerState::Armed);
  rig.run_for(0.5);
  EXPECT_NEAR(rig.snapshot().hoists[0].commanded_position_m, 3.0, 1e-9);
}

// The swing the payload keeps after everything stopped: half theta1's peak-to-peak over two
// periods of the final ropes, sampled every cycle [deg].
double residual_swing_deg(CoreRig& rig, double period_s) {
  double lo = 1e9, hi = -1e9;
  const double end = rig.now + 2 * period_s;
  while (rig.now < end) {
    rig.run_for(rig.cfg.cycle_period_s());
    const double th = rig.crane->state(rig.now).theta1 * 180 / M_PI;
    lo = std::min(lo, th);
    hi = std::max(hi, th);
  }
  return 0.5 * (hi - lo);
}

// Unequal hoisting swings the load by itself. The plan made as the case is simulated
// (plan_hoisting_move: the trolleys' ZVD following the ropes, each hoist's reference shaped too)
// carries its rope profiles, and the hoist drives follow those, not the plain trapezoids: the
// hoists' setpoints are the shaped profiles, and the simulated crane hanging from the drives
// keeps a fraction of the swing the plain profiles leave.
TEST(HoistDrives, UnequalHoistingStreamsTheShapedRopeProfilesAndLeavesLessSwing) {
  HoistSpec h = hoisting({9.0, 8.0}, 0.4, 0.4);
  const auto run = [&](bool shaped_ropes, std::vector<double>* hoist2_x, double* a0) {
    CoreRig rig(hoist_config());
    rig.bind_crane();
    rig.connect_and_arm();
    MotionPlan plan = rig.tandem(3.0, 1.0, 0.5);
    const CraneParams crane = *plan.crane;
    const double period = compute_periods(crane).linearized_s;
    const Shaper zvd = design_shaper(ShaperType::ZVD, period);
    const HoistingMove mv =
        plan_hoisting_move(crane, crane, test::trapezoid(3.0, 1.0, 0.5), zvd, period, h,
                           RopeScheduleMode::Phase, PeriodModel::Linearized, SimOptions{});
    EXPECT_TRUE(mv.ropes.unequal());
    if (a0) *a0 = mv.shaper.impulses.front().amplitude;
    plan.displacement = {mv.trolleys, mv.trolleys};
    plan.hoist = h;
    if (shaped_ropes) plan.ropes = mv.ropes;
    const CheckedPlan checked = admit(rig.cfg, plan);
    EXPECT_TRUE(checked.ok()) << checked.violations().front().message;
    const std::size_t sent_before = rig.sent.size();
    const auto s = rig.run(plan, 60);
    EXPECT_TRUE(s && s->completed);
    for (std::size_t k = sent_before; k < rig.sent.size() && hoist2_x; ++k)
      if (rig.sent[k].kind == RequestKind::WriteSetpoint && rig.sent[k].drive == 3)
        hoist2_x->push_back(rig.sent[k].position_m);
    CraneParams end = crane;
    set_rope_lengths(end, 9.0, 8.0);
    return residual_swing_deg(rig, compute_periods(end).linearized_s);
  };
  std::vector<double> x;
  double first_amplitude = 0;
  const double shaped = run(true, &x, &first_amplitude);
  const double plain = run(false, nullptr, nullptr);
  // The shaped rope 2 (10 -> 8 m, hoist position 2 -> 4 m; rope 1 10 -> 9 m) starts with the
  // shaper's first impulse alone: until the second (half a period, about 2 s, later) it is the
  // trapezoid scaled by that impulse's amplitude, so its first 0.5 s lift A0 * a t^2 / 2.
  ASSERT_GT(first_amplitude, 0.1);
  ASSERT_LT(first_amplitude, 0.9);
  const double dt = hoist_config().cycle_period_s();
  const auto at = [&](double t) { return x.at(static_cast<std::size_t>(t / dt)) - 2.0; };
  EXPECT_NEAR(at(0.5), first_amplitude * 0.5 * 0.4 * 0.25, 2e-3);
  EXPECT_NEAR(x.back(), 4.0, 1e-9);
  EXPECT_GT(plain, 0.3) << "unequal hoisting swings the load by itself";
  EXPECT_LT(shaped, plain / 20) << "shaped " << shaped << " deg, plain " << plain << " deg";
}

// Hoisting both ropes 10 -> 6 m at D = 6 m moves where the ropes hang at rest from 11.5 to
// 19.5 deg, and swings the load very little by itself. The swing supervision (3 deg here)
// measures from the rest angle of the measured ropes, so the lift completes; the run's peak
// swing is about that moving rest angle, and its residual is fitted at the 6 m ropes' period.
TEST(HoistDrives, TheSwingLimitAndThePeakSwingFollowTheRestAngleWhileHoisting) {
  DrivesConfig c = hoist_config();
  for (auto& d : c.drives) d.sensor = SwingSensor{};
  c.swing_limit_deg = 3.0;
  CoreRig rig(c);
  rig.bind_crane();
  rig.connect_and_arm();
  MotionPlan plan = rig.tandem();
  plan.displacement = {make_stationary(), make_stationary()};  // the hoists alone move
  HoistSpec h = hoisting({6.0, 6.0}, 0.4, 0.4);
  plan.hoist = h;
  plan.hold_s = 6.0;
  const auto s = rig.run(plan, 60);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->completed) << s->stop_message;
  const double rest10 = std::asin(4.0 / 20.0) * 180 / M_PI,
               rest6 = std::asin(4.0 / 12.0) * 180 / M_PI;
  ASSERT_GT(rest6 - rest10, 7.9);
  EXPECT_NEAR(rig.crane->state(rig.now).theta1 * 180 / M_PI, rest6, 0.5);
  ASSERT_TRUE(s->measured && s->measured->peak_swing_deg);
  EXPECT_LT(*s->measured->peak_swing_deg, 1.0);
  ASSERT_TRUE(s->measured->residual_swing_deg);
  CraneParams end = *plan.crane;
  set_rope_lengths(end, 6.0, 6.0);
  EXPECT_NEAR(s->measured->fitted_period_s, compute_periods(end).linearized_s, 0.1);
  EXPECT_LT(*s->measured->residual_swing_deg, 1.0);
}

// Unequal ropes split the payload unequally: hoisting crane 2's rope 10 -> 7 m moves load onto
// one crane. A rating between that crane's static load on the start ropes and on the end ropes
// passes the plan on fixed ropes and refuses it once the check follows the hoisting.
TEST(HoistDrives, TheHookLoadCheckFollowsTheRopesAsTheyHoist) {
  CoreRig rig(hoist_config());
  rig.bind_crane();
  MotionPlan plan = rig.tandem(1.0, 0.5, 0.5);
  const auto still = make_stationary();
  const auto static_loads = [&](double l2) {
    CraneParams c = *plan.crane;
    set_rope_lengths(c, 10.0, l2);
    const HookLoadSeries s = predict_hook_loads(c, *still, *still, 1.0);
    return std::array<double, 2>{s.load[0].back(), s.load[1].back()};
  };
  const auto before = static_loads(10.0), after = static_loads(7.0);
  const std::size_t k = after[0] > before[0] ? 0 : 1;  // the crane that takes more
  ASSERT_GT(after[k], before[k] * 1.02);
  CraneRating r;
  r.rated_loads = {1e6, 1e6};
  (*r.rated_loads)[k] = 0.5 * (before[k] + after[k]) / r.tandem_derating;
  plan.crane->rating = r;
  EXPECT_TRUE(check_plan(rig.cfg, plan).empty()) << check_plan(rig.cfg, plan).front().message;
  HoistSpec h = hoisting({10.0, 7.0}, 0.2, 0.2);
  plan.hoist = h;
  const auto v = check_plan(rig.cfg, plan);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.front().kind, ViolationKind::HookLoad) << v.front().message;
  EXPECT_EQ(v.front().drive, static_cast<int>(k));
  EXPECT_GT(v.front().value, 0.5 * (before[k] + after[k]));
}

// Rope profiles planned for other ropes than the plan's crane has (or to other targets than
// its move.hoist) are refused: the hoists would jump to their first setpoint.
TEST(HoistDrives, RopeProfilesThatAreNotThePlansHoistingAreRefused) {
  CoreRig rig(hoist_config());
  rig.bind_crane();
  MotionPlan plan = rig.tandem(3.0, 1.0, 0.5);
  HoistSpec h;
  h.rope_lengths_to = {9.0, 9.0};
  plan.hoist = h;
  CraneParams other = *plan.crane;
  set_rope_lengths(other, 8.0, 8.0);
  plan.ropes = RopeSchedule::make(other, h);
  auto v = check_plan(rig.cfg, plan);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::Hoisting);
  EXPECT_NE(v[0].message.find("crane's ropes are 10 m, 10 m"), std::string::npos) << v[0].message;
  HoistSpec elsewhere = h;
  elsewhere.rope_lengths_to = {9.0, 8.5};
  plan.ropes = RopeSchedule::make(*plan.crane, elsewhere);
  EXPECT_FALSE(check_plan(rig.cfg, plan).empty());
  plan.ropes = RopeSchedule::make(*plan.crane, h);
  EXPECT_TRUE(check_plan(rig.cfg, plan).empty());
}

// A hoist that is a converter (speed reference) filters its rope's profile through its own ramp
// as a trolley's converter does: a rope acceleration beyond reference speed / ramp time is
// refused at that hoist's speed.ramp_time_s.
TEST(HoistDrives, AConverterHoistsRampHoldsTheRopesAcceleration) {
  DrivesConfig c = hoist_config();
  HoistDrive& h2 = (*c.hoists)[1];
  h2.drive.speed.reference_speed_m_s = 1.0;
  h2.drive.use_profile(ProfileId::AbbDrives);
  h2.drive.speed.ramp_time_s = 5.0;  // 0.2 m/s^2 at most
  if (!h2.drive.registers.actual_position) h2.drive.position_sensor = PositionSensor{};
  CoreRig rig(c);
  rig.bind_crane();
  MotionPlan plan = rig.tandem(3.0, 1.0, 0.5);
  plan.hoist = hoisting({9.0, 9.0}, 0.3, 0.4);
  const auto v = check_plan(rig.cfg, plan);
  ASSERT_EQ(v.size(), 1u) << v.front().message;
  EXPECT_EQ(v[0].field, rig.cfg.path(3) + ".speed.ramp_time_s");
  EXPECT_EQ(v[0].drive, 3);
  EXPECT_NEAR(std::fabs(v[0].value), 0.4, 1e-9);
  EXPECT_NEAR(v[0].limit, 0.2, 1e-12);
  plan.hoist = hoisting({9.0, 9.0}, 0.3, 0.2);
  EXPECT_TRUE(check_plan(rig.cfg, plan).empty());
}

// A hoist profile beyond its hoist drive's speed limit, or its rope beyond the drive's travel,
// is refused before anything moves, naming the drive's limits; without hoist drives a plan that
// hoists is refused as before (ViolationKind::Hoisting).
TEST(HoistDrives, AHoistProfileBeyondItsLimitsIsRefusedBeforeAnythingMoves) {
  CoreRig rig(hoist_config());
  rig.bind_crane();
  rig.connect_and_arm();
  MotionPlan plan = rig.tandem(3.0, 1.0, 0.5);
  HoistSpec h;
  h.rope_lengths_to = {6.0, 0.5};  // hoist 2's rope below its travel_min_m = 1 m
  h.speed = 0.8;                   // over both hoists' max_speed_m_s = 0.5
  h.acceleration = 0.4;
  plan.hoist = h;
  const auto v = check_plan(rig.cfg, plan);
  const auto has = [&](const std::string& field, ViolationKind kind, int drive) {
    return std::any_of(v.begin(), v.end(), [&](const Violation& x) {
      return x.field == field && x.kind == kind && x.drive == drive;
    });
  };
  EXPECT_TRUE(has("drives[2].limits.max_speed_m_s", ViolationKind::Speed, 2));
  EXPECT_TRUE(has("drives[3].limits.max_speed_m_s", ViolationKind::Speed, 3));
  EXPECT_TRUE(has("drives[3].limits.travel_min_m", ViolationKind::Travel, 3));
  EXPECT_FALSE(has("drives[2].limits.travel_min_m", ViolationKind::Travel, 2));
  for (const Violation& x : v) {
    if (x.drive == 2) {
      EXPECT_NE(x.message.find("hoist1"), std::string::npos) << x.message;
    }
  }
  const auto before = rig.count(RequestKind::WriteSetpoint, 2);
  const auto s = rig.run(plan, 5);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->completed);
  EXPECT_FALSE(s->violations.empty());
  rig.run_for(1.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(rig.status(i).position_m, rig.cfg.drive(i).sim.initial_position_m, 1e-9) << i;
    EXPECT_EQ(rig.status(i).state, State::OperationEnabled) << i;
  }
  EXPECT_GT(rig.count(RequestKind::WriteSetpoint, 2), before);  // holding, as armed
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  // Within the limits it is admitted; with no hoist drives, never.
  h.rope_lengths_to = {9.0, 9.0};
  h.speed = 0.4;
  plan.hoist = h;
  EXPECT_TRUE(check_plan(rig.cfg, plan).empty());
  const auto none = check_plan(test::sim_config(), plan);
  ASSERT_FALSE(none.empty());
  EXPECT_EQ(none.back().kind, ViolationKind::Hoisting);
}

// The operator's Stop during a hoisting move: the trolleys' shaped stop, the hoists brought to
// rest within their acceleration limit meanwhile, then the quick stop of all four, latched.
TEST(HoistDrives, AStopDuringHoistingBringsTheHoistsToRestThenQuickStopsAllFour) {
  CoreRig rig(hoist_config());
  rig.bind_crane();
  rig.connect_and_arm();
  MotionPlan plan = rig.tandem(3.0, 1.0, 0.5);
  HoistSpec h = hoisting({8.0, 8.0}, 0.4, 0.4);
  plan.hoist = h;
  rig.start(plan);
  rig.run_for(2.0);  // the ropes at 0.4 m/s
  EXPECT_GT(std::fabs(rig.status(2).velocity_m_s), 0.3);
  rig.stop();
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 20));
  expect_all_four_quick_stopped_and_latched(rig);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(rig.status(i).velocity_m_s, 0.0, 1e-3) << i;
  ASSERT_FALSE(rig.runs.empty());
  EXPECT_EQ(rig.runs.back().stop_reason, StopReason::OperatorStop);
}

// A client that enables unit 3 (crane 1's hoist) and moves it 1 m changes the rope length the
// trolleys' units report at register 22, through the mapping (rope = -position + 12).
TEST(HoistDrives, DrivesimsHoistUnitsMoveTheSimulatedCranesRopes) {
#ifndef DUALCRANE_DRIVESIM
  GTEST_SKIP() << "dualcrane-drivesim is not built";
#else
  test::Child sim({DUALCRANE_DRIVESIM, "--listen", "127.0.0.1:0", "--hoists", "--hoist-direction",
                   "-1", "--hoist-offset", "12", "--hoist-max-speed", "0.5"});
  ASSERT_TRUE(sim.started());
  ASSERT_TRUE(sim.wait_for_err("hoists 3 and 4", kEventuallyMsHoists)) << sim.err();
  const std::string err = sim.err();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("Modbus TCP on 127\\.0\\.0\\.1:(\\d+)")));
  test::ModbusProbe probe(std::stoi(m[1]));
  ASSERT_TRUE(probe.ok());
  // The paper's 10 m ropes: both hoists stand at 12 - 10 = 2 m.
  for (const std::uint8_t unit : {std::uint8_t{3}, std::uint8_t{4}}) {
    const auto d = probe.read(unit);
    ASSERT_TRUE(d.ok) << "unit " << int(unit);
    EXPECT_NEAR(d.x_m, 2.0, 1e-6);
  }
  ASSERT_TRUE(eventually([&] {
    const auto l = probe.read_s32(1, 22);
    return l && std::fabs(*l - 10.0) < 1e-6;
  })) << sim.err();
  // Enable (the drive holds where it stands), then target 3 m (3,000,000 um = 0x002D'C6C0, the
  // low word first: 2 m is 0x001E'8480): rope 1 goes to 9 m, rope 2 stays.
  for (const int cw : {0x06, 0x07, 0x0F})
    ASSERT_EQ(probe.write_register(3, 0, static_cast<std::uint16_t>(cw)), 0);
  ASSERT_TRUE(eventually([&] { return probe.read(3).operation_enabled(); })) << sim.err();
  ASSERT_EQ(probe.write_register(3, 3, 0xC6C0), 0);
  ASSERT_EQ(probe.write_register(3, 2, 0x002D), 0);
  ASSERT_TRUE(eventually([&] {
    const auto l = probe.read_s32(1, 22);
    return l && std::fabs(*l - 9.0) < 1e-3;
  })) << "rope 1 reads "
      << probe.read_s32(1, 22).value_or(NAN) << "\n"
      << sim.err();
  EXPECT_NEAR(probe.read(3).x_m, 3.0, 1e-3);
  EXPECT_NEAR(probe.read_s32(2, 22).value_or(NAN), 10.0, 1e-6);
  // The unequal ropes tilt the payload (registers 14-15, theta3, urad).
  EXPECT_GT(std::fabs(probe.read_s32(1, 14).value_or(0)), 1e-3);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.finish(kEventuallyMsHoists).exit_code, 0);
#endif
}

// --hoists and --hoist-to (hoists someone else runs) are one rope twice.
TEST(HoistDrives, DrivesimRefusesHoistDrivesBesideHoistsSomeoneElseRuns) {
#ifndef DUALCRANE_DRIVESIM
  GTEST_SKIP() << "dualcrane-drivesim is not built";
#else
  const auto r = test::run_process(
      {DUALCRANE_DRIVESIM, "--listen", "127.0.0.1:0", "--hoists", "--hoist-to", "8", "9"},
      kEventuallyMsHoists);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("two answers to one rope"), std::string::npos) << r.err;
#endif
}

}  // namespace dualcrane::drivers
