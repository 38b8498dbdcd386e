// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/target_panel.hpp"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <algorithm>
#include <cmath>
#include <limits>

#include "drive_names.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

using namespace drivers;

namespace {

// Readings older than this are of no use to the settle fit (1.5 swing periods of any crane the
// studio designs for fit well within it).
constexpr double kKeepReadingsS = 60.0;

bool moving(ControllerState s) {
  return s == ControllerState::Running || s == ControllerState::Stopping ||
         s == ControllerState::Jogging || s == ControllerState::Decelerating;
}

// The target is a field like the case's: committed by Enter (or leaving it), refused at the
// field with its range when outside it, never clamped into the range behind the operator's back.
FieldSpec target_spec() {
  FieldSpec s;
  s.key = QStringLiteral("target.x1");
  s.label = QT_TRANSLATE_NOOP("dualcrane::TargetPanel", "Target x1");
  s.context = "dualcrane::TargetPanel";
  s.unit = QStringLiteral("m");
  s.decimals = 3;
  return s;
}

}  // namespace

std::array<double, 2> trolleys_stand(const DriveAdapter& adapter, const DrivesConfig& d,
                                     double spacing_m) {
  std::array<std::optional<double>, 2> models;
  for (std::size_t i = 0; i < 2; ++i) {
    // The built-in trolleys stand where the last move left them, connected or not.
    if (auto m = adapter.simModel(static_cast<int>(i)))
      models[i] = m->status(sim_clock_now()).position_m;
  }
  return where_trolleys_stand(d, spacing_m, &adapter.snapshot(), models);
}

TargetPanel::TargetPanel(DriveAdapter* adapter, QWidget* parent)
    : QGroupBox(parent), adapter_(adapter), drives_(adapter->drivesConfig()) {
  setObjectName(QStringLiteral("targetPanel"));
  target_ = new FieldEditor(target_spec(), this);
  target_->spinBox()->setObjectName(QStringLiteral("targetX1Field"));
  // Where the range starts, once: from then on only the operator changes the target.
  const TargetRange r0 = range();
  target_->setValue(r0.min_m <= r0.max_m ? std::clamp(0.0, r0.min_m, r0.max_m) : 0.0);
  range_label_ = wrapped_label(this, QStringLiteral("targetRangeLabel"));
  range_label_->setStyleSheet(theme::text_style(theme::kMuted));
  go_ = named<QPushButton>(this, QStringLiteral("goToTargetButton"));
  return_ = named<QPushButton>(this, QStringLiteral("returnToStartButton"));
  settle_ = named<QPushButton>(this, QStringLiteral("settleButton"));
  for (QPushButton* b : {go_, return_, settle_}) b->setFocusPolicy(Qt::TabFocus);
  auto* grid = new QGridLayout(this);
  grid->addWidget(target_->label(), 0, 0, Qt::AlignTop);
  grid->addWidget(target_, 0, 1);
  grid->addWidget(go_, 0, 2, Qt::AlignTop);
  grid->addWidget(range_label_, 1, 0, 1, 3);
  grid->addWidget(return_, 2, 0, 1, 2);
  grid->addWidget(settle_, 2, 2);
  connect(target_, &FieldEditor::edited, this, &TargetPanel::refresh);
  connect(target_, &FieldEditor::inputStateChanged, this, &TargetPanel::refresh);
  connect(go_, &QPushButton::clicked, this, &TargetPanel::goToTarget);
  connect(return_, &QPushButton::clicked, this, &TargetPanel::returnToStart);
  connect(settle_, &QPushButton::clicked, this, &TargetPanel::settle);
  connect(adapter_, &DriveAdapter::stateChanged, this, &TargetPanel::onSnapshot);
  retranslate();
}

double TargetPanel::spacing() const {
  return config_
             ? config_->crane.trolley_spacing
             : drives_.drives[1].sim.initial_position_m - drives_.drives[0].sim.initial_position_m;
}

void TargetPanel::setCase(const Config& c, const Shaper& shaper) {
  config_ = c;
  shaper_ = shaper;
  refresh();
}

