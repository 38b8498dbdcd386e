// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/motion_plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "dualcrane/linkage.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/run_result.hpp"
#include "input_messages.hpp"

namespace dualcrane::drivers {
namespace {

using detail::number_text;

// "trolley2 (drives[1])": the drive's name and its place in the file (a hoist listed first
// moves the trolleys' places).
std::string drive_label(const DrivesConfig& cfg, int i) {
  return cfg.drive(i).name + " (" + cfg.path(i) + ")";
}

std::string fixed(double v, int digits = 3) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

ViolationKind kind_of(const std::string& limit_field) {
  const auto ends = [&](const char* tail) {
    const std::string t(tail);
    return limit_field.size() >= t.size() &&
           limit_field.compare(limit_field.size() - t.size(), t.size(), t) == 0;
  };
  if (ends("max_speed_m_s")) return ViolationKind::Speed;
  if (ends("max_acceleration_m_s2") || ends("ramp_time_s")) return ViolationKind::Acceleration;
  return ViolationKind::Travel;
}

// Worst excursion per (drive, field): one violation per limit, at its worst instant, is what an
// operator can act on; thousands of samples over the same limit are not.
class Worst {
 public:
  void offer(int drive, const std::string& field, double value, double limit, double excess,
             double t, const std::string& what, const std::string& unit, const std::string& who,
             const std::string& allowed) {
    auto& w = by_key_[{drive, field}];
    if (w.second && excess <= w.first) return;
    w.first = excess;
    w.second = true;
    Violation v;
    v.kind = kind_of(field);
    v.drive = drive;
    v.field = field;
    v.value = value;
    v.limit = limit;
    v.at_s = t;
    v.message = who + ": commanded " + what + " " + number_text(value) + " " + unit +
                " at t = " + fixed(t) + " s exceeds " + field + " = " + number_text(limit) + " " +
                unit + " (allowed: " + allowed + ")";
    out_[{drive, field}] = v;
  }
  std::vector<Violation> take() {
    std::vector<Violation> v;
    for (auto& [k, x] : out_) v.push_back(x);
    return v;
  }

 private:
  std::map<std::pair<int, std::string>, std::pair<double, bool>> by_key_;
  std::map<std::pair<int, std::string>, Violation> out_;
};

}  // namespace

double MotionPlan::motion_end_s() const {
  double d = 0;
  for (const auto& t : displacement) {
    if (t) d = std::max(d, t->duration());
  }
  return d;
}

double MotionPlan::duration_s() const {
  return motion_end_s() + (std::isfinite(hold_s) && hold_s > 0 ? hold_s : 0.0);
}

double MotionPlan::commanded_position(int i, double t) const {
  const auto k = static_cast<std::size_t>(i);
  return start_m[k] + displacement[k]->position(std::max(0.0, t));
}
double MotionPlan::commanded_velocity(int i, double t) const {
  return displacement[static_cast<std::size_t>(i)]->velocity(std::max(0.0, t));
}
double MotionPlan::commanded_acceleration(int i, double t) const {
  return displacement[static_cast<std::size_t>(i)]->acceleration(std::max(0.0, t));
}

std::string MotionPlan::describe() const {
  std::ostringstream o;
  for (int i = 0; i < 2; ++i) {
    const auto& d = displacement[static_cast<std::size_t>(i)];
    o << "trolley" << i + 1 << ": x" << i + 1
      << "(t) = " << fixed(start_m[static_cast<std::size_t>(i)]) << " m + "
      << (d ? d->describe() : std::string("(none)"));
    if (d)
      o << ", ends at " << fixed(start_m[static_cast<std::size_t>(i)] + d->final_position())
        << " m after " << fixed(d->duration(), 2) << " s";
    o << "\n";
  }
  o << "spacing D = " << fixed(nominal_spacing_m) << " m, duration " << fixed(duration_s(), 2)
    << " s";
  if (hold_s > 0)
    o << " (motion " << fixed(motion_end_s(), 2) << " s, then held " << fixed(hold_s, 2) << " s)";
  return o.str();
}

MotionPlan make_tandem_plan(TrajectoryPtr shaped, double x1_start_m, double spacing_m,
                            std::optional<CraneParams> crane) {
  MotionPlan p;
  p.crane = std::move(crane);
  p.displacement = {shaped, shaped};
  p.start_m = {x1_start_m, x1_start_m + spacing_m};
  p.nominal_spacing_m = spacing_m;
  return p;
}

namespace {

Violation plan_violation(int drive, const std::string& msg, double value, double t = 0,
                         ViolationKind kind = ViolationKind::PlanShape) {
  Violation v;
  v.kind = kind;
  v.drive = drive;
  v.field = "plan";
  v.value = value;
  v.at_s = t;
  v.message = msg;
  return v;
}

// What must hold before the plan can be sampled at all: trajectories, finite starts, a hold
// and a duration in range.
std::vector<Violation> check_shape(const DrivesConfig& cfg, const MotionPlan& plan) {
  std::vector<Violation> out;
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!plan.displacement[k]) {
      out.push_back(plan_violation(
          i, drive_label(cfg, i) + ": the plan has no trajectory for this trolley", 0));
    }
    if (!std::isfinite(plan.start_m[k])) {
      out.push_back(plan_violation(i,
                                   drive_label(cfg, i) + ": start position " +
                                       number_text(plan.start_m[k]) + " m is not finite",
                                   plan.start_m[k]));
    }
  }
  if (const auto why = hold_problem(plan.hold_s, "hold after the motion")) {
    out.push_back(plan_violation(-1, *why, plan.hold_s));
  }
  if (!out.empty()) return out;
  const double duration = plan.duration_s();
  constexpr double kMaxDuration = 3600;
  if (!std::isfinite(duration) || duration < 0 || duration > kMaxDuration) {
    out.push_back(plan_violation(-1,
                                 "plan duration " + number_text(duration) +
                                     " s is out of range (allowed: 0 <= value <= 3600 s)",
                                 duration));
  }
  return out;
}

