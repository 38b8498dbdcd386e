// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/drive_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dualcrane::drivers {
namespace {

using cia402::State;

constexpr double kMaxStep = 0.0005;        // integration substep [s]
constexpr double kMaxExtrapolation = 0.1;  // a drive interpolates between setpoints, briefly

}  // namespace

DriveModel::DriveModel(SimDriveParams p, RegisterMap map, ProfileId profile)
    : p_(p),
      map_(std::move(map)),
      feedback_blocks_(map_.feedback_blocks()),
      profile_(drivers::profile(profile)) {
  x_ = p_.initial_position_m;
  target_x_ = x_;
  comm_timeout_s_ = p_.comm_loss_timeout_s;
  reply_delay_ms_ = 0;
}

// A drive whose watchdog is its own parameter acts as that parameter says; one the master sets
// (register comm_timeout) always faults.
bool DriveModel::comm_loss_stops() const {
  if (!map_.comm_loss_action) return true;
  const CommLossAction* a = profile_.comm_loss_action(p_.comm_loss_action);
  return a && a->stops;
}

double DriveModel::since_enable(double t) const {
  return enabled_at_ ? t - *enabled_at_ : -1.0;
}

void DriveModel::advance(double t) {
  std::lock_guard lk(mu_);
  advance_locked(t);
}

void DriveModel::advance_locked(double t) {
  if (!t_valid_) {
    t_ = t;
    t_valid_ = true;
    last_write_t_ = t;
    if (tap_) tap_(t_, x_, v_);
    return;
  }
  while (t_ < t) {
    const double dt = std::min(kMaxStep, t - t_);
    const double now = t_ + dt;
    const double since = since_enable(now);
    if (enabled_at_) {
      // The injected timeline, relative to the first enable so "at 3 s" means 3 s into a run.
      if (!fault_fired_ && p_.faults.fault_at_s >= 0 && since >= p_.faults.fault_at_s) {
        fault_fired_ = true;
        fault_locked(now, p_.faults.fault_code);
      }
      if (!stall_fired_ && p_.faults.stall_at_s >= 0 && since >= p_.faults.stall_at_s) {
        stall_fired_ = true;
        stalled_ = true;
      }
    }
    if (state_ == State::OperationEnabled && comm_timeout_s_ > 0 &&
        now - last_write_t_ > comm_timeout_s_ && comm_loss_stops()) {
      fault_locked(now, kFaultCommunicationLoss);
    }

    double a_cmd = 0;
    if (state_ == State::OperationEnabled) {
      a_cmd = profile_.reference == Reference::Speed ? converter_accel(now, dt)
                                                     : position_loop_accel(now, dt);
    } else {
      // Every other state brings the trolley to rest on the quick-stop ramp (drive or brake).
      const double dec = p_.quick_stop_deceleration_m_s2;
      a_cmd = std::clamp(-v_ / dt, -dec, dec);
      ramp_v_ = v_ + a_cmd * dt;
      loop_v_ = ramp_v_;
    }
    v_ += a_cmd * dt;
    if (stalled_) v_ = 0;
    x_ += v_ * dt;
    t_ = now;
    if (state_ == State::FaultReactionActive && std::fabs(v_) < 1e-9) state_ = State::Fault;
    // ABB and PROFIdrive: OFF3 ends in switch-on inhibited once the trolley stands.
    if (state_ == State::QuickStopActive && profile_.quick_stop_ends_inhibited &&
        std::fabs(v_) < 1e-9)
      state_ = State::SwitchOnDisabled;
    if (tap_) tap_(t_, x_, v_);
  }
}

// A servo drive's position loop on top of the velocity feed-forward. Its correction is capped
// at the speed from which half the drive's acceleration can still close the gap, so a large
// error (a step, a recovered stall) is taken without overshoot.
double DriveModel::position_loop_accel(double now, double dt) const {
  const double horizon = std::clamp(now - target_t_, 0.0, kMaxExtrapolation);
  const double x_ref = target_x_ + target_v_ * horizon;
  const double e = x_ref - x_;
  const double cap = std::sqrt(p_.max_acceleration_m_s2 * std::fabs(e));
  double v_des = target_v_ + std::copysign(std::min(p_.position_gain_per_s * std::fabs(e), cap), e);
  v_des = std::clamp(v_des, -p_.max_speed_m_s, p_.max_speed_m_s);
  return std::clamp((v_des - v_) / dt, -p_.max_acceleration_m_s2, p_.max_acceleration_m_s2);
}

