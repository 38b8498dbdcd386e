// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The simulated rig with each crane's hoist as a drive of its own (issue 23), shared by the
// hoist-drive and hoist-jog suites.
#include <gtest/gtest.h>

#include "core_rig.hpp"

namespace dualcrane::drivers::test {

// The simulated pair with each crane's hoist as a drive (units 3 and 4): rope = 12 - position,
// so the hoists stand at 2 m for the paper's 10 m ropes.
inline DrivesConfig hoist_rig_config() {
  DrivesConfig c = sim_config();
  add_sim_hoists(c);
  for (HoistDrive& h : *c.hoists) {
    h.rope = RopeMapping{12.0, -1};
    h.drive.sim.initial_position_m = h.rope.position(10.0);
    h.drive.comm_loss_timeout_ms = 500;
    h.drive.reply_timeout_ms = 10;
  }
  return c;
}

inline bool quick_stopped(CoreRig& rig, int i) {
  return rig.status(i).state != cia402::State::OperationEnabled &&
         rig.models[static_cast<std::size_t>(i)]->counters().last_quick_stop_t.has_value();
}

// Every drive quick-stopped and out of operation, the stop latched: arming is refused until a
// fault reset.
inline void expect_all_four_quick_stopped_and_latched(CoreRig& rig) {
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(quick_stopped(rig, i)) << "drive " << i;
  EXPECT_TRUE(rig.snapshot().stop_latched);
  EXPECT_FALSE(rig.wait(rig.arm()).ok);
}

}  // namespace dualcrane::drivers::test
