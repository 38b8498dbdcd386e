// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/lift_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "dualcrane/angles.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/linkage.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane {

const char* to_string(MarginKind k) {
  return k == MarginKind::SharePlus ? "share" : "derating";
}

MarginKind margin_kind_from_string(const std::string& s) {
  if (s == "derating") return MarginKind::Derating;
  if (s == "share") return MarginKind::SharePlus;
  throw InputError("margin_rule", not_allowed_text("margin_rule", s, "is not a margin rule",
                                                   "\"derating\" or \"share\""));
}

const std::vector<ParamInfo>& margin_rule_table() {
  static const std::vector<ParamInfo> table{
      {"share_margin", "Share margin", "", "", 0.0, 1.0, true, 0.20, 2,
       "With the \"share\" rule: how much larger than its dynamic peak each crane's rating "
       "must be (0.20: 20 %)."}};
  return table;
}

std::vector<ValidationIssue> validate(const MarginRule& r) {
  std::vector<ValidationIssue> out;
  if (auto issue = range_issue(margin_rule_table().front(), r.share_margin, "margin_rule."))
    out.push_back(std::move(*issue));
  return out;
}

std::array<double, 2> static_rope_tensions(const CraneParams& p) {
  const Angles q = Linkage::equilibrium(p);
  const auto [l1, l2] = rope_lengths(p);
  const double x1 = 0, x2 = p.trolley_spacing;
  const Point c = payload_centre(p, x1, x2, q);
  // Each rope pulls its attachment A_i towards its trolley: -T_i (sin, cos), y down.
  const double s[2] = {std::sin(q.theta1), std::sin(q.theta2)};
  const double co[2] = {std::cos(q.theta1), std::cos(q.theta2)};
  const Point a[2] = {{x1 + l1 * s[0], l1 * co[0]}, {x2 + l2 * s[1], l2 * co[1]}};
  // Rows: horizontal force, vertical force, moment about the centre of mass; per unit tension.
  double m[3][2];
  for (int i = 0; i < 2; ++i) {
    const double rx = a[i].x - c.x, ry = a[i].y - c.y;
    m[0][i] = -s[i];
    m[1][i] = -co[i];
    m[2][i] = -(rx * co[i] - ry * s[i]);
  }
  const double rhs[3] = {0, -p.payload_mass * p.gravity, 0};
  // Normal equations of the 3 x 2 system (consistent at the rest: an exact solution).
  double n00 = 0, n01 = 0, n11 = 0, b0 = 0, b1 = 0;
  for (int r = 0; r < 3; ++r) {
    n00 += m[r][0] * m[r][0];
    n01 += m[r][0] * m[r][1];
    n11 += m[r][1] * m[r][1];
    b0 += m[r][0] * rhs[r];
    b1 += m[r][1] * rhs[r];
  }
  const double det = n00 * n11 - n01 * n01;
  return {(b0 * n11 - b1 * n01) / det, (n00 * b1 - n01 * b0) / det};
}

namespace {

void require_rated(const CraneRating& r) {
  if (r.rated_loads) return;
  throw InputError("crane.rated_loads",
                   "crane.rated_loads is not set: a lift plan judges each crane against its "
                   "rating; give \"rated_loads\": [R1, R2] in N in the config's \"crane\" (or "
                   "--set crane.rated_loads=[R1,R2])");
}

CranePlan rated(const CraneRating& r, std::size_t i) {
  CranePlan c;
  c.rated_load_n = (*r.rated_loads)[i];
  c.derating = r.tandem_derating;
  return c;
}

void finish_verdict(CranePlan& c, const CraneRating& r, int i, const MarginRule& rule) {
  c.utilisation = hook_utilisation(r, c.dynamic_peak_n, i).value();
  if (rule.kind == MarginKind::Derating) {
    c.required_rating_n = c.dynamic_peak_n / c.derating;
  } else {
    c.required_rating_n = (1 + rule.share_margin) * c.dynamic_peak_n;
  }
  c.pass = c.min_load_n > 0 && c.rated_load_n >= c.required_rating_n;
}

// Peaks and minima of each hook load over the simulated samples, and the series to plot.
void read_samples(const CaseResult& r, LiftPlan& plan) {
  const double theta1d = r.sim.equilibrium.theta1;
  LiftPlanSeries& s = plan.series;
  for (auto& c : plan.cranes) {
    c.dynamic_peak_n = -std::numeric_limits<double>::infinity();
    c.min_load_n = std::numeric_limits<double>::infinity();
  }
  for (const SimSample& x : r.sim.samples) {
    s.t_s.push_back(x.t);
    s.x1_m.push_back(x.x1);
    s.x1_reference_m.push_back(r.reference->position(x.t));
    s.theta1_deg.push_back((x.theta1 - theta1d) * kDegPerRad);
    s.theta3_deg.push_back(x.theta3 * kDegPerRad);
    const double load[2] = {x.tension1, x.tension2};
    for (std::size_t i = 0; i < 2; ++i) {
      s.load_n[i].push_back(load[i]);
      CranePlan& c = plan.cranes[i];
      if (load[i] > c.dynamic_peak_n) {
        c.dynamic_peak_n = load[i];
        c.dynamic_peak_at_s = x.t;
      }
      c.min_load_n = std::min(c.min_load_n, load[i]);
    }
    plan.move_peak_speed_mps = std::max(plan.move_peak_speed_mps, std::fabs(x.v1));
  }
}

}  // namespace

LiftPlan plan_lift(const Config& config, const MarginRule& rule, const PlanUncertainty& u) {
  auto issues = validate(rule);
  const auto more = validate(u);
  issues.insert(issues.end(), more.begin(), more.end());
  if (!issues.empty()) {
    const ValidationIssue& i = issues.front();
    throw InputError(i.field, i.message, i.value, i.unit, i.allowed);
  }
  Config c = config;
  c.simulation.record_samples = true;
  const Checked<Config> checked = check(c);
  require_rated(c.crane.rating);
  const CaseResult r = run_case(checked);

  LiftPlan plan;
  plan.config = c;
  plan.rule = rule;
  plan.rope_lengths_m = rope_lengths(c.crane);
  plan.rest_angles_deg = {r.sim.equilibrium.theta1 * kDegPerRad,
                          r.sim.equilibrium.theta2 * kDegPerRad};
  plan.rest_attitude_deg = r.sim.equilibrium.theta3 * kDegPerRad;
  plan.move_distance_m = r.shaped->final_position();
  plan.move_duration_s = r.shaped->duration();
  plan.shaper = r.shaper;
  plan.reference_period_s = r.reference_period_s;
  plan.shaper_delay_s = r.shaper.duration();
  plan.metrics = r.sim.metrics;

  const auto shares = static_rope_tensions(c.crane);
  for (std::size_t i = 0; i < 2; ++i) {
    plan.cranes[i] = rated(c.crane.rating, i);
    plan.cranes[i].static_share_n = shares[i];
  }
  read_samples(r, plan);
  plan.pass = !plan.metrics.slack_rope;
  for (int i = 0; i < 2; ++i) {
    CranePlan& cp = plan.cranes[static_cast<std::size_t>(i)];
    finish_verdict(cp, c.crane.rating, i, rule);
    plan.pass = plan.pass && cp.pass;
  }
  if (plan.reference_period_s > 0)
    plan.sensitivity = sensitivity_curve(r.shaper, 2 * std::numbers::pi / plan.reference_period_s,
                                         c.shaper.damping, 0.0, 2.0, 201);
  plan.robustness = robustness_map(c, u);
  return plan;
}

}  // namespace dualcrane