// A frequency converter: the reference as written dead_time_ms ago (zero while the profile's
// ramp bits hold it), through the ramp generator, then the speed loop's first-order lag, less
// the slip of an induction motor without an encoder: the rotor runs slip_fraction() below the
// speed the converter sets, and the trolley with it.
double DriveModel::converter_accel(double now, double dt) {
  double ref = 0;
  for (const auto& [t, v] : references_) {
    if (t > now - p_.dead_time_ms * 1e-3) break;
    ref = v;
  }
  while (references_.size() > 1 && references_[1].first <= now - p_.dead_time_ms * 1e-3)
    references_.pop_front();
  if (!profile_.reference_enabled(last_control_) || local_control_) ref = 0;
  ref = std::clamp(ref, -p_.max_speed_m_s, p_.max_speed_m_s);
  const double ramp = p_.ramp_time_s > 0 ? p_.reference_speed_m_s / p_.ramp_time_s
                                         : std::numeric_limits<double>::infinity();
  ramp_v_ += std::clamp(ref - ramp_v_, -ramp * dt, ramp * dt);
  const double tau = p_.speed_lag_ms * 1e-3;
  loop_v_ = tau > 0 ? loop_v_ + (ramp_v_ - loop_v_) * (1 - std::exp(-dt / tau)) : ramp_v_;
  const double v_next = loop_v_ * (1 - p_.slip_fraction());
  return std::clamp((v_next - v_) / dt, -p_.max_acceleration_m_s2, p_.max_acceleration_m_s2);
}

void DriveModel::fault_locked(double /*t*/, std::uint16_t code) {
  fault_code_ = code;
  if (state_ == State::OperationEnabled || state_ == State::QuickStopActive) {
    state_ = State::FaultReactionActive;
  } else if (state_ != State::FaultReactionActive) {
    state_ = State::Fault;
  }
}

void DriveModel::touch_locked(double t) {
  last_write_t_ = t;
}

void DriveModel::control_locked(double t, std::uint16_t cw) {
  ++counters_.control_writes;
  const bool reset_edge = (cw & 0x80) && !(last_control_ & 0x80);
  last_control_ = cw;
  const auto c = profile_.command_of(cw);
  if (c == DriveCommand::QuickStop) {
    counters_.last_quick_stop_t = t;
    if (!counters_.first_quick_stop_t) counters_.first_quick_stop_t = t;
  }
  // Under local control (or without the profile's master-control bit) the word is not ours.
  if (local_control_ || !c) return;
  if (state_ == State::Fault) {
    if (reset_edge) {
      fault_code_ = 0;
      state_ = State::SwitchOnDisabled;
    }
    return;
  }
  if (state_ == State::FaultReactionActive || *c == DriveCommand::FaultReset) return;
  apply_command(t, *c);
}

// The shared state machine (CiA 402 figure 28; the ABB Drives and PROFIdrive diagrams have the
// same transitions for these commands).
void DriveModel::apply_command(double t, DriveCommand c) {
  using C = DriveCommand;
  const bool off = c == C::DisableVoltage || c == C::QuickStop;
  switch (state_) {
    case State::SwitchOnDisabled:
      if (c == C::Shutdown) state_ = State::ReadyToSwitchOn;
      break;
    case State::ReadyToSwitchOn:
      if (off)
        state_ = State::SwitchOnDisabled;
      else if (c == C::SwitchOn || c == C::EnableOperation)
        state_ = State::SwitchedOn;
      break;
    case State::SwitchedOn:
      if (off)
        state_ = State::SwitchOnDisabled;
      else if (c == C::Shutdown)
        state_ = State::ReadyToSwitchOn;
      else if (c == C::EnableOperation) {
        state_ = State::OperationEnabled;
        // Hold where the trolley is: a stale target must never become a jump on enable.
        target_x_ = x_;
        target_v_ = 0;
        target_t_ = t;
        references_ = {{t, 0.0}};
        ramp_v_ = v_;
        loop_v_ = v_;
        last_write_t_ = t;
        if (!enabled_at_) enabled_at_ = t;
        counters_.first_quick_stop_t.reset();
      }
      break;
    case State::OperationEnabled:
      if (c == C::DisableVoltage)
        state_ = State::SwitchOnDisabled;
      else if (c == C::QuickStop)
        state_ = State::QuickStopActive;
      else if (c == C::Shutdown)
        state_ = State::ReadyToSwitchOn;
      else if (c == C::SwitchOn)
        state_ = State::SwitchedOn;
      break;
    case State::QuickStopActive:
      // Quick-stop option code 6: stay here at standstill until the voltage is disabled.
      if (c == C::DisableVoltage) state_ = State::SwitchOnDisabled;
      break;
    default:
      break;
  }
}

