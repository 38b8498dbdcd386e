// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/calibration_verification.hpp"

#include <QEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "display_names.hpp"
#include "drive_names.hpp"
#include "dualcrane/drivers/verification.hpp"
#include "dualcrane/widgets/background_job.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

using namespace drivers;

struct CalibrationVerification::Planned {
  VerificationMove move;
  QString error;  // none could be planned: why
};

CalibrationVerification::CalibrationVerification(DriveAdapter* adapter, QWidget* parent)
    : QGroupBox(parent), adapter_(adapter), jobs_(new BackgroundJob(this)) {
  setObjectName(QStringLiteral("calibrateVerifyBox"));
  intro_ = wrapped_label(this, QStringLiteral("calibrateVerifyIntro"));
  status_label_ = wrapped_label(this, QStringLiteral("calibrateVerifyStatus"));
  results_ = wrapped_label(this, QStringLiteral("calibrateVerifyResults"));
  results_->setTextFormat(Qt::RichText);
  results_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  plan_ = named<QPushButton>(this, QStringLiteral("calibrateVerifyButton"));
  plan_->setFocusPolicy(Qt::TabFocus);
  settle_ = named<QPushButton>(this, QStringLiteral("calibrateVerifySettleButton"));
  settle_->setFocusPolicy(Qt::TabFocus);
  // One above the other: side by side they widened the Drives tab's narrow right column.
  auto* buttons = new QVBoxLayout;
  buttons->addWidget(plan_);
  buttons->addWidget(settle_);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(6, 4, 6, 4);
  lay->addWidget(intro_);
  lay->addLayout(buttons);
  lay->addWidget(status_label_);
  lay->addWidget(results_);
  connect(plan_, &QPushButton::clicked, this, &CalibrationVerification::planNext);
  connect(settle_, &QPushButton::clicked, this, &CalibrationVerification::settleRequested);
  connect(adapter_, &DriveAdapter::stateChanged, this, &CalibrationVerification::refresh);
  setVisible(false);
  retranslate();
}

// The lane, a child, waits for a plan still being made; it touches only its copies.
CalibrationVerification::~CalibrationVerification() = default;

void CalibrationVerification::offer(const Config& before, const Config& after,
                                    const CraneParams& identified) {
  jobs_->cancel();
  offered_ = true;
  before_ = before;
  after_ = after;
  identified_ = identified;
  hold_s_ = verification_hold_s(identified);
  which_ = 0;
  step_ = Step::Ready;
  runs_ = {};
  not_measured_ = {};
  status_.clear();
  status_problem_ = false;
  setVisible(true);
  retranslate();
}

void CalibrationVerification::clear() {
  jobs_->cancel();
  offered_ = false;
  step_ = Step::Ready;
  runs_ = {};
  not_measured_ = {};
  status_.clear();
  setVisible(false);
}

// The load's rest as the console's settle readings show it, for the identified plant.
std::optional<RestCheck> CalibrationVerification::restCheck() const {
  return rest_judge_ ? rest_judge_(identified_) : std::nullopt;
}

bool CalibrationVerification::canPlan(QString* whyNot) const {
  QString why;
  const Permission p = adapter_->permission(Command::Start);
  const auto rest = restCheck();
  if (!offered_) {
    why = tr("no calibration applied yet");
  } else if (busy()) {
    why = tr("a verification move is planned or running");
  } else if (!p.ok) {
    why = tr("the drives must be armed (%1)").arg(permission_text(p.why));
  } else if (!rest) {
    why = tr("watching the load's swing for a period first");
  } else if (!rest->at_rest) {
    why = tr("the load swings %1° and rests only below %2°: settle it first")
              .arg(shown_number(rest->amplitude_deg, 2), shown_number(kRestSwingDeg));
  }
  if (whyNot) *whyNot = why;
  return why.isEmpty();
}

std::optional<RecordVerification> CalibrationVerification::verification() const {
  if (!runs_[0] || !runs_[1] || !runs_[0]->residual_deg || !runs_[1]->residual_deg)
    return std::nullopt;
  RecordVerification v;
  v.distance_m = distance_m_;
  v.hold_s = hold_s_;
  v.before = *runs_[0];
  v.after = *runs_[1];
  return v;
}