// Fine samples over the plan, plus both sides of every breakpoint: limits are most likely
// crossed right at one, on either side of a jump.
std::vector<double> sample_times(const MotionPlan& plan, const CheckOptions& opt) {
  const double duration = plan.duration_s();
  std::vector<double> times;
  const double step = opt.sample_step_s > 0 ? opt.sample_step_s : 0.001;
  const auto n = static_cast<std::size_t>(std::ceil(duration / step));
  times.reserve(n + 64);
  for (std::size_t k = 0; k <= n; ++k)
    times.push_back(std::min(duration, static_cast<double>(k) * step));
  for (const auto& d : plan.displacement) {
    for (double b : d->breakpoints()) {
      for (double t : {b - 1e-7, b, b + 1e-7}) {
        if (t >= 0 && t <= duration) times.push_back(t);
      }
    }
  }
  std::sort(times.begin(), times.end());
  return times;
}

// A converter's own ramp filters the shaped reference: a plan that needs more acceleration
// than the ramp allows would arrive at the trolley as the ramp, not as the shaped motion.
// `reported`: the ramp time is the one the drive holds (read on connecting), not the file's.
// Drive i as DrivesConfig::drive numbers them: a hoist's ramp filters its rope's profile alike.
void check_ramp(const DrivesConfig& cfg, int i, double a, double t, double tol, Worst& worst,
                bool reported = false) {
  const DriveConfig& d = cfg.drive(i);
  if (!d.speed_reference() || d.speed.ramp_time_s <= 0) return;
  const double allowed = d.speed.ramp_acceleration();
  if (std::fabs(a) <= allowed + tol) return;
  worst.offer(i, cfg.path(i) + ".speed.ramp_time_s", a, allowed, std::fabs(a) - allowed, t,
              "acceleration", "m/s^2", drive_label(cfg, i),
              "|a| <= " + number_text(allowed) + " m/s^2, the converter's ramp of " +
                  number_text(d.speed.ramp_time_s) + " s" +
                  (reported ? " (as the drive reports it; the drives file says less)" : "") +
                  " from 0 to reference_speed_m_s = " + number_text(d.speed.reference_speed_m_s) +
                  " m/s; set the drive's ramp to its minimum, the shaping is dualcrane's");
}

