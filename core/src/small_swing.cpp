// SPDX-License-Identifier: GPL-3.0-or-later
#include "small_swing.hpp"

#include <cmath>

#include "loop_closure.hpp"

namespace dualcrane::detail {

// Derivatives along the constraint manifold by implicit differentiation of Phi(q(theta1)) = 0:
// first order Phi_q q' = 0, second order Phi_q q'' + q'^T Phi_qq q' = 0 (q = (theta1, 2, 3)),
// exact to rounding, so no finite-difference step has to be tuned per geometry.
SmallSwing small_swing(const CraneParams& p) {
  const double l = p.rope_length, a = p.attachment_half_span, b = p.com_offset;
  const double m = p.payload_mass, g = p.gravity;
  SmallSwing out;
  out.theta1d = std::asin((p.trolley_spacing - 2 * a) / (2 * l));
  const LoopGeometry geo(l, a);
  LoopPose q;
  DependentSolver dep{};
  double inv_cos23 = 0;
  if (!close_loop(geo, p.trolley_spacing, std::sin(out.theta1d), std::cos(out.theta1d), q,
                  &inv_cos23) ||
      !DependentSolver::make(geo, q, inv_cos23, dep)) {
    out.stiffness = out.omega2 = std::nan("");
    return out;
  }
  double g2 = 0, g3 = 0;
  dep.solve(-l * q.c1, l * q.s1, g2, g3);
  const double h0 = -l * q.s1 + l * q.s2 * g2 * g2 - 2 * a * q.c3 * g3 * g3;
  const double h1 = -l * q.c1 + l * q.c2 * g2 * g2 - 2 * a * q.s3 * g3 * g3;
  double z2 = 0, z3 = 0;
  dep.solve(-h0, -h1, z2, z3);

  // P_y = l (c1 + c2) / 2 + b c3 and V = -m g P_y.
  const double rope_curv = 0.5 * l * (-q.c1 - q.c2 * g2 * g2 - q.s2 * z2);
  const double body_curv = -q.c3 * g3 * g3 - q.s3 * z3;
  out.gamma2 = g2;
  out.gamma3 = g3;
  out.stiffness_at_zero_offset = -m * g * rope_curv;
  out.stiffness_per_offset = -m * g * body_curv;
  out.stiffness = out.stiffness_at_zero_offset + b * out.stiffness_per_offset;

  const double px = 0.5 * l * (q.c1 + q.c2 * g2) - b * q.c3 * g3;
  const double py = -0.5 * l * (q.s1 + q.s2 * g2) - b * q.s3 * g3;
  out.inertia = m * (px * px + py * py) + p.payload_inertia * g3 * g3;
  out.omega2 = out.stiffness / out.inertia;
  return out;
}

}  // namespace dualcrane::detail
