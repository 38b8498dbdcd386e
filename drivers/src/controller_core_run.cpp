// SPDX-License-Identifier: GPL-3.0-or-later
// ControllerCore's moves: start, the run's figures and log rows, completion and settling, and
// the end of a run.
#include <limits>

#include "controller_core_detail.hpp"
#include "dualcrane/drivers/controller_core.hpp"
#include "dualcrane/drivers/plan_result.hpp"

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
    if (latch_.latched) refused.stop_reason = latch_.reason;
    refused.stop_message = refused.stop_text.str();
    out_.run_done = refused;
    return;
  }
  // A jog run recording the swing at rest ends where a move begins.
  end_jog_hold(now);
  plan_ = checked.plan();
  begin_run(MoveRun{});
  // admit() checked the hoisting against the hoist drives (or refused it without them).
  hoisting_.reset();
  if (cfg_.hoists && plan_->hoist) hoisting_ = plan_->hoist_ropes();
  // The move's rows, settling included, so that its trace grows in no cycle of the move.
  const double rows = (move_end_s() + cfg_.settle_timeout_ms * 1e-3) / cfg_.cycle_period_s();
  if (std::isfinite(rows) && rows > 0) {
    const std::size_t n = std::min(kMaxTraceRows, static_cast<std::size_t>(rows) + 16);
    RunTrace& tr = figures_.trace;
    for (auto* v : {&tr.t_s, &tr.theta1_deg, &tr.hook_load_n[0], &tr.hook_load_n[1], &tr.speed_m_s})
      v->reserve(n);
  }
  emit(now, EventKind::Info, -1, Text(texts::kMoveStarted, {plan_->describe()}));
  set_state(now, ControllerState::Running);
}

// A move or a jog run begins: its own figures and log, no earlier stop's reason.
void ControllerCore::begin_run(Run run) {
  run_ = std::move(run);
  figures_ = {};
  figures_.jog = std::holds_alternative<JogRun>(run_);
  latch_.clear_reason();
  row_events_.clear();
  for (std::size_t i = 0; i < 2; ++i) figures_.start_x[i] = d_[i].fb.position_m;
}

// The plan's time is over: the move completes once both trolleys stand at its end, or stops
// when they have not by settle_timeout_ms.
void ControllerCore::check_completed(double now, MoveRun& m) {
  if (figures_.t < move_end_s()) return;
  if (!m.done) {
    m.done = true;
    m.settle_deadline = now + cfg_.settle_timeout_ms * 1e-3;
  }
  bool settled = true;
  for (int i = 0; i < n_; ++i) {
    const DriveRt& r = d_[static_cast<std::size_t>(i)];
    settled = settled && std::fabs(r.fb.velocity_m_s) <= cfg_.standstill_speed_m_s &&
              std::fabs(r.fb.position_m - r.cmd_x) <=
                  std::min(cfg_.drive(i).limits.tracking_error_limit_m, 0.005);
  }
  if (settled) {
    for (auto& r : d_) r.hold_x = r.cmd_x;
    log_row();
    emit(now, EventKind::MoveCompleted, -1,
         Text(texts::kMoveCompleted, {number_text(std::round(figures_.t * 1000) / 1000) + " s",
                                      mm(figures_.max_track), mm(figures_.max_spacing)}));
    set_state(now, ControllerState::Armed);
    finish_run(now, true);
    return;
  }
  if (now >= m.settle_deadline) {
    trigger_stop(now, StopReason::SettleTimeout,
                 Text(texts::kSettleTimeout, {number_text(cfg_.settle_timeout_ms) + " ms"}), -1);
  }
}

double ControllerCore::move_end_s() const {
  const double plan = plan_ ? plan_->duration_s() : 0.0;
  return hoisting_ ? std::max(plan, hoisting_->end()) : plan;
}

std::pair<double, double> ControllerCore::hoist_reference(int k, double t) const {
  const auto kk = static_cast<std::size_t>(k);
  const DriveRt& r = d_[kk + 2];
  if (!hoisting_) return {r.hold_x, 0.0};
  const RopeMapping& m = (*cfg_.hoists)[kk].rope;
  const RopeKinematics rope = hoisting_->rope(k, std::min(t, hoisting_->end()));
  return {m.position(rope.l), t >= hoisting_->end() ? 0.0 : m.direction * rope.l_dot};
}