void DriveModel::local_quick_stop(double t) {
  std::lock_guard lk(mu_);
  advance_locked(t);
  if (state_ == State::OperationEnabled) state_ = State::QuickStopActive;
}

void DriveModel::write_control(double t, std::uint16_t cw) {
  std::lock_guard lk(mu_);
  advance_locked(t);
  touch_locked(t);
  control_locked(t, cw);
}

void DriveModel::write_setpoint(double t, double position_m, double velocity_m_s) {
  std::lock_guard lk(mu_);
  advance_locked(t);
  touch_locked(t);
  ++counters_.setpoint_writes;
  counters_.last_setpoint_t = t;
  if (record_times_) setpoint_times_.push_back(t);
  if (local_control_) return;
  target_x_ = position_m;
  target_v_ = velocity_m_s;
  target_t_ = t;
  if (profile_.reference == Reference::Speed) {
    // As the reference word carries it: in whole counts.
    const double q = map_.target_velocity.scale;
    target_v_ = std::round(velocity_m_s / q) * q;
    references_.emplace_back(t, target_v_);
  }
}

void DriveModel::write_comm_timeout(double t, double timeout_s) {
  std::lock_guard lk(mu_);
  advance_locked(t);
  touch_locked(t);
  comm_timeout_s_ = std::max(0.0, timeout_s);
}

DriveModel::Status DriveModel::status(double t) {
  std::lock_guard lk(mu_);
  advance_locked(t);
  Status s;
  s.state = state_;
  s.status_word = profile_.status_word(state_, !local_control_);
  const bool at_setpoint = profile_.reference == Reference::Speed
                               ? std::fabs(v_ - target_v_) < 1e-3
                               : std::fabs(x_ - target_x_) < 1e-3 && std::fabs(v_) < 1e-3;
  if (state_ == State::OperationEnabled && at_setpoint)
    s.status_word = static_cast<std::uint16_t>(s.status_word | profile_.at_setpoint_bit);
  s.fault_code = fault_code_;
  s.position_m = x_;
  s.velocity_m_s = v_;
  s.target_position_m = target_x_;
  s.comm_timeout_s = comm_timeout_s_;
  s.control_word = last_control_;
  s.target_velocity_m_s = target_v_;
  return s;
}

