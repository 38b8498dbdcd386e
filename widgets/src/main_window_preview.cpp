// SPDX-License-Identifier: GPL-3.0-or-later
// Edit -> check -> preview -> show: the path every keystroke in an editor takes.
#include <QFileInfo>
#include <QLabel>
#include <QStatusBar>
#include <QTabWidget>
#include <algorithm>
#include <cmath>

#include "display_names.hpp"
#include "dualcrane/widgets/animation_view.hpp"
#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/design_panel.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/impulse_table.hpp"
#include "dualcrane/widgets/issue_sink.hpp"
#include "dualcrane/widgets/main_window.hpp"
#include "dualcrane/widgets/metrics_panel.hpp"
#include "dualcrane/widgets/move_panel.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/parameter_panel.hpp"
#include "dualcrane/widgets/preview_controller.hpp"
#include "dualcrane/widgets/robustness_panel.hpp"
#include "dualcrane/widgets/sensitivity_plot.hpp"
#include "dualcrane/widgets/swing_plot.hpp"
#include "dualcrane/widgets/tension_plot.hpp"
#include "dualcrane/widgets/trolley_plot.hpp"
#include "run_series.hpp"
#include "theme.hpp"

namespace dualcrane {

namespace {

QString status_seconds(double v) {
  return std::isfinite(v) ? QStringLiteral("%1 s").arg(v, 0, 'f', 3) : QStringLiteral("n/a");
}

}  // namespace

Config MainWindow::editedConfig() const {
  Config c = base_;
  c.crane = crane_panel_->params();
  design_panel_->applyTo(c);
  // After the shaper's panel: the move's hoist group sets shaper.rope_schedule.
  move_panel_->applyTo(c);
  return c;
}

void MainWindow::setConfig(const Config& c) {
  // The drives follow the case shown: it does not change under them.
  if (case_locked_) return;
  base_ = c;
  crane_panel_->setParams(c.crane);
  move_panel_->setConfig(c);
  design_panel_->setConfig(c);
  onEdited();
  setWindowModified(false);
}

void MainWindow::onEdited() {
  const Config c = editedConfig();
  design_panel_->setPlant(c.crane);
  if (impulses_) impulses_->setShaperSpec(c.shaper);
  issues_ = validate(c);
  preview_error_.clear();
  applyIssues();
  if (issues_.empty()) {
    last_valid_ = c;
    preview_->request(c);
  }
  metrics_->setStale(!issues_.empty());
  setWindowModified(true);
  updateStatus();
  updateReadiness();
}

void MainWindow::applyCalibration(const CraneParams& plant, double damping, ShaperType shaper) {
  // The editors' own path: the crane, design and shaper editors take the identified values as
  // if typed, then the edit is checked, previewed and marks the case modified.
  if (case_locked_) {
    drives_->note(tr("Calibration not applied: the case is locked while the drives are armed; "
                     "disarm first."),
                  true);
    return;
  }
  const Config old = editedConfig();
  Config c = old;
  // Only what was identified: the rope that explains the measured period and the swing's
  // damping. The plant is the crane every prediction is made for (the Drives tab's residual,
  // the hook loads), so it must be the measured one, not just the design.
  c.crane.rope_length = plant.rope_length;
  c.shaper.damping = std::clamp(damping, 0.0, kMaxShaperDamping);
  c.shaper.type = shaper;
  // A design of its own is replaced by the identified crane; without one the design is the
  // plant, which now is the identified crane.
  if (c.design) c.design = c.crane;
  crane_panel_->setParams(c.crane);
  design_panel_->setConfig(c);
  onEdited();
  const QString changes = calibrationChanges(old, editedConfig());
  drives_->calibrationPage()->noteApplied(old, editedConfig());
  drives_->note(tr("Calibration applied: %1.").arg(changes));
  drives_->calibrationPage()->showApplied(changes);
}

void MainWindow::useDesignedShaper(const std::vector<double>& times,
                                   const std::vector<double>& amplitudes) {
  if (case_locked_) {
    statusBar()->showMessage(tr("Designed sequence not applied: the case is locked while the "
                                "drives are armed; disarm first."),
                             10000);
    return;
  }
  Config c = editedConfig();
  c.shaper.type = ShaperType::Custom;
  c.shaper.times = times;
  c.shaper.amplitudes = amplitudes;
  const std::vector<ValidationIssue> issues = validate(c);
  if (!issues.empty()) {
    statusBar()->showMessage(tr("Designed sequence not applied: %1").arg(issueText(issues.front())),
                             10000);
    return;
  }
  design_panel_->setConfig(c);
  onEdited();
  statusBar()->showMessage(
      tr("The designed sequence is the case's shaper now (custom, %n impulse(s)).", nullptr,
         static_cast<int>(times.size())),
      10000);
}

QString MainWindow::calibrationChanges(const Config& before, const Config& after) {
  QStringList parts;
  auto number = [&parts](const char* key, double from, double to, const QString& unit) {
    parts << tr("%1 %2 → %3")
                 .arg(QLatin1String(key), shown_number(from, unit, 5), shown_number(to, unit, 5));
  };
  if (before.crane.rope_length != after.crane.rope_length) {
    number("crane.rope_length", before.crane.rope_length, after.crane.rope_length,
           QStringLiteral("m"));
  }
  if (before.design && after.design && before.design->rope_length != after.design->rope_length) {
    number("design.rope_length", before.design->rope_length, after.design->rope_length,
           QStringLiteral("m"));
  }
  if (before.shaper.damping != after.shaper.damping) {
    number("shaper.damping", before.shaper.damping, after.shaper.damping, QString());
  }
  if (before.shaper.type != after.shaper.type) {
    parts << tr("shaper %1 → %2")
                 .arg(shaper_display_name(before.shaper.type),
                      shaper_display_name(after.shaper.type));
  }
  if (parts.isEmpty()) return tr("nothing changed, the case already has the identified crane");
  return parts.join(QStringLiteral("; "));
}

QString MainWindow::issueText(const ValidationIssue& issue) const {
  const FieldEditor* editor = fieldEditor(QString::fromStdString(issue.field));
  return issue_text(issue, editor ? &editor->spec() : nullptr);
}

void MainWindow::applyIssues() {
  for (IssueSink* s : sinks_) s->clearIssues();
  QStringList unclaimed;
  for (const ValidationIssue& i : issues_) {
    const QString field = QString::fromStdString(i.field);
    const QString message = issueText(i);
    bool claimed = false;
    for (IssueSink* s : sinks_) {
      if (s->showIssue(field, message)) {
        claimed = true;
        break;
      }
    }
    if (!claimed) unclaimed << message;
  }
  if (!preview_error_.isEmpty()) unclaimed << preview_error_;
  if (!issues_.empty()) {
    unclaimed.prepend(tr("The plots show the last valid input until the marked values are fixed."));
  }
  banner_->setText(unclaimed.join(QStringLiteral("\n")));
  banner_->setVisible(!unclaimed.isEmpty());
}

void MainWindow::showPreview(const PreviewPtr& r) {
  shown_ = r;
  trolley_plot_->showPreview(*r);
  swing_plot_->showPreview(*r);
  tension_plot_->showPreview(*r);
  sensitivity_plot_->showPreview(*r);
  // One render each, now: the result is already the coalesced latest, so there is no burst
  // left to merge, and previewShown() must mean "on screen".
  for (QCustomPlot* p : std::initializer_list<QCustomPlot*>{trolley_plot_, swing_plot_,
                                                            tension_plot_, sensitivity_plot_}) {
    p->replot();
  }
  const bool had_utilisation = comparison_->utilisationShown();
  comparison_->setPreview(r);
  // The utilisation columns come and go with the rating: room for them where there is some.
  if (comparison_->utilisationShown() != had_utilisation) fitDocks();
  metrics_->showPreview(*r);
  metrics_->setStale(!issues_.empty());
  impulses_->showPreview(*r);
  design_panel_->setShownShaper(r->shaped.shaper);
  design_panel_->setPeriods(
      r->shaped.plant_periods,
      r->config.design ? std::optional<Periods>(r->shaped.design_periods) : std::nullopt);
  // Sweeps and the drives always work from the last valid case, never from refused input.
  robustness_->setConfig(r->config);
  // The drive console's limit check and the animation's copy of the runs cost more than all
  // the plots together; they run when their tab is (or becomes) visible. Start is on that tab,
  // so the console always checks the newest plan before anything can move.
  animation_dirty_ = true;
  drives_dirty_ = true;
  updateHiddenTabs();
  if (!preview_error_.isEmpty()) {
    preview_error_.clear();
    applyIssues();
  }
  updateStatus();
  updateReadiness();
  emit previewShown(r->generation);
}

void MainWindow::updateHiddenTabs() {
  if (!shown_) return;
  QWidget* current = tabs_->currentWidget();
  if (animation_dirty_ && current == animation_) {
    animation_dirty_ = false;
    animation_->setCrane(shown_->config.crane);
    animation_->setRuns(&shown_->unshaped.sim, &shown_->shaped.sim);
  }
  if (drives_dirty_ && current && current->isAncestorOf(drives_)) {
    drives_dirty_ = false;
    drives_->setCaseName(QFileInfo(file_).fileName());
    drives_->setPlan(shown_->config, shown_->shaped.shaped, shown_->shaped.sim.metrics,
                     shown_->shaped.ropes);
    const SimResult& sim = shown_->shaped.sim;
    const double eq = sim.equilibrium.theta1;
    drives_->setPredictedSwing(run_times(sim), run_column(sim, [eq](const SimSample& k) {
                                 return (k.theta1 - eq) * kDegPerRad;
                               }));
  }
}

void MainWindow::onPreviewFailed(const QString& field, const QString& message) {
  // The core accepted the values but the run did not (e.g. the linkage cannot assemble along
  // the move): keep the last good preview, say why where it belongs.
  bool claimed = false;
  if (!field.isEmpty()) {
    for (IssueSink* s : sinks_) {
      if (s->showIssue(field, message)) {
        claimed = true;
        break;
      }
    }
  }
  preview_error_ = tr("The preview could not be computed: %1").arg(message);
  if (!claimed) {
    banner_->setText(preview_error_);
    banner_->setVisible(true);
  }
  metrics_->setStale(true);
  updateStatus();
  updateReadiness();
}

void MainWindow::updateStatus() {
  if (!validity_label_) return;
  QString validity;
  QString style;
  if (!issues_.empty()) {
    validity = tr("✖ %n value(s) refused — showing the last valid case", nullptr,
                  static_cast<int>(issues_.size()));
    style = theme::text_style(theme::kError, true);
  } else if (!preview_error_.isEmpty()) {
    validity = tr("✖ Preview failed — showing the last valid case");
    style = theme::text_style(theme::kError, true);
  } else if (preview_->isBusy()) {
    validity = tr("● Computing…");
    style = theme::text_style(theme::kWarning);
  } else {
    validity = tr("✔ Valid");
    style = theme::text_style(theme::kOk, true);
  }
  validity_label_->setText(validity);
  validity_label_->setStyleSheet(style);

  if (!shown_) {
    periods_label_->setText(tr("Periods: —"));
    design_label_->clear();
    timing_label_->clear();
    return;
  }
  const Periods& p = shown_->shaped.plant_periods;
  periods_label_->setText(tr("Plant period: exact %1 · eq. 16 %2 · pendulum %3")
                              .arg(status_seconds(p.linearized_s),
                                   status_seconds(p.formula16_valid ? p.formula16_s : std::nan("")),
                                   status_seconds(p.single_pendulum_s)));
  const ShaperType t = shown_->config.shaper.type;
  const QString model = period_model_short_name(shown_->config.shaper.period_model);
  const double adds = shown_->shaped.shaper.duration();
  const double t_ref = shown_->shaped.reference_period_s;
  const int impulses = static_cast<int>(shown_->shaped.shaper.impulses.size());
  if (t == ShaperType::Unshaped) {
    design_label_->setText(tr("Unshaped"));
  } else if (t != ShaperType::Custom) {
    design_label_->setText(
        tr("%1 designed for T = %2 (%3) · adds %4 s")
            .arg(shaper_display_name(t), status_seconds(shown_->shaped.design_period_s), model)
            .arg(adds, 0, 'f', 2));
  } else if (t_ref > 0) {
    // Designed for no period of this case: named with the one it is judged against.
    design_label_->setText(
        tr("%1: %n impulse(s), judged against T = %2 (%3) · adds %4 s", nullptr, impulses)
            .arg(shaper_display_name(t), status_seconds(t_ref), model)
            .arg(adds, 0, 'f', 2));
  } else {
    design_label_->setText(
        tr("%1: %n impulse(s), no period to judge it against (%2 gives none) · adds %3 s", nullptr,
           impulses)
            .arg(shaper_display_name(t), model)
            .arg(adds, 0, 'f', 2));
  }
  timing_label_->setText(tr("preview %1 ms").arg(shown_->compute_ms, 0, 'f', 0));
}

}  // namespace dualcrane
