// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/shaper.hpp"

// The numbers of a tandem lift plan (docs/cli.md, "lift-plan"): each crane's static share and
// the dynamic peak of its hook load over the planned, shaped move, held against its rating by
// the plan's margin rule. Front ends only format these (the CLI's --json, the PDF).
namespace dualcrane {

// How a crane's capacity is judged against its hook load.
enum class MarginKind {
  // dynamic peak <= rated load x crane.tandem_derating (sites' usual 75-80 %)
  Derating,
  // rated load >= (1 + share_margin) x dynamic peak (the Australian mobile-crane code's
  // "each crane at least 20 % larger than its calculated share", the share taken as the
  // dynamic peak: the larger and so the safer of the two shares the plan computes)
  SharePlus,
};
const char* to_string(MarginKind k);                       // "derating", "share"
MarginKind margin_kind_from_string(const std::string& s);  // throws InputError("margin_rule")

struct MarginRule {
  MarginKind kind = MarginKind::Derating;
  double share_margin = 0.20;  // the fraction over the share, SharePlus only
};
// The rule's number, its range: 0 < share_margin <= 1 ("margin_rule.share_margin").
const std::vector<ParamInfo>& margin_rule_table();
std::vector<ValidationIssue> validate(const MarginRule& r);

// The uncertainty the plan states about its plant: rope length +-rope_fraction of its value,
// trolley spacing +-spacing_m, over a kMapSteps x kMapSteps grid (the robustness map).
struct PlanUncertainty {
  double rope_fraction = 0.05;
  double spacing_m = 0.3;
};
// Ranges: 0 < rope_fraction <= 0.5, 0 < spacing_m <= 2 m ("uncertainty.*").
const std::vector<ParamInfo>& plan_uncertainty_table();
std::vector<ValidationIssue> validate(const PlanUncertainty& u);
inline constexpr int kMapSteps = 9;

// theta1res and the larger hook load over the uncertainty box, the shaper designed for the
// nominal plant (as `sweep` judges a design): each grid point, the worst and where.
struct RobustnessMap {
  PlanUncertainty uncertainty;
  std::array<double, 2> rope_range_m{}, spacing_range_m{};
  std::vector<double> rope_m, spacing_m;  // the grid's values
  // [i_rope * kMapSteps + i_spacing]; NaN where the plant cannot be simulated
  std::vector<double> theta1_res_deg, hook_load_max_n;
  double worst_theta1_res_deg = 0;
  std::array<double, 2> worst_theta1_res_at{};  // rope length, spacing [m]
  double worst_hook_load_n = 0;
  std::array<double, 2> worst_hook_load_at{};
  bool available = false;  // false with unequal ropes (one rope length is swept)
};

struct CranePlan {
  double rated_load_n = 0;
  double derating = 0;        // crane.tandem_derating
  double static_share_n = 0;  // rope tension hanging still at the planned spacing (statics)
  double dynamic_peak_n = 0;  // largest rope tension over the simulated, shaped move
  double dynamic_peak_at_s = 0;
  double min_load_n = 0;         // smallest rope tension over the move (slack-rope check)
  double utilisation = 0;        // dynamic peak / (rated load x derating)
  double required_rating_n = 0;  // the rating the margin rule asks for this peak
  bool pass = false;
  const char* verdict() const { return pass ? "PASS" : "FAIL"; }
};

// The plan's time series, for its plots (every output step of the simulation).
struct LiftPlanSeries {
  std::vector<double> t_s;
  std::vector<double> x1_m, x1_reference_m;    // shaped and unshaped trolley displacement
  std::vector<double> theta1_deg, theta3_deg;  // swing off the rest angle, payload attitude
  std::array<std::vector<double>, 2> load_n;   // hook loads
};

struct LiftPlan {
  Config config;  // the case planned (validated)
  std::array<double, 2> rope_lengths_m{};
  std::array<double, 2> rest_angles_deg{};  // theta1, theta2 at rest from the vertical
  double rest_attitude_deg = 0;             // theta3 at rest
  double move_distance_m = 0;
  double move_peak_speed_mps = 0;
  double move_duration_s = 0;  // the shaped move's duration
  Shaper shaper;
  double reference_period_s = 0;
  double shaper_delay_s = 0;
  SimMetrics metrics;  // theta1max, theta1res, theta3max, slack rope
  MarginRule rule;
  std::array<CranePlan, 2> cranes;
  bool pass = false;                          // both cranes pass and no rope goes slack
  std::vector<SensitivityPoint> sensitivity;  // V over omega / omega_design, 0..2
  LiftPlanSeries series;
  RobustnessMap robustness;
};

// Runs the case (run_case) and judges it. InputError when the config is invalid, the rule is
// ("margin_rule.share_margin"), or crane.rated_loads is not set.
LiftPlan plan_lift(const Config& c, const MarginRule& rule = {},
                   const PlanUncertainty& uncertainty = {});
// The map alone (plan_lift's part), for a valid config.
RobustnessMap robustness_map(const Config& c, const PlanUncertainty& u);

// Each rope's tension with the payload hanging still at its rest (Linkage::equilibrium), from
// statics alone: the two ropes' pulls balance the weight m g and have no moment about the
// centre of mass (three equations, consistent at the rest, solved for T1, T2 by least squares
// so that parallel ropes, D = 2a, need no case of their own).
std::array<double, 2> static_rope_tensions(const CraneParams& p);

}  // namespace dualcrane