QString CalibrationVerification::moveTitle() const {
  return which_ == 0 ? tr("Verification move (old config)")
                     : tr("Verification move (calibrated config)");
}

void CalibrationVerification::planNext() {
  QString why;
  if (!canPlan(&why)) {
    say(tr("%1 not planned: %2.").arg(moveTitle(), why), true);
    return;
  }
  if (which_ == 0 && runs_[1]) {  // run again: both moves anew
    runs_ = {};
    not_measured_ = {};
  }
  step_ = Step::Planning;
  status_ = tr("Planning the %1…").arg(moveTitle());
  status_problem_ = false;
  refresh();
  const Snapshot& s = adapter_->snapshot();
  const std::array<double, 2> x{s.drives[0].actual_position_m, s.drives[1].actual_position_m};
  // The config's shaper is designed here (an optimised one takes a while): not on the GUI
  // thread. A newer job drops this one's result.
  jobs_->submit([c = nextConfig(), d = adapter_->drivesConfig(), x,
                 hold = hold_s_](const BackgroundJob::Context&) { return makePlan(c, d, x, hold); },
                [this](const Planned& p) {
                  if (step_ == Step::Planning) takePlan(p);
                });
}

CalibrationVerification::Planned CalibrationVerification::makePlan(const Config& c,
                                                                   const DrivesConfig& d,
                                                                   const std::array<double, 2>& x,
                                                                   double hold_s) {
  Planned p;
  try {
    p.move = verification_plan(c, d, x, hold_s);
    // A calibration move: it keeps its own hold, and runs the old config's ropes on purpose.
    p.move.plan.purpose = MotionPurpose::Calibration;
  } catch (const std::exception& e) {
    p.error = QString::fromStdString(e.what());
  }
  return p;
}

void CalibrationVerification::takePlan(const Planned& p) {
  if (!p.error.isEmpty()) {
    step_ = Step::Ready;
    say(tr("%1 not planned: %2").arg(moveTitle(), p.error), true);
    return;
  }
  if (which_ == 0) distance_m_ = p.move.distance_m;
  step_ = Step::Planned;
  status_ = tr("%1 planned: %2 m with %3, then held %4 s. Review it in the Move panel and press "
               "Start.")
                .arg(moveTitle(), shown_number(p.move.distance_m, 4),
                     shaper_display_name(nextConfig().shaper.type), shown_number(hold_s_));
  status_problem_ = false;
  emit logLine(tr("Calibration: %1").arg(status_), false);
  refresh();
  emit planned(p.move.plan, {}, {});
}

void CalibrationVerification::planStarted() {
  if (step_ != Step::Planned) return;
  step_ = Step::Moving;
  status_ = tr("%1 running; its residual swing is measured over the hold…").arg(moveTitle());
  refresh();
}

void CalibrationVerification::planDropped() {
  if (step_ != Step::Planning && step_ != Step::Planned) return;
  jobs_->cancel();
  step_ = Step::Ready;
  say(tr("The %1 was not run: another motion was chosen.").arg(moveTitle()), true);
}

void CalibrationVerification::runFinished(const RunSummary& s, const QString& why) {
  if (step_ != Step::Moving) return;
  step_ = Step::Ready;
  const auto k = static_cast<std::size_t>(which_);
  if (!s.completed || !s.measured || !s.measured->residual_swing_deg) {
    runs_[k].reset();
    not_measured_[k] = !s.completed ? tr("did not complete (%1)").arg(why)
                                    : tr("no residual swing measured over the hold");
    say(tr("%1 not measured: %2.").arg(moveTitle(), not_measured_[k]), true);
    showRuns();
    return;
  }
  VerificationRun r;
  r.shaper = to_string(nextConfig().shaper.type);
  r.residual_deg = s.measured->residual_swing_deg;
  r.residual_sigma_deg = s.measured->residual_sigma_deg;
  r.peak_swing_deg = s.measured->peak_swing_deg;
  r.log = s.log_path;
  runs_[k] = r;
  not_measured_[k].clear();
  const QString done =
      tr("%1: residual swing %2°.").arg(moveTitle(), shown_number(*r.residual_deg, 2));
  which_ = 1 - which_;
  say(done, false);
  showRuns();
}

