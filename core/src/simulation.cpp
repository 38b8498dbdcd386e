// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "drive_pair.hpp"
#include "dualcrane/messages.hpp"
#include "dynamics.hpp"
#include "ode.hpp"
#include "sim_metrics.hpp"
#include "small_swing.hpp"

namespace dualcrane {

namespace {

using dualcrane::number_text;

constexpr double kPi = std::numbers::pi;
// Integration segments: the trajectories' acceleration jumps, which a Runge-Kutta step must
// not straddle (its error estimate would see the jump, not the solution's smoothness).
std::vector<double> segment_bounds(const Trajectory& a, const Trajectory& b, double duration) {
  std::vector<double> t{0.0};
  for (const Trajectory* tr : {&a, &b}) {
    for (double bp : tr->breakpoints()) {
      if (std::isfinite(bp) && bp > 0 && bp < duration) t.push_back(bp);
    }
  }
  t.push_back(duration);
  std::sort(t.begin(), t.end());
  std::vector<double> out;
  for (double x : t) {
    if (out.empty() || x - out.back() > 1e-9 * std::max(1.0, x)) out.push_back(x);
  }
  out.back() = duration;
  return out;
}

[[noreturn]] void cannot_assemble(const CraneParams& p, double t, double spacing, double th1) {
  const double deg = 180.0 / kPi;
  throw std::runtime_error(
      "the rope/payload linkage cannot assemble at t = " + figure_text(t) +
      " s (trolley spacing x2 - x1 = " + figure_text(spacing) + " m, theta1 = " +
      figure_text(th1 * deg) + " deg): two ropes of l = " + number_text(p.rope_length) +
      " m cannot hold attachment points 2a = " + number_text(2 * p.attachment_half_span) +
      " m apart there; the trolleys' motions must keep |x2 - x1 - 2a| well below 2l");
}

[[noreturn]] void cannot_follow(const CraneParams& p, double t, double spacing, double th1) {
  const double deg = 180.0 / kPi;
  throw std::runtime_error(
      "the rope/payload linkage cannot follow the trolleys beyond t = " + figure_text(t) +
      " s (trolley spacing x2 - x1 = " + figure_text(spacing) +
      " m, theta1 = " + figure_text(th1 * deg) +
      " deg): the integrator's step collapsed as the loop approached a configuration where it "
      "cannot assemble or locks (|x2 - x1 - 2a| near 2l = " +
      number_text(2 * p.rope_length) + " m, or a rope in line with the payload)");
}

struct MotionEnd {
  std::optional<std::size_t> last_moving;  // last grid index at which a trolley moves
  double time = 0;                         // the instant itself, refined between grid points
};

// Found from the trajectories alone, before integrating. The Trajectory contract (no motion
// after duration()) lets the backward scan start there instead of at the end of the run, which
// spares a trajectory evaluation per sample.
template <class GridTime>
MotionEnd find_motion_end(const detail::DrivePair& drives, GridTime&& grid_time,
                          std::size_t n_grid) {
  auto moving = [&](double t) { return drives.max_speed(t) > kStoppedSpeed; };
  // Start at the first grid instant after both motions are done.
  std::size_t k = n_grid;
  const double done = drives.motion_end();
  while (k > 0 && grid_time(k - 1) > done) --k;
  // A trajectory still moving after its own duration() breaks the contract; scan it all then.
  if (k < n_grid && moving(grid_time(k))) k = n_grid;
  while (!moving(grid_time(k))) {
    if (k == 0) return {};
    --k;
  }
  if (k == n_grid) return {k, grid_time(k)};
  double lo = grid_time(k), hi = grid_time(k + 1);
  for (int i = 0; i < 60 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (moving(mid) ? lo : hi) = mid;
  }
  return {k, lo};
}

class Run {
 public:
  Run(const CraneParams& p, const Trajectory& x1, const Trajectory& x2, const SimOptions& opt,
      SimResult& out)
      : p_(p),
        md_(p),
        drives_(x1, x2, p.trolley_spacing),
        opt_(opt),
        out_(out),
        theta1d_(out.equilibrium.theta1) {}