std::uint8_t DriveModel::read_registers(double t, std::uint16_t address, std::uint16_t count,
                                        std::vector<std::uint16_t>& out) {
  const unsigned end = unsigned{address} + count;
  const auto touches = [&](const RegisterField& f) {
    return f.address<end&& unsigned{f.address} + f.registers()> address;
  };
  const auto sensors = swing_sensor_registers(map_);
  SwingSource source;
  {
    std::lock_guard lk(mu_);
    source = swing_;
  }
  // Asked without our lock: the crane advances both drives to `t` before it answers, and the
  // other drive may be asking it the same about us at this moment.
  SwingReading swing;
  const bool wants_swing =
      source && (touches(sensors.rope_angle) || touches(sensors.payload_tilt) ||
                 touches(sensors.hook_load) || touches(sensors.rope_length));
  if (wants_swing) {
    swing = source(t);
    if (!swing.ok) return 0x04;
  }
  const Status s = status(t);
  std::lock_guard lk(mu_);
  ++counters_.reads;
  out.assign(count, 0);
  const auto put = [&](const RegisterField& f, double value) -> bool {
    std::vector<std::uint16_t> regs;
    try {
      regs = f.encode(value);
    } catch (const std::out_of_range&) {
      // A position beyond a 32-bit register is a wiring/scale problem: report, do not wrap.
      return false;
    }
    for (std::size_t i = 0; i < regs.size(); ++i) {
      const unsigned a = f.address + static_cast<unsigned>(i);
      if (a >= address && a < end) out[a - address] = regs[i];
    }
    return true;
  };
  // Every register asked for must belong to a mapped field (02 otherwise); the swing sensors
  // count only while a crane stands behind this drive.
  for (unsigned a = address; a < end; ++a) {
    bool mapped = map_.maps(a);  // a field, or the process data's unused words (read as 0)
    for (const auto* f :
         {&sensors.rope_angle, &sensors.payload_tilt, &sensors.hook_load, &sensors.rope_length}) {
      if (swing_ && a >= f->address && a < unsigned{f->address} + f->registers()) mapped = true;
    }
    if (encoder_served() && a >= kPositionEncoderRegister && a < kPositionEncoderRegister + 2u)
      mapped = true;
    if (!mapped) return 0x02;
  }
  bool ok = true;
  if (wants_swing)
    ok = put(sensors.rope_angle, swing.rope_rad) && put(sensors.payload_tilt, swing.tilt_rad) &&
         put(sensors.hook_load, swing.hook_load_n) && put(sensors.rope_length, swing.rope_length_m);
  // The map's own fields last: where a custom map puts one of them on 12..17, it wins.
  if (encoder_served()) ok = ok && put(encoder_field(), s.position_m);
  const auto put_opt = [&](const std::optional<RegisterField>& f, double value) {
    return !f || put(*f, value);
  };
  ok = ok && put(map_.control_word, last_control_) && put(map_.status_word, s.status_word) &&
       put_opt(map_.target_position, target_x_) && put(map_.target_velocity, target_v_) &&
       put_opt(map_.actual_position, s.position_m) && put(map_.actual_velocity, s.velocity_m_s) &&
       put_opt(map_.fault_code, s.fault_code) && put_opt(map_.comm_timeout, comm_timeout_s_) &&
       put_opt(map_.ramp_time, p_.ramp_time_s) &&
       put_opt(map_.comm_loss_action, p_.comm_loss_action) &&
       put_opt(map_.comm_loss_time, comm_timeout_s_);
  return ok ? 0 : 0x04;
}

std::vector<DriveModel::Writable> DriveModel::writable_locked() const {
  std::vector<Writable> w = {{&map_.control_word, WriteTarget::ControlWord},
                             {&map_.target_velocity, WriteTarget::TargetVelocity}};
  if (map_.target_position) w.push_back({&*map_.target_position, WriteTarget::TargetPosition});
  if (map_.comm_timeout) w.push_back({&*map_.comm_timeout, WriteTarget::CommTimeout});
  return w;
}

double DriveModel::written_value_locked(WriteTarget what) const {
  switch (what) {
    case WriteTarget::ControlWord:
      return last_control_;
    case WriteTarget::TargetPosition:
      return target_x_;
    case WriteTarget::TargetVelocity:
      return target_v_;
    case WriteTarget::CommTimeout:
      return comm_timeout_s_;
  }
  return 0;
}

