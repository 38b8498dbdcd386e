// SPDX-License-Identifier: GPL-3.0-or-later
// The controller's stepped core in simulated time: the operator-safety behaviour (latches,
// cancellation, foreign masters, log failures, late cycles) proven without a clock.
#include <gtest/gtest.h>

#include "core_rig.hpp"

namespace dualcrane::drivers {
namespace {

using cia402::State;
using test::CoreRig;

void expect_both_quick_stopped(const CoreRig& rig) {
  for (int i = 0; i < 2; ++i) {
    const auto s = rig.status(i);
    EXPECT_NE(s.state, State::OperationEnabled) << "drive " << i;
    EXPECT_NEAR(s.velocity_m_s, 0.0, 1e-6) << "drive " << i;
    EXPECT_TRUE(rig.models[static_cast<std::size_t>(i)]->counters().last_quick_stop_t)
        << "drive " << i << " never got a quick stop";
  }
}

TEST(ControllerCore, CompletesATandemMoveAndHoldsArmed) {
  CoreRig rig(test::sim_config());
  rig.connect_and_arm();
  const auto s = rig.run(rig.tandem());
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->completed) << s->stop_message;
  EXPECT_NEAR(rig.status(0).position_m, 0.3, 0.005);
  EXPECT_NEAR(rig.status(1).position_m, 6.3, 0.005);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  EXPECT_LT(s->max_spacing_error_m, 0.01);
}

// Item 9: nothing is compared with a commanded position of 0 before arming.
TEST(ControllerCore, NoTrackingOrSpacingErrorBeforeArming) {
  CoreRig rig(test::sim_config());
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  rig.run_for(0.1);
  auto snap = rig.snapshot();
  EXPECT_FALSE(snap.tracking_valid);
  EXPECT_EQ(snap.spacing_error_m, 0.0);
  EXPECT_EQ(snap.drives[1].tracking_error_m, 0.0);
  EXPECT_EQ(snap.not_ready_to_arm, "");
  ASSERT_TRUE(rig.wait(rig.arm()).ok);
  snap = rig.snapshot();
  EXPECT_TRUE(snap.tracking_valid);
  EXPECT_LT(std::fabs(snap.spacing_error_m), 1e-4);
  const auto s = rig.run(rig.tandem());
  ASSERT_TRUE(s && s->completed);
  ASSERT_FALSE(rig.rows.empty());
  EXPECT_LT(std::fabs(rig.rows.front().spacing_error_m), 0.005) << "first row";
}

// The safety tests that run on every drive profile (servo and converters alike).
class EveryProfile : public ::testing::TestWithParam<ProfileId> {};
INSTANTIATE_TEST_SUITE_P(ControllerCore, EveryProfile, ::testing::ValuesIn(test::kAllProfiles),
                         test::profile_name);

// Item 1: the latch lives in the controller and survives disconnect/connect.
TEST_P(EveryProfile, EStopLatchSurvivesDisconnectAndConnect) {
  CoreRig rig(test::with_profile(test::sim_config(), GetParam()));
  rig.connect_and_arm();
  rig.start(rig.tandem(1.0));
  rig.run_for(0.5);
  const double x_stop = rig.status(0).position_m;
  rig.stop(StopReason::EStop, "E-STOP button");
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 3));
  expect_both_quick_stopped(rig);
  EXPECT_FALSE(rig.snapshot().tracking_valid) << "stopped: no setpoint to track";
  ASSERT_TRUE(rig.wait(rig.disconnect()).ok);
  EXPECT_TRUE(rig.snapshot().stop_latched);
  EXPECT_TRUE(rig.snapshot().estop_latched);
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Stopped);
  const auto a = rig.wait(rig.arm());
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find("latched by estop"), std::string::npos) << a.message;
  EXPECT_FALSE(allowed(rig.snapshot().state, rig.snapshot().stop_latched, Command::Arm).ok);
  // Nothing jumped back: the trolleys stand where the stop left them.
  EXPECT_NEAR(rig.status(0).position_m, x_stop, 0.2);
  EXPECT_GT(rig.status(0).position_m, 0.05);
  // Only a reset confirmed by both drives clears it.
  ASSERT_TRUE(rig.wait(rig.fault_reset()).ok);
  EXPECT_FALSE(rig.snapshot().stop_latched);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Connected);
  EXPECT_TRUE(rig.wait(rig.arm()).ok);
}

