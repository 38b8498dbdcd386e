// SPDX-License-Identifier: GPL-3.0-or-later
// Plans from where the trolleys stand: absolute targets, the hook-load check, and a settle move
// after an E-STOP, on the stepped controller core with the simulated payload (simulated time).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "core_rig.hpp"
#include "dualcrane/drivers/motion_target.hpp"
#include "dualcrane/periods.hpp"

namespace dualcrane::drivers {
namespace {

using test::CoreRig;

MoveSpec trapezoid_move() {
  MoveSpec m;
  m.profile = MoveProfile::Trapezoid;
  m.max_velocity = 0.5;
  m.max_acceleration = 0.5;
  return m;
}

TEST(MotionTarget, TheTargetRangeKeepsBothTrolleysInTheirTravel) {
  // Trolley 1 on [-1, 20], trolley 2 on [5, 26]: at spacing 6, x1 may be -1 .. 20; at
  // spacing 8, trolley 2's end caps x1 at 18.
  const DrivesConfig d = default_sim_config(6.0);
  auto r = x1_target_range(d, 6.0);
  EXPECT_DOUBLE_EQ(r.min_m, -1.0);
  EXPECT_DOUBLE_EQ(r.max_m, 20.0);
  r = x1_target_range(d, 8.0);
  EXPECT_DOUBLE_EQ(r.max_m, 18.0);
  EXPECT_NO_THROW(require_x1_target(d, 12.5, 6.0, "--to"));
  for (double bad : {20.5, -3.0, std::nan("")}) {
    try {
      require_x1_target(d, bad, 6.0, "--to");
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--to");
      const std::string m = e.what();
      EXPECT_NE(m.find("--to = "), std::string::npos) << m;
      EXPECT_NE(m.find("-1 <= value <= 20 m"), std::string::npos) << m;
    }
  }
}

TEST(MotionTarget, APlanToATargetStartsWhereTheTrolleysStandAndKeepsTheirSpacing) {
  const CraneParams crane;  // D = 6
  const Shaper zv = design_shaper(ShaperType::ZV, compute_periods(crane).linearized_s);
  // Standing 2 mm closer than D: the spacing they have is the one kept.
  const MotionPlan p = plan_to_target({3.0, 8.998}, 7.5, trapezoid_move(), zv, crane);
  EXPECT_DOUBLE_EQ(p.commanded_position(0, 0.0), 3.0);
  EXPECT_DOUBLE_EQ(p.commanded_position(1, 0.0), 8.998);
  EXPECT_NEAR(p.commanded_position(0, p.duration_s()), 7.5, 1e-9);
  EXPECT_NEAR(p.commanded_position(1, p.duration_s()), 7.5 + 5.998, 1e-9);
  EXPECT_DOUBLE_EQ(p.nominal_spacing_m, 6.0);
  EXPECT_TRUE(check_plan(default_sim_config(6.0), p).empty());
  // Backwards, and the exponential profile's alpha, too.
  MoveSpec e;
  const MotionPlan back = plan_to_target({3.0, 9.0}, 1.0, e, zv, crane);
  EXPECT_NEAR(back.commanded_position(0, back.duration_s()), 1.0, 2e-6);
  // Already there: no motion.
  const MotionPlan none = plan_to_target({3.0, 9.0}, 3.0, e, zv, crane);
  EXPECT_DOUBLE_EQ(none.duration_s(), 0.0);
}

TEST(MotionTarget, WhereTheTrolleysStandPrefersTheLiveReading) {
  const DrivesConfig d = default_sim_config(6.0);
  auto x = where_trolleys_stand(d, 6.0);
  EXPECT_DOUBLE_EQ(x[0], 0.0);
  EXPECT_DOUBLE_EQ(x[1], 6.0);
  x = where_trolleys_stand(d, 6.0, nullptr, {2.0, 8.1});
  EXPECT_DOUBLE_EQ(x[1], 8.1);
  Snapshot s;
  s.state = ControllerState::Connected;
  s.drives[0].link_up = s.drives[1].link_up = true;
  s.drives[0].actual_position_m = 4.0;
  s.drives[1].actual_position_m = 10.0;
  x = where_trolleys_stand(d, 6.0, &s, {2.0, 8.1});
  EXPECT_DOUBLE_EQ(x[0], 4.0);
  DrivesConfig tcp = d;
  for (auto& dr : tcp.drives) dr.transport = Transport::Tcp;
  x = where_trolleys_stand(tcp, 6.5);
  EXPECT_DOUBLE_EQ(x[1], 6.5);
}

// The paper's payload (1000 kg) hangs 5001 N on each rope; rated 9 kN and 6 kN at 0.8, crane 2
// may carry 4.8 kN: the move is refused before anything moves, naming crane 2.
TEST(MotionTarget, AMoveOverACranesRatingTimesDeratingIsRefusedBeforeAnythingMoves) {
  CoreRig rig(test::sim_config());
  rig.bind_crane();
  rig.connect_and_arm();
  CraneParams crane;
  crane.rating.rated_loads = std::array<double, 2>{9000.0, 6000.0};
  const Shaper zv = design_shaper(ShaperType::ZV, compute_periods(crane).linearized_s);
  const MotionPlan p = plan_to_target({rig.status(0).position_m, rig.status(1).position_m}, 2.0,
                                      trapezoid_move(), zv, crane);
  const auto v = check_plan(rig.cfg, p);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].field, "crane.rated_loads.1");
  EXPECT_EQ(v[0].drive, 1);
  EXPECT_NEAR(v[0].limit, 4800.0, 1e-9);
  EXPECT_GT(v[0].value, 5000.0);
  EXPECT_NE(v[0].message.find("crane 2"), std::string::npos) << v[0].message;
  EXPECT_NE(v[0].message.find("margin -"), std::string::npos) << v[0].message;
  const auto s = rig.run(p);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->completed);
  ASSERT_FALSE(s->violations.empty());
  EXPECT_EQ(s->violations[0].field, "crane.rated_loads.1");
  rig.run_for(0.5);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(rig.status(i).velocity_m_s, 0.0, 1e-12);
  EXPECT_NEAR(rig.status(0).position_m, 0.0, 1e-9);
  EXPECT_NEAR(rig.status(1).position_m, 6.0, 1e-9);
  // Rated so that 0.8 x rating carries the swing of the move: the same plan passes.
  crane.rating.rated_loads = std::array<double, 2>{9000.0, 7000.0};
  EXPECT_TRUE(
      check_plan(rig.cfg, plan_to_target({0.0, 6.0}, 2.0, trapezoid_move(), zv, crane)).empty());
}

