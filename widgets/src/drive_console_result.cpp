// SPDX-License-Identifier: GPL-3.0-or-later
// DriveConsole's result of each motion: the hold it is fitted over (a field of the Move box)
// and, once a move, settle, calibration move or jog has ended, its measured peak and residual
// swing and both hook loads beside what the model predicted for its plan.
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QTabWidget>
#include <QVBoxLayout>

#include "dualcrane/files.hpp"
#include "dualcrane/run_history.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/run_history_panel.hpp"
#include "dualcrane/widgets/run_result_text.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

using namespace drivers;

// The hold field, beside Disarm in the Move box's buttons.
QWidget* DriveConsole::buildHoldField() {
  auto* box = new QWidget(this);
  hold_field_ = named<QDoubleSpinBox>(box, QStringLiteral("holdField"));
  hold_field_->setRange(0, kMaxResultHold_s);
  hold_field_->setDecimals(1);
  hold_field_->setSingleStep(1);
  hold_field_->setSuffix(QStringLiteral(" s"));
  tip(hold_field_,
      QT_TR_NOOP("After each motion both trolleys stand still under control this long, the swing "
                 "recorded: the residual swing is fitted over it (half a swing period at least; "
                 "a few periods for a figure to trust)"));
  connect(hold_field_, &QDoubleSpinBox::valueChanged, this, [this] { recheck(); });
  auto* row = new QHBoxLayout(box);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(label(QT_TR_NOOP("Hold:")));
  row->addWidget(hold_field_);
  row->addStretch(1);
  return box;
}

// The result's lines, their room kept (a result appearing after the first move moves nothing
// below it): three, a heading and the predicted and measured rows.
QWidget* DriveConsole::buildResultLines() {
  result_label_ = wrapped_label(this, QStringLiteral("moveResultLabel"));
  result_label_->setTextFormat(Qt::RichText);
  result_label_->setMinimumHeight((result_label_->fontMetrics().lineSpacing() + 2) * 3);
  result_label_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  return result_label_;
}

double DriveConsole::holdSeconds() const {
  return hold_field_ ? hold_field_->value() : 0.0;
}

void DriveConsole::noteRunStarted(const QString& title, std::optional<RunResult> prediction) {
  run_title_ = title;
  run_prediction_ = std::move(prediction);
  run_config_.reset();
}

// A result nobody started here is a jog's (the Jog box runs its own): measured only.
void DriveConsole::showRunResult(const RunSummary& s) {
  const QString title = run_title_ ? *run_title_ : tr("Jog");
  const std::optional<RunResult> predicted = run_title_ ? run_prediction_ : std::nullopt;
  const std::optional<Config> ran = run_title_ ? run_config_ : std::nullopt;
  run_title_.reset();
  run_prediction_.reset();
  run_config_.reset();
  if (!s.violations.empty()) return;  // refused: nothing ran
  result_label_->setText(run_result_html(title, predicted, s.measured));
  writeRunRecord(s, title, predicted, ran ? ran : config_);
}

// The run's record beside its log, for the Runs tab: what ran, with which case and shaper, and
// its result. A record that cannot be written costs the history its line, not the run.
void DriveConsole::writeRunRecord(const RunSummary& s, const QString& title,
                                  const std::optional<RunResult>& predicted,
                                  const std::optional<Config>& config) {
  if (s.log_path.empty()) return;
  RunHistoryEntry e;
  e.log_path = s.log_path;
  e.date =
      QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")).toStdString();
  e.case_name = case_name_.toStdString();
  e.motion = title.toStdString();
  if (config) {
    e.shaper = to_string(config->shaper.type);
    e.config = config;
  }
  if (s.measured) {
    e.measured_residual_deg = s.measured->residual_swing_deg;
    e.measured_peak_deg = s.measured->peak_swing_deg;
  }
  if (predicted) {
    e.predicted_residual_deg = predicted->residual_swing_deg;
    e.predicted_peak_deg = predicted->peak_swing_deg;
  }
  try {
    write_file_atomically(run_record_path(e.log_path), run_record_text(e),
                          OutputFile{"record", {}});
  } catch (const std::exception& x) {
    appendLog(tr("Run record not written: %1").arg(QString::fromStdString(x.what())), true);
  }
  if (history_->isVisible()) history_->setDirectory(adapter_->runLogDirectory());
}

}  // namespace dualcrane
