// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/plant.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "dualcrane/angles.hpp"
#include "dualcrane/linkage.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/periods.hpp"
#include "dynamics.hpp"

namespace dualcrane {

namespace {

void check_options(const PlantOptions& o) {
  if (!std::isfinite(o.swing_damping) || !(o.swing_damping >= 0) ||
      o.swing_damping > kMaxSwingDamping) {
    throw InputError("plant.swing_damping",
                     out_of_range_text("plant.swing_damping", o.swing_damping, "",
                                       bounds_text(0, true, kMaxSwingDamping, true)));
  }
  if (!std::isfinite(o.max_step) || !(o.max_step > 0) || o.max_step > kMaxPlantStep) {
    throw InputError("plant.max_step",
                     out_of_range_text("plant.max_step", o.max_step, "s",
                                       bounds_text(0, false, kMaxPlantStep, true, "s")));
  }
}

void require_finite(const char* what, double t, double x1, double v1, double x2, double v2) {
  if (std::isfinite(t) && std::isfinite(x1) && std::isfinite(v1) && std::isfinite(x2) &&
      std::isfinite(v2)) {
    return;
  }
  throw std::invalid_argument(std::string(what) + ": the time and the trolleys' positions and " +
                              "velocities must be finite numbers (t = " + number_text(t) +
                              " s, x1 = " + number_text(x1) + " m, v1 = " + number_text(v1) +
                              " m/s, x2 = " + number_text(x2) + " m, v2 = " + number_text(v2) +
                              " m/s)");
}

[[noreturn]] void cannot_assemble(const CraneParams& p, double t, double spacing, double th1) {
  throw std::runtime_error(
      "payload plant: the rope/payload linkage cannot assemble at t = " + figure_text(t) +
      " s (trolley spacing x2 - x1 = " + figure_text(spacing) + " m, theta1 = " +
      figure_text(th1 * kDegPerRad) + " deg): two ropes of " + rope_lengths_text(p) +
      " cannot hold attachment points 2a = " + number_text(2 * p.attachment_half_span) +
      " m apart there, or the loop is locked (a rope in line with the payload); the plant keeps "
      "its state at t = " +
      figure_text(t) + " s before this step");
}

// Classical RK4 on (theta1, theta1_dot) over `dt` in equal steps of at most `max_step`;
// accel(tau, th1, th1_dot, out) gives theta1'' at tau into the interval, false where the loop
// cannot assemble (then so is this, q and w part-way).
template <class Accel>
bool rk4_steps(double dt, double max_step, double& q, double& w, Accel&& accel) {
  const auto n = std::max(static_cast<long>(std::ceil(dt / max_step * (1 - 1e-12))), 1L);
  const double h = dt / static_cast<double>(n);
  for (long i = 0; i < n; ++i) {
    const double tau = static_cast<double>(i) * h;
    double k1, k2, k3, k4;
    const bool ok = accel(tau, q, w, k1) &&
                    accel(tau + 0.5 * h, q + 0.5 * h * w, w + 0.5 * h * k1, k2) &&
                    accel(tau + 0.5 * h, q + 0.5 * h * (w + 0.5 * h * k1), w + 0.5 * h * k2, k3) &&
                    accel(tau + h, q + h * (w + 0.5 * h * k2), w + h * k3, k4);
    if (!ok) return false;
    const double w1 = w + 0.5 * h * k1, w2 = w + 0.5 * h * k2, w3 = w + h * k3;
    q += h / 6 * (w + 2 * w1 + 2 * w2 + w3);
    w += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return true;
}

// theta1 and its rate over `dt` from a step's start at t0: the model's theta1'' at each stage
// (motion(tau, th1, th1_dot, mo) -> {assembled, spacing}) plus the viscous term of `opt`.
// Throws cannot_assemble's error where the loop does not close.
template <class Motion>
void integrate_swing(const CraneParams& p, double t0, double dt, const PlantOptions& opt,
                     double omega_n, double& q, double& w, Motion&& motion) {
  const double damp = 2 * opt.swing_damping * omega_n;
  double fail_tau = 0, fail_spacing = 0, fail_th1 = 0;
  auto accel = [&](double tau, double th1, double th1_dot, double& out) {
    detail::LoopMotion mo;
    const auto [ok, spacing] = motion(tau, th1, th1_dot, mo);
    if (!ok || !std::isfinite(mo.th1_ddot)) {
      fail_tau = tau;
      fail_spacing = spacing;
      fail_th1 = th1;
      return false;
    }
    out = mo.th1_ddot - damp * th1_dot;
    return true;
  };
  if (!rk4_steps(dt, opt.max_step, q, w, accel))
    cannot_assemble(p, t0 + fail_tau, fail_spacing, fail_th1);
}

// The rest at spacing `spacing`: the level payload of eq. 5 with equal ropes, tilted otherwise.
double equilibrium_at(const CraneParams& p, double spacing) {
  CraneParams q = p;
  q.trolley_spacing = spacing;
  return Linkage::equilibrium(q).theta1;
}

}  // namespace

PayloadPlant::PayloadPlant(const CraneParams& p, double t0, double x1, double x2, PlantOptions opt)
    : p_(p), opt_(opt) {
  require_valid(p);
  check_options(opt);
  require_finite("PayloadPlant", t0, x1, 0, x2, 0);
  // The plant's own crane is the one the trolleys actually stand at: its spacing is x2 - x1.
  p_.trolley_spacing = x2 - x1;
  const std::vector<ValidationIssue> issues = validate(p_, "crane.");
  if (!issues.empty()) {
    throw std::runtime_error("payload plant: the payload cannot hang at rest with the trolleys " +
                             figure_text(x2 - x1) + " m apart (x1 = " + number_text(x1) +
                             " m, x2 = " + number_text(x2) + " m): " + issues.front().message);
  }
  const Periods per = compute_periods(p_);
  omega_n_ = 2 * kPi / per.linearized_s;
  omega_l_ = rope_lengths(p_);
  if (!std::isfinite(omega_n_) || !(omega_n_ > 0)) {
    throw std::runtime_error("payload plant: the swing has no linearised frequency at spacing " +
                             figure_text(x2 - x1) + " m (linearised period " +
                             figure_text(per.linearized_s) + " s)");
  }
  s_.t = t0;
  s_.x1 = x1;
  s_.x2 = x2;
  s_.theta1_eq = equilibrium_at(p_, x2 - x1);
  s_.theta1 = s_.theta1_eq;
  s_.theta1_dot = 0;
  s_.l1 = rope_lengths(p_)[0];
  s_.l2 = rope_lengths(p_)[1];
  // Fills theta2, theta3 and the static tensions (zero interval: zero accelerations).
  const detail::PayloadModel md(p_);
  detail::LoopMotion mo;
  if (!detail::loop_motion_at(md, {x2 - x1, 0.0, 0.0, 0.0}, s_.theta1, 0.0, mo)) {
    cannot_assemble(p_, t0, x2 - x1, s_.theta1);
  }
  s_.theta2 = std::atan2(mo.pose.s2, mo.pose.c2);
  s_.theta3 = std::atan2(mo.pose.s3, mo.pose.c3);
  detail::rope_tensions(md, mo, s_.tension1, s_.tension2);
  s_.l1 = rope_lengths(p_)[0];
  s_.l2 = rope_lengths(p_)[1];
}

void PayloadPlant::advance(double t, double x1, double v1, double x2, double v2) {
  require_finite("PayloadPlant::advance", t, x1, v1, x2, v2);
  if (!(t > s_.t)) return;
  if (s_.l1_dot != 0 || s_.l2_dot != 0) {
    // Hoists that were moving stop here (a rope's rate falls to 0 over the substep).
    return advance(t, x1, v1, x2, v2, RopeMotion{s_.l1, 0.0, s_.l2, 0.0});
  }
  const double dt = t - s_.t;
  // One drive substep: constant acceleration from the previous velocity to the new one.
  const double a1 = (v1 - s_.v1) / dt, a2 = (v2 - s_.v2) / dt;
  const double x1p = s_.x1, x2p = s_.x2, v1p = s_.v1, v2p = s_.v2;
  auto drive_at = [&](double tau) {
    const double xx1 = x1p + tau * (v1p + 0.5 * a1 * tau);
    const double xx2 = x2p + tau * (v2p + 0.5 * a2 * tau);
    return detail::LoopDrive{xx2 - xx1, (v1p + a1 * tau) - (v2p + a2 * tau), a1, a2};
  };

  const detail::PayloadModel md(p_);
  double q = s_.theta1, w = s_.theta1_dot;
  integrate_swing(p_, s_.t, dt, opt_, omega_n_, q, w,
                  [&](double tau, double th1, double th1_dot, detail::LoopMotion& mo) {
                    const detail::LoopDrive d = drive_at(tau);
                    return std::pair{detail::loop_motion_at(md, d, th1, th1_dot, mo), d.spacing};
                  });

  // The caller's positions are the truth for the trolleys: the loop is closed at them.
  const detail::LoopDrive end{x2 - x1, v1 - v2, a1, a2};
  detail::LoopMotion mo;
  if (!std::isfinite(q) || !std::isfinite(w) || !detail::loop_motion_at(md, end, q, w, mo)) {
    cannot_assemble(p_, t, x2 - x1, q);
  }
  s_.t = t;
  s_.x1 = x1;
  s_.x2 = x2;
  s_.v1 = v1;
  s_.v2 = v2;
  s_.theta1 = q;
  s_.theta1_dot = w;
  s_.theta2 = std::atan2(mo.pose.s2, mo.pose.c2);
  s_.theta3 = std::atan2(mo.pose.s3, mo.pose.c3);
  s_.theta1_eq = equilibrium_at(p_, x2 - x1);
  // The ropes carry the conservative model's forces; the damping is not attributed to them.
  detail::rope_tensions(md, mo, s_.tension1, s_.tension2);
}

}  // namespace dualcrane

namespace dualcrane {

namespace {

void require_ropes(const RopeMotion& r) {
  if (std::isfinite(r.l1) && std::isfinite(r.l2) && std::isfinite(r.l1_dot) &&
      std::isfinite(r.l2_dot) && r.l1 > 0 && r.l2 > 0)
    return;
  throw std::invalid_argument(
      "PayloadPlant::advance: the ropes' lengths must be finite and > 0 "
      "and their rates finite (l1 = " +
      number_text(r.l1) + " m, l1' = " + number_text(r.l1_dot) + " m/s, l2 = " + number_text(r.l2) +
      " m, l2' = " + number_text(r.l2_dot) + " m/s)");
}

}  // namespace

void PayloadPlant::advance(double t, double x1, double v1, double x2, double v2,
                           const RopeMotion& ropes) {
  require_finite("PayloadPlant::advance", t, x1, v1, x2, v2);
  require_ropes(ropes);
  if (!(t > s_.t)) return;
  const double dt = t - s_.t;
  const double a1 = (v1 - s_.v1) / dt, a2 = (v2 - s_.v2) / dt;
  const double b1 = (ropes.l1_dot - s_.l1_dot) / dt, b2 = (ropes.l2_dot - s_.l2_dot) / dt;
  const PlantState from = s_;
  auto drive_at = [&](double tau) {
    const double xx1 = from.x1 + tau * (from.v1 + 0.5 * a1 * tau);
    const double xx2 = from.x2 + tau * (from.v2 + 0.5 * a2 * tau);
    return detail::LoopDrive{xx2 - xx1, (from.v1 + a1 * tau) - (from.v2 + a2 * tau), a1, a2};
  };
  auto model_at = [&](double tau, detail::RopeRates& rates) {
    rates = {from.l1_dot + b1 * tau, from.l2_dot + b2 * tau, b1, b2};
    return detail::PayloadModel(p_, from.l1 + tau * (from.l1_dot + 0.5 * b1 * tau),
                                from.l2 + tau * (from.l2_dot + 0.5 * b2 * tau));
  };
  double q = s_.theta1, w = s_.theta1_dot;
  integrate_swing(p_, s_.t, dt, opt_, omega_n_, q, w,
                  [&](double tau, double th1, double th1_dot, detail::LoopMotion& mo) {
                    const detail::LoopDrive d = drive_at(tau);
                    detail::RopeRates rates;
                    const detail::PayloadModel md = model_at(tau, rates);
                    return std::pair{detail::loop_motion(md, d, std::sin(th1), std::cos(th1),
                                                         th1_dot, mo, rates),
                                     d.spacing};
                  });
  // The caller's trolleys and ropes are the truth at t: the loop is closed at them.
  CraneParams at_end = p_;
  set_rope_lengths(at_end, ropes.l1, ropes.l2);
  const detail::PayloadModel md(at_end, ropes.l1, ropes.l2);
  const detail::RopeRates rates{ropes.l1_dot, ropes.l2_dot, b1, b2};
  detail::LoopMotion mo;
  if (!std::isfinite(q) || !std::isfinite(w) ||
      !detail::loop_motion(md, {x2 - x1, v1 - v2, a1, a2}, std::sin(q), std::cos(q), w, mo,
                           rates)) {
    cannot_assemble(at_end, t, x2 - x1, q);
  }
  const auto old = rope_lengths(p_);
  p_ = at_end;
  s_ = {t, x1, x2, v1, v2, q, 0, 0, w, 0, 0, 0, ropes.l1, ropes.l2, ropes.l1_dot, ropes.l2_dot};
  s_.theta2 = std::atan2(mo.pose.s2, mo.pose.c2);
  s_.theta3 = std::atan2(mo.pose.s3, mo.pose.c3);
  detail::rope_tensions(md, mo, s_.tension1, s_.tension2);
  try {
    s_.theta1_eq = equilibrium_at(p_, x2 - x1);
    // The damping's frequency follows the ropes (a centimetre moves it by 0.05 %: let it lag).
    if (std::fabs(old[0] - ropes.l1) + std::fabs(old[1] - ropes.l2) > 0 &&
        std::fabs(omega_l_[0] - ropes.l1) + std::fabs(omega_l_[1] - ropes.l2) > 0.01) {
      omega_n_ = 2 * kPi / compute_periods(p_).linearized_s;
      omega_l_ = {ropes.l1, ropes.l2};
    }
  } catch (const std::exception&) {
    // No rest on these ropes at this spacing (out of the table's range): keep the last figures.
  }
}

}  // namespace dualcrane
