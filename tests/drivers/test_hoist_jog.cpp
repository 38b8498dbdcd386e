// SPDX-License-Identifier: GPL-3.0-or-later
// Jogging the hoists (issue 23): PgUp / PgDn in the studio, both cranes' hooks or one crane's,
// through the same jog session, heartbeat, stops and supervision as the trolleys' jog, on the
// simulated drives with the simulated payload behind them (its ropes follow the hoist drives),
// stepped in simulated time. Figures are compared with the drives' limits, the ropes the plant
// has, and the same jog unshaped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core_rig.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"
#include "hoist_rig.hpp"

// A namespace of its own: the suite is built as a unity build beside test_hoist_drives.cpp and
// test_jog.cpp, whose helpers have the same names.
namespace dualcrane::drivers::hoist_jog_test {

using cia402::State;
using test::CoreRig;

constexpr double kHoistJogSpeed = 0.2;  // m/s of rope
constexpr double kHoistAccel = 0.25;    // m/s^2 of rope

// The simulated pair with swing sensors and each crane's hoist as a drive (rope = 12 - position,
// so the hoists stand at 2 m for the paper's 10 m ropes), jogged at 0.2 m/s, 0.25 m/s^2.
DrivesConfig hoist_jog_config() {
  DrivesConfig c = test::hoist_rig_config();
  for (auto& d : c.drives) d.sensor = SwingSensor{};
  for (HoistDrive& h : *c.hoists) {
    h.drive.limits.jog_speed_m_s = kHoistJogSpeed;
    h.drive.limits.max_acceleration_m_s2 = kHoistAccel;
  }
  return c;
}

Shaper designed(ShaperType t) {
  return t == ShaperType::Unshaped ? Shaper{}
                                   : design_shaper(t, compute_periods(CraneParams{}).linearized_s);
}

// Armed on the simulated crane, jogs shaped by `t`'s shaper and supervised against its crane.
void arm(CoreRig& rig, ShaperType t = ShaperType::ZV) {
  rig.bind_crane();
  rig.core->set_shaper(designed(t));
  rig.core->set_crane(rig.crane->plant().crane, JogLoadLimit{});
  rig.connect_and_arm();
}

// Holds `command` for `hold_s` (repeated every 0.1 s, as a held key's heartbeat), then lets
// go; `each` sees every 0.1 s step.
template <class Each>
void hold_hoists(CoreRig& rig, std::array<double, 2> command, double hold_s, Each each,
                 const JogOptions& opt = {}) {
  for (double t = 0; t < hold_s - 1e-9; t += 0.1) {
    rig.jog_hoists(command, opt);
    rig.run_for(0.1);
    each();
  }
  rig.jog_hoists({0, 0}, opt);
}
void hold_hoists(CoreRig& rig, std::array<double, 2> command, double hold_s,
                 const JogOptions& opt = {}) {
  hold_hoists(
      rig, command, hold_s, [] {}, opt);
}

PlantState plant(CoreRig& rig) {
  return rig.crane->state(rig.now);
}

using test::expect_all_four_quick_stopped_and_latched;

// Each hoist's setpoints from `from` on: speed within its jog speed, speed changes within its
// acceleration limit (per cycle).
void expect_within_hoist_limits(const CoreRig& rig, std::size_t from) {
  const double dt = rig.cfg.cycle_period_s();
  for (int i = 2; i < 4; ++i) {
    double last_v = 0;
    double max_v = 0, max_a = 0;
    for (std::size_t k = from; k < rig.sent.size(); ++k) {
      const DriveRequest& q = rig.sent[k];
      if (q.drive != i || q.kind != RequestKind::WriteSetpoint) continue;
      max_v = std::max(max_v, std::fabs(q.velocity_m_s));
      max_a = std::max(max_a, std::fabs(q.velocity_m_s - last_v) / dt);
      last_v = q.velocity_m_s;
    }
    EXPECT_LE(max_v, kHoistJogSpeed + 1e-9) << "drive " << i;
    // A cycle that comes early or late changes the ramp's step by its share of a cycle.
    EXPECT_LE(max_a, kHoistAccel * 1.05) << "drive " << i;
  }
}

// PgUp: both hooks rise (the ropes shorten) alike, the trolleys stay; the release brings both
// hoists to rest and the jog back to Armed, not latched.
TEST(HoistJog, RaisesBothRopesAlikeAndComesToRestOnRelease) {
  CoreRig rig(hoist_jog_config());
  arm(rig);
  const std::size_t from = rig.sent.size();
  const std::array<double, 2> x{rig.status(0).position_m, rig.status(1).position_m};
  double worst_unequal = 0;
  hold_hoists(rig, {1, 1}, 3.0, [&] {
    const PlantState p = plant(rig);
    worst_unequal = std::max(worst_unequal, std::fabs(p.l1 - p.l2));
  });
  ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 20));
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  EXPECT_FALSE(rig.snapshot().stop_latched);
  EXPECT_TRUE(rig.runs.back().completed) << rig.runs.back().stop_message;
  rig.run_for(0.5);  // the drives' servos settle onto the last setpoint
  const PlantState p = plant(rig);
  // About 3 s at 0.2 m/s, less the ramps' share: well over 0.4 m, at most 0.2 m/s x 3.5 s.
  EXPECT_LT(p.l1, 10.0 - 0.4);
  EXPECT_GT(p.l1, 10.0 - kHoistJogSpeed * 3.5);
  EXPECT_LT(worst_unequal, 1e-3) << "one command changes both ropes alike";
  EXPECT_NEAR(p.l1, p.l2, 1e-3);
  for (int i = 2; i < 4; ++i) EXPECT_LT(std::fabs(rig.status(i).velocity_m_s), 1e-6) << i;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(rig.status(i).position_m, x[i], 1e-4) << i;
  expect_within_hoist_limits(rig, from);
  // PgDn takes them back down.
  hold_hoists(rig, {-1, -1}, 1.0);
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Armed; }, 20));
  EXPECT_GT(plant(rig).l1, p.l1 + 0.05);
}