  // Output instants are queued and evaluated a batch at a time (see lanes.hpp); metrics and
  // samples still see them in time order.
  // (ref_th1, ref_s1, ref_c1): a nearby angle with its sine and cosine, from which the sample's
  // own are rotated (see sincos_near) instead of evaluated afresh.
  void observe(std::size_t k, double t, double th1, double th1_dot, double ref_th1, double ref_s1,
               double ref_c1) {
    bref_th1_[n_] = ref_th1;
    bref_s1_[n_] = ref_s1;
    bref_c1_[n_] = ref_c1;
    bk_[n_] = k;
    bt_[n_] = t;
    bth1_[n_] = th1;
    bth1_dot_[n_] = th1_dot;
    if (++n_ == detail::kLanes) flush();
  }

  void flush() {
    if (n_ == 0) return;
    detail::BasicLoopDrive<detail::Lanes> ld;
    detail::Lanes th1, ref_th1, ref_s1, ref_c1, th1_dot;
    for (int i = 0; i < detail::kLanes; ++i) {
      if (i < n_) {
        const detail::LoopDrive d = drives_.loop(bt_[i]);
        ld.spacing[i] = d.spacing;
        ld.rel_velocity[i] = d.rel_velocity;
        ld.acc1[i] = d.acc1;
        ld.acc2[i] = d.acc2;
      } else {  // unused lanes repeat the last instant, so they cannot fail on their own
        ld.spacing[i] = ld.spacing[n_ - 1];
        ld.rel_velocity[i] = ld.rel_velocity[n_ - 1];
        ld.acc1[i] = ld.acc1[n_ - 1];
        ld.acc2[i] = ld.acc2[n_ - 1];
      }
      const int j = std::min(i, n_ - 1);
      th1[i] = bth1_[j];
      ref_th1[i] = bref_th1_[j];
      ref_s1[i] = bref_s1_[j];
      ref_c1[i] = bref_c1_[j];
      th1_dot[i] = bth1_dot_[j];
    }
    detail::Lanes s1, c1;
    detail::sincos_near(th1, ref_th1, ref_s1, ref_c1, s1, c1);
    detail::BasicLoopMotion<detail::Lanes> mo;
    if (!detail::loop_motion(md_, ld, s1, c1, th1_dot, mo)) {
      // Some lane is at the edge of assembly: redo the batch lane by lane, which either names
      // the instant that fails or fills in the lanes that a rounding difference had tipped.
      for (int i = 0; i < detail::kLanes; ++i) {
        const int j = std::min(i, n_ - 1);
        const detail::LoopDrive d{ld.spacing[i], ld.rel_velocity[i], ld.acc1[i], ld.acc2[i]};
        detail::LoopMotion one;
        if (!detail::loop_motion_at(md_, d, bth1_[j], bth1_dot_[j], one)) {
          cannot_assemble(p_, bt_[j], d.spacing, bth1_[j]);
        }
        set_lane(mo, i, one);
      }
    }
    detail::Lanes ten1, ten2;
    detail::rope_tensions(md_, mo, ten1, ten2);
    // Energy in trolley 1's frame: the payload's energy whenever the trolleys are at rest (the
    // only case in which it is conserved), and it needs no trolley velocity per sample.
    const detail::Lanes frame_velocity = -0.5 * ld.rel_velocity;
    const detail::Lanes energy = detail::payload_energy(md_, mo, frame_velocity);
    const detail::Lanes residual = detail::pose_residual(md_, ld.spacing, mo.pose);
    for (int i = 0; i < n_; ++i) {
      const bool moving = motion_.last_moving && bk_[i] <= *motion_.last_moving;
      acc_.add(bth1_[i] - theta1d_, mo.pose.s3[i], mo.pose.c3[i], ten1[i], ten2[i], residual[i],
               energy[i], moving);
      if (opt_.record_samples) record(i, ld.spacing[i], mo, ten1[i], ten2[i]);
    }
    n_ = 0;
  }

