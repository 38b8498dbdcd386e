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
  build_ramps();
  shapers_stale_ = false;
}

// Why resting at `rest` would be outside a trolley's travel limits ("" when inside).
Text ControllerCore::travel_problem(const std::array<double, 2>& rest) const {
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& l = cfg_.drives[i].limits;
    if (rest[i] < l.travel_min_m || rest[i] > l.travel_max_m) {
      const bool low = rest[i] < l.travel_min_m;
      return Text(low ? texts::kRestBeyondMin : texts::kRestBeyondMax,
                  {who(static_cast<int>(i)), number_text(rest[i]) + " m", std::to_string(i),
                   number_text(low ? l.travel_min_m : l.travel_max_m) + " m"});
    }
  }
  return {};
}

Permission ControllerCore::jog(double now, double command, const JogOptions& opt) {
  Permission p = allowed(state_, latch_.latched, Command::Jog);
  Text why = Text::permission(p.why);
  if (p.ok && !std::isfinite(command)) {
    why = Text(texts::kJogNotANumber, {number_text(command)});
    p = {false, why.str()};
  }
  // No acceleration keeps both hook loads within their limits: no jog at all.
  if (p.ok && command != 0 && state_ == ControllerState::Armed && jog_load_.limited &&
      jog_load_.acceleration_m_s2 <= 0) {
    why = jog_load_.message;
    p = {false, why.str()};
  }
  // A jog is a motion too: it does not start while the load swings (check_swing_now).
  if (p.ok && command != 0 && state_ == ControllerState::Armed && jog_crane_) {
    if (const auto v = check_swing_now(cfg_, *jog_crane_, live_state())) {
      why = Text(v->message);
      p = {false, v->message};
    }
  }
  if (!p.ok) {
    // A held jog key repeats jog() every cycle or so: the log says why once per reason, the
    // caller still gets the reason with every refusal.
    const std::string reason = why.str();
    if (reason != last_jog_refusal_)
      emit(now, EventKind::Warning, -1, Text(texts::kJogRefused, {why}));
    last_jog_refusal_ = reason;
    return p;
  }
  if (command != 0) last_jog_refusal_.clear();  // a jog that moves: the next refusal is news
  command = std::clamp(command, -1.0, 1.0);
  if (state_ == ControllerState::Armed) {
    if (command == 0) return p;  // a release with nothing jogging
    begin_jog(now, opt);
  }
  // Armed began the jog run just now; Jogging is always in one.
  auto& run = std::get<JogRun>(run_);
  run.cmd = command;
  run.last_cmd_t = now;
  out_.snapshot_changed = true;
  return p;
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
  ref_.prev_t = now;
  ref_.limited = false;
  ref_.stop_latches = false;
  set_state(now, ControllerState::Jogging);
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
  if (auto* jog = std::get_if<JogRun>(&run_)) jog->cmd = 0;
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
  step_hoists_to_rest(dt);
  // At rest held back by a travel limit, with the key still held, the jog goes on (the
  // operator may reverse); a release or a shaped stop ends it.
  const bool ending = state_ == ControllerState::Decelerating || !jog || jog->cmd == 0;
  if (c == 0 && ending && ref_.rt[0]->at_rest() && ref_.rt[1]->at_rest()) jog_at_rest(now);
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
void ControllerCore::check_jog_heartbeat(double now) {
  auto* jog = std::get_if<JogRun>(&run_);
  if (state_ != ControllerState::Jogging || !jog || jog->cmd == 0 ||
      now - jog->last_cmd_t <= cfg_.jog_heartbeat_ms * 1e-3)
    return;
  latch_.note(StopReason::JogTimeout,
              Text(texts::kNoJogCommand,
                   {ms(now - jog->last_cmd_t), number_text(cfg_.jog_heartbeat_ms) + " ms"}));
  emit(now, EventKind::Stop, -1,
       Text(texts::kShapedStop, {Text::reason(StopReason::JogTimeout), latch_.text}));
  jog->cmd = 0;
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
    for (int i = 0; i < 2; ++i) {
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