TEST(ControllerCore, EStopWithNothingConnectedLatchesForTheNextConnect) {
  CoreRig rig(test::sim_config());
  rig.stop(StopReason::EStop, "E-STOP button");
  EXPECT_TRUE(rig.has_event("nothing connected"));
  EXPECT_TRUE(rig.snapshot().estop_latched);
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Stopped);
  EXPECT_FALSE(rig.wait(rig.arm()).ok);
}

// A restarted console (a new core) finds the drives still in quick stop active: latched.
TEST(ControllerCore, ARestartedConsoleFindsTheStopLatchedInTheDrives) {
  CoreRig rig(test::sim_config());
  rig.connect_and_arm();
  rig.start(rig.tandem(1.0));
  rig.run_for(0.4);
  rig.stop(StopReason::EStop, "E-STOP");
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 3));
  rig.restart_core();
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().stop_latched; }, 1));
  EXPECT_EQ(rig.snapshot().state, ControllerState::Stopped);
  EXPECT_NE(rig.snapshot().stop_message.find("Quick stop active"), std::string::npos)
      << rig.snapshot().stop_message;
  const auto a = rig.wait(rig.arm());
  EXPECT_FALSE(a.ok) << "armed drives an earlier session stopped";
  EXPECT_TRUE(rig.wait(rig.fault_reset()).ok);
  EXPECT_TRUE(rig.wait(rig.arm()).ok);
}

TEST(ControllerCore, FaultResetNeedsBothDrivesToConfirm) {
  auto cfg = test::sim_config();
  CoreRig rig(cfg);
  rig.connect_and_arm();
  rig.models[1]->inject_fault(rig.now, 0x2310);
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 3));
  EXPECT_EQ(rig.snapshot().stop_reason, StopReason::DriveFault);
  // One drive silent: the reset is refused, the latch holds.
  rig.silent[0] = true;
  rig.run_for(0.2);
  const auto r = rig.wait(rig.fault_reset());
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(rig.snapshot().stop_latched);
  rig.silent[0] = false;
  rig.run_for(0.1);
  // A fault that comes straight back: not confirmed, still latched.
  rig.on_request = [&](const DriveRequest& q) {
    if (q.drive == 1 && q.kind == RequestKind::WriteControl)
      rig.models[1]->inject_fault(rig.now, 0x2310);
  };
  const auto r2 = rig.wait(rig.fault_reset(), 10);
  EXPECT_FALSE(r2.ok);
  EXPECT_NE(r2.message.find("0x2310"), std::string::npos) << r2.message;
  EXPECT_TRUE(rig.snapshot().stop_latched);
  rig.on_request = nullptr;
  const auto r3 = rig.wait(rig.fault_reset());
  EXPECT_TRUE(r3.ok) << r3.message;
  EXPECT_FALSE(rig.snapshot().stop_latched);
}

// Item 4: a stop during arming sends no further enable step, and nothing moves.
TEST(ControllerCore, StopWhileArmingSendsNoFurtherEnableStep) {
  for (int steps = 0; steps < 4; ++steps) {
    CoreRig rig(test::sim_config());
    ASSERT_TRUE(rig.wait(rig.connect()).ok);
    rig.run_for(0.05);
    const auto a = rig.arm();
    for (int k = 0; k < steps; ++k) rig.run_for(rig.cfg.cycle_period_s());
    const auto enables_before = rig.count(RequestKind::WriteControl, 0, cia402::kEnableOperation);
    const auto setpoints_before = rig.count(RequestKind::WriteSetpoint, 0);
    rig.stop(StopReason::OperatorStop, "SIGINT");
    rig.run_for(1.0);
    const auto r = rig.result(a);
    ASSERT_TRUE(r) << "arm has no outcome after " << steps << " steps";
    EXPECT_FALSE(r->ok) << steps;
    EXPECT_EQ(rig.count(RequestKind::WriteControl, 0, cia402::kEnableOperation), enables_before);
    EXPECT_EQ(rig.count(RequestKind::WriteSetpoint, 0), setpoints_before);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NE(rig.status(i).state, State::OperationEnabled) << "steps " << steps;
      EXPECT_NEAR(rig.status(i).position_m,
                  rig.cfg.drives[static_cast<std::size_t>(i)].sim.initial_position_m, 1e-4);
    }
    EXPECT_EQ(rig.snapshot().state, ControllerState::Stopped);
    EXPECT_FALSE(rig.runs.size());
  }
}

