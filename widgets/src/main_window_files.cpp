// SPDX-License-Identifier: GPL-3.0-or-later
// Files: open, save, presets, recent files, exports, and the session kept in QSettings.
#include <qcustomplot.h>

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>

#include "data_export.hpp"
#include "dualcrane/liftplan/lift_plan_document.hpp"
#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/commissioning_box.hpp"
#include "dualcrane/widgets/comparison_model.hpp"
#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/main_window.hpp"
#include "dualcrane/widgets/recent_files.hpp"
#include "dualcrane/widgets/soft_modal.hpp"

namespace dualcrane {

namespace {

const QString kGeometry = QStringLiteral("window/geometry");
const QString kState = QStringLiteral("window/state");
const QString kTab = QStringLiteral("window/tab");
const QString kLanguage = QStringLiteral("ui/language");
const QString kSessionConfig = QStringLiteral("session/config");
const QString kSessionFile = QStringLiteral("session/file");
const QString kSessionPreset = QStringLiteral("session/preset");
const QString kLastDir = QStringLiteral("files/last_dir");

// The config as planned: its file when the case is that file unchanged, else the case's own
// text (an edited or preset case has no file whose hash would say what was planned).
liftplan::FileIdentity planned_config(const QString& file, bool modified, const Config& c) {
  if (!file.isEmpty() && !modified && !file.startsWith(QLatin1Char(':')))
    return liftplan::identify_file(file.toStdString(), "config");
  const std::string name = file.isEmpty() ? std::string("unsaved case")
                                          : QFileInfo(file).fileName().toStdString() + " (edited)";
  return liftplan::identify_text(name, to_json_text(c));
}

const QString kDefaultPreset = QStringLiteral(":/presets/paper-simulation.json");

}  // namespace

bool MainWindow::openConfig(const QString& path, QString* error) {
  if (case_locked_) {
    if (error)
      *error =
          tr("Not opened: the drives are armed or moving and follow the case shown. "
             "Stop or disarm them first.");
    return false;
  }
  try {
    const Config c = load_config_file(path);
    setConfig(c);
    file_ = path.startsWith(QLatin1String(":/")) ? QString() : QFileInfo(path).absoluteFilePath();
    preset_ = path.startsWith(QLatin1String(":/presets/")) ? path : QString();
    setWindowModified(false);
    if (!file_.isEmpty()) {
      recent_->add(file_);
      settings_->setValue(kLastDir, QFileInfo(file_).absolutePath());
    }
    hint_label_->hide();  // done what it said
    updateTitle();
    const QString shown = path.startsWith(QLatin1String(":/presets/"))
                              ? preset_title(QFileInfo(path).completeBaseName())
                              : QDir::toNativeSeparators(path);
    statusBar()->showMessage(tr("Opened %1").arg(shown), 5000);
    return true;
  } catch (const std::exception& e) {
    if (error)
      *error = tr("Could not open %1:\n%2")
                   .arg(QDir::toNativeSeparators(path), QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::saveConfig(const QString& path, QString* error) {
  const Config c = editedConfig();
  // A file that would not load again is worse than no file.
  const auto problems = validate(c);
  if (!problems.empty()) {
    if (error) {
      *error = tr("Not saved: fix the marked values first.\n%1").arg(issueText(problems.front()));
    }
    return false;
  }
  try {
    save_config_file(path, c);
  } catch (const std::exception& e) {
    if (error)
      *error = tr("Could not save %1:\n%2")
                   .arg(QDir::toNativeSeparators(path), QString::fromUtf8(e.what()));
    return false;
  }
  file_ = QFileInfo(path).absoluteFilePath();
  preset_.clear();
  base_ = c;
  setWindowModified(false);
  recent_->add(file_);
  settings_->setValue(kLastDir, QFileInfo(file_).absolutePath());
  hint_label_->hide();
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(file_)), 5000);
  return true;
}

bool MainWindow::exportPlot(QCustomPlot* plot, const QString& path, QString* error) {
  if (!plot) {
    if (error) *error = tr("The current tab has no plot to export.");
    return false;
  }
  return export_plot(plot, path, error);
}

bool MainWindow::exportData(const QString& path, QString* error) {
  if (!shown_) {
    if (error) *error = tr("There is no preview to export yet.");
    return false;
  }
  try {
    write_text_atomically(path, preview_csv(*shown_));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

bool MainWindow::exportComparison(const QString& path, QString* error) {
  if (!shown_) {
    if (error) *error = tr("There is no preview to export yet.");
    return false;
  }
  try {
    write_text_atomically(path, comparison_->comparisonModel()->toCsv());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

bool MainWindow::maybeDiscard() {
  if (!isWindowModified()) return true;
  const auto answer = ask_question(
      this, tr("Unsaved changes"), tr("The configuration has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return saveDialog(false);
  return true;
}

void MainWindow::openDialog() {
  if (case_locked_ || !maybeDiscard()) return;
  const QString dir = settings_->value(kLastDir, QDir::homePath()).toString();
  const QString path = open_file_name(this, tr("Open configuration"), dir,
                                      tr("Configurations (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!openConfig(path, &error)) show_warning(this, tr("Open configuration"), error);
}

bool MainWindow::saveDialog(bool save_as) {
  QString path = file_;
  if (save_as || path.isEmpty()) {
    const QString dir = settings_->value(kLastDir, QDir::homePath()).toString();
    path = save_file_name(this, tr("Save configuration"), dir + QStringLiteral("/dualcrane.json"),
                          tr("Configurations (*.json)"), nullptr, QStringLiteral("json"));
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
  }
  QString error;
  if (!saveConfig(path, &error)) {
    show_warning(this, tr("Save configuration"), error);
    return false;
  }
  return true;
}

void MainWindow::exportPlotDialog() {
  QCustomPlot* plot = currentPlot();
  if (!plot) {
    show_information(this, tr("Export plot"),
                     tr("Choose a tab with a plot first (Ctrl+1 … Ctrl+4)."));
    return;
  }
  const QString dir = settings_->value(kLastDir, QDir::homePath()).toString();
  QString selected;
  QString path = save_file_name(
      this, tr("Export plot"), dir + QLatin1Char('/') + plot->objectName() + QStringLiteral(".png"),
      tr("PNG image (*.png);;PDF document (*.pdf)"), &selected);
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty())
    path +=
        selected.contains(QLatin1String("pdf")) ? QStringLiteral(".pdf") : QStringLiteral(".png");
  QString error;
  if (exportPlot(plot, path, &error)) {
    statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
  } else {
    show_warning(this, tr("Export plot"), error);
  }
}

void MainWindow::exportDataDialog() {
  exportCsvDialog(tr("Export data"), QStringLiteral("dualcrane-preview.csv"),
                  &MainWindow::exportData);
}

void MainWindow::exportComparisonDialog() {
  exportCsvDialog(tr("Export comparison table"), QStringLiteral("dualcrane-comparison.csv"),
                  &MainWindow::exportComparison);
}

bool MainWindow::exportLiftPlan(const QString& path, QString* error) {
  if (!editedConfigValid() || !last_valid_) {
    if (error) *error = tr("The case has invalid fields: correct them before planning the lift.");
    return false;
  }
  try {
    const LiftPlan plan = plan_lift(*last_valid_);
    const drivers::DrivesConfig drives = drives_->drivesConfig();
    liftplan::PlanDocument doc;
    doc.plan = &plan;
    doc.drives = liftplan::drive_summaries(drives);
    doc.identity = liftplan::make_identity(
        planned_config(file_, isWindowModified(), *last_valid_),
        liftplan::identify_text("Drives tab", drivers::to_json_text(drives)));
    doc.language = language();
    std::vector<std::string> inputs;
    if (!file_.isEmpty()) inputs.push_back(file_.toStdString());
    liftplan::write_lift_plan_pdf(doc, path.toStdString(), inputs);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

// Who made the Calibrate page's record from what: as the lift plan names its files.
CalibrationRecordSource MainWindow::calibrationRecordSource() const {
  const Config c = last_valid_ ? *last_valid_ : editedConfig();
  const liftplan::PlanIdentity id = liftplan::make_identity(
      planned_config(file_, isWindowModified(), c),
      liftplan::identify_text("Drives tab", drivers::to_json_text(drives_->drivesConfig())));
  CalibrationRecordSource s;
  s.identity.date = id.date;
  s.identity.time = id.time;
  s.identity.software_version = id.software_version;
  s.identity.git_commit = id.git_commit;
  s.identity.config = {id.config.name, id.config.sha256};
  s.identity.drives = {id.drives->name, id.drives->sha256};
  s.language = language();
  s.settings_changed = drives_->commissioning()->changes();
  if (!file_.isEmpty() && !file_.startsWith(QLatin1Char(':')))
    s.inputs.push_back(file_.toStdString());
  return s;
}

// File > Export > Lift plan: the same document as `dualcrane lift-plan` for the case shown.
void MainWindow::exportLiftPlanDialog() {
  const QString dir = settings_->value(kLastDir, QDir::homePath()).toString();
  QString path =
      save_file_name(this, tr("Export lift plan"), dir + QStringLiteral("/dualcrane-lift-plan.pdf"),
                     tr("PDF document (*.pdf)"), nullptr, QStringLiteral("pdf"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".pdf");
  QString error;
  if (exportLiftPlan(path, &error)) {
    statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
  } else {
    show_warning(this, tr("Export lift plan"), error);
  }
}

void MainWindow::exportCsvDialog(const QString& title, const QString& file_name,
                                 bool (MainWindow::*write)(const QString&, QString*)) {
  const QString dir = settings_->value(kLastDir, QDir::homePath()).toString();
  QString path = save_file_name(this, title, dir + QLatin1Char('/') + file_name, tr("CSV (*.csv)"),
                                nullptr, QStringLiteral("csv"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".csv");
  QString error;
  if ((this->*write)(path, &error)) {
    statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
  } else {
    show_warning(this, title, error);
  }
}

void MainWindow::rebuildPresetsMenu() {
  presets_menu_->clear();
  for (const Preset& p : builtin_presets()) {
    QAction* a = presets_menu_->addAction(p.title);
    a->setStatusTip(p.path);
    const QString path = p.path;
    connect(a, &QAction::triggered, this, [this, path] {
      if (case_locked_ || !maybeDiscard()) return;
      QString error;
      if (!openConfig(path, &error)) show_warning(this, tr("Open preset"), error);
    });
  }
  if (presets_menu_->isEmpty()) presets_menu_->addAction(tr("(none embedded)"))->setEnabled(false);
}

void MainWindow::updateTitle() {
  // What the case came from: its file, else the preset it was opened from (edits mark it
  // modified, "[*]"), else nothing yet.
  const QString name = !file_.isEmpty()     ? QFileInfo(file_).fileName()
                       : !preset_.isEmpty() ? preset_title(QFileInfo(preset_).completeBaseName())
                                            : tr("untitled");
  setWindowTitle(tr("%1[*] — dualcrane studio").arg(name));
}

QString MainWindow::firstStartHint() {
  return tr(
      "A preset is loaded to start from: edit it, pick another (File ▸ Open preset) or open a "
      "case; the preview follows every edit, and the Drives tab runs it on the simulated "
      "crane.");
}

void MainWindow::showFirstStartHint() {
  // Over the preset a first start loads, until the first file is opened or saved: afterwards
  // the recent files say where to go on. A case restored from the last session needs no hint.
  hint_label_->setVisible(recent_->files().isEmpty() && !preset_.isEmpty());
}

bool MainWindow::firstStartHintShown() const {
  return !hint_label_->isHidden();
}

void MainWindow::restoreSession() {
  const QByteArray state =
      options_.restore_session ? settings_->value(kState).toByteArray() : QByteArray();
  // Dock sizes need a laid-out window: after the first show, unless the user's layout returns.
  if (state.isEmpty()) QTimer::singleShot(0, this, &MainWindow::fitDocks);
  // English too: its catalogue holds the plural forms ("1 impulse", "3 impulses").
  const QString lang = options_.restore_session
                           ? settings_->value(kLanguage, QStringLiteral("en")).toString()
                           : QStringLiteral("en");
  if (!setLanguage(lang)) setLanguage(QStringLiteral("en"));
  if (!options_.restore_session) {
    openConfig(kDefaultPreset);
    showFirstStartHint();
    return;
  }
  restoreGeometry(settings_->value(kGeometry).toByteArray());
  clampToScreen();  // a layout saved on a larger screen must not put the E-STOP off this one
  initial_size_ = size();
  restoreState(state);
  tabs_->setCurrentIndex(settings_->value(kTab, 0).toInt());

  // The last valid case comes back as it was, modified or not, so nothing typed is lost.
  const QString text = settings_->value(kSessionConfig).toString();
  const QString file = settings_->value(kSessionFile).toString();
  bool restored = false;
  if (!text.isEmpty()) {
    try {
      setConfig(parse_config(text.toStdString(), "session"));
      file_ = file;
      preset_ = file.isEmpty() ? settings_->value(kSessionPreset).toString() : QString();
      restored = true;
    } catch (const std::exception&) {
    }
  }
  if (!restored) openConfig(kDefaultPreset);
  updateTitle();
  showFirstStartHint();
}

void MainWindow::saveSession() {
  if (!options_.persist) return;
  if (results_folded_) results_dock_->show();  // the layout to keep is the user's
  settings_->setValue(kGeometry, saveGeometry());
  settings_->setValue(kState, saveState());
  settings_->setValue(kTab, tabs_->currentIndex());
  settings_->setValue(kLanguage, language());
  if (last_valid_) {
    settings_->setValue(kSessionConfig, QString::fromStdString(to_json_text(*last_valid_)));
  }
  settings_->setValue(kSessionFile, file_);
  settings_->setValue(kSessionPreset, preset_);
  settings_->sync();
}

}  // namespace dualcrane