// Shift+PgUp: crane 1's hook alone. The other rope never moves; the one that does is shaped, so
// the payload it tilts is left swinging a fraction of what the same jog unshaped leaves.
RunSummary one_crane_jog(ShaperType t, double* other_rope_moved, double* rope_moved) {
  CoreRig rig(hoist_jog_config());
  arm(rig, t);
  rig.run_for(0.5);
  double worst = 0;
  const JogOptions opt{12.0};  // the swing the jog leaves, watched at rest
  hold_hoists(
      rig, {1, 0}, 3.0, [&] { worst = std::max(worst, std::fabs(plant(rig).l2 - 10.0)); }, opt);
  EXPECT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 40));
  *other_rope_moved = std::max(worst, std::fabs(plant(rig).l2 - 10.0));
  *rope_moved = 10.0 - plant(rig).l1;
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed) << rig.snapshot().stop_message;
  return rig.runs.empty() ? RunSummary{} : rig.runs.back();
}

TEST(HoistJog, OneCraneChangesItsRopeOnlyAndIsShaped) {
  double other_shaped = 0, moved_shaped = 0, other_unshaped = 0, moved_unshaped = 0;
  const RunSummary shaped = one_crane_jog(ShaperType::ZV, &other_shaped, &moved_shaped);
  const RunSummary unshaped = one_crane_jog(ShaperType::Unshaped, &other_unshaped, &moved_unshaped);
  ASSERT_TRUE(shaped.completed) << shaped.stop_message;
  ASSERT_TRUE(unshaped.completed) << unshaped.stop_message;
  EXPECT_LT(other_shaped, 1e-4) << "crane 2's rope stays";
  EXPECT_GT(moved_shaped, 0.4);
  // The shaper delays the reference; it neither adds nor removes rope.
  EXPECT_NEAR(moved_shaped, moved_unshaped, 0.01);
  ASSERT_TRUE(shaped.residual_swing_deg && unshaped.residual_swing_deg);
  RecordProperty("residual_shaped_deg", std::to_string(*shaped.residual_swing_deg));
  RecordProperty("residual_unshaped_deg", std::to_string(*unshaped.residual_swing_deg));
  EXPECT_GT(*unshaped.residual_swing_deg, 0.05) << "hoisting one rope alone swings the load";
  EXPECT_LE(*shaped.residual_swing_deg, 0.1 * *unshaped.residual_swing_deg);
}