TEST(ControllerCore, StopWhileConnectingCancelsAtOnce) {
  CoreRig rig(test::sim_config());
  rig.connect_delay = {30.0, 30.0};  // a TCP connect that would hang for its timeout
  const auto c = rig.connect();
  rig.run_for(0.05);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Connecting);
  rig.stop(StopReason::OperatorStop, "SIGINT");
  const auto r = rig.result(c);
  ASSERT_TRUE(r) << "connect still pending after the stop";
  EXPECT_FALSE(r->ok);
  EXPECT_NE(r->message.find("cancelled"), std::string::npos) << r->message;
  EXPECT_EQ(rig.snapshot().state, ControllerState::Disconnected);
  // The late connect completions belong to closed links and change nothing.
  rig.run_for(31);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Disconnected);
}

// Item 5: a run log that cannot be written stops both.
TEST(ControllerCore, LogWriteFailureStopsBoth) {
  CoreRig rig(test::sim_config());
  rig.connect_and_arm();
  rig.log_fail_after_rows = 20;
  const auto s = rig.run(rig.tandem(1.0));
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->completed);
  EXPECT_EQ(s->stop_reason, StopReason::LogFailed);
  EXPECT_STREQ(to_string(s->stop_reason), "log_failed");
  expect_both_quick_stopped(rig);
}

// A move stopped before its first cycle has not begun: it lasted no time, however long ago the
// previous run (or the core) started.
TEST(ControllerCore, AMoveStoppedBeforeItsFirstCycleLastsNoTime) {
  CoreRig rig(test::sim_config());
  rig.connect_and_arm();
  rig.run_for(5.0);
  // Replies slower than a cycle: the stop waits for standstill over a few cycles.
  rig.latency = 3 * rig.cfg.cycle_period_s();
  rig.start(rig.tandem());
  rig.stop(StopReason::EStop, "at once");
  ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 5.0));
  EXPECT_FALSE(rig.runs.back().completed);
  EXPECT_EQ(rig.runs.back().stop_reason, StopReason::EStop);
  EXPECT_EQ(rig.runs.back().duration_s, 0.0);
  ASSERT_FALSE(rig.rows.empty());
  EXPECT_EQ(rig.rows.back().t_s, 0.0);
}

// Item 8: another master.
TEST(ControllerCore, RefusesToArmADriveEnabledBySomeoneElse) {
  CoreRig rig(test::sim_config());
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  for (auto cw : {cia402::kShutdown, cia402::kSwitchOn, cia402::kEnableOperation}) {
    rig.models[1]->write_control(rig.now, cw);
  }
  rig.run_for(0.1);
  EXPECT_NE(rig.snapshot().not_ready_to_arm.find("another master"), std::string::npos)
      << rig.snapshot().not_ready_to_arm;
  const auto a = rig.wait(rig.arm());
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find("another master"), std::string::npos) << a.message;
  EXPECT_EQ(rig.count(RequestKind::WriteControl, 0), 0u) << "nothing may be sent to either";
}

TEST(ControllerCore, ForeignSetpointsStopBoth) {
  CoreRig rig(test::sim_config());
  rig.connect_and_arm();
  rig.start(rig.tandem(1.0));
  rig.run_for(0.3);
  // A second master writes its own hold position between our cycles.
  const double foreign = rig.status(0).position_m;
  rig.on_request = [&](const DriveRequest& q) {
    if (q.drive == 0 && q.kind == RequestKind::WriteSetpoint) {
      rig.models[0]->write_setpoint(rig.now + 1e-4, foreign, 0.0);
    }
  };
  ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 5));
  EXPECT_EQ(rig.runs.back().stop_reason, StopReason::ForeignMaster) << rig.runs.back().stop_message;
  expect_both_quick_stopped(rig);
}

