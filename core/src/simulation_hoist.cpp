// SPDX-License-Identifier: GPL-3.0-or-later
// The simulation of a move with hoisting (dualcrane/hoist.hpp). The ropes' lengths change on a
// schedule, so the loop's geometry is that of the instant: the model is rebuilt per evaluation
// and stepped with the rope rates' terms (dynamics.hpp, RopeRates). A third state integrates the
// work the ropes' tensions do on the payload, so the energy balance E - E0 - W = 0 checks the
// whole model, the hoists' terms included, at every output instant.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "drive_pair.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/hoist.hpp"
#include "dualcrane/linkage.hpp"
#include "dualcrane/messages.hpp"
#include "dynamics.hpp"
#include "ode.hpp"
#include "small_swing.hpp"

namespace dualcrane {

// Named, not anonymous: the core builds as unity files, beside simulation.cpp's own Instant.
namespace hoist_run {

using State = detail::OdeVec<3>;  // theta1, theta1_dot, W (the ropes' work on the payload)

// The model at one instant: the trolleys and the ropes as prescribed, the loop closed.
struct Instant {
  detail::DriveSample ds;
  detail::RopeRates rates;
  double l1 = 0, l2 = 0;
  detail::LoopMotion mo;
  double ten1 = 0, ten2 = 0;
};

class HoistRun {
 public:
  HoistRun(const CraneParams& p, const Trajectory& x1, const Trajectory& x2,
           const RopeSchedule& ropes, const SimOptions& opt, SimResult& out)
      : p_(p), drives_(x1, x2, p.trolley_spacing), ropes_(ropes), opt_(opt), out_(out) {}

  void run() {
    out_.equilibrium = rest_at(0.0);
    final_rest_ = rest_at(ropes_.end() + 1.0);
    const double l_max =
        std::max({ropes_.from()[0], ropes_.from()[1], ropes_.to()[0], ropes_.to()[1]});
    energy_scale_ = p_.payload_mass * p_.gravity * l_max;
    move_end_ = find_move_end();
    out_.metrics.move_end = move_end_;
    const detail::SmallSwing sw = detail::small_swing(crane_at(p_, ropes_, 0.0));
    const double omega = std::sqrt(std::max(sw.omega2, 1e-12));
    const State tol{opt_.tolerance, opt_.tolerance * omega, opt_.tolerance * energy_scale_};
    detail::OdeControl ctl;
    ctl.fixed_step = opt_.fixed_step;
    ctl.max_step = kPi / (2 * omega);
    State y{out_.equilibrium.theta1, 0.0, 0.0}, f{};
    double h = 0.04 * kPi / omega;
    const std::vector<double> stops = stop_times();
    const std::size_t n_grid =
        static_cast<std::size_t>(std::floor(opt_.duration / opt_.output_step + 1e-9));
    if (opt_.record_samples) out_.samples.reserve(n_grid + 1);
    const Instant first = eval(0.0, y);
    e0_ = energy_of(first);
    observe(0.0, y, first);
    std::size_t next_grid = 1;
    detail::OdeStats stats;
    for (std::size_t i = 0; i + 1 < stops.size(); ++i) {
      const double ta = stops[i], tb = stops[i + 1];
      integrate(ta, tb, y, f, h, tol, ctl, stats);
      if (next_grid <= n_grid && std::abs(tb - grid_time(next_grid)) <= 1e-9 * std::max(1.0, tb)) {
        observe(tb, y, eval(tb, y));
        ++next_grid;
      }
    }
    out_.rhs_evaluations = stats.rhs_evaluations;
    out_.integrated_to = opt_.duration;
  }

 private:
  double grid_time(std::size_t k) const {
    return std::min(static_cast<double>(k) * opt_.output_step, opt_.duration);
  }

  // The output instants and every breakpoint of the trolleys' and the ropes' profiles, each
  // once, ascending: no step straddles an acceleration jump, and every output instant is a
  // step's end.
  std::vector<double> stop_times() const {
    std::vector<double> t;
    const std::size_t n_grid =
        static_cast<std::size_t>(std::floor(opt_.duration / opt_.output_step + 1e-9));
    for (std::size_t k = 0; k <= n_grid; ++k) t.push_back(grid_time(k));
    for (const Trajectory* tr : {&drives_.first(), &drives_.second()})
      for (double b : tr->breakpoints()) t.push_back(b);
    for (double b : ropes_.breakpoints()) t.push_back(b);
    std::sort(t.begin(), t.end());
    std::vector<double> out;
    for (double x : t) {
      if (x < 0 || x > opt_.duration) continue;
      if (!out.empty() && x - out.back() <= 1e-9 * std::max(1.0, x)) {
        // A breakpoint a hair from an output instant is that instant.
        if (is_grid(x)) out.back() = x;
        continue;
      }
      out.push_back(x);
    }
    return out;
  }
  bool is_grid(double x) const {
    const double k = std::round(x / opt_.output_step);
    return std::abs(grid_time(static_cast<std::size_t>(k)) - x) == 0;
  }