std::uint8_t DriveModel::write_registers(double t, std::uint16_t address,
                                         std::span<const std::uint16_t> values) {
  std::lock_guard lk(mu_);
  advance_locked(t);
  const std::vector<Writable> writable = writable_locked();
  const unsigned end = unsigned{address} + static_cast<unsigned>(values.size());
  const auto covers = [](const Writable& w, unsigned a) {
    return a >= w.f->address && a < unsigned{w.f->address} + w.f->registers();
  };
  for (unsigned a = address; a < end; ++a) {
    if (std::none_of(writable.begin(), writable.end(),
                     [&](const Writable& w) { return covers(w, a); }))
      return 0x02;  // unmapped or read-only
  }
  touch_locked(t);
  if (local_control_) return 0;  // accepted on the wire, not acted on
  bool setpoint = false;
  std::optional<std::uint16_t> control;
  for (const Writable& w : writable) {
    const unsigned f0 = w.f->address, f1 = f0 + w.f->registers();
    if (f1 <= address || f0 >= end) continue;
    // The field's current raw image patched with the written registers, so a write of half a
    // 32-bit value keeps the other half.
    std::vector<std::uint16_t> regs;
    try {
      regs = w.f->encode(written_value_locked(w.what));
    } catch (const std::out_of_range&) {
      regs.assign(w.f->registers(), 0);
    }
    for (unsigned a = std::max(f0, unsigned{address}); a < std::min(f1, end); ++a)
      regs[a - f0] = values[a - address];
    const double v = w.f->decode(regs.data());
    switch (w.what) {
      case WriteTarget::ControlWord:
        control = static_cast<std::uint16_t>(w.f->decode_raw(regs.data()));
        break;
      case WriteTarget::TargetPosition:
        target_x_ = v;
        setpoint = true;
        break;
      case WriteTarget::TargetVelocity:
        target_v_ = v;
        setpoint = true;
        break;
      case WriteTarget::CommTimeout:
        if (v < 0) return 0x03;
        comm_timeout_s_ = v;
        break;
    }
  }
  if (setpoint) {
    target_t_ = t;
    if (profile_.reference == Reference::Speed) references_.emplace_back(t, target_v_);
    ++counters_.setpoint_writes;
    counters_.last_setpoint_t = t;
    if (record_times_) setpoint_times_.push_back(t);
  }
  if (control) control_locked(t, *control);
  return 0;
}

bool DriveModel::link_dropped(double t) {
  std::lock_guard lk(mu_);
  advance_locked(t);
  if (link_dropped_) return true;
  return p_.faults.drop_link_at_s >= 0 && enabled_at_ &&
         since_enable(t) >= p_.faults.drop_link_at_s;
}

double DriveModel::reply_delay_s(double t) {
  std::lock_guard lk(mu_);
  double ms = reply_delay_ms_;
  if (p_.faults.reply_delay_ms > 0 &&
      (p_.faults.reply_delay_from_s < 0 ||
       (enabled_at_ && since_enable(t) >= p_.faults.reply_delay_from_s))) {
    ms = std::max(ms, p_.faults.reply_delay_ms);
  }
  return ms * 1e-3;
}

void DriveModel::inject_fault(double t, std::uint16_t code) {
  std::lock_guard lk(mu_);
  advance_locked(t);
  fault_locked(t, code);
}

void DriveModel::set_motion_tap(MotionTap tap) {
  std::lock_guard lk(mu_);
  tap_ = std::move(tap);
  if (tap_ && t_valid_) tap_(t_, x_, v_);
}

void DriveModel::set_swing_source(SwingSource source) {
  std::lock_guard lk(mu_);
  swing_ = std::move(source);
}

bool DriveModel::has_swing_source() {
  std::lock_guard lk(mu_);
  return static_cast<bool>(swing_);
}

void DriveModel::set_stalled(bool stalled) {
  std::lock_guard lk(mu_);
  stalled_ = stalled;
}

// Taken over locally, the drive follows its panel, whose reference here is zero: it brings the
// trolley to rest on its own ramp and takes no setpoint or control word from the bus.
void DriveModel::set_local_control(bool local) {
  std::lock_guard lk(mu_);
  local_control_ = local;
  if (!local) return;
  target_x_ = x_;
  target_v_ = 0;
  references_.clear();
}

void DriveModel::set_link_dropped(bool dropped) {
  std::lock_guard lk(mu_);
  link_dropped_ = dropped;
}

void DriveModel::set_reply_delay_ms(double ms) {
  std::lock_guard lk(mu_);
  reply_delay_ms_ = std::max(0.0, ms);
}

void DriveModel::record_setpoint_times(bool on) {
  std::lock_guard lk(mu_);
  record_times_ = on;
  if (!on) setpoint_times_.clear();
}

std::vector<double> DriveModel::setpoint_times() {
  std::lock_guard lk(mu_);
  return setpoint_times_;
}

DriveModel::Counters DriveModel::counters() {
  std::lock_guard lk(mu_);
  return counters_;
}

}  // namespace dualcrane::drivers
