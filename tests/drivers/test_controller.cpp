// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "controller_rig.hpp"
#include "dualcrane/drivers/run_log.hpp"
#include "dualcrane/shaper.hpp"

using namespace dualcrane::drivers;
using namespace std::chrono_literals;
using cia402::State;
using test::SimRig;

namespace {

void expect_both_stopped(SimRig& rig) {
  // Whatever went wrong, neither trolley may be left enabled and moving.
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(rig.cfg.drives[i].name);
    EXPECT_TRUE(rig.models[i]->counters().last_quick_stop_t.has_value() ||
                rig.models[i]->status(sim_clock_now()).fault_code != 0);
    EXPECT_TRUE(test::wait_until(
        [&] {
          const auto s = rig.models[i]->status(sim_clock_now());
          return s.state != State::OperationEnabled && std::fabs(s.velocity_m_s) < 1e-6;
        },
        3s));
  }
}

void expect_log_ends_with_stop(const std::string& path, const std::string& reason) {
  const auto lines = test::read_lines(path);
  ASSERT_GE(lines.size(), 3u) << path;
  EXPECT_EQ(lines[0], RunLog::header());
  bool found = false;
  for (const auto& l : lines) found = found || l.find(reason) != std::string::npos;
  EXPECT_TRUE(found) << "no '" << reason << "' in the log";
  // Every row complete: as many fields as the header.
  const auto commas = [](const std::string& s) {
    std::size_t n = 0;
    bool quoted = false;
    for (char c : s) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++n;
    }
    return n;
  };
  for (const auto& l : lines) EXPECT_EQ(commas(l), commas(lines[0])) << l;
}

}  // namespace

TEST(Controller, CompletesATandemMove) {
  const auto log = test::temp_path("complete.csv");
  SimRig rig(test::sim_config(), log);
  rig.connect_and_arm();
  const auto plan = rig.tandem();
  const auto s = rig.run(plan);
  EXPECT_TRUE(s.completed) << s.stop_message;
  EXPECT_EQ(s.stop_reason, StopReason::None);
  // The whole 1.1 s plan ran in real time, one cycle per 10 ms period at most: a late cycle
  // skips the periods it missed rather than sending them in a burst, so a loaded or sanitized
  // build runs fewer cycles (ASan at load 11: 70), never more.
  const double period_s = test::sim_config().cycle_period_s();
  EXPECT_GE(s.duration_s, plan.displacement[0]->duration() - period_s);
  EXPECT_GT(s.cycles, 0u);
  EXPECT_LE(static_cast<double>(s.cycles), s.duration_s / period_s + 2);
  EXPECT_LT(s.max_tracking_error_m, 0.01);
  EXPECT_LT(s.max_spacing_error_m, 0.01);
  EXPECT_EQ(s.log_path, log);
  EXPECT_NEAR(rig.models[0]->status(sim_clock_now()).position_m, 0.3, 0.005);
  EXPECT_NEAR(rig.models[1]->status(sim_clock_now()).position_m, 6.3, 0.005);
  // Still armed and holding: a completed move leaves the drives enabled at the end position.
  EXPECT_EQ(rig.ctl->snapshot().state, ControllerState::Armed);
  const auto lines = test::read_lines(log);
  EXPECT_GE(lines.size(), s.cycles);
  EXPECT_TRUE(rig.has_event("move completed"));
  ::unlink(log.c_str());
}

TEST(Controller, DriveFaultStopsBoth) {
  auto cfg = test::sim_config();
  cfg.drives[1].sim.faults.fault_at_s = 0.4;
  const auto log = test::temp_path("fault.csv");
  SimRig rig(cfg, log);
  rig.connect_and_arm();
  const auto s = rig.run(rig.tandem());
  EXPECT_FALSE(s.completed);
  EXPECT_EQ(s.stop_reason, StopReason::DriveFault) << s.stop_message;
  EXPECT_NE(s.stop_message.find("trolley2"), std::string::npos) << s.stop_message;
  EXPECT_NE(s.stop_message.find("0x2310"), std::string::npos) << s.stop_message;
  expect_both_stopped(rig);
  EXPECT_EQ(rig.models[0]->status(sim_clock_now()).state, State::QuickStopActive);
  expect_log_ends_with_stop(log, "drive_fault");
  EXPECT_EQ(rig.ctl->snapshot().state, ControllerState::Stopped);
  ::unlink(log.c_str());
}