  void integrate(double ta, double tb, State& y, State& f, double& h, const State& tol,
                 const detail::OdeControl& ctl, detail::OdeStats& stats) {
    // The profiles are taken strictly inside the interval, so that a jump at a bound is seen
    // from the interval's own side.
    const double lo = std::nextafter(ta, tb), hi = std::nextafter(tb, ta);
    auto rhs = [&](double t, const State& yy, State& ff) {
      return derivative(std::clamp(t, lo, hi), yy, ff);
    };
    if (!rhs(ta, y, f)) cannot_follow(ta, y[0]);
    auto on_step = [](double, const State&, const State&, double, const State&, const State&) {};
    const detail::OdeStatus st =
        detail::integrate_verner65<3>(rhs, ta, tb, y, f, h, tol, ctl, on_step, stats);
    if (st != detail::OdeStatus::Ok) cannot_follow(stats.t_reached, y[0]);
  }

  bool evaluate(double t, double th1, double th1_dot, Instant& in) const {
    in.ds = drives_.sample(t);
    const RopeKinematics r1 = ropes_.rope(0, t), r2 = ropes_.rope(1, t);
    in.l1 = r1.l;
    in.l2 = r2.l;
    in.rates = {r1.l_dot, r2.l_dot, r1.l_ddot, r2.l_ddot};
    const detail::PayloadModel md(p_, in.l1, in.l2);
    const detail::LoopDrive ld{in.ds.x2 - in.ds.x1, in.ds.v1 - in.ds.v2, in.ds.a1, in.ds.a2};
    if (!detail::loop_motion(md, ld, std::sin(th1), std::cos(th1), th1_dot, in.mo, in.rates))
      return false;
    detail::rope_tensions(md, in.mo, in.ten1, in.ten2);
    return true;
  }

  Instant eval(double t, const State& y) const {
    Instant in;
    if (!evaluate(t, y[0], y[1], in)) cannot_follow(t, y[0]);
    return in;
  }

  // theta1', theta1'', and the power of the ropes' tensions on the payload: each pulls its
  // attachment point towards its trolley, which moves it along the rope at v_i s_i + l_i'.
  bool derivative(double t, const State& y, State& f) const {
    Instant in;
    if (!evaluate(t, y[0], y[1], in)) return false;
    const detail::LoopPose& q = in.mo.pose;
    f[0] = y[1];
    f[1] = in.mo.th1_ddot;
    f[2] = -in.ten1 * (in.ds.v1 * q.s1 + in.rates.l1_dot) -
           in.ten2 * (in.ds.v2 * q.s2 + in.rates.l2_dot);
    return true;
  }

  double energy_of(const Instant& in) const {
    const detail::PayloadModel md(p_, in.l1, in.l2);
    return detail::payload_energy(md, in.mo, 0.5 * (in.ds.v1 + in.ds.v2), in.rates);
  }

  // The rest configuration of the ropes at t at the starting spacing (as simulate() judges the
  // swing about the rest at its spacing).
  Angles rest_at(double t) const { return dualcrane::rest_at(p_, ropes_, t); }

  double find_move_end() const {
    const double end = std::max({drives_.motion_end(), ropes_.end()});
    const double dt = opt_.output_step;
    for (double t = std::min(end, opt_.duration); t > 0; t -= 0.1 * dt) {
      if (drives_.max_speed(t) > kStoppedSpeed || ropes_.max_speed(t) > kStoppedSpeed) return t;
    }
    return 0;
  }

  // One output instant, evaluated once: its metrics, and its sample when samples are kept.
  void observe(double t, const State& y, const Instant& in) {
    const double residual = observe_metrics(t, y, in);
    if (!opt_.record_samples) return;
    const detail::LoopPose& q = in.mo.pose;
    const Angles ang{y[0], std::atan2(q.s2, q.c2), std::atan2(q.s3, q.c3)};
    const detail::PayloadModel md(p_, in.l1, in.l2);
    const double spacing = in.ds.x2 - in.ds.x1;
    out_.samples.push_back({.t = t,
                            .x1 = in.ds.x1,
                            .x2 = in.ds.x2,
                            .v1 = in.ds.v1,
                            .v2 = in.ds.v2,
                            .a1 = in.ds.a1,
                            .a2 = in.ds.a2,
                            .theta1 = ang.theta1,
                            .theta2 = ang.theta2,
                            .theta3 = ang.theta3,
                            .theta1_dot = y[1],
                            .payload_x = in.ds.x1 + detail::payload_x_rel(md, spacing, q),
                            .payload_y = detail::payload_y(md, q),
                            .tension1 = in.ten1,
                            .tension2 = in.ten2,
                            .force1 = md.m1 * in.ds.a1 - in.ten1 * q.s1,
                            .force2 = md.m2 * in.ds.a2 - in.ten2 * q.s2,
                            .residual = residual,
                            .l1 = in.l1,
                            .l2 = in.l2,
                            .l1_dot = in.rates.l1_dot,
                            .l2_dot = in.rates.l2_dot,
                            .l1_ddot = in.rates.l1_ddot,
                            .l2_ddot = in.rates.l2_ddot});
  }