// Half the peak-to-peak of trolley 1's readings over [from, to] (deg): the swing as measured.
double measured_swing(const std::vector<double>& t, const std::vector<double>& y, double from,
                      double to) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < from || t[k] > to || !std::isfinite(y[k])) continue;
    lo = std::min(lo, y[k]);
    hi = std::max(hi, y[k]);
  }
  return 0.5 * (hi - lo);
}

TEST(MotionTarget, SettleAfterAnEStopReducesTheMeasuredSwingFiveFold) {
  auto cfg = test::sim_config();
  for (auto& d : cfg.drives) d.sensor = SwingSensor{};
  CoreRig rig(cfg);
  rig.bind_crane();
  const CraneParams crane = rig.crane->plant().crane;
  const double period = compute_periods(crane).linearized_s;
  const double cycle = cfg.cycle_period_s();
  std::vector<double> t, y;
  const auto record = [&](double seconds) {
    const double end = rig.now + seconds;
    while (rig.now < end - 1e-9) {
      rig.run_for(cycle);
      const auto th = rig.snapshot().drives[0].theta_meas_deg;
      t.push_back(rig.now);
      y.push_back(th ? *th : NAN);
    }
  };
  rig.connect_and_arm();
  // A 4 m move at 0.5 m/s, E-STOP while cruising: the quick stop (3 m/s^2) swings the load.
  rig.start(rig.tandem(4.0, 0.5, 0.5));
  record(4.0);
  rig.stop(StopReason::EStop, "test E-STOP");
  record(2.0);
  ASSERT_EQ(rig.snapshot().stop_reason, StopReason::EStop);
  ASSERT_TRUE(rig.snapshot().stop_latched);
  // Confirmed reset, re-arm; the swing meanwhile carries on (the plant is undamped).
  ASSERT_TRUE(rig.wait(rig.fault_reset()).ok);
  ASSERT_FALSE(rig.snapshot().stop_latched);
  ASSERT_TRUE(rig.wait(rig.arm()).ok);
  record(1.6 * period);
  const double before = measured_swing(t, y, rig.now - period, rig.now);
  ASSERT_GT(before, 1.0) << "the E-STOP should leave a swing of degrees";

  const std::array<double, 2> standing{rig.status(0).position_m, rig.status(1).position_m};
  // The plan begins on the next cycle (its schedule).
  const double start_at = (std::floor(rig.now / cycle + 1e-6) + 1) * cycle;
  const SettlePlan sp = plan_settle(cfg, crane, standing, t, y, start_at);
  EXPECT_NEAR(sp.swing.amplitude_deg, before, 0.05 * before);
  ASSERT_TRUE(check_plan(cfg, sp.plan).empty());
  const double t_start = rig.now;
  rig.start(sp.plan);
  record(sp.plan.duration_s() + 0.2);
  ASSERT_FALSE(rig.runs.empty());
  EXPECT_TRUE(rig.runs.back().completed) << rig.runs.back().stop_message;
  const double move_end = t_start + sp.plan.duration_s() + 0.2;
  record(2 * period);
  const double after = measured_swing(t, y, move_end, rig.now);
  const double ratio = before / after;
  std::cout << "[ settle ] swing before " << before << " deg, after " << after << " deg, ratio "
            << ratio << " (move " << sp.design.distance_m << " m in " << sp.design.move_s
            << " s after " << sp.design.delay_s << " s; predicted residual "
            << sp.design.predicted_residual_deg << " deg)\n";
  EXPECT_GE(ratio, 5.0);
  // Inside travel and the drives' limits (check_plan held it), and both stand still.
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(rig.status(i).velocity_m_s, 0.0, 1e-3);
}

}  // namespace
}  // namespace dualcrane::drivers
