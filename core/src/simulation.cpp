// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "drive_pair.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"
#include "dynamics.hpp"
#include "ode.hpp"
#include "segment_bounds.hpp"
#include "sim_metrics.hpp"
#include "small_swing.hpp"

namespace dualcrane {

namespace {

using dualcrane::number_text;

[[noreturn]] void cannot_assemble(const CraneParams& p, double t, double spacing, double th1) {
  const double deg = 180.0 / kPi;
  throw std::runtime_error(
      "the rope/payload linkage cannot assemble at t = " + figure_text(t) +
      " s (trolley spacing x2 - x1 = " + figure_text(spacing) +
      " m, theta1 = " + figure_text(th1 * deg) + " deg): two ropes of " + rope_lengths_text(p) +
      " cannot hold attachment points 2a = " + number_text(2 * p.attachment_half_span) +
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
// after duration(), and below a speed after stopped_after(speed)) lets the backward scan start
// there instead of at the end of the run, which spares a trajectory evaluation per sample (the
// paper's exponential move is within 1 um only 4 s after it is slower than 1 mm/s).
template <class GridTime>
MotionEnd find_motion_end(const detail::DrivePair& drives, GridTime&& grid_time,
                          std::size_t n_grid) {
  // > 0 while a trolley moves.
  auto excess = [&](double t) { return drives.max_speed(t) - kStoppedSpeed; };
  auto moving = [&](double t) { return excess(t) > 0; };
  // Start at the first grid instant after both trolleys are stopped. The bound is asked for a
  // slightly lower speed, so that rounding in a sum of impulses cannot tip a speed over it.
  std::size_t k = n_grid;
  const double done =
      std::min(drives.motion_end(), drives.stopped_after(kStoppedSpeed * (1 - 1e-9)));
  while (k > 0 && grid_time(k - 1) > done) --k;
  // A trajectory still moving after its own bound breaks the contract; scan it all then.
  if (k < n_grid && moving(grid_time(k))) k = n_grid;
  while (!moving(grid_time(k))) {
    if (k == 0) return {};
    --k;
  }
  if (k == n_grid) return {k, grid_time(k)};
  // The instant itself, to 1e-12 s, by regula falsi with the Illinois modification (the end
  // of the bracket that stays has its value halved, so both ends close in): on a smooth speed
  // that takes a handful of trajectory evaluations where bisection takes about 33. An iterate
  // outside the bracket (rounding) falls back to the midpoint.
  double lo = grid_time(k), hi = grid_time(k + 1);
  double f_lo = excess(lo), f_hi = excess(hi);
  int kept = 0;  // +1: lo was kept last time, -1: hi was
  for (int i = 0; i < 60 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    double mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    const double f = excess(mid);
    if (f > 0) {
      lo = mid;
      f_lo = f;
      if (kept == -1) f_hi *= 0.5;
      kept = -1;
    } else {
      hi = mid;
      f_hi = f;
      if (kept == 1) f_lo *= 0.5;
      kept = 1;
    }
  }
  return {k, lo};
}

// Margins around a located extremum, in output steps: the grid instants within them are
// evaluated. theta1's dense output is exactly what the grid samples, so one step (the instants
// either side) suffices; theta3's and the tensions' curves per step are approximations (a Hermite
// from the step's ends, a cubic through four of its instants) whose extremum may sit a little
// off, and a wider margin absorbs that.
constexpr double kTheta1Margin = 1.0;
constexpr double kTheta3Margin = 1.5;
constexpr double kTensionMargin = 2.0;
// Steps with fewer output instants than this are evaluated at all of them.
constexpr std::size_t kMinAnalysedInstants = 5;

// An output instant: grid index k at time t, theta1 and its rate there, and a nearby angle
// with its sine and cosine (ref_*), from which the instant's own are rotated (see
// sincos_near) instead of evaluated afresh.
struct Instant {
  std::size_t k;
  double t, th1, th1_dot;
  double ref_th1, ref_s1, ref_c1;
};
// What an instant is evaluated for. `metric`: it counts for the metrics; `record`: it is
// recorded as a sample (recorded instants arrive in time order); `node` >= 0: its tensions
// feed a step's tension curve (see TensionStep).
struct InstantUse {
  bool metric = true;
  bool record = true;
  int node = -1;
};
// An instant recorded already, or the image of one (see repeat_swing): for the metrics only.
constexpr InstantUse kMetricOnly{true, false, -1};

class Run {
 public:
  Run(const CraneParams& p, const Trajectory& x1, const Trajectory& x2, const SimOptions& opt,
      SimResult& out)
      : p_(p),
        md_(p),
        drives_(x1, x2, p.trolley_spacing),
        opt_(opt),
        out_(out),
        theta1d_(out.equilibrium.theta1),
        tilted_(out.equilibrium.theta3 != 0),
        tilt_s_(std::sin(out.equilibrium.theta3)),
        tilt_c_(std::cos(out.equilibrium.theta3)),
        every_(opt.metric_sampling == MetricSampling::EveryInstant),
        repeat_(opt.repeat_free_swing && !every_ && !opt.record_samples),
        rest_(drives_.motion_end()) {}

  // Output instants are queued and evaluated a batch at a time (see lanes.hpp).
  void observe(const Instant& in, InstantUse use = {}) {
    bref_th1_[n_] = in.ref_th1;
    bref_s1_[n_] = in.ref_s1;
    bref_c1_[n_] = in.ref_c1;
    bk_[n_] = in.k;
    bt_[n_] = in.t;
    bth1_[n_] = in.th1;
    bth1_dot_[n_] = in.th1_dot;
    bmetric_[n_] = use.metric;
    brec_[n_] = use.record && opt_.record_samples;
    bnode_[n_] = use.node;
    if (++n_ == detail::kLanes) flush();
  }

  void flush() {
    if (n_ == 0) return;
    out_.instants_evaluated += static_cast<std::size_t>(n_);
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
    std::array<int, detail::kLanes> completed{};
    int n_completed = 0;
    for (int i = 0; i < n_; ++i) {
      // theta3's metrics are about the rest attitude: (s3, c3) turned back by a tilted rest.
      double s3 = mo.pose.s3[i], c3 = mo.pose.c3[i];
      if (tilted_) {
        const double s = s3 * tilt_c_ - c3 * tilt_s_;
        c3 = c3 * tilt_c_ + s3 * tilt_s_;
        s3 = s;
      }
      if (every_) {
        const bool moving = motion_.last_moving && bk_[i] <= *motion_.last_moving;
        acc_.add(bth1_[i] - theta1d_, s3, c3, ten1[i], ten2[i], residual[i], energy[i], moving);
      } else if (bmetric_[i]) {
        ext_.add(bk_[i], bth1_[i] - theta1d_, s3, c3, ten1[i], ten2[i], residual[i], energy[i]);
      }
      if (brec_[i]) record(i, ld.spacing[i], mo, ten1[i], ten2[i]);
      if (bnode_[i] >= 0) {
        TensionStep& st = steps_[static_cast<std::size_t>(bnode_[i] / 2)];
        const int at = 1 + bnode_[i] % 2;  // nodes 1 and 2: the step's first and last instant
        st.ten1[at] = ten1[i];
        st.ten2[at] = ten2[i];
        if (--st.pending == 0) completed[n_completed++] = bnode_[i] / 2;
      }
    }
    n_ = 0;
    for (int c = 0; c < n_completed; ++c) analyse_tensions(completed[c]);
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
    const Angles ang{bth1_[i], std::atan2(q.s2, q.c2), std::atan2(q.s3, q.c3)};
    out_.samples.push_back({.t = bt_[i],
                            .x1 = ds.x1,
                            .x2 = ds.x2,
                            .v1 = ds.v1,
                            .v2 = ds.v2,
                            .a1 = ds.a1,
                            .a2 = ds.a2,
                            .theta1 = ang.theta1,
                            .theta2 = ang.theta2,
                            .theta3 = ang.theta3,
                            .theta1_dot = bth1_dot_[i],
                            .payload_x = ds.x1 + detail::payload_x_rel(md_, spacing, q),
                            .payload_y = detail::payload_y(md_, q),
                            .tension1 = ten1,
                            .tension2 = ten2,
                            .force1 = md_.m1 * ds.a1 - ten1 * q.s1,
                            .force2 = md_.m2 * ds.a2 - ten2 * q.s2,
                            .residual = Linkage::residual(p_, ds.x1, ds.x2, ang),
                            .l1 = md_.l1,
                            .l2 = md_.l2});
  }

  void integrate(double th1_0, double th1_dot_0) {
    n_grid_ = static_cast<std::size_t>(std::floor(opt_.duration / opt_.output_step + 1e-9));
    if (opt_.record_samples) out_.samples.reserve(n_grid_ + 1);
    const Stepping sp = stepping();
    detail::OdeStats stats;
    start(th1_0, th1_dot_0);
    detail::OdeVec<2> y{th1_0, th1_dot_0}, f{};
    double h = 0.04 * kPi / sp.omega;  // a fiftieth of a period; the controller adapts it
    fail_ = {0, 0, th1_0};

    bool stopped = false;
    for (detail::SegmentBounds bounds(x1_(), x2_(), opt_.duration); bounds.next();) {
      const detail::OdeStatus st =
          integrate_segment(bounds.from(), bounds.to(), sp, y, f, h, stats);
      if (st == detail::OdeStatus::Stopped) {
        stopped = true;
        break;
      }
      if (st != detail::OdeStatus::Ok) {
        if (st == detail::OdeStatus::RhsFailed) {
          cannot_assemble(p_, fail_.t, fail_.spacing, fail_.th1);
        }
        cannot_follow(p_, stats.t_reached, drives_.loop(stats.t_reached).spacing, y[0]);
      }
    }
    finish(stopped, y, stats);
  }

 private:
  // The integrator's tolerances and step limits, from the swing's small-oscillation frequency.
  struct Stepping {
    detail::OdeVec<2> tol;
    detail::OdeControl ctl;
    double omega;        // [rad/s]
    bool previous_core;  // the Dormand-Prince 5(4) pair instead of Verner's 6(5)
  };
  Stepping stepping() const {
    const detail::SmallSwing sw = detail::small_swing(p_);
    Stepping sp;
    sp.omega = std::sqrt(std::max(sw.omega2, 1e-12));
    // An error in theta1_dot counts as the swing amplitude it would add, error / omega.
    sp.tol = {opt_.tolerance, opt_.tolerance * sp.omega};
    sp.ctl.fixed_step = opt_.fixed_step;
    // Never step across much of a swing: with nothing to resolve (a payload at rest) the error
    // estimate alone would let steps grow until rounding noise is amplified. A quarter period for
    // the 6(5) pair, whose steps are accuracy-limited below that on the paper's moves (an eighth
    // cut its residual-phase steps short); the previous core keeps its eighth.
    sp.previous_core = opt_.method == OdeMethod::DormandPrince54;
    sp.ctl.max_step = kPi / ((sp.previous_core ? 4 : 2) * sp.omega);
    return sp;
  }

  // Before the first step: the motion's end, the residual window, and the initial state as the
  // first output instant.
  void start(double th1_0, double th1_dot_0) {
    motion_ = find_motion_end(
        drives_, [&](std::size_t k) { return grid_time(k); }, n_grid_);
    // The residual-swing window: the instants after the last one at which a trolley moves (the
    // last instant, if they never stop).
    res_from_ = motion_.last_moving ? std::min(*motion_.last_moving + 1, n_grid_) : 0;
    ext_ = detail::ExtremaAccumulator(res_from_);
    detail::LoopMotion start;
    const detail::LoopDrive d0 = drives_.loop(0.0);
    if (!detail::loop_motion_at(md_, d0, th1_0, th1_dot_0, start)) {
      throw InputError("simulation.initial_state",
                       "simulation.initial_state: theta1 = " + number_text(th1_0 * 180 / kPi) +
                           " deg cannot be assembled with trolley spacing " +
                           number_text(d0.spacing) + " m (the initial swing is out of reach)");
    }
    observe({0, 0.0, th1_0, th1_dot_0, th1_0, std::sin(th1_0), std::cos(th1_0)});
    k_ = 1;
  }

  // One segment [ta, tb] between the trajectories' jumps, from the state (y, f) with the step
  // h, all three carried on to the next segment.
  detail::OdeStatus integrate_segment(double ta, double tb, const Stepping& sp,
                                      detail::OdeVec<2>& y, detail::OdeVec<2>& f, double& h,
                                      detail::OdeStats& stats) {
    // Stage times are nudged inside the segment for the drives only, so that a jump exactly at
    // a bound is seen from the segment's own side whatever the trajectory does at the jump.
    const double lo = std::nextafter(ta, tb), hi = std::nextafter(tb, ta);
    auto rhs = [&](double t, const detail::OdeVec<2>& yy, detail::OdeVec<2>& ff) {
      return stage(t, std::clamp(t, lo, hi), yy, ff);
    };
    set_reference(y[0]);
    ++stats.rhs_evaluations;
    if (!rhs(ta, y, f)) cannot_assemble(p_, fail_.t, fail_.spacing, fail_.th1);
    if (!every_) start_ = step_end(std::atan2(stage_mo_.pose.s3, stage_mo_.pose.c3));
    auto on_step = [&](double t0, const detail::OdeVec<2>& y0, const detail::OdeVec<2>& f0,
                       double t1, const detail::OdeVec<2>& y1,
                       const detail::OdeVec<2>& f1) { return accept_step(t0, y0, f0, t1, y1, f1); };
    return sp.previous_core
               ? detail::integrate_dp54<2>(rhs, ta, tb, y, f, h, sp.tol, sp.ctl, on_step, stats)
               : detail::integrate_verner65<2>(rhs, ta, tb, y, f, h, sp.tol, sp.ctl, on_step,
                                               stats);
  }

  // The right-hand side at time t, the drives taken at td (t kept inside the segment); false
  // when the loop cannot assemble there, noted in fail_.
  bool stage(double t, double td, const detail::OdeVec<2>& yy, detail::OdeVec<2>& ff) {
    // The drives at the stage's time, unless the stage before was at the same time: the
    // 6(5) pair's last stage and its FSAL stage both sit at the step's end.
    if (td != stage_t_) {
      stage_ld_ = drives_.loop(td);
      stage_t_ = td;
    }
    // A stage's angle lies near the step's start, whose sine and cosine are known: rotating
    // them costs less than evaluating sin and cos afresh at every stage.
    detail::sincos_near(yy[0], ref_th1_, ref_s1_, ref_c1_, last_s1_, last_c1_);
    if (!detail::loop_motion(md_, stage_ld_, last_s1_, last_c1_, yy[1], stage_mo_)) {
      fail_ = {t, stage_ld_.spacing, yy[0]};
      return false;
    }
    ff[0] = yy[1];
    ff[1] = stage_mo_.th1_ddot;
    return true;
  }

  // An accepted step from (t0, y0, f0) to (t1, y1, f1); false: the free swing repeats from here
  // on (SimOptions::repeat_free_swing).
  bool accept_step(double t0, const detail::OdeVec<2>& y0, const detail::OdeVec<2>& f0, double t1,
                   const detail::OdeVec<2>& y1, const detail::OdeVec<2>& f1) {
    set_reference(y1[0]);
    const StepCurve curve{detail::QuinticHermite(y0[0], y0[1], f0[1], y1[0], y1[1], f1[1], t1 - t0),
                          t0,
                          t1,
                          y1[0],
                          ref_s1_,
                          ref_c1_};
    if (every_) {
      for (; k_ <= n_grid_ && grid_time(k_) <= t1; ++k_) observe_on(curve, k_, grid_time(k_));
      return true;
    }
    on_step_extrema(curve);
    return !(repeat_ && t1 > rest_ && swing_repeats(curve));
  }

  // After the last step: the instants left (repeated from the free swing, or at the final
  // state), and the metrics.
  void finish(bool stopped, const detail::OdeVec<2>& y, const detail::OdeStats& stats) {
    out_.integrated_to = stopped ? stats.t_reached : opt_.duration;
    if (stopped) {
      repeat_swing();
    } else {
      for (; k_ <= n_grid_; ++k_) {
        observe({k_, grid_time(k_), y[0], y[1], y[0], std::sin(y[0]), std::cos(y[0])});
      }
    }
    // A batch's completed steps add their tension instants to the next batch: until none is left.
    while (n_ > 0) flush();
    out_.rhs_evaluations = stats.rhs_evaluations;

    const double scale = p_.payload_mass * p_.gravity * p_.rope_length;
    out_.metrics = every_ ? acc_.finish(motion_.time, scale) : ext_.finish(motion_.time, scale);
  }

  // What a step's end contributes beyond theta1: theta3 with its rates and the tensions, from
  // the FSAL stage the integrator evaluated there (stage_mo_), and that stage's own residual and
  // energy as checks.
  struct StepEnd {
    double th3 = 0, th3_dot = 0, th3_ddot = 0, ten1 = 0, ten2 = 0;
  };
  StepEnd step_end(double th3) {
    StepEnd e{th3, stage_mo_.th3_dot, stage_mo_.th3_ddot, 0, 0};
    detail::rope_tensions(md_, stage_mo_, e.ten1, e.ten2);
    ext_.add_check(detail::pose_residual(md_, stage_ld_.spacing, stage_mo_.pose),
                   detail::payload_energy(md_, stage_mo_, -0.5 * stage_ld_.rel_velocity));
    return e;
  }

  // An accepted step's theta1: its dense output over [t0, t1], and the angle at its end with
  // that angle's sine and cosine, from which the output instants in it rotate theirs.
  struct StepCurve {
    detail::QuinticHermite dense{0, 0, 0, 0, 0, 0, 1};
    double t0 = 0, t1 = 1, ref_th1 = 0, ref_s1 = 0, ref_c1 = 1;
  };

  // Queues output instant k at time t, with theta1 and its rate from the step's curve.
  void observe_on(const StepCurve& c, std::size_t k, double t, InstantUse use = {}) {
    const double s = (t - c.t0) / (c.t1 - c.t0);
    observe({k, t, c.dense.position(s), c.dense.velocity(s), c.ref_th1, c.ref_s1, c.ref_c1}, use);
  }

  // A step's tension curves: a cubic in s per rope through the tensions at the step's ends and
  // at its first and last output instant (nodes 0..3), known once those instants are evaluated.
  struct TensionStep {
    StepCurve curve;
    std::size_t kf = 0, kl = 0;
    std::array<double, 4> ten1{}, ten2{};
    int pending = 0;  // nodes not yet evaluated; the slot is free at 0
    // The instants already counted for the metrics (in step_picks_[slot], sorted), or all.
    std::size_t n_picked = 0;
    bool all_picked = false;
  };

  // The next step starts at th1: its sine and cosine afresh, for the stages to rotate from (so
  // rounding cannot accumulate from step to step) and for the output instants in the step.
  void set_reference(double th1) {
    ref_th1_ = th1;
    ref_s1_ = std::sin(th1);
    ref_c1_ = std::cos(th1);
  }

  double grid_time(std::size_t k) const {
    return std::min(static_cast<double>(k) * opt_.output_step, opt_.duration);
  }

  // The output instants of [kf, kl] from a to b, both in output steps.
  template <class Add>
  static void instants_between(double a, double b, std::size_t kf, std::size_t kl, Add&& add) {
    const double first = std::max(std::ceil(a - 1e-9), static_cast<double>(kf));
    const double last = std::min(std::floor(b + 1e-9), static_cast<double>(kl));
    if (!(first <= last)) return;
    for (auto k = static_cast<std::size_t>(first); k <= static_cast<std::size_t>(last); ++k) add(k);
  }

  // The output instants of [kf, kl] within `margin` output steps of the times t0 + h [lo, hi].
  template <class Add>
  void instants_near(double t0, double h, double lo, double hi, double margin, std::size_t kf,
                     std::size_t kl, Add&& add) const {
    const double dt = opt_.output_step;
    instants_between((t0 + lo * h) / dt - margin, (t0 + hi * h) / dt + margin, kf, kl, add);
  }

  // The output instants of a step that are needed (extrema of theta1 and theta3, and through
  // the step's tension curve those of the tensions), queued; the rest skipped.
  void on_step_extrema(const StepCurve& curve) {
    const double t0 = curve.t0, t1 = curve.t1;
    const StepEnd start = start_;
    start_ = step_end(std::atan2(stage_mo_.pose.s3, stage_mo_.pose.c3));
    const StepEnd& end = start_;
    const double dt = opt_.output_step;
    // A step without its own extrema search is noted whole for the swing's repetition, with an
    // output step either side.
    if (k_ > n_grid_ || grid_time(k_) > t1) {
      note_window(t1, t0 - dt, t1 + dt);
      return;
    }
    const std::size_t kf = k_;
    const std::size_t kl = last_instant_until(t1, kf);
    k_ = kl + 1;
    if (kl - kf + 1 < kMinAnalysedInstants) {
      for (std::size_t k = kf; k <= kl; ++k) observe_on(curve, k, grid_time(k));
      note_window(t1, t0 - dt, t1 + dt);
      return;
    }
    Picks picks;
    pick_extrema(curve, start, end, kf, kl, picks);
    queue_step(curve, start, end, kf, kl, picks);
  }

  // The last instant <= t1 from kf on, from a first guess by division instead of a walk over
  // the grid.
  std::size_t last_instant_until(double t1, std::size_t kf) const {
    std::size_t kl = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::max(0.0, std::floor(t1 / opt_.output_step))), kf, n_grid_);
    while (kl < n_grid_ && grid_time(kl + 1) <= t1) ++kl;
    while (kl > kf && grid_time(kl) > t1) --kl;
    return kl;
  }

  // A step's instants picked for the metrics.
  struct Picks {
    std::array<std::size_t, 48> k;  // NOLINT: filled before use
    std::size_t n = 0;
    bool overflow = false;  // more than k holds: all of the step's instants count
    void add(std::size_t i) {
      if (n < k.size()) {
        k[n++] = i;
      } else {
        overflow = true;
      }
    }
  };

  // The instants of [kf, kl] the metrics need: the step's first and last (an extremum of a
  // neighbouring step's may lie just beyond its end, and at a segment's end a tension jumps),
  // the start of the residual window, and those next to theta1's and theta3's extrema; sorted,
  // each once.
  void pick_extrema(const StepCurve& curve, const StepEnd& start, const StepEnd& end,
                    std::size_t kf, std::size_t kl, Picks& picks) {
    const double t0 = curve.t0, t1 = curve.t1;
    const double dt = opt_.output_step;
    const double h = t1 - t0;
    const detail::QuinticHermite& dense = curve.dense;
    auto add = [&](std::size_t k) { picks.add(k); };
    add(kf);
    add(kl);
    if (res_from_ > kf && res_from_ < kl) add(res_from_);
    const double width = 0.25 * dt / h;
    auto near = [&](double margin) {
      return [&, margin](double lo, double hi) {
        note_window(t1, t0 + lo * h - margin * dt, t0 + hi * h + margin * dt);
        instants_near(t0, h, lo, hi, margin, kf, kl, add);
      };
    };
    detail::stationary_brackets([&](double s) { return dense.slope(s); }, width,
                                near(kTheta1Margin));
    const detail::QuinticHermite th3(start.th3, start.th3_dot, start.th3_ddot, end.th3, end.th3_dot,
                                     end.th3_ddot, h);
    detail::stationary_brackets([&](double s) { return th3.slope(s); }, width, near(kTheta3Margin));
    auto& pick = picks.k;
    std::sort(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(picks.n));
    picks.n = static_cast<std::size_t>(
        std::unique(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(picks.n)) -
        pick.begin());
  }

  // The step's tension curve takes a slot (its nodes: the step's ends and its first and last
  // instant), and the picked instants are queued; with samples recorded, all of them are, the
  // others not counted for the metrics.
  void queue_step(const StepCurve& curve, const StepEnd& start, const StepEnd& end, std::size_t kf,
                  std::size_t kl, const Picks& picks) {
    const std::size_t n = picks.n;
    const bool overflow = picks.overflow;
    const int slot = claim_step();
    TensionStep& ts = steps_[static_cast<std::size_t>(slot)];
    ts = TensionStep{curve, kf, kl, {}, {}, 2};
    ts.ten1[0] = start.ten1;
    ts.ten2[0] = start.ten2;
    ts.ten1[3] = end.ten1;
    ts.ten2[3] = end.ten2;
    ts.n_picked = n;
    ts.all_picked = overflow;
    std::copy(picks.k.begin(), picks.k.begin() + static_cast<std::ptrdiff_t>(n),
              step_picks_[static_cast<std::size_t>(slot)].begin());
    auto node = [&](std::size_t k) { return k == kf ? 2 * slot : k == kl ? 2 * slot + 1 : -1; };
    auto at = [&](std::size_t k, bool metric) {
      observe_on(curve, k, grid_time(k), {metric, true, node(k)});
    };
    if (opt_.record_samples || overflow) {
      std::size_t next = 0;
      for (std::size_t k = kf; k <= kl; ++k) {
        const bool picked = overflow || (next < n && picks.k[next] == k);
        if (picked && !overflow) ++next;
        at(k, picked);
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) at(picks.k[i], true);
    }
  }

  int claim_step() {
    for (;;) {
      for (std::size_t i = 0; i < steps_.size(); ++i) {
        const std::size_t j = (next_step_ + i) % steps_.size();
        if (steps_[j].pending == 0) {
          next_step_ = j + 1;
          return static_cast<int>(j);
        }
      }
      flush();  // every pending step has its nodes in the batch: evaluating it frees them
    }
  }

  // Once a step's first and last instants are known: the instants next to each rope's tension
  // extrema, located on the cubic through the four nodes.
  void analyse_tensions(int slot) {
    const TensionStep ts = steps_[static_cast<std::size_t>(slot)];
    const StepCurve& curve = ts.curve;
    const double h = curve.t1 - curve.t0;
    const double s1 = (grid_time(ts.kf) - curve.t0) / h, s2 = (grid_time(ts.kl) - curve.t0) / h;
    const double dt = opt_.output_step;
    const double width = 0.25 * dt / h;
    // Each rope's slope is a quadratic: at most two zeros, each reported at most twice (as a sign
    // change and as an exact zero at a quarter point), each bracket at most five instants wide
    // (two output steps either side of a bracket under a quarter step): 40 at most, so none is
    // ever left out.
    std::array<std::size_t, 40> pick;  // NOLINT: filled before use
    std::size_t n = 0;
    // An instant the step's theta1 and theta3 extrema picked is counted already (the metrics
    // are maxima over a set: a second evaluation would change nothing).
    const auto picked = step_picks_[static_cast<std::size_t>(slot)].begin();
    const auto picked_end = picked + static_cast<std::ptrdiff_t>(ts.n_picked);
    auto add = [&](std::size_t k) {
      if (ts.all_picked || std::binary_search(picked, picked_end, k)) return;
      if (n < pick.size()) pick[n++] = k;
    };
    for (const std::array<double, 4>* ten : {&ts.ten1, &ts.ten2}) {
      const std::array<double, 4>& v = *ten;
      // Newton's divided differences on s = 0, s1, s2, 1; without a distinct last node (the
      // last instant is the step's end) the curve is the quadratic through the first three.
      const double f01 = (v[1] - v[0]) / s1, f12 = (v[2] - v[1]) / (s2 - s1);
      const double f012 = (f12 - f01) / s2;
      double d3 = 0;
      if (1 - s2 > 1e-9) {
        const double f23 = (v[3] - v[2]) / (1 - s2);
        d3 = ((f23 - f12) / (1 - s1) - f012);
      }
      // p(s) = v0 + f01 s + f012 s (s - s1) + d3 s (s - s1) (s - s2); its slope:
      const double c0 = f01 - f012 * s1 + d3 * s1 * s2;
      const double c1 = 2 * f012 - 2 * d3 * (s1 + s2);
      const double c2 = 3 * d3;
      detail::stationary_brackets([&](double s) { return c0 + s * (c1 + s * c2); }, width,
                                  [&](double lo, double hi) {
                                    note_window(curve.t1, curve.t0 + lo * h - kTensionMargin * dt,
                                                curve.t0 + hi * h + kTensionMargin * dt);
                                    instants_near(curve.t0, h, lo, hi, kTensionMargin, ts.kf, ts.kl,
                                                  add);
                                  });
    }
    std::sort(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(n));
    n = static_cast<std::size_t>(
        std::unique(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(n)) - pick.begin());
    // Already recorded if samples are: counted for the metrics only.
    for (std::size_t i = 0; i < n; ++i) observe_on(curve, pick[i], grid_time(pick[i]), kMetricOnly);
  }

  // A time window examined after rest_.
  struct Window {
    double from, to;  // [s]
  };

  // The free swing's repetition (SimOptions::repeat_free_swing). After rest_ the loop is a
  // conservative system of one degree of freedom: theta1 swings between two turning points and
  // the state (theta1, 0) at a turning point comes back at the next turning point of the same
  // kind, one period P later, after which everything repeats. So the integration can end one
  // period after the first turning point past rest_, and every instant the full run would examine
  // after that, next to an extremum of theta1, theta3 or a tension, is the examined instant's
  // image: the state P (or a multiple) earlier, taken from that step's dense output.
  //
  // Called for every accepted step ending after rest_; true once the period is complete.
  bool swing_repeats(const StepCurve& piece) {
    const double t0 = piece.t0, t1 = piece.t1, h = t1 - t0;
    bool complete = false;
    std::size_t n_kept = n_pieces_;
    // The turning points in the step, to 1e-13 of it, where theta1's slope changes sign.
    detail::stationary_brackets(
        [&](double s) { return piece.dense.slope(s); }, 1e-13,
        [&](double lo, double hi) {
          const double s = 0.5 * (lo + hi), t = t0 + s * h;
          if (lo == hi || !(t > rest_) || (turn_kind_ != 0 && !(t > turn_t_)) || complete) return;
          const int kind = piece.dense.slope(lo) > 0 ? 1 : -1;  // 1: a maximum of theta1
          const double th1 = piece.dense.position(s);
          if (kind != turn_kind_ && turn_kind_ != 0) return;  // the other turning point
          // The same kind again: the state has come back unless the trolleys were not at rest
          // after all (a profile breaking its duration() contract); then count from here anew.
          if (turn_kind_ != 0 && std::abs(th1 - turn_th1_) <= 10 * opt_.tolerance) {
            period_ = t - turn_t_;
            complete = true;
            return;
          }
          turn_kind_ = kind;
          turn_t_ = t;
          turn_th1_ = th1;
          n_kept = 0;  // the steps before it are not needed
        });
    if (turn_kind_ == 0) return false;
    if (n_kept == kMaxPieces) {  // a period of very short steps: integrate it all instead
      repeat_ = false;
      return false;
    }
    pieces_[n_kept] = piece;
    n_pieces_ = n_kept + 1;
    if (!complete) return false;
    // The steps still to be analysed note their tension windows after this one (up to five
    // per rope and step): there must be room for them. A period of a few output steps or less
    // has nothing to save.
    if (n_windows_ + 10 * steps_.size() > kMaxWindows || period_ < 4 * opt_.output_step) {
      repeat_ = false;
      return false;
    }
    // Worth it only while there is a window left to take from the repetition.
    if (!(t1 < grid_time(n_grid_))) return false;
    stop_t_ = t1;
    return true;
  }

  // The times around an extremum examined in a step ending at step_end, kept if that is after
  // rest_ (see swing_repeats).
  void note_window(double step_end, double from, double to) {
    if (!repeat_ || !(step_end > rest_)) return;
    if (n_windows_ == kMaxWindows) {
      repeat_ = false;  // more extrema than a swing has: not a plain swing, integrate it all
      return;
    }
    windows_[n_windows_++] = {from, to};
  }

  // After the integration stopped at stop_t_: the instants from k_ on that lie in the images
  // (shifted by multiples of the period) of the windows examined during the last period, each
  // evaluated at its image's state in that period.
  void repeat_swing() {
    while (n_ > 0) flush();  // every pending step analysed: its tension windows are noted
    const double dt = opt_.output_step, end = grid_time(n_grid_);
    const std::size_t first = k_;
    std::array<std::size_t, 256> todo;  // NOLINT: filled before use
    std::size_t n = 0;
    auto evaluate = [&] {
      std::sort(todo.begin(), todo.begin() + static_cast<std::ptrdiff_t>(n));
      const auto last = std::unique(todo.begin(), todo.begin() + static_cast<std::ptrdiff_t>(n));
      for (auto it = todo.begin(); it != last; ++it) {
        const double g = grid_time(*it);
        // The same state one to several periods earlier, within the last period integrated.
        const double tau = g - std::ceil((g - stop_t_) / period_) * period_;
        const StepCurve& pc = piece_at(tau);
        observe_on(pc, *it, std::clamp(tau, pc.t0, pc.t1), kMetricOnly);
      }
      n = 0;
    };
    auto add = [&](std::size_t k) {
      if (n == todo.size()) evaluate();
      todo[n++] = k;
    };
    for (std::size_t w = 0; w < n_windows_; ++w) {
      const Window win = windows_[w];
      if (!(win.to > stop_t_ - period_)) continue;  // repeated by a later window
      for (double shift = period_; win.from + shift <= end; shift += period_) {
        instants_between((win.from + shift) / dt, (win.to + shift) / dt, first, n_grid_, add);
      }
    }
    evaluate();
  }

  const StepCurve& piece_at(double t) const {
    const auto last = pieces_.begin() + static_cast<std::ptrdiff_t>(n_pieces_);
    const auto it = std::lower_bound(pieces_.begin(), last, t,
                                     [](const StepCurve& pc, double x) { return pc.t1 < x; });
    return it == last ? *(last - 1) : *it;
  }

  const Trajectory& x1_() const { return drives_.first(); }
  const Trajectory& x2_() const { return drives_.second(); }

  const CraneParams& p_;
  detail::PayloadModel md_;
  detail::DrivePair drives_;
  const SimOptions& opt_;
  SimResult& out_;
  double theta1d_;
  bool tilted_;             // unequal ropes: the payload rests tilted by theta3 = atan2(s, c)
  double tilt_s_, tilt_c_;  // sin, cos of the rest's theta3
  bool every_;
  detail::MetricAccumulator acc_;
  detail::ExtremaAccumulator ext_{0};
  std::array<std::size_t, detail::kLanes> bk_{};
  std::array<double, detail::kLanes> bt_{}, bth1_{}, bth1_dot_{}, bref_th1_{}, bref_s1_{},
      bref_c1_{};
  std::array<bool, detail::kLanes> bmetric_{}, brec_{};
  std::array<int, detail::kLanes> bnode_{};
  std::array<TensionStep, 16> steps_{};
  std::array<std::array<std::size_t, 48>, 16> step_picks_{};  // see TensionStep
  std::size_t next_step_ = 0;
  detail::LoopMotion stage_mo_;
  detail::LoopDrive stage_ld_;
  double stage_t_ = std::numeric_limits<double>::quiet_NaN();  // stage_ld_'s time
  StepEnd start_;
  double last_s1_ = 0, last_c1_ = 1;
  double ref_th1_ = 0, ref_s1_ = 0, ref_c1_ = 1;
  // Where the right-hand side last failed (the loop cannot assemble there).
  struct Failure {
    double t = 0, spacing = 0, th1 = 0;
  } fail_;
  MotionEnd motion_;
  std::size_t n_grid_ = 0, k_ = 0, res_from_ = 0;
  int n_ = 0;

  // The free swing's repetition (see swing_repeats).
  static constexpr std::size_t kMaxPieces = 64, kMaxWindows = 320;
  bool repeat_;        // still possible
  double rest_;        // both trolleys at rest from here (DrivePair::motion_end)
  int turn_kind_ = 0;  // the turning point counted from: 1 a maximum of theta1, -1 a minimum
  double turn_t_ = 0, turn_th1_ = 0;
  double period_ = 0, stop_t_ = 0;
  std::array<StepCurve, kMaxPieces> pieces_{};  // the steps from the turning point on
  std::size_t n_pieces_ = 0;
  std::array<Window, kMaxWindows> windows_{};
  std::size_t n_windows_ = 0;
};

}  // namespace

SimResult simulate_from(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                        double dtheta1, double theta1_dot, const SimOptions& opt) {
  return simulate_from(check(p), x1_traj, x2_traj, dtheta1, theta1_dot, check(opt));
}

SimResult simulate_from(const Checked<CraneParams>& checked_p, const Trajectory& x1_traj,
                        const Trajectory& x2_traj, double dtheta1, double theta1_dot,
                        const Checked<SimOptions>& checked_opt) {
  const CraneParams& p = *checked_p;
  const SimOptions& opt = *checked_opt;
  if (!std::isfinite(dtheta1) || !std::isfinite(theta1_dot)) {
    throw InputError("simulation.initial_state",
                     "simulation.initial_state = (" + number_text(dtheta1) + " rad, " +
                         number_text(theta1_dot) + " rad/s) is not finite");
  }
  SimResult out;
  out.equilibrium = Linkage::equilibrium(p);
  out.final_rest = out.equilibrium;
  Run run(p, x1_traj, x2_traj, opt, out);
  run.integrate(out.equilibrium.theta1 + dtheta1, theta1_dot);
  return out;
}

SimResult simulate(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                   const SimOptions& opt) {
  return simulate_from(check(p), x1_traj, x2_traj, 0.0, 0.0, check(opt));
}

SimResult simulate(const Checked<CraneParams>& p, const Trajectory& x1_traj,
                   const Trajectory& x2_traj, const Checked<SimOptions>& opt) {
  return simulate_from(p, x1_traj, x2_traj, 0.0, 0.0, opt);
}

}  // namespace dualcrane