// Travel, speed and acceleration of one drive; false (and a violation) when the trajectory is
// not finite somewhere.
bool check_drive(const DrivesConfig& cfg, const MotionPlan& plan, int i,
                 const std::vector<double>& times, double tol, Worst& worst,
                 std::vector<Violation>& out) {
  const auto& lim = cfg.drives[static_cast<std::size_t>(i)].limits;
  const std::string p = cfg.path(i) + ".limits.";
  const std::string who = drive_label(cfg, i);
  const std::string travel =
      number_text(lim.travel_min_m) + " <= x <= " + number_text(lim.travel_max_m) + " m";
  for (double t : times) {
    const double x = plan.commanded_position(i, t);
    const double v = plan.commanded_velocity(i, t);
    const double a = plan.commanded_acceleration(i, t);
    if (!std::isfinite(x) || !std::isfinite(v) || !std::isfinite(a)) {
      out.push_back(plan_violation(
          i, who + ": the trajectory is not finite at t = " + fixed(t) + " s", x, t));
      return false;
    }
    if (x > lim.travel_max_m + tol) {
      worst.offer(i, p + "travel_max_m", x, lim.travel_max_m, x - lim.travel_max_m, t, "position",
                  "m", who, travel);
    }
    if (x < lim.travel_min_m - tol) {
      worst.offer(i, p + "travel_min_m", x, lim.travel_min_m, lim.travel_min_m - x, t, "position",
                  "m", who, travel);
    }
    if (std::fabs(v) > lim.max_speed_m_s + tol) {
      worst.offer(i, p + "max_speed_m_s", v, lim.max_speed_m_s, std::fabs(v) - lim.max_speed_m_s, t,
                  "velocity", "m/s", who, "|v| <= " + number_text(lim.max_speed_m_s) + " m/s");
    }
    if (std::fabs(a) > lim.max_acceleration_m_s2 + tol) {
      worst.offer(i, p + "max_acceleration_m_s2", a, lim.max_acceleration_m_s2,
                  std::fabs(a) - lim.max_acceleration_m_s2, t, "acceleration", "m/s^2", who,
                  "|a| <= " + number_text(lim.max_acceleration_m_s2) + " m/s^2");
    }
    check_ramp(cfg, i, a, t, tol, worst);
  }
  return true;
}

// Two trolleys on one rail: the plan must never drive trolley 2 onto or behind trolley 1.
void check_gap(const MotionPlan& plan, const std::vector<double>& times,
               std::vector<Violation>& out) {
  double min_gap = INFINITY, min_gap_t = 0;
  for (double t : times) {
    const double gap = plan.commanded_position(1, t) - plan.commanded_position(0, t);
    if (gap < min_gap) {
      min_gap = gap;
      min_gap_t = t;
    }
  }
  if (!(min_gap > 0)) {
    out.push_back(plan_violation(-1,
                                 "commanded spacing x2 - x1 = " + number_text(min_gap) +
                                     " m at t = " + fixed(min_gap_t) +
                                     " s: the trolleys would collide (allowed: x2 - x1 > 0)",
                                 min_gap, min_gap_t, ViolationKind::Gap));
  }
}

void check_start_spacing(const DrivesConfig& cfg, const MotionPlan& plan,
                         std::vector<Violation>& out) {
  const double spacing0 = plan.start_m[1] - plan.start_m[0] - plan.nominal_spacing_m;
  if (std::fabs(spacing0) <= cfg.spacing_error_limit_m) return;
  Violation v;
  v.kind = ViolationKind::Spacing;
  v.field = "spacing_error_limit_m";
  v.value = spacing0;
  v.limit = cfg.spacing_error_limit_m;
  v.message = "start spacing x2 - x1 = " + number_text(plan.start_m[1] - plan.start_m[0]) +
              " m differs from D = " + number_text(plan.nominal_spacing_m) + " m by " +
              number_text(spacing0) + " m (allowed: |(x2 - x1) - D| <= spacing_error_limit_m = " +
              number_text(cfg.spacing_error_limit_m) + " m)";
  out.push_back(v);
}