TEST(Controller, OperatorStopAndEStopLatch) {
  SimRig rig(test::sim_config());
  rig.connect_and_arm();
  auto f = rig.ctl->start(rig.tandem(0.6, 0.5, 1.0));
  ASSERT_TRUE(test::wait_under_way(*rig.ctl));
  rig.ctl->stop("test stop");
  auto s = test::get_within(f, 5s);
  EXPECT_EQ(s.stop_reason, StopReason::OperatorStop);
  EXPECT_NE(s.stop_message.find("test stop"), std::string::npos);
  expect_both_stopped(rig);
  // After a stop, arming needs a reset first.
  auto a = rig.ctl->arm();
  EXPECT_FALSE(test::get_within(a, 2s).ok);
  auto r = rig.ctl->fault_reset();
  EXPECT_TRUE(test::get_within(r, 2s).ok);
  auto a2 = rig.ctl->arm();
  ASSERT_TRUE(test::get_within(a2, 2s).ok);

  rig.ctl->estop();
  ASSERT_TRUE(test::wait_until([&] { return rig.ctl->snapshot().estop_latched; }, 2s));
  ASSERT_TRUE(
      test::wait_until([&] { return rig.ctl->snapshot().state == ControllerState::Stopped; }, 3s));
  EXPECT_EQ(rig.ctl->snapshot().stop_reason, StopReason::EStop);
  auto a3 = rig.ctl->arm();
  const auto r3 = test::get_within(a3, 2s);
  EXPECT_FALSE(r3.ok);
  EXPECT_NE(r3.message.find("latched by estop"), std::string::npos) << r3.message;
  auto r4 = rig.ctl->fault_reset();
  EXPECT_TRUE(test::get_within(r4, 2s).ok);
  EXPECT_FALSE(rig.ctl->snapshot().estop_latched);
}

// The verdict shown before Start (check_plan) sees the measured ropes as the start does: a
// plan made for 8 m ropes while the hoist drives hold them at 10 m is refused for the rope.
TEST(Controller, CheckPlanSeesTheMeasuredRopes) {
  auto cfg = test::sim_config();
  add_sim_hoists(cfg, {10.0, 10.0});
  DualDriveController ctl(cfg, ControllerOptions{});  // the factory's simulated drives, all four
  auto c = ctl.connect();
  ASSERT_TRUE(test::get_within(c, 5s).ok);
  ASSERT_TRUE(test::wait_until(
      [&] {
        const Snapshot s = ctl.snapshot();
        return s.drives[0].rope_length_m && s.drives[1].rope_length_m;
      },
      3s));
  dualcrane::CraneParams crane;
  const double x1 = cfg.drives[0].sim.initial_position_m;
  const double D = cfg.drives[1].sim.initial_position_m - x1;
  crane.trolley_spacing = D;
  crane.rope_length = 10.0;
  const CheckedPlan same =
      ctl.admit(make_tandem_plan(test::trapezoid(0.3, 0.5, 1.0), x1, D, crane));
  for (const Violation& v : ctl.check_plan(same))
    EXPECT_NE(v.kind, ViolationKind::RopeLength) << v.message;
  crane.rope_length = 8.0;
  const CheckedPlan other =
      ctl.admit(make_tandem_plan(test::trapezoid(0.3, 0.5, 1.0), x1, D, crane));
  const auto v = ctl.check_plan(other);
  const auto rope = std::find_if(
      v.begin(), v.end(), [](const Violation& x) { return x.kind == ViolationKind::RopeLength; });
  ASSERT_NE(rope, v.end());
  EXPECT_NEAR(rope->value, 10.0, 1e-6) << rope->message;
  auto d = ctl.disconnect();
  (void)test::get_within(d, 5s);
}

