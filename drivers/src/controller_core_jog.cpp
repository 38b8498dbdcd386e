// SPDX-License-Identifier: GPL-3.0-or-later
// ControllerCore's jogs and shaped stops: the speed reference through the ramp and the shaper,
// held inside the travel limits, and what happens at rest.
#include "controller_core_detail.hpp"
#include "dualcrane/drivers/controller_core.hpp"
#include "dualcrane/periods.hpp"

namespace dualcrane::drivers {

using namespace core_detail;

void ControllerCore::set_shaper(const Shaper& s) {
  shaper_ = s;
  shapers_stale_ = true;  // rebuilt when the next jog or stop begins, never mid-way
}

void ControllerCore::set_crane(const CraneParams& crane, const JogLoadLimit& limit) {
  jog_crane_ = crane;
  jog_load_ = limit;
  shapers_stale_ = true;  // the ramps too, from the next jog or stop
}

double ControllerCore::phase_rate() {
  const LiveState live = live_state();
  const std::optional<CraneParams>& crane = supervised_crane();
  if (!live.rope_length_m[0] || !live.rope_length_m[1] || !crane) return 1.0;
  const std::array<double, 2> ropes{*live.rope_length_m[0], *live.rope_length_m[1]};
  const double spacing = live.position_m[1] - live.position_m[0];
  // A millimetre of rope moves a 10 m rope's period by 50 ppm: below what a shaper resolves.
  if (std::fabs(ropes[0] - phase_.ropes[0]) < 1e-3 &&
      std::fabs(ropes[1] - phase_.ropes[1]) < 1e-3 && std::fabs(spacing - phase_.spacing) < 1e-2)
    return phase_.rate;
  phase_ = {ropes, spacing, 1.0};
  try {
    CraneParams design = *crane;
    design.trolley_spacing = spacing;
    CraneParams now = design;
    set_rope_lengths(now, ropes[0], ropes[1]);
    phase_.rate = compute_periods(design).linearized_s / compute_periods(now).linearized_s;
  } catch (const std::exception&) {
    phase_.rate = 1.0;  // no period on these ropes (no assembly): the spacing check says so
  }
  if (!std::isfinite(phase_.rate)) phase_.rate = 1.0;
  return phase_.rate;
}

void ControllerCore::build_shapers() {
  if (!shapers_stale_ && ref_.rt[0] && ref_.rt[1]) return;
  for (auto& r : ref_.rt) r.emplace(shaper_, cfg_.cycle_period_s());
  for (int k = 0; k + 2 < n_; ++k)
    ref_.hoist[static_cast<std::size_t>(k)].rt.emplace(shaper_, cfg_.cycle_period_s());
  build_ramps();
  shapers_stale_ = false;
}

// Why resting at `rest` would be outside a trolley's travel limits ("" when inside).
Text ControllerCore::travel_problem(const std::array<double, 2>& rest) const {
  for (int i = 0; i < 2; ++i) {
    if (auto why = beyond_travel(i, rest[static_cast<std::size_t>(i)]); !why.empty()) return why;
  }
  return {};
}

Text ControllerCore::beyond_travel(int i, double rest) const {
  const auto& l = cfg_.drive(i).limits;
  if (rest >= l.travel_min_m && rest <= l.travel_max_m) return {};
  const bool low = rest < l.travel_min_m;
  return Text(low ? texts::kRestBeyondMin : texts::kRestBeyondMax,
              {who(i), number_text(rest) + " m", file_index(i),
               number_text(low ? l.travel_min_m : l.travel_max_m) + " m"});
}

Permission ControllerCore::jog(double now, double command, const JogOptions& opt) {
  return jog_axis(now, JogAxis::Trolleys, {command, command}, opt);
}

Permission ControllerCore::jog_hoists(double now, std::array<double, 2> command,
                                      const JogOptions& opt) {
  return jog_axis(now, JogAxis::Hoists, command, opt);
}

Text ControllerCore::jog_refusal(JogAxis axis, const std::array<double, 2>& c) const {
  if (axis == JogAxis::Hoists && !cfg_.hoists) return Text(texts::kNoHoistDrives);
  const Permission p = allowed(state_, latch_.latched, Command::Jog);
  if (!p.ok) return Text::permission(p.why);
  for (const double x : c) {
    if (!std::isfinite(x)) return Text(texts::kJogNotANumber, {number_text(x)});
  }
  const bool starts = (c[0] != 0 || c[1] != 0) && state_ == ControllerState::Armed;
  // No acceleration keeps both hook loads within their limits: no jog at all.
  if (starts && jog_load_.limited && jog_load_.acceleration_m_s2 <= 0) return jog_load_.message;
  // A jog is a motion too: it does not start while the load swings (check_swing_now).
  if (starts && jog_crane_) {
    if (const auto v = check_swing_now(cfg_, *jog_crane_, live_state())) return Text(v->message);
  }
  return {};
}

Permission ControllerCore::jog_axis(double now, JogAxis axis, std::array<double, 2> c,
                                    const JogOptions& opt) {
  const bool moves = c[0] != 0 || c[1] != 0;
  if (const Text why = jog_refusal(axis, c); !why.empty()) {
    // A held jog key repeats jog() every cycle or so: the log says why once per reason, the
    // caller still gets the reason with every refusal.
    const std::string reason = why.str();
    if (reason != last_jog_refusal_)
      emit(now, EventKind::Warning, -1, Text(texts::kJogRefused, {why}));
    last_jog_refusal_ = reason;
    return {false, reason};
  }
  if (moves) last_jog_refusal_.clear();  // a jog that moves: the next refusal is news
  for (double& x : c) x = std::clamp(x, -1.0, 1.0);
  if (state_ == ControllerState::Armed) {
    if (!moves) return {true, {}};  // a release with nothing jogging
    begin_jog(now, opt);
  }
  // Armed began the jog run just now; Jogging is always in one.
  auto& run = std::get<JogRun>(run_);
  if (axis == JogAxis::Trolleys) {
    run.cmd = c[0];
    run.last_cmd_t = now;
  } else {
    run.hoist_cmd = c;
    run.hoist_cmd_t = now;
  }
  out_.snapshot_changed = true;
  return {true, {}};
}

void ControllerCore::end_jog_hold(double now) {
  if (std::holds_alternative<JogRun>(run_) && state_ == ControllerState::Armed) {
    finish_run(now, true);
  }
}

void ControllerCore::begin_jog(double now, const JogOptions& opt) {
  // A jog run holding at rest goes on with this jog; otherwise one begins.
  if (!std::holds_alternative<JogRun>(run_)) {
    begin_run(JogRun{opt, now});
    emit(now, EventKind::Info, -1,
         Text(texts::kJogStarted,
              {std::string(to_string(shaper_.type)), std::to_string(shaper_.impulses.size()),
               number_text(std::round(shaper_.duration() * 1000) / 1000) + " s",
               number_text(ref_.ramp[0]->v_max()) + " m/s",
               number_text(ref_.ramp[0]->a_max()) + " m/s^2"}));
    if (jog_load_.limited) emit(now, EventKind::Info, -1, jog_load_.message);
  }
  std::get<JogRun>(run_).rest_since = -1;
  build_shapers();
  for (std::size_t i = 0; i < 2; ++i) {
    ref_.base_x[i] = d_[i].hold_x;
    ref_.rest_x[i] = d_[i].hold_x;
    ref_.ramp[i]->reset(0);
    ref_.rt[i]->reset(now, 0);
  }
  begin_hoist_jog(now);
  ref_.prev_t = now;
  ref_.limited = false;
  ref_.stop_latches = false;
  set_state(now, ControllerState::Jogging);
}

// The hoists' references start where they hold, on the joint ramp (unshaped) until the two
// ropes are asked to change unequally.
void ControllerCore::begin_hoist_jog(double now) {
  if (!cfg_.hoists) return;
  for (std::size_t k = 0; k < 2; ++k) {
    auto& h = ref_.hoist[k];
    h.l = h.base_l = h.rest_l = (*cfg_.hoists)[k].rope.rope(d_[k + 2].hold_x);
    h.v = 0;
    h.ramp->reset(0);
    h.rt->reset(now, 0);
  }
  ref_.hoist_joint->reset(0);
  ref_.hoist_shaped = false;
  ref_.hoist_limited = false;
}

// The operator's Stop while the trolleys move: the reference ramps down from where it is (a
// jog's, or each trolley's current setpoint velocity in a move) through the shaper. False when
// that stop could not end inside the travel limits: the caller quick-stops instead.
bool ControllerCore::begin_shaped_stop(double now, StopReason reason, const Text& why) {
  const double dt = cfg_.cycle_period_s();
  if (state_ == ControllerState::Running) {
    build_shapers();
    std::array<double, 2> rest{};
    for (std::size_t i = 0; i < 2; ++i) {
      // From the last setpoint sent: the reference has stood at its velocity (see docs).
      ref_.base_x[i] = d_[i].cmd_x;
      ref_.ramp[i]->reset(d_[i].cmd_v);
      ref_.rt[i]->reset(last_tick_, d_[i].cmd_v, phase_rate());
      rest[i] = ref_.base_x[i] + ref_.rt[i]->rest_position(*ref_.ramp[i], dt);
    }
    if (const auto problem = travel_problem(rest); !problem.empty()) {
      emit(now, EventKind::Warning, -1, Text(texts::kNoShapedStop, {problem}));
      return false;
    }
    ref_.rest_x = rest;
    ref_.prev_t = last_tick_;
    ref_.limited = false;
  }
  if (auto* jog = std::get_if<JogRun>(&run_)) jog->release();
  ref_.stop_latches = true;
  latch_.set(reason, why);
  emit(now, EventKind::Stop, -1,
       Text(texts::kShapedStopTo, {Text::reason(reason), why,
                                   Text(texts::kPositions, {number_text(ref_.rest_x[0]) + " m",
                                                            number_text(ref_.rest_x[1]) + " m"})}));
  set_state(now, ControllerState::Decelerating);
  out_.sync_log = true;
  return true;
}

// One step of the shaped reference, in Jogging and Decelerating.
void ControllerCore::step_jog(double now) {
  const double dt = now - ref_.prev_t;
  if (!(dt > 0)) return;
  ref_.prev_t = now;
  ++figures_.cycles;
  if (cycle_late_) ++figures_.late_cycles;
  if (const auto t0 = run_t0()) figures_.t = std::max(0.0, now - *t0);
  const double nominal = cfg_.cycle_period_s();
  check_jog_heartbeat(now);
  const auto* jog = std::get_if<JogRun>(&run_);
  double c = state_ == ControllerState::Jogging && jog ? jog->cmd : 0.0;
  c = held_at_travel_limit(now, c, dt);
  const double rate = phase_rate();
  for (std::size_t i = 0; i < 2; ++i) {
    auto& r = d_[i];
    const double v = ref_.ramp[i]->step(c, dt);
    ref_.rt[i]->step(now, v, rate);
    r.cmd_x = ref_.base_x[i] + ref_.rt[i]->position();
    r.cmd_v = ref_.rt[i]->velocity();
    ref_.rest_x[i] = ref_.base_x[i] + ref_.rt[i]->rest_position(*ref_.ramp[i], nominal);
  }
  // A jog's hoists follow their jog reference; a move's stop brings them to rest.
  if (jog) {
    step_hoist_jog(now, dt, rate);
  } else {
    step_hoists_to_rest(dt);
  }
  // At rest held back by a travel limit, with the key still held, the jog goes on (the
  // operator may reverse); a release or a shaped stop ends it.
  const bool released = !jog || (jog->cmd == 0 && jog->hoist_cmd == std::array<double, 2>{});
  const bool ending = state_ == ControllerState::Decelerating || released;
  if (c == 0 && ending && ref_.rt[0]->at_rest() && ref_.rt[1]->at_rest() && hoists_at_rest())
    jog_at_rest(now);
}

// The hoists in a jog: the operator's command per crane (+ raises: the rope's rate is minus
// it), held back at the rope limits, on the joint ramp or shaped (ShapedRef::Hoist), and the
// rope reference to each hoist's position through its mapping.
void ControllerCore::step_hoist_jog(double now, double dt, double rate) {
  if (!cfg_.hoists) return;
  const auto* jog = std::get_if<JogRun>(&run_);
  std::array<double, 2> u{};
  if (state_ == ControllerState::Jogging && jog) u = {-jog->hoist_cmd[0], -jog->hoist_cmd[1]};
  if (!ref_.hoist_shaped && u[0] != u[1]) shape_hoists(now - dt, rate);
  u = hoists_held_at_rope_limit(now, u, dt);
  const double nominal = cfg_.cycle_period_s();
  const double joint = ref_.hoist_shaped ? 0.0 : ref_.hoist_joint->step(u[0], dt);
  for (std::size_t k = 0; k < 2; ++k) {
    auto& h = ref_.hoist[k];
    if (ref_.hoist_shaped) {
      h.rt->step(now, h.ramp->step(u[k], dt), rate);
      h.l = h.base_l + h.rt->position();
      h.v = h.rt->velocity();
      h.rest_l = h.base_l + h.rt->rest_position(*h.ramp, nominal);
    } else {
      h.l += 0.5 * (h.v + joint) * dt;  // the ramp is linear between cycles
      h.v = joint;
      h.rest_l = h.l + ref_.hoist_joint->distance_to_rest(joint, nominal);
    }
    const RopeMapping& m = (*cfg_.hoists)[k].rope;
    auto& r = d_[k + 2];
    r.cmd_x = m.position(h.l);
    r.cmd_v = m.direction * h.v;
  }
  // Both at rest, shaped: the next joint command is unshaped again.
  if (ref_.hoist_shaped && u == std::array<double, 2>{} && ref_.hoist[0].rt->at_rest() &&
      ref_.hoist[1].rt->at_rest()) {
    ref_.hoist_shaped = false;
    ref_.hoist_joint->reset(0);
  }
}

// From `since` (the latest step) on, each rope through its own ramp and shaper, starting at
// the speed it has (the reference has stood there: no jump in speed or position).
void ControllerCore::shape_hoists(double since, double rate) {
  for (auto& h : ref_.hoist) {
    h.base_l = h.l;
    h.ramp->reset(h.v);
    h.rt->reset(since, h.v, rate);
  }
  ref_.hoist_shaped = true;
}

// The rope rate commands `u` for this step: both 0 where going on with them, either hoist
// could no longer come to rest inside its rope range (ref_.hoist_limited, said once).
std::array<double, 2> ControllerCore::hoists_held_at_rope_limit(double now, std::array<double, 2> u,
                                                                double dt) {
  if (u == std::array<double, 2>{}) {
    ref_.hoist_limited = false;
    return u;
  }
  const double nominal = cfg_.cycle_period_s();
  Text problem;
  for (std::size_t k = 0; k < 2 && problem.empty(); ++k) {
    const auto& h = ref_.hoist[k];
    double rest = 0;
    if (ref_.hoist_shaped) {
      RampLimiter next = *h.ramp;
      const double v = next.step(u[k], dt);
      rest = h.base_l + h.rt->rest_position_after(now, v, next, nominal);
    } else {
      RampLimiter next = *ref_.hoist_joint;
      const double v = next.step(u[k], dt);
      rest = h.l + 0.5 * (h.v + v) * dt + next.distance_to_rest(v, nominal);
    }
    problem = beyond_travel(static_cast<int>(k) + 2, rest);
  }
  if (!problem.empty() && !ref_.hoist_limited) {
    emit(now, EventKind::Info, -1, Text(texts::kJogHeldBack, {problem}));
  }
  ref_.hoist_limited = !problem.empty();
  return ref_.hoist_limited ? std::array<double, 2>{} : u;
}

bool ControllerCore::hoists_at_rest() const {
  if (!cfg_.hoists) return true;
  if (!ref_.hoist_shaped) return ref_.hoist_joint->value() == 0;
  return ref_.hoist[0].rt->at_rest() && ref_.hoist[1].rt->at_rest();
}

// The hoists in a shaped stop (a hoisting move's): each rope's speed down to zero within its
// hoist's acceleration limit, the position integrated; at rest they hold.
void ControllerCore::step_hoists_to_rest(double dt) {
  for (int i = 2; i < n_; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    if (r.cmd_v == 0) continue;
    const double dv = cfg_.drive(i).limits.max_acceleration_m_s2 * dt;
    const double v = std::fabs(r.cmd_v) <= dv ? 0.0 : r.cmd_v - std::copysign(dv, r.cmd_v);
    r.cmd_x += 0.5 * (r.cmd_v + v) * dt;
    r.cmd_v = v;
  }
}

// No jog() for jog_heartbeat_ms while the command moves: the jog comes to a shaped stop that
// ends at rest in Armed, not latched, and the jog run not completed (jog_at_rest).
// Each axis (trolleys, hoists) repeats its own command: either one falling silent stops all.
void ControllerCore::check_jog_heartbeat(double now) {
  auto* jog = std::get_if<JogRun>(&run_);
  if (state_ != ControllerState::Jogging || !jog) return;
  const double limit = cfg_.jog_heartbeat_ms * 1e-3;
  const bool hoisting = jog->hoist_cmd != std::array<double, 2>{};
  double silent = 0;
  if (jog->cmd != 0) silent = now - jog->last_cmd_t;
  if (hoisting) silent = std::max(silent, now - jog->hoist_cmd_t);
  if (silent <= limit) return;
  latch_.note(StopReason::JogTimeout,
              Text(texts::kNoJogCommand, {ms(silent), number_text(cfg_.jog_heartbeat_ms) + " ms"}));
  emit(now, EventKind::Stop, -1,
       Text(texts::kShapedStop, {Text::reason(StopReason::JogTimeout), latch_.text}));
  jog->release();
  ref_.stop_latches = false;
  set_state(now, ControllerState::Decelerating);
}

// The jog command `c` for this step: 0 where going on with it, both trolleys could no longer
// stop inside their travel limits (ref_.limited, said once when it begins).
double ControllerCore::held_at_travel_limit(double now, double c, double dt) {
  if (c == 0) {
    ref_.limited = false;
    return c;
  }
  const double nominal = cfg_.cycle_period_s();
  std::array<double, 2> rest{};
  for (std::size_t i = 0; i < 2; ++i) {
    RampLimiter next = *ref_.ramp[i];
    const double v = next.step(c, dt);
    rest[i] = ref_.base_x[i] + ref_.rt[i]->rest_position_after(now, v, next, nominal);
  }
  const auto problem = travel_problem(rest);
  if (!problem.empty() && !ref_.limited) {
    emit(now, EventKind::Info, -1, Text(texts::kJogHeldBack, {problem}));
  }
  ref_.limited = !problem.empty();
  return ref_.limited ? 0.0 : c;
}

void ControllerCore::jog_at_rest(double now) {
  for (auto& r : d_) {
    r.hold_x = r.cmd_x;
    r.cmd_v = 0;
  }
  const Text where(texts::kPositions,
                   {number_text(d_[0].hold_x) + " m", number_text(d_[1].hold_x) + " m"});
  if (state_ == ControllerState::Decelerating && ref_.stop_latches) {
    // At rest now: the word that ends the operator's Stop in the drives too (it moves nothing
    // any more): a servo drive's quick stop, which latches it as any other stop; a converter's
    // normal stop, OFF1 (its quick stop, OFF3, is for E-STOP and faults). Either way the
    // controller's latch holds until a confirmed reset.
    const bool converters = cfg_.drives[0].speed_reference() && cfg_.drives[1].speed_reference();
    emit(now, EventKind::Stop, -1,
         Text(converters ? texts::kAtRestLatchedOff1 : texts::kAtRestLatched, {where}));
    // Every drive: the hoists were in the jog too.
    for (int i = 0; i < n_; ++i) {
      const bool converter = cfg_.drive(i).speed_reference();
      control(i, converter ? DriveCommand::Shutdown : DriveCommand::QuickStop, true, true);
    }
    stop_deadline_ = now + cfg_.stop_timeout_ms * 1e-3;
    set_state(now, ControllerState::Stopping);
    out_.sync_log = true;
    return;
  }
  const bool timed_out = state_ == ControllerState::Decelerating;
  set_state(now, ControllerState::Armed);
  emit(now, EventKind::Info, -1, Text(texts::kJogAtRest, {where}));
  auto* jog = std::get_if<JogRun>(&run_);
  if (!jog) return;
  if (timed_out) {
    finish_run(now, false);
  } else if (jog->opt.hold_s <= 0) {
    finish_run(now, true);
  } else {
    jog->rest_since = now;
  }
}
}  // namespace dualcrane::drivers