// A plan must end at rest, or the last setpoint would leave a drive running on.
void check_end_at_rest(const DrivesConfig& cfg, const MotionPlan& plan,
                       std::vector<Violation>& out) {
  const double duration = plan.duration_s();
  for (int i = 0; i < 2; ++i) {
    const double v_end = plan.commanded_velocity(i, duration);
    if (std::fabs(v_end) > cfg.standstill_speed_m_s) {
      out.push_back(plan_violation(i,
                                   drive_label(cfg, i) + ": commanded velocity " +
                                       number_text(v_end) +
                                       " m/s at the end of the plan (t = " + fixed(duration) +
                                       " s) is not standstill (allowed: |v| <= "
                                       "standstill_speed_m_s = " +
                                       number_text(cfg.standstill_speed_m_s) + " m/s)",
                                   v_end, duration, ViolationKind::NotAtRest));
    }
  }
}

// A rope whose hook load falls to zero goes slack: the load drops into it and snatches, and the
// model (rigid ropes) no longer describes what follows. Refused for every crane, rated or not.
void check_slack(const HookLoadSeries& s, std::vector<Violation>& out) {
  for (std::size_t c = 0; c < 2; ++c) {
    const auto& load = s.load[c];
    if (load.empty()) continue;
    const auto k =
        static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    if (load[k] > 0) continue;
    Violation v;
    v.kind = ViolationKind::SlackRope;
    v.drive = static_cast<int>(c);
    v.field = "crane.slack_rope." + std::to_string(c);
    v.value = load[k];
    v.limit = 0;
    v.at_s = s.t_s[k];
    v.message = "crane " + std::to_string(c + 1) +
                ": predicted slack rope: the hook load falls to " + fixed(load[k] * 1e-3) +
                " kN at t = " + fixed(s.t_s[k]) +
                " s (allowed: hook load > 0; a gentler move or a shaper keeps the rope taut)";
    out.push_back(v);
  }
}

// The hook loads of `plan` started from `start`, one swing period past its motion.
HookLoadSeries predict_from(const MotionPlan& plan, const SwingStart& start) {
  if (!plan.crane || !plan.displacement[0] || !plan.displacement[1])
    throw std::invalid_argument("predict_plan_hook_loads: the plan has no crane or trajectory");
  CraneParams p = *plan.crane;
  p.trolley_spacing = plan.start_m[1] - plan.start_m[0];
  return predict_hook_loads(p, *plan.displacement[0], *plan.displacement[1],
                            prediction_span_s(plan, std::nullopt), start);
}

// Where the check starts the plan: from initial_swing; or, for a load measured to swing by an
// amplitude of unknown phase, from that amplitude at kSwingPhases phases evenly round the
// cycle (the worst lies within 1 - cos(15 deg) = 3.4 % of the swing's share of the load).
constexpr int kSwingPhases = 12;
std::vector<SwingStart> check_starts(const MotionPlan& plan) {
  const bool given = plan.initial_swing.dtheta1 != 0 || plan.initial_swing.theta1_dot != 0;
  if (given || !(plan.measured_swing_deg > 0)) return {plan.initial_swing};
  CraneParams p = *plan.crane;
  p.trolley_spacing = plan.start_m[1] - plan.start_m[0];
  const double omega = 2 * M_PI / compute_periods(p).linearized_s;
  const double a = plan.measured_swing_deg * M_PI / 180;
  std::vector<SwingStart> out;
  for (int k = 0; k < kSwingPhases; ++k) {
    const double phase = 2 * M_PI * k / kSwingPhases;
    out.push_back({a * std::cos(phase), -a * omega * std::sin(phase)});
  }
  return out;
}

// Keeps, per field, the violation furthest past its limit (a slack rope's lowest load, an
// overload's highest), so that the phases checked give one refusal per crane and limit.
void keep_worst(std::vector<Violation>& all, std::vector<Violation>& out) {
  std::map<std::string, Violation> worst;
  for (Violation& v : all) {
    auto [it, fresh] = worst.try_emplace(v.field, v);
    const bool lower = v.kind == ViolationKind::SlackRope;
    if (!fresh && (lower ? v.value < it->second.value : v.value > it->second.value))
      it->second = std::move(v);
  }
  for (auto& [field, v] : worst) out.push_back(std::move(v));
}

// The plan's hook loads on its ropes as they hoist, from rest (none without hoisting).
std::optional<HookLoadSeries> predict_hoisting(const MotionPlan& plan) {
  const std::optional<RopeSchedule> ropes = plan.hoist_ropes();
  if (!ropes) return std::nullopt;
  CraneParams p = *plan.crane;
  p.trolley_spacing = plan.start_m[1] - plan.start_m[0];
  return predict_hook_loads(p, *plan.displacement[0], *plan.displacement[1], *ropes,
                            prediction_span_s(plan, ropes));
}