TEST(Controller, LimitViolationRefusedBeforeAnyWrite) {
  auto cfg = test::sim_config();
  cfg.drives[1].limits.max_speed_m_s = 0.3;
  SimRig rig(cfg);
  auto c = rig.ctl->connect();
  ASSERT_TRUE(test::get_within(c, 2s).ok);
  const auto plan = rig.tandem(0.6, 0.5, 1.0);
  EXPECT_FALSE(rig.ctl->check_plan(plan).empty());
  // Not even armed: refused for the plan, and nothing at all reached either drive.
  auto s = rig.run(plan);
  EXPECT_FALSE(s.completed);
  ASSERT_FALSE(s.violations.empty());
  EXPECT_EQ(s.violations[0].field, "drives[1].limits.max_speed_m_s");
  EXPECT_NE(s.stop_message.find("plan refused"), std::string::npos);
  for (const auto& m : rig.models) {
    EXPECT_EQ(m->counters().setpoint_writes, 0u);
    EXPECT_EQ(m->counters().control_writes, 0u);
  }
  // Armed: refused again, the drives keep holding where they stand, never a plan setpoint.
  auto a = rig.ctl->arm();
  ASSERT_TRUE(test::get_within(a, 2s).ok);
  s = rig.run(plan);
  EXPECT_FALSE(s.violations.empty());
  // Ten more controller cycles, each a chance to write a setpoint it must not write.
  const auto cycles = rig.ctl->snapshot().total_cycles;
  ASSERT_TRUE(
      test::wait_until([&] { return rig.ctl->snapshot().total_cycles >= cycles + 10; }, 5s));
  EXPECT_EQ(rig.ctl->snapshot().state, ControllerState::Armed);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto st = rig.models[i]->status(sim_clock_now());
    EXPECT_DOUBLE_EQ(st.target_position_m, cfg.drives[i].sim.initial_position_m);
    EXPECT_DOUBLE_EQ(st.target_velocity_m_s, 0.0);
  }
}

TEST(Controller, PlanMustStartWhereTheTrolleysStand) {
  SimRig rig(test::sim_config());
  rig.connect_and_arm();
  auto plan = rig.tandem();
  plan.start_m = {1.0, 7.0};
  const auto s = rig.run(plan);
  ASSERT_FALSE(s.violations.empty());
  EXPECT_EQ(s.violations[0].field, "drives[0].limits.tracking_error_limit_m");
}

TEST(Controller, ArmIsBothOrNeither) {
  SimRig rig(test::sim_config());
  auto c = rig.ctl->connect();
  ASSERT_TRUE(test::get_within(c, 2s).ok);
  rig.models[1]->inject_fault(sim_clock_now(), 0x4310);
  auto a = rig.ctl->arm();
  const auto r = test::get_within(a, 5s);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("trolley2"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("0x4310"), std::string::npos) << r.message;
  EXPECT_TRUE(test::wait_until(
      [&] { return rig.models[0]->status(sim_clock_now()).state != State::OperationEnabled; }, 1s));
  // Refused (or stopped after its first step): the fault latches until the reset.
  EXPECT_NE(rig.ctl->snapshot().state, ControllerState::Armed);
  // Reset clears it and then both arm.
  auto fr = rig.ctl->fault_reset();
  EXPECT_TRUE(test::get_within(fr, 2s).ok);
  auto a2 = rig.ctl->arm();
  const auto r2 = test::get_within(a2, 5s);
  EXPECT_TRUE(r2.ok) << r2.message;
}

TEST(Controller, SnapshotsAndEventsReachAnotherThread) {
  // What the callbacks touch is declared before the rig, so it outlives the controller: its
  // thread calls them until the destructor detaches the observer (ASan found a
  // heap-use-after-free on `seen` when the rig came first).
  std::mutex mu;
  std::vector<std::string> seen;
  std::atomic<int> cycles{0};
  SimRig rig(test::sim_config());
  struct Obs : ControllerObserver {
    std::function<void(const Event&)> ev;
    std::function<void()> cyc;
    void on_event(const Event& e) override { ev(e); }
    void on_snapshot(const Snapshot&) override { cyc(); }
  };
  auto obs = std::make_shared<Obs>();
  obs->ev = [&](const Event& e) {
    std::lock_guard lk(mu);
    seen.push_back(e.message);
  };
  obs->cyc = [&] { ++cycles; };
  rig.ctl->set_observer(obs);
  rig.connect_and_arm();
  const auto s = rig.run(rig.tandem(0.1, 0.5, 1.0));
  EXPECT_TRUE(s.completed) << s.stop_message;
  EXPECT_GT(cycles.load(), 10);
  const auto snap = rig.ctl->snapshot();
  EXPECT_EQ(snap.drives[0].state, State::OperationEnabled);
  EXPECT_EQ(snap.drives[0].state_text.substr(7), "Operation enabled");
  EXPECT_GT(snap.drives[1].setpoint_writes, 10u);
  std::lock_guard lk(mu);
  EXPECT_EQ(seen.size(), rig.ctl->event_log().size());
}