void ControllerCore::finish_run(double /*now*/, bool completed) {
  if (!run_active()) return;
  run_ = NoRun{};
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
  s.max_tracking_error_m = figures_.max_track;
  s.max_spacing_error_m = figures_.max_spacing;
  s.cycles = figures_.cycles;
  s.late_cycles = figures_.late_cycles;
  s.duration_s = figures_.t;
  s.travel_m = d_[0].fb.position_m - figures_.start_x[0];
  s.measured = measured_result();
  for (const SwingMeter& m : figures_.swing) {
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

// A run's trace ends at kMaxTraceRows (over an hour at a 10 ms cycle): its memory stays bounded
// on a jog session left open, and the result is then none rather than one of the run's start.
void ControllerCore::trace_row(const LogRow& row) {
  RunTrace& tr = figures_.trace;
  if (tr.rows() >= kMaxTraceRows) {
    figures_.trace_full = true;
    return;
  }
  const auto val = [](const std::optional<double>& v) {
    return v.value_or(std::numeric_limits<double>::quiet_NaN());
  };
  tr.add(row.t_s, val(row.theta_meas_deg[0]), val(row.hook_load_n[0]), val(row.hook_load_n[1]),
         std::max(std::fabs(row.act_v_m_s[0]), std::fabs(row.act_v_m_s[1])));
}

// What the run did, from its trace: the crane that supervised it, at the spacing the trolleys
// started with; the residual over the plan's hold (a jog's: all of its rest).
std::optional<RunResult> ControllerCore::measured_result() const {
  if (figures_.trace.rows() == 0 || figures_.trace_full) return std::nullopt;
  std::optional<CraneParams> crane = supervised_crane();
  if (!crane) return std::nullopt;
  crane->trolley_spacing = figures_.start_x[1] - figures_.start_x[0];
  const double hold = figures_.jog || !plan_ ? 0.0 : plan_->hold_s;
  try {
    return measure_run(figures_.trace, result_options(cfg_, *crane, hold));
  } catch (const std::exception&) {
    return std::nullopt;  // a spacing the crane's geometry cannot take: no period to fit with
  }
}

void ControllerCore::log_row() {
  LogRow row;
  row.t_s = figures_.t;
  row.cycle = figures_.cycles;
  for (std::size_t i = 0; i < 2; ++i) {
    row.cmd_m[i] = d_[i].cmd_x;
    row.act_m[i] = d_[i].fb.position_m;
    row.cmd_v_m_s[i] = d_[i].cmd_v;
    row.act_v_m_s[i] = d_[i].fb.velocity_m_s;
    // What exchange() last wrote: this row's cycle's (the log runs one cycle behind).
    row.ref_v_m_s[i] = d_[i].last_reference;
    row.status[i] = d_[i].fb.status_word;
    if (d_[i].have_fb && d_[i].fb.swing_rad)
      row.theta_meas_deg[i] = *d_[i].fb.swing_rad * kDegPerRad;
    if (d_[i].have_fb) row.hook_load_n[i] = d_[i].fb.hook_load_n;
    row.rope_length_m[i] = rope_length(static_cast<int>(i));
  }
  // The swing the run leaves, from the readings alone (SwingMeter: no model, bias cancels):
  // residual only once every drive stands, the hoists too (hoisting moves the rest angle).
  bool moving = false;
  for (int i = 0; i < n_; ++i) {
    const DriveRt& r = d_[static_cast<std::size_t>(i)];
    moving = moving || std::fabs(r.fb.velocity_m_s) > cfg_.standstill_speed_m_s;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (row.theta_meas_deg[i]) figures_.swing[i].add(figures_.t, *row.theta_meas_deg[i], moving);
  }
  trace_row(row);
  row.spacing_error_m = spacing_err_;
  row.late = cycle_late_;
  row.events = std::move(row_events_);
  row_events_.clear();
  out_.log_rows.push_back(std::move(row));
}
}  // namespace dualcrane::drivers
