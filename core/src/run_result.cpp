// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/run_result.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/settle.hpp"
#include "dualcrane/simulation.hpp"

namespace dualcrane {
namespace {

// The period is refined within this factor of the model's: a crane whose ropes are 20 % longer
// than its config says swings 10 % slower, and the fit must follow it to measure its amplitude
// (a sinusoid fitted at the wrong frequency over a few periods reports less than there is).
constexpr double kPeriodSearch = 0.2;
constexpr int kPeriodSteps = 40;
// Refined only over this many periods of readings or more: a shorter hold cannot tell a period.
constexpr double kRefinePeriods = 1.5;

std::optional<double> peak_of(const std::vector<double>& v) {
  std::optional<double> peak;
  for (const double x : v) {
    if (std::isfinite(x)) peak = std::max(peak.value_or(x), x);
  }
  return peak;
}

double motion_end(const RunTrace& tr, double standstill) {
  double end = tr.rows() ? tr.t_s.front() : 0.0;
  for (std::size_t k = 0; k < tr.speed_m_s.size() && k < tr.rows(); ++k) {
    if (tr.speed_m_s[k] > standstill) end = tr.t_s[k];
  }
  return end;
}

// The readings from the motion's end up to the end of the hold.
struct HoldReadings {
  std::vector<double> t, theta;
  double span = 0;
};
HoldReadings hold_readings(const RunTrace& tr, double from, double hold_s) {
  HoldReadings h;
  const double to = hold_s > 0 ? from + hold_s : std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < tr.rows() && k < tr.theta1_deg.size(); ++k) {
    if (tr.t_s[k] < from || tr.t_s[k] > to || !std::isfinite(tr.theta1_deg[k])) continue;
    h.t.push_back(tr.t_s[k]);
    h.theta.push_back(tr.theta1_deg[k]);
  }
  if (h.t.size() > 1) h.span = h.t.back() - h.t.front();
  return h;
}

std::optional<SwingEstimate> fit(const HoldReadings& h, double period) {
  if (h.t.size() < 8 || !(h.span >= 0.5 * period)) return std::nullopt;
  try {
    return estimate_swing(h.t, h.theta, period, h.span + 1e-9);
  } catch (const InputError&) {
    return std::nullopt;  // non-finite input: no figure rather than a failed run report
  }
}

// The period of least fit RMS near the model's: a scan, then one finer scan about the best.
SwingEstimate refine_period(const HoldReadings& h, double period, SwingEstimate best) {
  double step = 2 * kPeriodSearch * period / kPeriodSteps, centre = period;
  double best_period = period;
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = -kPeriodSteps / 2; i <= kPeriodSteps / 2; ++i) {
      const double p = centre + i * step;
      const auto e = fit(h, p);
      if (e && e->fit_rms_deg < best.fit_rms_deg) {
        best = *e;
        best_period = p;
      }
    }
    centre = best_period;
    step /= kPeriodSteps / 2.0;
  }
  return best;
}

}  // namespace

std::optional<std::string> hold_problem(double hold_s, const std::string& name) {
  if (std::isfinite(hold_s) && hold_s >= 0 && hold_s <= kMaxResultHold_s) return std::nullopt;
  return name + " " + number_text(hold_s) +
         " s is out of range (allowed: 0 <= value <= " + number_text(kMaxResultHold_s) + " s)";
}

void require_valid_hold(double hold_s, const std::string& field) {
  if (const auto why = hold_problem(hold_s, field)) throw InputError(field, *why);
}

void RunTrace::clear() {
  t_s.clear();
  theta1_deg.clear();
  for (auto& h : hook_load_n) h.clear();
  speed_m_s.clear();
  theta1_rest_deg.clear();
}

void RunTrace::add(double t, double theta1, double hook1, double hook2, double speed,
                   double theta1_rest) {
  t_s.push_back(t);
  theta1_deg.push_back(theta1);
  hook_load_n[0].push_back(hook1);
  hook_load_n[1].push_back(hook2);
  speed_m_s.push_back(speed);
  theta1_rest_deg.push_back(theta1_rest);
}