// A hoist's travel limits are its rope range: a held PgUp comes to rest inside it, the ropes
// still equal, and the jog stays on (the key still held) until PgDn backs away.
TEST(HoistJog, HeldBackAtAHoistTravelLimit) {
  DrivesConfig cfg = hoist_jog_config();
  cfg.drive(2).limits.travel_min_m = 9.5;  // crane 1's hook rises 0.5 m at most
  CoreRig rig(cfg);
  arm(rig);
  bool held_back = false;
  double shortest = 10;
  for (double t = 0; t < 8; t += 0.1) {
    rig.jog_hoists({1, 1});
    rig.run_for(0.1);
    held_back = held_back || rig.snapshot().jog_at_travel_limit;
    shortest = std::min(shortest, plant(rig).l1);
  }
  EXPECT_TRUE(held_back);
  EXPECT_TRUE(rig.has_event("jog held back")) << "said once, in words";
  EXPECT_GE(shortest, 9.5 - 1e-4);
  EXPECT_LT(shortest, 9.6) << "it used the room up to the limit";
  EXPECT_NEAR(plant(rig).l2, plant(rig).l1, 1e-3) << "both held back together";
  EXPECT_EQ(rig.snapshot().state, ControllerState::Jogging) << "the key is still held";
  for (int i = 2; i < 4; ++i) EXPECT_LT(std::fabs(rig.status(i).velocity_m_s), 1e-3) << i;
  for (double t = 0; t < 1; t += 0.1) {
    rig.jog_hoists({-1, -1});
    rig.run_for(0.1);
  }
  EXPECT_GT(plant(rig).l1_dot, 0.01) << "away from the limit it jogs again";
}

// A hoist jog whose commands stop coming comes to a shaped stop of its own (jog_timeout), back
// in Armed, not latched, nothing quick-stopped.
TEST(HoistJog, ALostHeartbeatStopsIt) {
  DrivesConfig cfg = hoist_jog_config();
  CoreRig rig(cfg);
  arm(rig);
  for (double t = 0; t < 2; t += 0.1) {
    rig.jog_hoists({-1, -1});  // PgDn: the ropes pay out
    rig.run_for(0.1);
  }
  ASSERT_GT(plant(rig).l1_dot, 0.1);
  // The input goes silent with the key held.
  rig.run_for(cfg.jog_heartbeat_ms * 1e-3 + 0.05);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Decelerating);
  ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 20));
  EXPECT_FALSE(rig.runs[0].completed);
  EXPECT_EQ(rig.runs[0].stop_reason, StopReason::JogTimeout) << rig.runs[0].stop_message;
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  EXPECT_FALSE(rig.snapshot().stop_latched);
  rig.run_for(0.3);
  const PlantState p = plant(rig);
  EXPECT_LT(std::fabs(p.l1_dot) + std::fabs(p.l2_dot), 1e-6);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(std::fabs(rig.status(i).velocity_m_s), 1e-6) << i;
    EXPECT_FALSE(rig.models[static_cast<std::size_t>(i)]->counters().last_quick_stop_t) << i;
  }
}

// Without hoist drives there is nothing to jog: refused in words (and said once in the log),
// nothing moves, the controller stays Armed.
TEST(HoistJog, RefusedWithoutHoistDrives) {
  DrivesConfig cfg = test::sim_config();
  CoreRig rig(cfg);
  rig.bind_crane();
  rig.connect_and_arm();
  const std::size_t setpoints = rig.sent.size();
  for (int k = 0; k < 3; ++k) {
    const Permission p = rig.jog_hoists({1, 1});
    EXPECT_FALSE(p.ok);
    EXPECT_NE(p.why.find("no hoist drives"), std::string::npos) << p.why;
    rig.run_for(0.1);
  }
  const auto said = std::count_if(rig.events.begin(), rig.events.end(), [](const Event& e) {
    return e.message.find("jog refused: no hoist drives") != std::string::npos;
  });
  EXPECT_EQ(said, 1);
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  EXPECT_TRUE(rig.runs.empty());
  for (std::size_t k = setpoints; k < rig.sent.size(); ++k) {
    if (rig.sent[k].kind != RequestKind::WriteSetpoint) continue;
    EXPECT_EQ(rig.sent[k].velocity_m_s, 0.0) << "drive " << rig.sent[k].drive;
  }
  // The trolleys' jog is unaffected.
  EXPECT_TRUE(rig.jog(0.5).ok);
}

