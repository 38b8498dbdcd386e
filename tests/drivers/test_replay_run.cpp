// SPDX-License-Identifier: GPL-3.0-or-later
// A run's measured swing is what the model replays from the run's own trolley record, checked
// in simulated time: the stepped core drives two drive models with a simulated crane behind
// them (rope 10.7 m where the config says 10 m), every cycle on schedule, the log written by
// the run log's own writer and read back by the run-record reader the CLI's --replay uses.
// The same comparison against dualcrane-drivesim on the wall clock (test_calibrate_cli.cpp)
// depends on how late the cycles ran; this one does not.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <string>

#include "core_rig.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/replay.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/trajectory.hpp"

namespace dualcrane::drivers {
namespace {

using test::CoreRig;

// The swing the crane served over a ZV move designed for 10 m (2 m at 1 m/s, 1 m/s^2) and a
// 5 s hold, replayed through a model of rope `rope_m`: theta1's deviation.
struct Replayed {
  ReplayDeviation theta1;
  double swing_deg = 0;  // half the peak-to-peak of the measured theta1
};

Replayed run_and_replay(double plant_rope_m, double model_rope_m) {
  auto cfg = test::sim_config();
  for (auto& d : cfg.drives) d.sensor = SwingSensor{};
  CoreRig rig(cfg);
  SimPlant plant;
  plant.crane.rope_length = plant_rope_m;
  rig.bind_crane(plant);
  rig.connect_and_arm();
  CraneParams believed;  // the paper's crane, rope 10 m
  const Shaper zv = design_shaper(ShaperType::ZV, compute_periods(believed).linearized_s);
  MotionPlan plan =
      make_tandem_plan(make_shaped(test::trapezoid(2.0, 1.0, 1.0), zv), rig.status(0).position_m,
                       rig.status(1).position_m - rig.status(0).position_m, believed);
  plan.hold_s = 5.0;
  const auto s = rig.run(plan, 60.0);
  EXPECT_TRUE(s && s->completed) << (s ? s->stop_message : "no outcome");

  const std::string path = "/tmp/dualcrane-replay-run-" + std::to_string(::getpid()) + ".csv";
  {
    RunLog log;
    log.open(path);
    for (const auto& r : rig.rows) log.write(r);
    log.close();
  }
  const RunRecord rec = read_run_record(path, "--replay");
  ::unlink(path.c_str());
  CraneParams model = believed;
  model.rope_length = model_rope_m;
  const ReplayResult r = replay(model, rec, SimOptions{});
  Replayed out;
  out.theta1 = r.theta1;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& row : rig.rows) {
    if (!row.theta_meas_deg[0]) continue;
    lo = std::min(lo, *row.theta_meas_deg[0]);
    hi = std::max(hi, *row.theta_meas_deg[0]);
  }
  out.swing_deg = 0.5 * (hi - lo);
  return out;
}

TEST(ReplayRun, TheMeasuredSwingOfARunIsWhatTheModelOfTheRealCraneReplaysFromItsRecord) {
  const Replayed right = run_and_replay(10.7, 10.7);
  EXPECT_GT(right.theta1.compared, 500u);
  // The move swings the load by degrees; the replay of the right crane follows it within
  // 0.02 deg at every row.
  EXPECT_GT(right.swing_deg, 1.0);
  EXPECT_LE(right.theta1.max_deg, 0.02);
  // The model of the crane the config believes in (10 m) does not: the comparison sees a
  // 7 % error in the rope.
  const Replayed wrong = run_and_replay(10.7, 10.0);
  EXPECT_GT(wrong.theta1.max_deg, 10 * right.theta1.max_deg);
  EXPECT_GT(wrong.theta1.max_deg, 0.1);
}

}  // namespace
}  // namespace dualcrane::drivers
