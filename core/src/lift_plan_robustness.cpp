// SPDX-License-Identifier: GPL-3.0-or-later
// The lift plan's robustness map: the planned shaper over the plant's stated uncertainty.
#include <cmath>
#include <limits>

#include "dualcrane/angles.hpp"
#include "dualcrane/lift_plan.hpp"
#include "dualcrane/robustness.hpp"

namespace dualcrane {

const std::vector<ParamInfo>& plan_uncertainty_table() {
  static const std::vector<ParamInfo> table{
      {"rope_fraction", "Rope length uncertainty", "", "", 0.0, 0.5, true, 0.05, 3,
       "The robustness map's rope lengths: the config's +- this fraction of it."},
      {"spacing_m", "Trolley spacing uncertainty", "", "m", 0.0, 2.0, true, 0.3, 3,
       "The robustness map's trolley spacings: the config's +- this."}};
  return table;
}

std::vector<ValidationIssue> validate(const PlanUncertainty& u) {
  std::vector<ValidationIssue> out;
  const auto& t = plan_uncertainty_table();
  if (auto i = range_issue(t[0], u.rope_fraction, "uncertainty.")) out.push_back(std::move(*i));
  if (auto i = range_issue(t[1], u.spacing_m, "uncertainty.")) out.push_back(std::move(*i));
  return out;
}

RobustnessMap robustness_map(const Config& c, const PlanUncertainty& u) {
  RobustnessMap m;
  m.uncertainty = u;
  if (!equal_ropes(c.crane)) return m;
  const double l = c.crane.rope_length, d = c.crane.trolley_spacing;
  const SweepAxis rope{"crane.rope_length", l * (1 - u.rope_fraction), l * (1 + u.rope_fraction),
                       kMapSteps};
  const SweepAxis spacing{"crane.trolley_spacing", d - u.spacing_m, d + u.spacing_m, kMapSteps};
  m.rope_range_m = {rope.from, rope.to};
  m.spacing_range_m = {spacing.from, spacing.to};
  for (int i = 0; i < kMapSteps; ++i) {
    m.rope_m.push_back(rope.value(i));
    m.spacing_m.push_back(spacing.value(i));
  }
  const SweepResult r = sweep(c, rope, spacing, {}, nullptr, 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.worst_theta1_res_deg = -1;
  m.worst_hook_load_n = -1;
  for (const SweepPoint& p : r.points) {
    m.theta1_res_deg.push_back(p.ok ? p.metrics.theta1_res * kDegPerRad : nan);
    m.hook_load_max_n.push_back(p.ok ? p.metrics.tension_max : nan);
    if (!p.ok) continue;
    if (m.theta1_res_deg.back() > m.worst_theta1_res_deg) {
      m.worst_theta1_res_deg = m.theta1_res_deg.back();
      m.worst_theta1_res_at = {p.value1, p.value2};
    }
    if (p.metrics.tension_max > m.worst_hook_load_n) {
      m.worst_hook_load_n = p.metrics.tension_max;
      m.worst_hook_load_at = {p.value1, p.value2};
    }
  }
  m.available = m.worst_theta1_res_deg >= 0;
  return m;
}

}  // namespace dualcrane