TEST(Controller, DestructorNeverCallsTheObserver) {
  // The destructor quick-stops a moving pair, which publishes a stop event and ends the run;
  // neither may reach the observer, whose owner may be half destroyed by then.
  struct Obs : ControllerObserver {
    std::mutex mu;
    std::vector<std::string> events;
    int runs_done = 0;
    void on_event(const Event& e) override {
      std::lock_guard lk(mu);
      events.push_back(e.message);
    }
    void on_run_done(const RunSummary&) override {
      std::lock_guard lk(mu);
      ++runs_done;
    }
  };
  auto obs = std::make_shared<Obs>();
  auto rig = std::make_unique<SimRig>(test::sim_config());
  rig->ctl->set_observer(obs);
  rig->connect_and_arm();
  auto f = rig->ctl->start(rig->tandem(0.6, 0.5, 1.0));
  ASSERT_TRUE(test::wait_under_way(*rig->ctl));
  rig->ctl.reset();
  EXPECT_FALSE(test::get_within(f, 1s).completed);  // the move did end, by the shutdown stop
  std::lock_guard lk(obs->mu);
  EXPECT_EQ(obs->runs_done, 0);
  for (const auto& m : obs->events) EXPECT_EQ(m.find("shut down"), std::string::npos) << m;
  EXPECT_FALSE(obs->events.empty());  // it was attached: connect and arm reached it
}

TEST(Controller, DestroyingWhileMovingQuickStopsBoth) {
  auto rig = std::make_unique<SimRig>(test::sim_config());
  rig->connect_and_arm();
  auto f = rig->ctl->start(rig->tandem(0.6, 0.5, 1.0));
  ASSERT_TRUE(test::wait_under_way(*rig->ctl));
  auto models = rig->models;
  rig->ctl.reset();
  for (auto& m : models) EXPECT_TRUE(m->counters().last_quick_stop_t.has_value());
  const auto s = test::get_within(f, 1s);
  EXPECT_FALSE(s.completed);
}

TEST(Controller, TheJogLimitIsComputedOnlyForAnotherShaperOrCrane) {
  // The studio hands over the shaper and crane after every preview, in the GUI thread; the
  // hook-load limit behind them (full simulations) is worked out once per pair.
  DualDriveController ctl(test::sim_config());
  dualcrane::CraneParams crane;
  crane.rating.rated_loads = std::array<double, 2>{8000, 8000};
  const dualcrane::Shaper zvd = dualcrane::design_shaper(dualcrane::ShaperType::ZVD, 6.0);
  ctl.set_shaper(zvd, crane);
  EXPECT_EQ(ctl.jog_limit_computations(), 1u);
  ctl.set_shaper(zvd, crane);
  ctl.set_shaper(dualcrane::design_shaper(dualcrane::ShaperType::ZVD, 6.0), crane);
  EXPECT_EQ(ctl.jog_limit_computations(), 1u);
  crane.rope_length = 9.5;
  ctl.set_shaper(zvd, crane);
  EXPECT_EQ(ctl.jog_limit_computations(), 2u);
  ctl.set_shaper(dualcrane::design_shaper(dualcrane::ShaperType::ZV, 6.0), crane);
  EXPECT_EQ(ctl.jog_limit_computations(), 3u);
  ctl.set_shaper(zvd, std::nullopt);  // no crane, no limit to compute
  EXPECT_EQ(ctl.jog_limit_computations(), 3u);
}

TEST(Controller, RefusesWhatTheDrivesFileReaderRefuses) {
  // The studio's Drives tab builds its DrivesConfig in code: the controller checks it with the
  // reader's own validate(), so 50 m/s never reaches a drive (it used to run them).
  DrivesConfig c = test::sim_config();
  c.drives[0].limits.max_speed_m_s = 50;
  try {
    DualDriveController ctl(c);
    ADD_FAILURE() << "the controller took 50 m/s";
  } catch (const dualcrane::InputError& e) {
    EXPECT_EQ(e.field(), "drives[0].limits.max_speed_m_s");
    EXPECT_EQ(e.value(), 50);
  }
  c = test::sim_config();
  c.spacing_error_limit_m = 8;
  EXPECT_THROW(DualDriveController{c}, dualcrane::InputError);
}
