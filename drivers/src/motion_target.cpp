// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/motion_target.hpp"

#include <algorithm>
#include <cmath>

#include "dualcrane/messages.hpp"
#include "dualcrane/periods.hpp"

namespace dualcrane::drivers {

std::array<double, 2> where_trolleys_stand(const DrivesConfig& d, double spacing_m,
                                           const Snapshot* live,
                                           const std::array<std::optional<double>, 2>& sim_models) {
  if (live && live->state != ControllerState::Disconnected && live->drives[0].link_up &&
      live->drives[1].link_up)
    return {live->drives[0].actual_position_m, live->drives[1].actual_position_m};
  std::array<double, 2> x{};
  for (std::size_t i = 0; i < 2; ++i) {
    if (sim_models[i]) {
      x[i] = *sim_models[i];
    } else if (d.drives[i].transport == Transport::Sim) {
      x[i] = d.drives[i].sim.initial_position_m;
    } else {
      x[i] = i == 0 ? 0.0 : x[0] + spacing_m;
    }
  }
  return x;
}

TargetRange x1_target_range(const DrivesConfig& d, double spacing_m) {
  const auto& a = d.drives[0].limits;
  const auto& b = d.drives[1].limits;
  return {std::max(a.travel_min_m, b.travel_min_m - spacing_m),
          std::min(a.travel_max_m, b.travel_max_m - spacing_m)};
}

void require_x1_target(const DrivesConfig& d, double x1_target_m, double spacing_m,
                       const std::string& field) {
  const TargetRange r = x1_target_range(d, spacing_m);
  if (std::isfinite(x1_target_m) && r.contains(x1_target_m)) return;
  throw InputError(field, field + " = " + number_text(x1_target_m, "m") +
                              " is out of range (allowed: " + number_text(r.min_m) +
                              " <= value <= " + number_text(r.max_m, "m") + ": " +
                              d.drives[0].name + " within its travel " +
                              number_text(d.drives[0].limits.travel_min_m) + " .. " +
                              number_text(d.drives[0].limits.travel_max_m, "m") + " and " +
                              d.drives[1].name + ", " + number_text(spacing_m, "m") +
                              " further, within " + number_text(d.drives[1].limits.travel_min_m) +
                              " .. " + number_text(d.drives[1].limits.travel_max_m, "m") + ")");
}

MotionPlan plan_to_target(const std::array<double, 2>& from_m, double x1_target_m,
                          const MoveSpec& move, const Shaper& shaper, const CraneParams& crane) {
  const double distance = x1_target_m - from_m[0];
  TrajectoryPtr shaped;
  if (std::fabs(distance) < 1e-6) {
    shaped = make_stationary();
  } else {
    MoveSpec m = move;
    (m.profile == MoveProfile::Exponential ? m.alpha : m.distance) = distance;
    shaped = make_shaped(make_trajectory(m), shaper);
  }
  MotionPlan p;
  p.purpose = MotionPurpose::GoTo;
  p.crane = crane;
  p.displacement = {shaped, shaped};
  p.start_m = from_m;
  p.nominal_spacing_m = crane.trolley_spacing;
  return p;
}

SettlePlan plan_settle(const DrivesConfig& d, const CraneParams& crane,
                       const std::array<double, 2>& standing_m, const std::vector<double>& t_s,
                       const std::vector<double>& theta1_deg, double start_at_s) {
  CraneParams here = crane;
  here.trolley_spacing = standing_m[1] - standing_m[0];
  const double period = compute_periods(here).linearized_s;
  SettlePlan out;
  out.swing = estimate_swing(t_s, theta1_deg, period, 1.5 * period);
  require_measurable(out.swing);  // noise is not a swing: a still load is left still
  const SwingStart at_start = out.swing.at(start_at_s);
  SettleLimits lim;
  lim.max_speed_m_s = std::min(d.drives[0].limits.max_speed_m_s, d.drives[1].limits.max_speed_m_s);
  lim.max_acceleration_m_s2 =
      std::min(d.drives[0].limits.max_acceleration_m_s2, d.drives[1].limits.max_acceleration_m_s2);
  lim.min_displacement_m = std::max(d.drives[0].limits.travel_min_m - standing_m[0],
                                    d.drives[1].limits.travel_min_m - standing_m[1]);
  lim.max_displacement_m = std::min(d.drives[0].limits.travel_max_m - standing_m[0],
                                    d.drives[1].limits.travel_max_m - standing_m[1]);
  out.design = design_settle(here, at_start, lim);
  out.plan.purpose = MotionPurpose::Settle;
  out.plan.crane = crane;
  out.plan.displacement = {out.design.displacement, out.design.displacement};
  out.plan.start_m = standing_m;
  out.plan.nominal_spacing_m = crane.trolley_spacing;
  out.plan.initial_swing = at_start;
  return out;
}

}  // namespace dualcrane::drivers