  static void set_lane(detail::BasicLoopMotion<detail::Lanes>& mo, int i,
                       const detail::LoopMotion& one) {
    mo.pose.s1[i] = one.pose.s1;
    mo.pose.c1[i] = one.pose.c1;
    mo.pose.s2[i] = one.pose.s2;
    mo.pose.c2[i] = one.pose.c2;
    mo.pose.s3[i] = one.pose.s3;
    mo.pose.c3[i] = one.pose.c3;
    mo.th1_dot[i] = one.th1_dot;
    mo.th2_dot[i] = one.th2_dot;
    mo.th3_dot[i] = one.th3_dot;
    mo.th1_ddot[i] = one.th1_ddot;
    mo.th3_ddot[i] = one.th3_ddot;
    mo.pdd_x[i] = one.pdd_x;
    mo.pdd_y[i] = one.pdd_y;
  }

  void record(int i, double spacing, const detail::BasicLoopMotion<detail::Lanes>& mo, double ten1,
              double ten2) {
    const detail::DriveSample ds = drives_.sample(bt_[i]);
    const detail::LoopPose q{mo.pose.s1[i], mo.pose.c1[i], mo.pose.s2[i],
                             mo.pose.c2[i], mo.pose.s3[i], mo.pose.c3[i]};
    SimSample s{};
    s.t = bt_[i];
    s.x1 = ds.x1;
    s.x2 = ds.x2;
    s.v1 = ds.v1;
    s.v2 = ds.v2;
    s.a1 = ds.a1;
    s.a2 = ds.a2;
    const Angles ang{bth1_[i], std::atan2(q.s2, q.c2), std::atan2(q.s3, q.c3)};
    s.theta1 = ang.theta1;
    s.theta2 = ang.theta2;
    s.theta3 = ang.theta3;
    s.theta1_dot = bth1_dot_[i];
    s.payload_x = ds.x1 + detail::payload_x_rel(md_, spacing, q);
    s.payload_y = detail::payload_y(md_, q);
    s.tension1 = ten1;
    s.tension2 = ten2;
    s.force1 = md_.m1 * ds.a1 - ten1 * q.s1;
    s.force2 = md_.m2 * ds.a2 - ten2 * q.s2;
    s.residual = Linkage::residual(p_, ds.x1, ds.x2, ang);
    out_.samples.push_back(s);
  }

