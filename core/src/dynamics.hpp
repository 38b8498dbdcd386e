// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "dualcrane/params.hpp"
#include "lanes.hpp"
#include "loop_closure.hpp"

// Inline templates throughout: these run once per integrator stage (T = double) and once per
// output sample in batches (T = Lanes); their cost is the latency of a few square roots and
// divisions, which only inlining and batching let overlap.
namespace dualcrane::detail {

// l1, l2: each crane's rope. Where the single-length model factored l out of a sum of both
// ropes' terms, the sum is kept with rope 2's term scaled by k = l2 / l1: with equal ropes
// k = 1 exactly, 1 * x = x, and every result is the single-length model's to the last bit.
struct PayloadModel {
  LoopGeometry geo;
  double l1, l2, k, a, b, m, J, g, m1, m2;
  double inv_lever;  // 1 / |A_i - P|
  explicit PayloadModel(const CraneParams& p)
      : PayloadModel(p, rope_lengths(p)[0], rope_lengths(p)[1]) {}
  // The crane with ropes of lengths l1_, l2_ at this instant (a hoisting move).
  PayloadModel(const CraneParams& p, double l1_, double l2_)
      : geo(l1_, l2_, p.attachment_half_span),
        l1(l1_),
        l2(l2_),
        k(l2 / l1),
        a(p.attachment_half_span),
        b(p.com_offset),
        m(p.payload_mass),
        J(p.payload_inertia),
        g(p.gravity),
        m1(p.trolley_masses[0]),
        m2(p.trolley_masses[1]),
        inv_lever(1 / std::sqrt(a * a + b * b)) {}
};

// What the payload's motion depends on at one instant. Trolley 1 is the origin: only the spacing
// and the relative velocity shape the loop, while both accelerations act on it.
template <class T>
struct BasicLoopDrive {
  T spacing{}, rel_velocity{};  // x2 - x1, v1 - v2
  T acc1{}, acc2{};
};
using LoopDrive = BasicLoopDrive<double>;

template <class T>
struct BasicLoopMotion {
  BasicLoopPose<T> pose;
  T th1_dot{}, th2_dot{}, th3_dot{};
  T th1_ddot{}, th3_ddot{};
  T pdd_x{}, pdd_y{};  // payload centre acceleration
};
using LoopMotion = BasicLoopMotion<double>;

// The ropes' rates while hoists change their lengths (a rheonomic constraint): l_i' [m/s] and
// l_i'' [m/s^2]. FixedRopes, the default, has none, and the model is the fixed-rope one to the
// last bit (the terms below are compiled out, not added as zeros).
struct FixedRopes {};
struct RopeRates {
  double l1_dot = 0, l2_dot = 0, l1_ddot = 0, l2_ddot = 0;
};

// The reduced equation of motion in theta1. With q = (theta1, theta2, theta3) on the manifold,
// q_dot = Gamma theta1_dot + w and q_ddot = Gamma theta1_ddot + kappa (Gamma spans the null space
// of Phi_q; w, kappa carry the trolleys' motion and the velocity products). Projecting Lagrange's
// equations with multipliers onto Gamma removes the constraint forces exactly:
//   (m |P_q Gamma|^2 + J Gamma3^2) theta1_ddot = -m (P_q Gamma).(c_P - g y) - J Gamma3 kappa3,
// c_P being the part of P_ddot that does not depend on theta1_ddot. theta2, theta3 come from the
// closed-form loop, so the constraints hold to rounding at every instant, with nothing to drift.
// (s1, c1) = (sin, cos) theta1. Returns false where the loop cannot assemble or is at a dead
// point (for a batch: in any lane).
// With RopeRates, the constraints' time derivatives gain the ropes' terms: q_dot's w carries
// -l1' u1 + l2' u2 and kappa the l'' and 2 l' theta_dot (Coriolis) terms; P_dot and P_ddot gain
// the same from P = ((x1 + x2)/2 + (l1 s1 + l2 s2)/2 - b s3, ...). The projection onto Gamma is
// unchanged: the virtual displacements are those at frozen time, with the ropes' lengths fixed
// (docs/model.md, "Hoisting").
template <class T, class Ropes = FixedRopes>
bool loop_motion(const PayloadModel& md, const BasicLoopDrive<T>& drive, const T& s1, const T& c1,
                 const T& th1_dot, BasicLoopMotion<T>& out, const Ropes& ropes = {}) {
  constexpr bool hoisting = std::is_same_v<Ropes, RopeRates>;
  const double l1 = md.l1, l2 = md.l2, k = md.k, a = md.a, b = md.b;
  BasicLoopPose<T>& q = out.pose;
  T inv_cos23;
  if (!close_loop(md.geo, drive.spacing, s1, c1, q, &inv_cos23)) return false;
  BasicDependentSolver<T> dep;
  if (!BasicDependentSolver<T>::make(md.geo, q, inv_cos23, dep)) return false;

  T g2, g3, w2, w3;
  dep.solve(-l1 * q.c1, l1 * q.s1, g2, g3);
  if constexpr (hoisting) {
    dep.solve(-drive.rel_velocity - ropes.l1_dot * q.s1 + ropes.l2_dot * q.s2,
              -ropes.l1_dot * q.c1 + ropes.l2_dot * q.c2, w2, w3);
  } else {
    dep.solve(-drive.rel_velocity, w2, w3);
  }
  const T th2_dot = g2 * th1_dot + w2;
  const T th3_dot = g3 * th1_dot + w3;

  const T v11 = th1_dot * th1_dot, v22 = th2_dot * th2_dot, v33 = th3_dot * th3_dot;
  // The sums below add the terms known early first and the late ones (theta2's and theta3's
  // rates, then kappa) last, and the inertia's reciprocal is taken while they are summed: this
  // chain is the latency of every integrator stage.
  T k2, k3;
  if constexpr (hoisting) {
    const double d1 = ropes.l1_dot, d2 = ropes.l2_dot, dd1 = ropes.l1_ddot, dd2 = ropes.l2_ddot;
    dep.solve((l1 * q.s1 * v11 - (drive.acc1 - drive.acc2)) +
                  (2 * a * q.c3 * v33 - l2 * q.s2 * v22) - dd1 * q.s1 - 2 * d1 * q.c1 * th1_dot +
                  dd2 * q.s2 + 2 * d2 * q.c2 * th2_dot,
              l1 * q.c1 * v11 + (2 * a * q.s3 * v33 - l2 * q.c2 * v22) - dd1 * q.c1 +
                  2 * d1 * q.s1 * th1_dot + dd2 * q.c2 - 2 * d2 * q.s2 * th2_dot,
              k2, k3);
  } else {
    dep.solve(
        (l1 * q.s1 * v11 - (drive.acc1 - drive.acc2)) + (2 * a * q.c3 * v33 - l2 * q.s2 * v22),
        l1 * q.c1 * v11 + (2 * a * q.s3 * v33 - l2 * q.c2 * v22), k2, k3);
  }

  // P = ((x1 + x2)/2 + (l1 s1 + l2 s2)/2 - b s3, (l1 c1 + l2 c2)/2 + b c3).
  const T pgx = 0.5 * l1 * (q.c1 + k * q.c2 * g2) - b * q.c3 * g3;
  const T pgy = -0.5 * l1 * (q.s1 + k * q.s2 * g2) - b * q.s3 * g3;
  const T inertia = md.m * (pgx * pgx + pgy * pgy) + md.J * g3 * g3;
  if (!all_of(inertia > 0.0)) return false;
  const T inv_inertia = 1.0 / inertia;
  T cpx = (0.5 * (drive.acc1 + drive.acc2) - 0.5 * l1 * (q.s1 * v11 + k * q.s2 * v22) +
           b * q.s3 * v33) +
          (0.5 * l2 * q.c2 * k2 - b * q.c3 * k3);
  T cpy_g = (-0.5 * l1 * (q.c1 * v11 + k * q.c2 * v22) - b * q.c3 * v33 - md.g) -
            (0.5 * l2 * q.s2 * k2 + b * q.s3 * k3);  // c_P,y - g
  if constexpr (hoisting) {
    cpx += 0.5 * (ropes.l1_ddot * q.s1 + ropes.l2_ddot * q.s2) +
           (ropes.l1_dot * q.c1 * th1_dot + ropes.l2_dot * q.c2 * th2_dot);
    cpy_g += 0.5 * (ropes.l1_ddot * q.c1 + ropes.l2_ddot * q.c2) -
             (ropes.l1_dot * q.s1 * th1_dot + ropes.l2_dot * q.s2 * th2_dot);
  }
  const T th1_ddot = -((md.J * g3) * k3 + (md.m * pgx) * cpx + (md.m * pgy) * cpy_g) * inv_inertia;

  out.th1_dot = th1_dot;
  out.th2_dot = th2_dot;
  out.th3_dot = th3_dot;
  out.th1_ddot = th1_ddot;
  out.th3_ddot = g3 * th1_ddot + k3;
  out.pdd_x = pgx * th1_ddot + cpx;
  out.pdd_y = pgy * th1_ddot + (cpy_g + md.g);
  return true;
}

inline bool loop_motion_at(const PayloadModel& md, const LoopDrive& drive, double th1,
                           double th1_dot, LoopMotion& out) {
  return loop_motion(md, drive, std::sin(th1), std::cos(th1), th1_dot, out);
}

// Rope tensions from Newton-Euler on the payload, m (P_ddot - g y) = -T1 u1 - T2 u2 and
// J theta3_ddot = sum (A_i - P) x (-T_i u_i). The three equations are consistent; using all of
// them keeps T1, T2 determined when the ropes are parallel (D = 2a), where the two force
// equations alone are singular.
template <class T>
void rope_tensions(const PayloadModel& md, const BasicLoopMotion<T>& mo, T& t1, T& t2) {
  const BasicLoopPose<T>& q = mo.pose;
  const double a = md.a, b = md.b;
  // Lever arms A_i - P; the moment row is scaled by their length so all rows weigh alike.
  const T r1x = -a * q.c3 + b * q.s3, r1y = -a * q.s3 - b * q.c3;
  const T r2x = a * q.c3 + b * q.s3, r2y = a * q.s3 - b * q.c3;
  const T m1 = (r1x * q.c1 - r1y * q.s1) * md.inv_lever;
  const T m2 = (r2x * q.c2 - r2y * q.s2) * md.inv_lever;
  const T f0 = -md.m * mo.pdd_x;
  const T f1 = -md.m * (mo.pdd_y - md.g);
  const T f2 = -md.J * md.inv_lever * mo.th3_ddot;
  // Normal equations of the 3x2 system [u1 u2; moment arms] (T1, T2) = f.
  const T n11 = q.s1 * q.s1 + q.c1 * q.c1 + m1 * m1;
  const T n12 = q.s1 * q.s2 + q.c1 * q.c2 + m1 * m2;
  const T n22 = q.s2 * q.s2 + q.c2 * q.c2 + m2 * m2;
  const T y1 = q.s1 * f0 + q.c1 * f1 + m1 * f2;
  const T y2 = q.s2 * f0 + q.c2 * f1 + m2 * f2;
  const T inv_det = 1.0 / (n11 * n22 - n12 * n12);
  t1 = (n22 * y1 - n12 * y2) * inv_det;
  t2 = (n11 * y2 - n12 * y1) * inv_det;
}

// Payload centre relative to trolley 1.
template <class T>
T payload_x_rel(const PayloadModel& md, const T& spacing, const BasicLoopPose<T>& q) {
  return 0.5 * spacing + 0.5 * md.l1 * (q.s1 + md.k * q.s2) - md.b * q.s3;
}

template <class T>
T payload_y(const PayloadModel& md, const BasicLoopPose<T>& q) {
  return 0.5 * md.l1 * (q.c1 + md.k * q.c2) + md.b * q.c3;
}

// Kinetic plus potential energy of the payload (V = -m g P_y); v_mean = (v1 + v2) / 2. With
// RopeRates the ropes' own rates add to the payload's velocity.
template <class T, class Ropes = FixedRopes>
T payload_energy(const PayloadModel& md, const BasicLoopMotion<T>& mo, const T& v_mean,
                 const Ropes& ropes = {}) {
  const BasicLoopPose<T>& q = mo.pose;
  const double l1 = md.l1, k = md.k, b = md.b;
  T vx = 0.5 * l1 * (q.c1 * mo.th1_dot + k * q.c2 * mo.th2_dot) - b * q.c3 * mo.th3_dot + v_mean;
  T vy = -0.5 * l1 * (q.s1 * mo.th1_dot + k * q.s2 * mo.th2_dot) - b * q.s3 * mo.th3_dot;
  if constexpr (std::is_same_v<Ropes, RopeRates>) {
    vx += 0.5 * (ropes.l1_dot * q.s1 + ropes.l2_dot * q.s2);
    vy += 0.5 * (ropes.l1_dot * q.c1 + ropes.l2_dot * q.c2);
  }
  return 0.5 * md.m * (vx * vx + vy * vy) + 0.5 * md.J * mo.th3_dot * mo.th3_dot -
         md.m * md.g * payload_y(md, q);
}

// 1 / |(s, c)|: a first-order Newton step is exact to rounding for the near-unit vectors the
// loop produces, and saves a square root and a division per sample.
template <class T>
T inverse_norm(const T& s, const T& c) {
  using std::abs;
  using std::sqrt;
  const T e = s * s + c * c - 1.0;
  if (all_of(abs(e) < 1e-8)) return 1.0 - 0.5 * e;
  return 1.0 / sqrt(1.0 + e);
}

inline double max_abs(double x, double y) {
  return std::max(std::abs(x), std::abs(y));
}
inline Lanes max_abs(const Lanes& x, const Lanes& y) {
  return x.abs().max(y.abs());
}

// max |constraint residual| of the angles atan2(s, c) the pose stands for: normalising the
// direction cosines reproduces sin and cos of those angles to rounding.
template <class T>
T pose_residual(const PayloadModel& md, const T& spacing, const BasicLoopPose<T>& q) {
  const T n1 = inverse_norm(q.s1, q.c1);
  const T n2 = inverse_norm(q.s2, q.c2);
  const T n3 = inverse_norm(q.s3, q.c3);
  const T r0 = md.l1 * q.s1 * n1 - md.l2 * q.s2 * n2 + 2 * md.a * q.c3 * n3 - spacing;
  const T r1 = md.l1 * q.c1 * n1 - md.l2 * q.c2 * n2 + 2 * md.a * q.s3 * n3;
  return max_abs(r0, r1);
}

}  // namespace dualcrane::detail