void CalibrationVerification::say(const QString& text, bool problem) {
  status_ = text;
  status_problem_ = problem;
  emit logLine(tr("Calibration: %1").arg(text), problem);
  refresh();
}

void CalibrationVerification::refresh() {
  if (!offered_) return;
  QString why;
  const bool ok = canPlan(&why);
  plan_->setText(which_ == 0 && runs_[1] ? tr("Verify again")
                 : which_ == 0           ? tr("Plan: old config")
                                         : tr("Plan: calibrated config"));
  plan_->setEnabled(ok);
  plan_->setToolTip(ok ? tr("Plans the move as the console's next motion; Start runs it")
                       : tr("Locked: %1").arg(why));
  const auto rest = restCheck();
  const bool swings = rest && !rest->at_rest;
  settle_->setVisible(swings && !busy());
  settle_->setEnabled(adapter_->permission(Command::Start).ok);
  QString text = status_;
  if (!busy() && !ok) {
    const QString next = tr("Next: %1 — %2.").arg(moveTitle(), why);
    text = text.isEmpty() ? next : text + QLatin1Char(' ') + next;
  }
  status_label_->setText(text);
  status_label_->setStyleSheet(theme::text_style(status_problem_ ? theme::kWarning : theme::kOk));
}

// Before and after side by side: the shaper, the residual swing ± its standard error, the
// peak (the run logs in the tooltip); a move not measured says why.
void CalibrationVerification::showRuns() {
  const auto deg = [](const std::optional<double>& v, int digits) {
    return v ? shown_number(*v, digits) + QStringLiteral("°") : QStringLiteral("—");
  };
  QStringList cells[3], logs;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& r = runs_[k];
    if (!r) {
      const QString none = not_measured_[k].isEmpty()
                               ? QStringLiteral("—")
                               : tr("not measured: %1").arg(not_measured_[k]);
      cells[0] << none.toHtmlEscaped();
      for (int row = 1; row < 3; ++row) cells[row] << QString();
      continue;
    }
    const ShaperType t = k == 0 ? before_.shaper.type : after_.shaper.type;
    cells[0] << shaper_display_name(t).toHtmlEscaped();
    cells[1] << deg(r->residual_deg, 2) + QStringLiteral(" ± ") + deg(r->residual_sigma_deg, 1);
    cells[2] << deg(r->peak_swing_deg, 3);
    logs << QString::fromStdString(r->log);
  }
  const QString heads[3] = {tr("Shaper"), tr("Residual swing"), tr("Peak swing")};
  QString html = QStringLiteral(
                     "<table cellspacing=\"0\" cellpadding=\"2\"><tr><th></th><th "
                     "align=\"left\">%1</th><th align=\"left\">%2</th></tr>")
                     .arg(tr("Old config"), tr("Calibrated"));
  for (int row = 0; row < 3; ++row) {
    html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td><td>%3</td></tr>")
                .arg(heads[row].toHtmlEscaped(), cells[row][0], cells[row][1]);
  }
  html += QStringLiteral("</table>");
  results_->setText(html);
  // The logs' paths are long: in the tooltip, the record and the Runs tab, not in the column.
  results_->setToolTip(logs.isEmpty()
                           ? QString()
                           : tr("Run logs:") + QLatin1Char('\n') + logs.join(QLatin1Char('\n')));
  results_->setVisible(runs_[0] || runs_[1] || !not_measured_[0].isEmpty() ||
                       !not_measured_[1].isEmpty());
}

void CalibrationVerification::retranslate() {
  setTitle(tr("Verification"));
  settle_->setText(tr("Settle the load"));
  settle_->setToolTip(
      tr("The console's settle as the next motion (Start runs it): a "
         "verification move starts from a load at rest"));
  intro_->setText(tr("The case's move with the old config, then the same move with the "
                     "calibrated one, each from a load at rest and held %1 s so its residual "
                     "swing is measured: the commissioning record's before and after.")
                      .arg(shown_number(hold_s_)));
  showRuns();
  refresh();
}

void CalibrationVerification::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(e);
}

}  // namespace dualcrane