  void integrate(double th1_0, double th1_dot_0) {
    const double step = opt_.output_step;
    const auto n_grid = static_cast<std::size_t>(std::floor(opt_.duration / step + 1e-9));
    auto grid_time = [&](std::size_t k) {
      return std::min(static_cast<double>(k) * step, opt_.duration);
    };
    if (opt_.record_samples) out_.samples.reserve(n_grid + 1);

    const detail::SmallSwing sw = detail::small_swing(p_);
    const double omega = std::sqrt(std::max(sw.omega2, 1e-12));
    // An error in theta1_dot counts as the swing amplitude it would add, error / omega.
    const detail::OdeVec<2> tol{opt_.tolerance, opt_.tolerance * omega};
    detail::OdeControl ctl;
    ctl.fixed_step = opt_.fixed_step;
    // Never step across much of a swing: with nothing to resolve (a payload at rest) the error
    // estimate alone would let steps grow until rounding noise is amplified.
    ctl.max_step = kPi / (4 * omega);
    detail::OdeStats stats;

    motion_ = find_motion_end(drives_, grid_time, n_grid);
    detail::LoopMotion start;
    const detail::LoopDrive d0 = drives_.loop(0.0);
    if (!detail::loop_motion_at(md_, d0, th1_0, th1_dot_0, start)) {
      throw InputError("simulation.initial_state",
                       "simulation.initial_state: theta1 = " + number_text(th1_0 * 180 / kPi) +
                           " deg cannot be assembled with trolley spacing " +
                           number_text(d0.spacing) + " m (the initial swing is out of reach)");
    }
    observe(0, 0.0, th1_0, th1_dot_0, th1_0, std::sin(th1_0), std::cos(th1_0));
    std::size_t k = 1;
    detail::OdeVec<2> y{th1_0, th1_dot_0}, f{};
    double h = 0.04 * kPi / omega;  // a fiftieth of a period; the controller adapts it
    double fail_t = 0, fail_spacing = 0, fail_th1 = th1_0;

    const std::vector<double> bounds = segment_bounds(x1_(), x2_(), opt_.duration);
    for (std::size_t seg = 0; seg + 1 < bounds.size(); ++seg) {
      const double ta = bounds[seg], tb = bounds[seg + 1];
      // Stage times are nudged inside the segment for the drives only, so that a jump exactly at
      // a bound is seen from the segment's own side whatever the trajectory does at the jump.
      const double lo = std::nextafter(ta, tb), hi = std::nextafter(tb, ta);
      auto rhs = [&](double t, const detail::OdeVec<2>& yy, detail::OdeVec<2>& ff) {
        const detail::LoopDrive ld = drives_.loop(std::clamp(t, lo, hi));
        detail::LoopMotion mo;
        last_s1_ = std::sin(yy[0]);
        last_c1_ = std::cos(yy[0]);
        if (!detail::loop_motion(md_, ld, last_s1_, last_c1_, yy[1], mo)) {
          fail_t = t;
          fail_spacing = ld.spacing;
          fail_th1 = yy[0];
          return false;
        }
        ff[0] = yy[1];
        ff[1] = mo.th1_ddot;
        return true;
      };
      ++stats.rhs_evaluations;
      if (!rhs(ta, y, f)) cannot_assemble(p_, fail_t, fail_spacing, fail_th1);

      auto on_step = [&](double t0, const detail::OdeVec<2>& y0, const detail::OdeVec<2>& f0,
                         double t1, const detail::OdeVec<2>& y1, const detail::OdeVec<2>& f1) {
        if (k > n_grid || grid_time(k) > t1) return;
        const detail::QuinticHermite dense(y0[0], y0[1], f0[1], y1[0], y1[1], f1[1], t1 - t0);
        for (; k <= n_grid && grid_time(k) <= t1; ++k) {
          const double tk = grid_time(k);
          const double s = (tk - t0) / (t1 - t0);
          // The last right-hand side evaluated was the FSAL stage at (t1, y1).
          observe(k, tk, dense.position(s), dense.velocity(s), y1[0], last_s1_, last_c1_);
        }
      };
      const detail::OdeStatus st =
          detail::integrate_dp54<2>(rhs, ta, tb, y, f, h, tol, ctl, on_step, stats);
      if (st != detail::OdeStatus::Ok) {
        if (st == detail::OdeStatus::RhsFailed) {
          cannot_assemble(p_, fail_t, fail_spacing, fail_th1);
        }
        cannot_follow(p_, stats.t_reached, drives_.loop(stats.t_reached).spacing, y[0]);
      }
    }
    for (; k <= n_grid; ++k) {
      observe(k, grid_time(k), y[0], y[1], y[0], std::sin(y[0]), std::cos(y[0]));
    }
    flush();
    out_.rhs_evaluations = stats.rhs_evaluations;

    const double scale = p_.payload_mass * p_.gravity * p_.rope_length;
    out_.metrics = acc_.finish(motion_.time, scale);
  }

 private:
  const Trajectory& x1_() const { return drives_.first(); }
  const Trajectory& x2_() const { return drives_.second(); }

  const CraneParams& p_;
  detail::PayloadModel md_;
  detail::DrivePair drives_;
  const SimOptions& opt_;
  SimResult& out_;
  double theta1d_;
  detail::MetricAccumulator acc_;
  std::array<std::size_t, detail::kLanes> bk_{};
  std::array<double, detail::kLanes> bt_{}, bth1_{}, bth1_dot_{}, bref_th1_{}, bref_s1_{},
      bref_c1_{};
  double last_s1_ = 0, last_c1_ = 1;
  MotionEnd motion_;
  int n_ = 0;
};

}  // namespace

SimResult simulate_from(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                        double dtheta1, double theta1_dot, const SimOptions& opt) {
  require_valid(p);
  require_valid(opt);
  if (!std::isfinite(dtheta1) || !std::isfinite(theta1_dot)) {
    throw InputError("simulation.initial_state",
                     "simulation.initial_state = (" + number_text(dtheta1) + " rad, " +
                         number_text(theta1_dot) + " rad/s) is not finite");
  }
  SimResult out;
  out.equilibrium = Linkage::equilibrium(p);
  Run run(p, x1_traj, x2_traj, opt, out);
  run.integrate(out.equilibrium.theta1 + dtheta1, theta1_dot);
  return out;
}

SimResult simulate(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                   const SimOptions& opt) {
  return simulate_from(p, x1_traj, x2_traj, 0.0, 0.0, opt);
}

}  // namespace dualcrane