RunResult measure_run(const RunTrace& tr, const ResultOptions& opt) {
  RunResult r;
  r.motion_end_s = motion_end(tr, opt.standstill_m_s);
  // About the first reading (a sensor's bias cancels), the rest angle's move since taken off.
  double first = std::numeric_limits<double>::quiet_NaN();
  double rest0 = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < tr.theta1_deg.size(); ++k) {
    const double th = tr.theta1_deg[k];
    if (!std::isfinite(th)) continue;
    const double rest = k < tr.theta1_rest_deg.size() ? tr.theta1_rest_deg[k] : rest0;
    if (!std::isfinite(first)) {
      first = th;
      rest0 = rest;
    }
    const double moved = std::isfinite(rest) && std::isfinite(rest0) ? rest - rest0 : 0.0;
    r.peak_swing_deg = std::max(r.peak_swing_deg.value_or(0.0), std::fabs(th - first - moved));
  }
  for (int i = 0; i < 2; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    r.hook_peak_n[ui] = peak_of(tr.hook_load_n[ui]);
    r.hook_limit_n[ui] = hook_load_limit(opt.rating, i);
  }
  if (!(opt.period_s > 0) || !std::isfinite(opt.period_s)) return r;
  const HoldReadings h = hold_readings(tr, r.motion_end_s, opt.hold_s);
  auto e = fit(h, opt.period_s);
  if (!e) return r;
  double period = opt.period_s;
  if (opt.refine_period && h.span >= kRefinePeriods * opt.period_s &&
      e->amplitude_deg >= kMeasurableSigmas * e->amplitude_sigma_deg) {
    e = refine_period(h, opt.period_s, *e);
    period = 2 * std::numbers::pi / e->omega;
  }
  r.residual_swing_deg = e->amplitude_deg;
  r.residual_sigma_deg = e->amplitude_sigma_deg;
  r.fitted_period_s = period;
  r.hold_s = h.span;
  return r;
}

RunResult predict_run(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                      const ResultOptions& opt, const SwingStart& start, double step_s) {
  const double motion = std::max(x1_traj.duration(), x2_traj.duration());
  // Without a hold the prediction looks two periods past the motion, as a hold would.
  const double hold = opt.hold_s > 0 ? opt.hold_s : 2 * opt.period_s;
  SimOptions so;
  so.duration = motion + hold + step_s;
  so.output_step = step_s;
  const SimResult sim = simulate_from(p, x1_traj, x2_traj, start.dtheta1, start.theta1_dot, so);
  RunTrace tr;
  for (const SimSample& s : sim.samples) {
    tr.add(s.t, s.theta1 * kDegPerRad, s.tension1, s.tension2,
           std::max(std::fabs(s.v1), std::fabs(s.v2)));
  }
  ResultOptions o = opt;
  o.hold_s = hold;
  o.refine_period = false;
  return measure_run(tr, o);
}

RunResult predict_run(const CraneParams& p, const Trajectory& x1_traj, const Trajectory& x2_traj,
                      const RopeSchedule& ropes, const ResultOptions& opt, double step_s) {
  const double motion = std::max({x1_traj.duration(), x2_traj.duration(), ropes.end()});
  const double hold = opt.hold_s > 0 ? opt.hold_s : 2 * opt.period_s;
  SimOptions so;
  so.duration = motion + hold + step_s;
  so.output_step = step_s;
  const SimResult sim = simulate_hoisting(p, x1_traj, x2_traj, ropes, so);
  RunTrace tr;
  for (const SimSample& s : sim.samples) {
    const double rest = rest_at(p, ropes, s.t).theta1;
    const double speed =
        std::max({std::fabs(s.v1), std::fabs(s.v2), std::fabs(s.l1_dot), std::fabs(s.l2_dot)});
    tr.add(s.t, s.theta1 * kDegPerRad, s.tension1, s.tension2, speed, rest * kDegPerRad);
  }
  ResultOptions o = opt;
  o.hold_s = hold;
  o.refine_period = false;
  return measure_run(tr, o);
}

}  // namespace dualcrane
