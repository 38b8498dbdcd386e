// SPDX-License-Identifier: GPL-3.0-or-later
// ControllerCore's moves: start, the run's figures and log rows, completion and settling, and
// the end of a run.
#include "controller_core_detail.hpp"
#include "dualcrane/drivers/controller_core.hpp"

namespace dualcrane::drivers {

using namespace core_detail;

void ControllerCore::start(double now, const CheckedPlan& checked) {
  const StartVerdict verdict = start_verdict(checked);
  RunSummary refused;
  refused.violations = verdict.violations;
  if (!refused.violations.empty()) {
    // The violation's own sentence stays English here; the studio shows each violation from
    // its fields (widgets' violation_text).
    const std::string& first = refused.violations.front().message;
    refused.stop_text =
        refused.violations.size() > 1
            ? Text(texts::kPlanRefusedMore, {first, std::to_string(refused.violations.size() - 1)})
            : Text(texts::kPlanRefused, {first});
    refused.stop_message = refused.stop_text.str();
    emit(now, EventKind::Warning, -1, refused.stop_text);
    out_.run_done = refused;
    return;
  }
  if (!verdict.state.empty()) {
    refused.stop_text = Text(texts::kCannotStart, {verdict.state});
    refused.stop_message = refused.stop_text.str();
    out_.run_done = refused;
    return;
  }
  // A jog run recording the swing at rest ends where a move begins.
  end_jog_hold(now);
  plan_ = checked.plan();
  begin_run(now);
  plan_started_ = false;  // the move starts on the next cycle, so it shares the schedule
  plan_done_ = false;
  emit(now, EventKind::Info, -1, Text(texts::kMoveStarted, {plan_->describe()}));
  set_state(now, ControllerState::Running);
}

void ControllerCore::begin_run(double /*now*/) {
  run_active_ = true;
  jog_run_ = false;
  plan_t_ = 0;
  run_cycles_ = late_cycles_ = 0;
  max_track_ = max_spacing_ = 0;
  swing_ = {};
  latch_.clear_reason();
  row_events_.clear();
  for (std::size_t i = 0; i < 2; ++i) run_start_x_[i] = d_[i].fb.position_m;
}

void ControllerCore::check_completed(double now) {
  if (plan_t_ < plan_->duration_s()) return;
  if (!plan_done_) {
    plan_done_ = true;
    settle_deadline_ = now + cfg_.settle_timeout_ms * 1e-3;
  }
  bool settled = true;
  for (std::size_t i = 0; i < 2; ++i) {
    settled = settled && std::fabs(d_[i].fb.velocity_m_s) <= cfg_.standstill_speed_m_s &&
              std::fabs(d_[i].fb.position_m - d_[i].cmd_x) <=
                  std::min(cfg_.drives[i].limits.tracking_error_limit_m, 0.005);
  }
  if (settled) {
    for (auto& r : d_) r.hold_x = r.cmd_x;
    log_row();
    emit(now, EventKind::MoveCompleted, -1,
         Text(texts::kMoveCompleted, {number_text(std::round(plan_t_ * 1000) / 1000) + " s",
                                      mm(max_track_), mm(max_spacing_)}));
    set_state(now, ControllerState::Armed);
    finish_run(now, true);
    return;
  }
  if (now >= settle_deadline_) {
    trigger_stop(now, StopReason::SettleTimeout,
                 Text(texts::kSettleTimeout, {number_text(cfg_.settle_timeout_ms) + " ms"}), -1);
  }
}

void ControllerCore::finish_run(double /*now*/, bool completed) {
  if (!run_active_) return;
  run_active_ = false;
  out_.run_done = summary(completed);
  out_.close_log = true;
  out_.snapshot_changed = true;
}

RunSummary ControllerCore::summary(bool completed) const {
  RunSummary s;
  s.completed = completed;
  s.stop_reason = completed ? StopReason::None : latch_.reason;
  s.stop_text = completed ? Text() : latch_.text;
  s.stop_message = s.stop_text.str();
  s.max_tracking_error_m = max_track_;
  s.max_spacing_error_m = max_spacing_;
  s.cycles = run_cycles_;
  s.late_cycles = late_cycles_;
  s.duration_s = plan_t_;
  s.travel_m = d_[0].fb.position_m - run_start_x_[0];
  for (const SwingMeter& m : swing_) {
    if (m.readings() == 0) continue;
    s.max_swing_deg = std::max(s.max_swing_deg.value_or(0.0), m.max_swing_deg());
    const double res = m.residual_swing_deg();
    if (std::isfinite(res)) {
      s.residual_swing_deg = std::max(s.residual_swing_deg.value_or(0.0), res);
      s.residual_window_s = m.residual_window_s();
    }
  }
  return s;
}

void ControllerCore::log_row() {
  LogRow row;
  row.t_s = plan_t_;
  row.cycle = run_cycles_;
  for (std::size_t i = 0; i < 2; ++i) {
    row.cmd_m[i] = d_[i].cmd_x;
    row.act_m[i] = d_[i].fb.position_m;
    row.cmd_v_m_s[i] = d_[i].cmd_v;
    row.act_v_m_s[i] = d_[i].fb.velocity_m_s;
    row.status[i] = d_[i].fb.status_word;
    if (d_[i].have_fb && d_[i].fb.swing_rad)
      row.theta_meas_deg[i] = *d_[i].fb.swing_rad * kDegPerRad;
    if (d_[i].have_fb) row.hook_load_n[i] = d_[i].fb.hook_load_n;
  }
  // The swing the run leaves, from the readings alone (SwingMeter: no model, bias cancels).
  const bool moving = std::fabs(d_[0].fb.velocity_m_s) > cfg_.standstill_speed_m_s ||
                      std::fabs(d_[1].fb.velocity_m_s) > cfg_.standstill_speed_m_s;
  for (std::size_t i = 0; i < 2; ++i) {
    if (row.theta_meas_deg[i]) swing_[i].add(plan_t_, *row.theta_meas_deg[i], moving);
  }
  row.spacing_error_m = spacing_err_;
  row.late = cycle_late_;
  row.events = std::move(row_events_);
  row_events_.clear();
  out_.log_rows.push_back(std::move(row));
}
}  // namespace dualcrane::drivers