// Each crane's predicted hook load: above zero always, within rated load x derating when rated.
// A plan that hoists is checked on its ropes as they move too (from rest; the swing it starts
// with is checked on the ropes it starts on).
void check_hook_loads(const MotionPlan& plan, std::vector<Violation>& out) {
  if (!plan.crane) return;
  std::vector<Violation> all;
  try {
    std::vector<HookLoadSeries> series;
    for (const SwingStart& start : check_starts(plan)) series.push_back(predict_from(plan, start));
    if (auto h = predict_hoisting(plan)) series.push_back(std::move(*h));
    for (const HookLoadSeries& s : series) {
      check_slack(s, all);
      if (!plan.crane->rating.rated_loads) continue;
      for (const HookLoadExcess& e : hook_load_excesses(s)) {
        all.push_back({.kind = ViolationKind::HookLoad,
                       .drive = e.crane,
                       .field = e.field,
                       .value = e.load,
                       .limit = e.limit,
                       .at_s = e.at_s,
                       .message = e.message});
      }
    }
  } catch (const std::exception& e) {
    out.push_back(plan_violation(
        -1, std::string("the hook loads cannot be predicted for this plan: ") + e.what(), 0, 0,
        ViolationKind::PredictionFailed));
    return;
  }
  if (plan.measured_swing_deg > 0) {
    for (Violation& v : all)
      v.message += " (from the swing of " + fixed(plan.measured_swing_deg, 1) +
                   " deg measured when the plan was made, at its worst phase)";
  }
  keep_worst(all, out);
}

}  // namespace

double prediction_span_s(const MotionPlan& plan, const std::optional<RopeSchedule>& ropes) {
  CraneParams end = *plan.crane;
  end.trolley_spacing = plan.start_m[1] - plan.start_m[0];
  double motion = plan.motion_end_s();
  if (ropes) {
    end = crane_at(end, *ropes, ropes->end());
    motion = std::max(motion, ropes->end());
  }
  return std::max(plan.duration_s(), motion + compute_periods(end).linearized_s);
}

HookLoadSeries predict_plan_hook_loads(const MotionPlan& plan) {
  const SwingStart& s = plan.initial_swing;
  if (s.dtheta1 == 0 && s.theta1_dot == 0) {
    if (auto h = predict_hoisting(plan)) return std::move(*h);
  }
  return predict_from(plan, plan.initial_swing);
}

std::vector<Violation> check_plan(const DrivesConfig& cfg, const MotionPlan& plan,
                                  const CheckOptions& opt) {
  std::vector<Violation> out = check_shape(cfg, plan);
  if (!out.empty()) return out;
  const std::vector<double> times = sample_times(plan, opt);
  Worst worst;
  for (int i = 0; i < 2; ++i) {
    if (!check_drive(cfg, plan, i, times, opt.tolerance, worst, out)) return out;
  }
  for (auto& v : worst.take()) out.push_back(v);
  check_gap(plan, times, out);
  check_start_spacing(cfg, plan, out);
  check_end_at_rest(cfg, plan, out);
  check_hook_loads(plan, out);
  for (Violation& v : check_hoisting(cfg, plan, opt)) out.push_back(std::move(v));
  return out;
}

namespace {

// Planned rope profiles (MotionPlan::ropes) that are not the plan's hoisting: from other ropes
// than its crane's, or to other targets than move.hoist's. Such a plan was put together wrong.
std::optional<Violation> profiles_mismatch(const MotionPlan& plan, const RopeSchedule& ropes) {
  const std::array<double, 2> from = rope_lengths(*plan.crane);
  const std::array<double, 2>& to = plan.hoist->rope_lengths_to;
  for (std::size_t k = 0; k < 2; ++k) {
    if (std::fabs(ropes.from()[k] - from[k]) <= 1e-9 && std::fabs(ropes.to()[k] - to[k]) <= 1e-9)
      continue;
    return plan_violation(-1,
                          "the plan's rope profiles go from " + number_text(ropes.from()[0]) +
                              " m, " + number_text(ropes.from()[1]) + " m to " +
                              number_text(ropes.to()[0]) + " m, " + number_text(ropes.to()[1]) +
                              " m, but its crane's ropes are " + number_text(from[0]) + " m, " +
                              number_text(from[1]) + " m and move.hoist goes to " +
                              number_text(to[0]) + " m, " + number_text(to[1]) + " m",
                          0, 0, ViolationKind::Hoisting);
  }
  return std::nullopt;
}

}  // namespace

