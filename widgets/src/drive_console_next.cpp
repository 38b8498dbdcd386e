// SPDX-License-Identifier: GPL-3.0-or-later
// The console's next motion: what the operator chose (the case's move, a go-to, a return, a
// settle, the calibration's test move), the plan made for it, its preview in the live plot and
// the settle's start, re-timed to the latest readings.
#include <qcustomplot.h>

#include <QPushButton>
#include <algorithm>
#include <cmath>

#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/target_panel.hpp"
#include "theme.hpp"

namespace dualcrane {

using namespace drivers;

void DriveConsole::chooseCaseMove() {
  setNext(NextMotion{});
}

void DriveConsole::chooseMotion(MotionPurpose purpose, double x1_m) {
  NextMotion m;
  m.purpose = purpose;
  m.x1_m = x1_m;
  if (purpose == MotionPurpose::Settle) {
    QString why;
    const auto s = target_->settlePlan(&why);
    if (!s) {
      appendLog(tr("Settle refused: %1.").arg(why), true);
      return;
    }
    m.plan = s->plan;
  }
  setNext(std::move(m));
}

void DriveConsole::choosePlan(const MotionPlan& plan, const QString& title,
                              const std::optional<Config>& config) {
  NextMotion m;
  m.purpose = plan.purpose;
  m.plan = plan;
  m.title = title;
  m.config = config;
  setNext(std::move(m));
}

// The Move panel shows the new next motion at once ("checking…" until its verdict is in); the
// live plot shows its prediction once that is computed.
void DriveConsole::setNext(NextMotion m) {
  const bool wasCalibration = next_.purpose == MotionPurpose::Calibration;
  next_ = std::move(m);
  if (wasCalibration && next_.purpose != MotionPurpose::Calibration) calibrate_->planDropped();
  preview_pending_ = true;
  appendLog(tr("Next motion: %1").arg(next_motion_title(next_)));
  recheck();
}

// Connected, the plan's hook loads are checked from the swing the load has now (measured, rounded
// up to 0.1 deg: the verdict shown holds while the swing stays within that step).
std::optional<MotionPlan> DriveConsole::nextPlan(QString* why) const {
  auto plan = nextPlanFromRest(why);
  // The hold the result's residual is fitted over; a calibration move keeps its own.
  if (plan && plan->purpose != MotionPurpose::Calibration) plan->hold_s = holdSeconds();
  const Snapshot& s = adapter_->snapshot();
  if (plan && s.state != ControllerState::Disconnected) take_measured_swing(*plan, live_state(s));
  return plan;
}

std::optional<MotionPlan> DriveConsole::nextPlanFromRest(QString* why) const {
  if (next_.isCase()) {
    if (!config_ || !shaped_) return std::nullopt;
    const double spacing = config_->crane.trolley_spacing;
    const auto from = trolleys_stand(*adapter_, base_, spacing);
    // The plan carries the crane: the check holds each crane's hook load to its rating; and the
    // case's hoisting as simulated, which the hoist drives follow (without them the gate
    // refuses it).
    auto plan = make_tandem_plan(shaped_, from[0], spacing, config_->crane);
    plan.hoist = config_->move.hoist;
    plan.ropes = ropes_;
    return plan;
  }
  if (next_.plan) return next_.plan;
  // A go-to or a return: planned again from where the trolleys stand now. The same plan
  // while they stand where it starts, so its verdict stays the one shown.
  const double spacing = config_ ? config_->crane.trolley_spacing : 0.0;
  const auto from = trolleys_stand(*adapter_, target_->drivesConfig(), spacing);
  if (target_cache_ && target_->range().contains(next_.x1_m) &&
      target_cache_->purpose == next_.purpose && target_cache_x1_ == next_.x1_m &&
      std::abs(target_cache_->start_m[0] - from[0]) <= 1e-4 &&
      std::abs(target_cache_->start_m[1] - from[1]) <= 1e-4)
    return target_cache_;
  auto plan = target_->targetPlan(next_.x1_m, why);
  if (plan) plan->purpose = next_.purpose;
  target_cache_ = plan;
  target_cache_x1_ = next_.x1_m;
  return plan;
}

const PlanPrediction* DriveConsole::shownPrediction() const {
  if (verdict_pending_ || !verdict_) return nullptr;
  return &verdict_->prediction;
}

QString DriveConsole::planText() const {
  const auto plan = currentPlan();
  const QString title = next_motion_title(next_);
  if (!plan) return tr("Next: %1 — no plan").arg(title);
  return tr("Next: %1 — %2").arg(title, planSummary(*plan));
}

// Before the click: the plan's commanded positions and its predicted θ1 in the live plot,
// unless a run is drawing there.
void DriveConsole::showPlanPreview() {
  const PlanPrediction* p = shownPrediction();
  if (!preview_pending_ || !p || (operating_ && snap_.state != ControllerState::Armed)) return;
  const auto plan = currentPlan();
  if (!plan) return;
  preview_pending_ = false;
  for (int g = 0; g < plot_->graphCount(); ++g) plot_->graph(g)->data()->clear();
  const double dur = std::max(1.0, plan->duration_s());
  for (int k = 0; k <= 200; ++k) {
    const double t = dur * k / 200.0;
    for (int i = 0; i < 2; ++i) plot_->graph(2 * i)->addData(t, plan->commanded_position(i, t));
  }
  plot_->graph(predictedSwingGraph())->setData(p->t_s, p->theta1_deg);
  plot_->xAxis->setRange(0, dur);
  if (!replot_.isActive()) replot_.start();
}

// A settle cancels the swing the load has when it starts: planned again from the latest
// readings now, so its timing is the swing's (the plan shown was made at the choice).
void DriveConsole::startSettle() {
  QString why;
  auto s = target_->settlePlan(&why);
  if (!s) {
    appendLog(tr("Start refused: %1.").arg(tr("the settle cannot be planned: %1").arg(why)), true);
    return;
  }
  const PlanPrediction* p = shownPrediction();
  prepareRun(s->plan, p ? p->t_s : QVector<double>{}, p ? p->theta1_deg : QVector<double>{});
  appendLog(tr("Settle re-timed to the latest swing readings; checked again before it is sent."));
  running_next_ = true;
  s->plan.hold_s = holdSeconds();
  // Its plan is made from the latest readings: no prediction was made for this one.
  noteRunStarted(purpose_text(MotionPurpose::Settle), std::nullopt);
  adapter_->start(s->plan);  // checked off the GUI thread, sent when its verdict arrives
}

// The swing from the rope's rest angle (half the peak-to-peak of the window's readings, so a
// sensor's bias drops out) and both measured hook loads, whenever a sensor is connected; over
// the start limit it says so and offers the settle.
void DriveConsole::refreshSwing(const Snapshot& s) {
  const DrivesConfig& cfg = adapter_->drivesConfig();
  const bool sensor = cfg.drives[0].sensor || cfg.drives[1].sensor;
  std::optional<double> amp;
  const LiveState live = live_state(s);
  for (int i = 0; i < 2; ++i) {
    const auto a = swing_amplitude(live, i);
    if (a && (!amp || *a > *amp)) amp = a;
  }
  const bool over = amp && *amp > cfg.start_swing_limit_deg;
  swing_settle_->setEnabled(over && target_->settleButton()->isEnabled());
  if (s.state == ControllerState::Disconnected || !sensor) {
    swing_label_->setText(sensor ? QString() : tr("Measured swing: no swing sensor."));
    swing_label_->setStyleSheet(theme::text_style(theme::kMuted));
    return;
  }
  if (!amp) {
    swing_label_->setText(tr("Measured swing: watching…"));
    swing_label_->setStyleSheet(theme::text_style(theme::kMuted));
    return;
  }
  const auto kn = [](const std::optional<double>& n) {
    return n ? shown_number(*n * 1e-3) : QStringLiteral("—");
  };
  QString text =
      tr("Measured swing %1° (rest angle removed); hook loads %2 kN, %3 kN.")
          .arg(shown_number(*amp), kn(s.drives[0].hook_load_n), kn(s.drives[1].hook_load_n));
  if (s.drives[0].rope_length_m && s.drives[1].rope_length_m)
    text += QLatin1Char(' ') + tr("Ropes measured %1 m, %2 m.")
                                   .arg(shown_number(*s.drives[0].rope_length_m),
                                        shown_number(*s.drives[1].rope_length_m));
  if (over) {
    text +=
        QLatin1Char(' ') + tr("Over the start limit %1°: settle the load before the next motion.")
                               .arg(shown_number(cfg.start_swing_limit_deg));
  }
  swing_label_->setText(text);
  swing_label_->setStyleSheet(over ? theme::text_style(theme::kError, true)
                                   : theme::text_style(theme::kMuted));
}

}  // namespace dualcrane