TEST(ControllerCore, ArmsOnlyAtStandstill) {
  CoreRig rig(test::sim_config());
  ASSERT_TRUE(rig.wait(rig.connect()).ok);
  // Someone else drives trolley 1, then disables it: it coasts down on its quick-stop ramp.
  auto& m = *rig.models[0];
  for (auto cw : {cia402::kShutdown, cia402::kSwitchOn, cia402::kEnableOperation}) {
    m.write_control(rig.now, cw);
  }
  m.write_setpoint(rig.now, 5.0, 1.0);
  rig.run_for(0.6);
  m.write_control(rig.now, cia402::kShutdown);
  rig.run_for(0.05);
  ASSERT_GT(std::fabs(rig.status(0).velocity_m_s), 0.01);
  const auto a = rig.wait(rig.arm());
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find("moving"), std::string::npos) << a.message;
  EXPECT_EQ(rig.count(RequestKind::WriteControl, 0), 0u);
  rig.run_for(2.0);
  EXPECT_TRUE(rig.wait(rig.arm()).ok) << "at standstill it arms";
}

TEST(ControllerCore, DisarmDisablesBothWithoutAQuickStop) {
  CoreRig rig(test::sim_config());
  rig.connect_and_arm();
  const auto d = rig.wait(rig.disarm());
  EXPECT_TRUE(d.ok) << d.message;
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(rig.status(i).state, State::ReadyToSwitchOn);
    EXPECT_FALSE(rig.models[static_cast<std::size_t>(i)]->counters().last_quick_stop_t);
  }
  EXPECT_EQ(rig.snapshot().state, ControllerState::Connected);
  EXPECT_FALSE(rig.snapshot().stop_latched);
  EXPECT_TRUE(rig.wait(rig.arm()).ok) << "a disarm needs no reset";
}

TEST_P(EveryProfile, EveryStopReasonStopsBothAndLatches) {
  struct Case {
    const char* name;
    std::function<void(CoreRig&)> cause;
    StopReason expected;
    std::function<void(DrivesConfig&)> setup = {};
  };
  const std::vector<Case> cases = {
      {"operator", [](CoreRig& r) { r.stop(StopReason::OperatorStop, "Stop"); },
       StopReason::OperatorStop},
      {"estop", [](CoreRig& r) { r.stop(StopReason::EStop, "E-STOP"); }, StopReason::EStop},
      {"fault", [](CoreRig& r) { r.models[1]->inject_fault(r.now, 0x2310); },
       StopReason::DriveFault},
      {"silent", [](CoreRig& r) { r.silent[1] = true; }, StopReason::ReplyTimeout},
      {"stall", [](CoreRig& r) { r.models[0]->set_stalled(true); }, StopReason::TrackingError},
      {"log", [](CoreRig& r) { r.log_fail_after_rows = static_cast<int>(r.rows.size()); },
       StopReason::LogFailed},
      // A stalled trolley with tracking limits too wide to trip: the pair's spacing does.
      {"spacing", [](CoreRig& r) { r.models[0]->set_stalled(true); }, StopReason::SpacingError,
       [](DrivesConfig& c) {
         for (auto& d : c.drives) d.limits.tracking_error_limit_m = 0.5;
         c.spacing_error_limit_m = 0.02;
       }},
      // Someone hits the local stop on drive 2's panel (the control word stays ours).
      {"panel stop", [](CoreRig& r) { r.models[1]->local_quick_stop(r.now); },
       StopReason::DriveStateLost},
  };
  for (const auto& c : cases) {
    auto cfg = test::with_profile(test::sim_config(), GetParam());
    if (c.setup) c.setup(cfg);
    CoreRig rig(cfg);
    rig.connect_and_arm();
    rig.start(rig.tandem(1.5));
    rig.run_for(0.5);
    c.cause(rig);
    ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 10)) << c.name;
    EXPECT_EQ(rig.runs.back().stop_reason, c.expected)
        << c.name << ": " << rig.runs.back().stop_message;
    EXPECT_TRUE(rig.snapshot().stop_latched) << c.name;
    EXPECT_EQ(rig.snapshot().state, ControllerState::Stopped) << c.name;
    for (int i = 0; i < 2; ++i) {
      if (rig.silent[static_cast<std::size_t>(i)]) continue;  // unreachable: its watchdog acts
      // The operator's Stop ends shaped: on a converter in its normal stop (OFF1), on a servo
      // drive in the quick stop at rest; every other stop is the quick stop at once.
      const auto& d = cfg.drives[static_cast<std::size_t>(i)];
      if (c.expected == StopReason::OperatorStop && d.speed_reference()) {
        EXPECT_GE(
            rig.count(RequestKind::WriteControl, i, d.drive_profile().word(DriveCommand::Shutdown)),
            1u)
            << c.name << ": drive " << i;
      } else {
        EXPECT_TRUE(rig.models[static_cast<std::size_t>(i)]->counters().last_quick_stop_t)
            << c.name << ": drive " << i;
      }
    }
    rig.run_for(1.0);
    if (rig.silent[1]) {
      EXPECT_EQ(rig.status(1).fault_code, kFaultCommunicationLoss) << "its watchdog tripped";
    }
    rig.silent = {false, false};
    rig.models[0]->set_stalled(false);
    rig.run_for(1.0);
    EXPECT_NEAR(rig.status(0).velocity_m_s, 0.0, 1e-6) << c.name;
    EXPECT_NEAR(rig.status(1).velocity_m_s, 0.0, 1e-6) << c.name;
    EXPECT_FALSE(rig.wait(rig.arm()).ok) << c.name << ": armed without a reset";
  }
}