std::optional<RopeSchedule> MotionPlan::hoist_ropes() const {
  if (!hoist || !crane) return std::nullopt;
  if (ropes) return ropes;
  return RopeSchedule::make(*crane, *hoist);
}

std::vector<Violation> check_hoisting(const DrivesConfig& cfg, const MotionPlan& plan,
                                      const CheckOptions& opt) {
  std::vector<Violation> out;
  if (!plan.hoist) return out;
  if (!cfg.hoists) {
    if (auto v = check_hoisting(plan)) out.push_back(*v);
    return out;
  }
  if (!plan.crane) {
    out.push_back(plan_violation(-1,
                                 "the plan hoists during the move (move.hoist) but carries no "
                                 "crane: its ropes have no lengths to start from",
                                 0, 0, ViolationKind::Hoisting));
    return out;
  }
  RopeSchedule ropes;
  try {
    ropes = *plan.hoist_ropes();
  } catch (const std::exception& e) {
    out.push_back(plan_violation(-1, std::string("the plan's hoisting: ") + e.what(), 0, 0));
    return out;
  }
  if (auto v = profiles_mismatch(plan, ropes)) {
    out.push_back(std::move(*v));
    return out;
  }
  // Every sample of the move and its hoisting, each rope's breakpoints on both sides.
  const double end = std::max(plan.duration_s(), ropes.end());
  const double step = opt.sample_step_s > 0 ? opt.sample_step_s : 0.001;
  std::vector<double> times;
  const auto n = static_cast<std::size_t>(std::ceil(end / step));
  for (std::size_t k = 0; k <= n; ++k)
    times.push_back(std::min(end, static_cast<double>(k) * step));
  for (double b : ropes.breakpoints())
    for (double t : {b - 1e-7, b, b + 1e-7})
      if (t >= 0 && t <= end) times.push_back(t);
  Worst worst;
  const double tol = opt.tolerance;
  for (int k = 0; k < 2; ++k) {
    const int i = k + 2;
    const DriveLimits& lim = cfg.drive(i).limits;
    const std::string p = cfg.path(i) + ".limits.";
    const std::string who = drive_label(cfg, i);
    const std::string travel =
        number_text(lim.travel_min_m) + " <= rope <= " + number_text(lim.travel_max_m) + " m";
    for (double t : times) {
      const RopeKinematics r = ropes.rope(k, t);
      if (r.l > lim.travel_max_m + tol)
        worst.offer(i, p + "travel_max_m", r.l, lim.travel_max_m, r.l - lim.travel_max_m, t,
                    "rope length", "m", who, travel);
      if (r.l < lim.travel_min_m - tol)
        worst.offer(i, p + "travel_min_m", r.l, lim.travel_min_m, lim.travel_min_m - r.l, t,
                    "rope length", "m", who, travel);
      if (std::fabs(r.l_dot) > lim.max_speed_m_s + tol)
        worst.offer(i, p + "max_speed_m_s", r.l_dot, lim.max_speed_m_s,
                    std::fabs(r.l_dot) - lim.max_speed_m_s, t, "rope speed", "m/s", who,
                    "|v| <= " + number_text(lim.max_speed_m_s) + " m/s");
      check_ramp(cfg, i, r.l_ddot, t, tol, worst);
      if (std::fabs(r.l_ddot) > lim.max_acceleration_m_s2 + tol)
        worst.offer(i, p + "max_acceleration_m_s2", r.l_ddot, lim.max_acceleration_m_s2,
                    std::fabs(r.l_ddot) - lim.max_acceleration_m_s2, t, "rope acceleration",
                    "m/s^2", who, "|a| <= " + number_text(lim.max_acceleration_m_s2) + " m/s^2");
    }
  }
  for (Violation& v : worst.take()) out.push_back(std::move(v));
  return out;
}