// The operator's Stop during a hoist jog: the shaped stop of the ropes, then the quick stop at
// rest of all four drives, latched.
TEST(HoistJog, AnOperatorStopStopsAllFourLatched) {
  CoreRig rig(hoist_jog_config());
  arm(rig);
  for (double t = 0; t < 2; t += 0.1) {
    rig.jog_hoists({1, 1});
    rig.run_for(0.1);
  }
  ASSERT_LT(plant(rig).l1_dot, -0.1);
  rig.stop();
  EXPECT_EQ(rig.snapshot().state, ControllerState::Decelerating);
  ASSERT_TRUE(
      rig.run_until([&] { return rig.snapshot().state != ControllerState::Decelerating; }, 20));
  // At rest, the word that ends the stop goes to every drive, once.
  for (int i = 0; i < 4; ++i) {
    const auto qs = rig.cfg.drive(i).drive_profile().word(DriveCommand::QuickStop);
    EXPECT_EQ(rig.count(RequestKind::WriteControl, i, qs), 1u) << "drive " << i;
  }
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 20));
  EXPECT_EQ(rig.snapshot().stop_reason, StopReason::OperatorStop);
  const PlantState p = plant(rig);
  EXPECT_LT(std::fabs(p.l1_dot) + std::fabs(p.l2_dot), 1e-6);
  expect_all_four_quick_stopped_and_latched(rig);
}

// Paying out both ropes 3 m moves the ropes' rest angle by some 2.7 deg (11.5 deg on 10 m
// ropes, 8.9 deg on 13 m ones, at the 6 m spacing): that is no swing, and a 1.5 deg
// swing_limit_deg must not stop the jog (the swing is measured from the rest angle on the
// measured ropes).
TEST(HoistJog, HoistingMovesTheRestAngleNotTheSwingLimit) {
  DrivesConfig cfg = hoist_jog_config();
  cfg.swing_limit_deg = 1.5;
  CoreRig rig(cfg);
  arm(rig);
  const double theta0 = plant(rig).theta1;
  hold_hoists(rig, {-1, -1}, 15.5);
  ASSERT_TRUE(rig.run_until([&] { return !rig.runs.empty(); }, 20));
  EXPECT_TRUE(rig.runs.back().completed) << rig.runs.back().stop_message;
  EXPECT_EQ(rig.snapshot().state, ControllerState::Armed);
  EXPECT_GT(plant(rig).l1, 12.9);
  EXPECT_GT(std::fabs(plant(rig).theta1 - theta0), 0.04) << "the ropes' angle did move";
}

// tilt_limit_deg during Shift+PgUp: the payload tilts as crane 1's rope shortens alone, and the
// trip is a quick stop of all four, latched.
TEST(HoistJog, ATiltTripDuringAOneCraneJogStopsAllFourLatched) {
  DrivesConfig cfg = hoist_jog_config();
  cfg.tilt_limit_deg = 1.0;
  CoreRig rig(cfg);
  arm(rig);
  const bool tripped = rig.run_until(
      [&] {
        rig.jog_hoists({1, 0});
        return rig.snapshot().stop_reason == StopReason::TiltLimit;
      },
      30);
  ASSERT_TRUE(tripped) << rig.snapshot().stop_message;
  EXPECT_LT(plant(rig).l1, 10.0 - 0.01) << "it did hoist";
  EXPECT_NEAR(plant(rig).l2, 10.0, 1e-4);
  ASSERT_TRUE(rig.run_until([&] { return rig.snapshot().state == ControllerState::Stopped; }, 20));
  expect_all_four_quick_stopped_and_latched(rig);
  EXPECT_FALSE(rig.jog_hoists({1, 0}).ok) << "latched: no jog until a fault reset";
}

}  // namespace dualcrane::drivers::hoist_jog_test