// A silent drive's last reading against the other's fresh ones is no spacing: the stop is for
// what happened (reply_timeout), even when the other trolley moves far in the meantime.
TEST(ControllerCore, ASilentDriveIsAReplyTimeoutNotASpacingError) {
  auto cfg = test::sim_config();
  cfg.missed_reply_cycles = 12;  // 120 ms at 10 ms
  for (auto& d : cfg.drives) {
    d.comm_loss_timeout_ms = 1000;
    d.limits.tracking_error_limit_m = 0.5;
  }
  CoreRig rig(cfg);
  rig.connect_and_arm();
  rig.start(rig.tandem(3.0, 1.0, 2.0));
  rig.run_for(1.0);
  // Trolley 2 goes silent while trolley 1 falls behind (on a shared RTU bus the silent drive's
  // timeouts delay the other's setpoints): trolley 1's fresh error against trolley 2's last
  // one would pass the 50 mm spacing limit within about 50 ms.
  rig.silent[1] = true;
  rig.models[0]->set_stalled(true);
  ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 5));
  EXPECT_EQ(rig.runs.back().stop_reason, StopReason::ReplyTimeout) << rig.runs.back().stop_message;
}

TEST(ControllerCore, LateCyclesAreWarnedBeforeTheWatchdogTrips) {
  auto cfg = test::sim_config();
  for (auto& d : cfg.drives) d.comm_loss_timeout_ms = 200;
  CoreRig rig(cfg);
  rig.connect_and_arm();
  rig.run_for(0.1);
  rig.delay_next_tick(0.12);  // 60 % of the watchdog without a setpoint
  rig.run_for(0.2);
  EXPECT_TRUE(rig.has_event("watchdog trips at")) << "no warning";
  EXPECT_TRUE(rig.has_event("late"));
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed) << rig.snapshot().stop_message;
}

TEST(ControllerCore, TableAcceptsStopAndEStopInEveryState) {
  for (auto s : {ControllerState::Disconnected, ControllerState::Connecting,
                 ControllerState::Connected, ControllerState::Arming, ControllerState::Armed,
                 ControllerState::Running, ControllerState::Stopping, ControllerState::Stopped}) {
    for (bool latched : {false, true}) {
      EXPECT_TRUE(allowed(s, latched, Command::Stop).ok) << to_string(s);
      EXPECT_TRUE(allowed(s, latched, Command::EStop).ok) << to_string(s);
      if (latched) {
        EXPECT_FALSE(allowed(s, latched, Command::Arm).ok) << to_string(s);
      }
      EXPECT_EQ(allowed(s, latched, Command::Start).ok, s == ControllerState::Armed && !latched);
      const auto p = allowed(s, latched, Command::Disarm);
      EXPECT_EQ(p.ok, s == ControllerState::Armed);
      if (!p.ok) {
        EXPECT_FALSE(p.why.empty());
      }
    }
  }
}

// The shell's sentence and the core's refusal are the table's words.
TEST(ControllerCore, RefusalsUseTheTablesWords) {
  CoreRig rig(test::sim_config());
  const auto a = rig.wait(rig.arm());
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.message.find(allowed(ControllerState::Disconnected, false, Command::Arm).why),
            std::string::npos)
      << a.message;
}

}  // namespace
}  // namespace dualcrane::drivers