std::vector<Violation> check_start(const DrivesConfig& cfg, const MotionPlan& plan,
                                   const std::array<double, 2>& actual_m) {
  std::vector<Violation> out;
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double lim = cfg.drives[k].limits.tracking_error_limit_m;
    const double err = actual_m[k] - plan.start_m[k];
    if (!(std::fabs(err) <= lim)) {
      Violation v;
      v.kind = ViolationKind::StartOffset;
      v.drive = i;
      v.field = cfg.path(i) + ".limits.tracking_error_limit_m";
      v.value = err;
      v.limit = lim;
      v.message = drive_label(cfg, i) + ": trolley stands at " + fixed(actual_m[k], 4) +
                  " m but the plan starts at " + fixed(plan.start_m[k], 4) + " m (" +
                  number_text(err) +
                  " m away; allowed: within tracking_error_limit_m = " + number_text(lim) + " m)";
      out.push_back(v);
    }
  }
  return out;
}

std::optional<double> swing_amplitude(const LiveState& live, int i) {
  const auto& w = live.swing[static_cast<std::size_t>(i)];
  if (!w) return std::nullopt;
  return 0.5 * (w->max_deg - w->min_deg);
}

namespace {

// Rope i's swing_amplitude once its readings cover a swing period of `crane` (before that the
// load may merely stand at the end of its swing).
std::optional<double> watched_amplitude(const CraneParams& crane, const LiveState& live, int i) {
  const auto& w = live.swing[static_cast<std::size_t>(i)];
  if (!w || w->span_s < 0.95 * swing_watch_s(crane, live)) return std::nullopt;
  return swing_amplitude(live, i);
}

// The plan's hook loads were checked from the swing measured when it was made: a load that
// swings clearly more at the start may load a hook beyond that verdict.
std::optional<Violation> swing_grown(const DrivesConfig& cfg, const MotionPlan& plan,
                                     const LiveState& live) {
  for (int i = 0; i < 2; ++i) {
    const auto watched = watched_amplitude(*plan.crane, live, i);
    if (!watched) continue;
    const double amp = *watched;
    const double assumed = plan.measured_swing_deg + kSwingGrowthAllowed_deg;
    if (amp <= assumed) continue;
    Violation v;
    v.kind = ViolationKind::Swinging;
    v.drive = i;
    v.field = "measured_swing_deg";
    v.value = amp;
    v.limit = assumed;
    v.message = drive_label(cfg, i) + ": the load swings " + fixed(amp, 2) +
                " deg now, more than the " + fixed(plan.measured_swing_deg, 1) +
                " deg the plan's hook-load check started from: plan it again";
    return v;
  }
  return std::nullopt;
}

}  // namespace

// The ramp each converter reports having, where it is slower than the drives file says: a drive
// left at a 3 s ramp after commissioning would filter the shaped reference into its own ramp.
void check_reported_ramps(const DrivesConfig& cfg, const MotionPlan& plan, const LiveState& live,
                          std::vector<Violation>& out) {
  DrivesConfig held = cfg;
  bool slower = false;
  for (std::size_t i = 0; i < 2; ++i) {
    auto& s = held.drives[i].speed;
    if (live.ramp_time_s[i] && *live.ramp_time_s[i] > s.ramp_time_s) {
      s.ramp_time_s = *live.ramp_time_s[i];
      slower = true;
    }
  }
  if (!slower || !check_shape(cfg, plan).empty()) return;
  const CheckOptions opt;
  Worst worst;
  for (double t : sample_times(plan, opt)) {
    for (int i = 0; i < 2; ++i)
      check_ramp(held, i, plan.commanded_acceleration(i, t), t, opt.tolerance, worst, true);
  }
  for (auto& v : worst.take()) out.push_back(v);
}

std::vector<Violation> check_live(const DrivesConfig& cfg, const MotionPlan& plan,
                                  const LiveState& live) {
  std::vector<Violation> out = check_start(cfg, plan, live.position_m);
  check_reported_ramps(cfg, plan, live, out);
  if (plan.crane && plan.purpose != MotionPurpose::Calibration) {
    for (Violation& v : check_ropes_now(cfg, *plan.crane, live)) out.push_back(std::move(v));
  }
  if (plan.purpose == MotionPurpose::Settle || !plan.crane) return out;
  if (auto v = check_swing_now(cfg, *plan.crane, live)) {
    out.push_back(*v);
  } else if (auto g = swing_grown(cfg, plan, live)) {
    out.push_back(*g);
  }
  return out;
}