  // Returns the instant's constraint residual [m].
  double observe_metrics(double t, const State& y, const Instant& in) {
    const detail::LoopPose& q = in.mo.pose;
    const double th3 = std::atan2(q.s3, q.c3);
    SimMetrics& m = out_.metrics;
    const bool after = t > move_end_;
    const Angles rest = after ? final_rest_ : rest_now(t);
    const double d1 = std::abs(y[0] - rest.theta1), d3 = std::abs(th3 - rest.theta3);
    m.theta1_max = std::max(m.theta1_max, d1);
    m.theta3_max = std::max(m.theta3_max, d3);
    if (after) {
      m.theta1_res = std::max(m.theta1_res, d1);
      m.theta3_res = std::max(m.theta3_res, d3);
    }
    const double tmin = std::min(in.ten1, in.ten2), tmax = std::max(in.ten1, in.ten2);
    if (first_) {
      m.tension_min = tmin;
      m.tension_max = tmax;
      m.hook_load_max = {in.ten1, in.ten2};
      first_ = false;
    }
    m.tension_min = std::min(m.tension_min, tmin);
    m.tension_max = std::max(m.tension_max, tmax);
    m.hook_load_max = {std::max(m.hook_load_max[0], in.ten1),
                       std::max(m.hook_load_max[1], in.ten2)};
    m.slack_rope = m.slack_rope || tmin <= 0;
    CraneParams c = p_;
    set_rope_lengths(c, in.l1, in.l2);
    const Angles ang{y[0], std::atan2(q.s2, q.c2), th3};
    const double residual = Linkage::residual(c, in.ds.x1, in.ds.x2, ang);
    m.residual_max = std::max(m.residual_max, residual);
    if (t > 0) {
      const double drift = std::abs(energy_of(in) - e0_ - y[2]) / energy_scale_;
      m.energy_drift = std::max(m.energy_drift, drift);
    }
    return residual;
  }

  // The rest of the ropes at t; the last one found is reused while the ropes keep their lengths.
  Angles rest_now(double t) {
    const auto l = ropes_.lengths(t);
    if (l != rest_lengths_) {
      rest_lengths_ = l;
      rest_cache_ = rest_at(t);
    }
    return rest_cache_;
  }

  [[noreturn]] void cannot_follow(double t, double th1) const {
    const auto l = ropes_.lengths(t);
    throw std::runtime_error(
        "the rope/payload linkage cannot follow the trolleys and hoists beyond t = " +
        figure_text(t) + " s (ropes l1 = " + figure_text(l[0]) + " m, l2 = " + figure_text(l[1]) +
        " m, trolley spacing x2 - x1 = " + figure_text(drives_.loop(t).spacing) +
        " m, theta1 = " + figure_text(th1 * 180 / kPi) +
        " deg): the loop cannot assemble there or locks (a rope in line with the payload)");
  }

  const CraneParams& p_;
  detail::DrivePair drives_;
  const RopeSchedule& ropes_;
  const SimOptions& opt_;
  SimResult& out_;
  Angles final_rest_;
  double energy_scale_ = 1, e0_ = 0, move_end_ = 0;
  bool first_ = true;
  std::array<double, 2> rest_lengths_{-1, -1};
  Angles rest_cache_;
};

}  // namespace hoist_run

SimResult simulate_hoisting(const CraneParams& p, const Trajectory& x1_traj,
                            const Trajectory& x2_traj, const RopeSchedule& ropes,
                            const SimOptions& opt) {
  require_valid(p);
  require_valid(opt);
  for (double t : {0.0, ropes.end() + 1.0}) {
    const CraneParams c = crane_at(p, ropes, t);
    const auto issues = validate(c, "move.hoist.rope_lengths_to.");
    if (!issues.empty()) throw InputError("move.hoist.rope_lengths_to", issues.front().message);
  }
  SimResult out;
  hoist_run::HoistRun run(p, x1_traj, x2_traj, ropes, opt, out);
  run.run();
  out.final_rest = rest_at(p, ropes, ropes.end() + 1.0);
  return out;
}

}  // namespace dualcrane