void TargetPanel::setDrives(const DrivesConfig& d) {
  drives_ = d;
  refresh();
}

void TargetPanel::noteRunStart(const std::array<double, 2>& at) {
  return_x1_ = at[0];
  refresh();
}

TargetRange TargetPanel::range() const {
  return x1_target_range(drives_, spacing());
}

std::optional<MotionPlan> TargetPanel::targetPlan(double x1_m, QString* why) const {
  const auto fail = [&](const QString& w) -> std::optional<MotionPlan> {
    if (why) *why = w;
    return std::nullopt;
  };
  if (!config_) return fail(tr("no case yet: a valid preview provides one"));
  try {
    require_x1_target(drives_, x1_m, spacing(), "target x1");
    const auto from = trolleys_stand(*adapter_, drives_, spacing());
    return plan_to_target(from, x1_m, config_->move, shaper_, config_->crane);
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
}

std::optional<MotionPlan> TargetPanel::returnPlan(QString* why) const {
  if (!return_x1_) {
    if (why) *why = tr("no run yet in this session");
    return std::nullopt;
  }
  return targetPlan(*return_x1_, why);
}

std::optional<SettlePlan> TargetPanel::settlePlan(QString* why) const {
  const auto fail = [&](const QString& w) -> std::optional<SettlePlan> {
    if (why) *why = w;
    return std::nullopt;
  };
  if (!config_) return fail(tr("no case yet: a valid preview provides one"));
  if (!drives_.drives[0].sensor) return fail(tr("trolley 1 has no swing sensor"));
  if (t_s_.empty()) return fail(tr("no swing readings yet"));
  try {
    const auto at = trolleys_stand(*adapter_, drives_, spacing());
    // The plan starts at the controller's first cycle after it arrives: a few cycles on.
    const double start_at = t_s_.back() + 3.0 * drives_.cycle_period_s();
    return plan_settle(drives_, config_->crane, at, t_s_, theta1_deg_, start_at);
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
}

std::optional<drivers::RestCheck> TargetPanel::restCheck(const CraneParams& crane) const {
  if (!drives_.drives[0].sensor || t_s_.empty()) return std::nullopt;
  try {
    return drivers::rest_check(crane, trolleys_stand(*adapter_, drives_, spacing()), t_s_,
                               theta1_deg_);
  } catch (const std::exception&) {
    return std::nullopt;  // no period for this spacing: the plan's own check says why
  }
}

double TargetPanel::target() const {
  return target_->value();
}

QString TargetPanel::targetIssue() const {
  return target_->issue();
}

void TargetPanel::goToTarget() {
  QString why;
  if (target_->hasPendingEdit()) {
    emit logLine(tr("Go to target refused: the typed target is not applied yet (Enter applies "
                    "it)."),
                 true);
    return;
  }
  if (target_->hasIssue()) {
    emit logLine(tr("Go to target refused: %1.").arg(target_->issue()), true);
    return;
  }
  const double x1 = target_->value();
  if (auto plan = targetPlan(x1, &why)) {
    emit motionChosen(MotionPurpose::GoTo, x1);
  } else {
    emit logLine(tr("Go to target refused: %1.").arg(why), true);
  }
}

void TargetPanel::returnToStart() {
  QString why;
  if (returnPlan(&why)) {
    emit motionChosen(MotionPurpose::Return, *return_x1_);
  } else {
    emit logLine(tr("Return to start refused: %1.").arg(why), true);
  }
}

void TargetPanel::settle() {
  QString why;
  if (auto s = settlePlan(&why)) {
    emit logLine(
        tr("Settle: measured swing %1° (fit RMS %2°), move %3 m in %4 s after %5 s, "
           "predicted residual < %6° (the fit's resolution; the model's errors not included)")
            .arg(shown_number(s->swing.amplitude_deg), shown_number(s->swing.fit_rms_deg),
                 shown_number(s->design.distance_m), shown_number(s->design.move_s),
                 shown_number(s->design.delay_s),
                 shown_number(predicted_residual_bound_deg(s->swing, s->design))),
        false);
    emit motionChosen(MotionPurpose::Settle, 0.0);
  } else {
    emit logLine(tr("Settle refused: %1.").arg(why), true);
  }
}

void TargetPanel::onSnapshot(const Snapshot& s) {
  if (s.state == ControllerState::Disconnected || s.total_cycles < last_cycle_ || moving(s.state)) {
    // A new connection restarts the clock; readings while the trolleys move are no free swing.
    t_s_.clear();
    theta1_deg_.clear();
  }
  if (s.state != ControllerState::Disconnected && s.total_cycles != last_cycle_ &&
      !moving(s.state)) {
    const double t = static_cast<double>(s.total_cycles) * drives_.cycle_period_s();
    t_s_.push_back(t);
    theta1_deg_.push_back(s.drives[0].theta_meas_deg ? *s.drives[0].theta_meas_deg
                                                     : std::numeric_limits<double>::quiet_NaN());
    std::size_t drop = 0;
    while (drop < t_s_.size() && t_s_[drop] < t - kKeepReadingsS) ++drop;
    t_s_.erase(t_s_.begin(), t_s_.begin() + static_cast<std::ptrdiff_t>(drop));
    theta1_deg_.erase(theta1_deg_.begin(), theta1_deg_.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  last_cycle_ = s.total_cycles;
  if (s.state != last_state_ || s.stop_latched != last_latched_) {
    last_state_ = s.state;
    last_latched_ = s.stop_latched;
    refresh();
  }
}

void TargetPanel::refresh() {
  const TargetRange r = range();
  const bool valid = r.min_m <= r.max_m;
  checkTarget(r);
  range_label_->setText(valid ? tr("Trolley 1 targets %1 … %2 m keep both trolleys inside "
                                   "their travel at %3 m spacing.")
                                    .arg(r.min_m, 0, 'f', 3)
                                    .arg(r.max_m, 0, 'f', 3)
                                    .arg(spacing(), 0, 'f', 3)
                              : tr("No trolley 1 target keeps both trolleys inside their travel "
                                   "at %1 m spacing.")
                                    .arg(spacing(), 0, 'f', 3));
  // Choosing plans nothing that moves: the console shows the plan, and its Start (locked
  // until the drives are armed and the plan passed its check) runs it.
  const bool can = config_.has_value();
  go_->setEnabled(can && valid && !target_->hasIssue() && !target_->hasPendingEdit());
  go_->setToolTip(
      tr("Plan a shaped move of both trolleys to this target, from where they "
         "stand, as the next motion: the Move panel shows it, Start runs it"));
  return_->setEnabled(can && return_x1_.has_value());
  return_->setText(return_x1_ ? tr("Plan return to start (x1 = %1 m)").arg(*return_x1_, 0, 'f', 3)
                              : tr("Plan return to start"));
  return_->setToolTip(
      tr("Plan the move back to where the last run of this session began as "
         "the next motion"));
  settle_->setEnabled(can && drives_.drives[0].sensor.has_value());
  settle_->setToolTip(
      tr("Plan a move that cancels the swing trolley 1's sensor measures, from "
         "the readings while standing, as the next motion (re-timed to the "
         "latest readings when Start sends it)"));
}

// The target outside the range is refused at the field, with the range: the field keeps what
// was typed (or what the operator set before the drive settings changed), Go stays locked.
void TargetPanel::checkTarget(const TargetRange& r) {
  const double x1 = target_->value();
  if (r.min_m <= r.max_m && r.contains(x1)) {
    target_->setIssue({});
    return;
  }
  const std::string field = target_->key().toStdString();
  const std::string allowed = r.min_m <= r.max_m ? bounds_text(r.min_m, true, r.max_m, true, "m")
                                                 : tr("no target at this spacing").toStdString();
  const ValidationIssue issue{field, x1, out_of_range_text(field, x1, "m", allowed),
                              std::string(1, 'm'), allowed};
  target_->setIssue(issue_text(issue, &target_->spec()));
}

void TargetPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(e);
}

void TargetPanel::retranslate() {
  setTitle(tr("Targets and settle"));
  go_->setText(tr("Plan go to target"));
  settle_->setText(tr("Plan settle"));
  refresh();
}

}  // namespace dualcrane