void take_measured_swing(MotionPlan& plan, const LiveState& live) {
  if (plan.purpose == MotionPurpose::Settle || !plan.crane) return;
  const double amp = watched_swing(*plan.crane, live).value_or(0);
  plan.measured_swing_deg = std::ceil(amp / kMeasuredSwingStep_deg) * kMeasuredSwingStep_deg;
}

std::optional<double> watched_swing(const CraneParams& crane, const LiveState& live) {
  std::optional<double> amp;
  for (int i = 0; i < 2; ++i) {
    const auto a = watched_amplitude(crane, live, i);
    if (a && (!amp || *a > *amp)) amp = a;
  }
  return amp;
}

double swing_watch_s(const CraneParams& crane, const LiveState& live) {
  CraneParams p = crane;
  p.trolley_spacing = live.position_m[1] - live.position_m[0];
  try {
    return std::min(kSwingWindow_s, compute_periods(p).linearized_s);
  } catch (const std::exception&) {
    return kSwingWindow_s;  // no assembly here: the plan's own check says so
  }
}

std::optional<Violation> check_swing_now(const DrivesConfig& cfg, const CraneParams& crane,
                                         const LiveState& live) {
  const double limit = cfg.start_swing_limit_deg;
  for (int i = 0; i < 2; ++i) {
    const auto& w = live.swing[static_cast<std::size_t>(i)];
    if (!w) continue;
    Violation v;
    v.kind = ViolationKind::Swinging;
    v.drive = i;
    v.field = "start_swing_limit_deg";
    v.limit = limit;
    const double need = swing_watch_s(crane, live);
    if (w->span_s < 0.95 * need) {
      // Too short a look: a load at the end of its swing looks still.
      v.value = NAN;
      v.message = drive_label(cfg, i) + ": the swing has been measured for " + fixed(w->span_s, 2) +
                  " s, one swing period takes " + fixed(need, 2) +
                  " s: wait until it has been watched that long";
      return v;
    }
    const double amp = *swing_amplitude(live, i);
    if (amp <= limit) continue;
    v.value = amp;
    v.message = drive_label(cfg, i) + ": the load swings " + fixed(amp, 2) +
                " deg (half its peak-to-peak over the last " + fixed(w->span_s, 1) +
                " s; allowed: start_swing_limit_deg = " + number_text(limit) +
                " deg): settle it first (Settle, run --settle)";
    return v;
  }
  return std::nullopt;
}

CheckedPlan admit(const DrivesConfig& cfg, MotionPlan plan, const CheckOptions& opt) {
  auto v = check_plan(cfg, plan, opt);
  return CheckedPlan(std::move(plan), std::move(v));
}

const char* to_string(MotionPurpose p) {
  switch (p) {
    case MotionPurpose::Move:
      return "move";
    case MotionPurpose::GoTo:
      return "go_to";
    case MotionPurpose::Return:
      return "return";
    case MotionPurpose::Settle:
      return "settle";
    case MotionPurpose::Calibration:
      return "calibration";
  }
  return "?";
}

const char* to_string(ViolationKind k) {
  switch (k) {
    case ViolationKind::Travel:
      return "travel";
    case ViolationKind::Speed:
      return "speed";
    case ViolationKind::Acceleration:
      return "acceleration";
    case ViolationKind::StartOffset:
      return "start_offset";
    case ViolationKind::Spacing:
      return "spacing";
    case ViolationKind::Gap:
      return "gap";
    case ViolationKind::HookLoad:
      return "hook_load";
    case ViolationKind::SlackRope:
      return "slack_rope";
    case ViolationKind::PlanShape:
      return "plan_shape";
    case ViolationKind::NotAtRest:
      return "not_at_rest";
    case ViolationKind::PredictionFailed:
      return "prediction_failed";
    case ViolationKind::Swinging:
      return "swinging";
    case ViolationKind::State:
      return "state";
    case ViolationKind::RopeLength:
      return "rope_length";
    case ViolationKind::Tilt:
      return "tilt";
    case ViolationKind::Hoisting:
      return "hoisting";
  }
  return "?";
}

}  // namespace dualcrane::drivers
