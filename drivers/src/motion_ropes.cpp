// SPDX-License-Identifier: GPL-3.0-or-later
// The ropes in the motion gate: what rope length sensors tell a start (check_live), and the
// refusal of a plan that hoists during the move.
#include <cmath>
#include <cstdio>

#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/linkage.hpp"

namespace dualcrane::drivers {
namespace {

constexpr double kRopeDegPerRad = 57.29577951308232;

std::string rope_figure(double v, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string crane_label(const DrivesConfig& cfg, int i) {
  return "crane " + std::to_string(i + 1) + " (" + cfg.drives[static_cast<std::size_t>(i)].name +
         ")";
}

}  // namespace

std::optional<Angles> rest_angles(const CraneParams& crane, const LiveState& live) {
  CraneParams p = crane;
  if (live.rope_length_m[0] && live.rope_length_m[1])
    set_rope_lengths(p, *live.rope_length_m[0], *live.rope_length_m[1]);
  p.trolley_spacing = live.position_m[1] - live.position_m[0];
  try {
    const Angles a = Linkage::equilibrium(p);
    if (std::isfinite(a.theta1) && std::isfinite(a.theta2) && std::isfinite(a.theta3)) return a;
  } catch (const std::exception&) {
    // No assembly at these ropes and this spacing: the spacing and start checks say so.
  }
  return std::nullopt;
}

std::optional<double> rest_tilt_rad(const CraneParams& crane, const LiveState& live) {
  if (!live.rope_length_m[0] || !live.rope_length_m[1]) return std::nullopt;
  const auto a = rest_angles(crane, live);
  return a ? std::optional<double>(a->theta3) : std::nullopt;
}

std::vector<Violation> check_ropes_now(const DrivesConfig& cfg, const CraneParams& crane,
                                       const LiveState& live) {
  std::vector<Violation> out;
  const auto planned = rope_lengths(crane);
  const double tol = cfg.rope_length_tolerance_m;
  for (int i = 0; i < 2; ++i) {
    const auto& m = live.rope_length_m[static_cast<std::size_t>(i)];
    const double want = planned[static_cast<std::size_t>(i)];
    if (!m || std::fabs(*m - want) <= tol) continue;
    Violation v;
    v.kind = ViolationKind::RopeLength;
    v.drive = i;
    v.field = "rope_length_tolerance_m";
    v.value = *m;
    v.limit = want;
    v.message = crane_label(cfg, i) + ": the rope measures " + rope_figure(*m, 3) +
                " m, the plan is for " + rope_figure(want, 3) + " m (allowed: within " +
                rope_figure(tol, 3) +
                " m, rope_length_tolerance_m): enter the rope lengths in the case";
    out.push_back(std::move(v));
  }
  if (!cfg.tilt_limit_deg) return out;
  const auto tilt = rest_tilt_rad(crane, live);
  if (!tilt || std::fabs(*tilt) * kRopeDegPerRad <= *cfg.tilt_limit_deg) return out;
  Violation v;
  v.kind = ViolationKind::Tilt;
  v.field = "tilt_limit_deg";
  v.value = *tilt * kRopeDegPerRad;
  v.limit = *cfg.tilt_limit_deg;
  v.message = "the payload tilts " + rope_figure(v.value, 2) +
              " deg at rest on the measured ropes (" + rope_figure(*live.rope_length_m[0], 3) +
              " m, " + rope_figure(*live.rope_length_m[1], 3) +
              " m; allowed: tilt_limit_deg = " + rope_figure(v.limit, 2) +
              " deg): level it with the hoists first";
  out.push_back(std::move(v));
  return out;
}

std::optional<Violation> check_hoisting(const MotionPlan& plan) {
  if (!plan.hoist) return std::nullopt;
  Violation v;
  v.kind = ViolationKind::Hoisting;
  v.field = "move.hoist";
  v.message =
      "the plan hoists during the move (move.hoist), and this controller drives the trolleys "
      "only: the ropes would keep their lengths while the shaping follows them. Hoist before "
      "or after the move, with the rope lengths entered in the case";
  return v;
}

}  // namespace dualcrane::drivers
