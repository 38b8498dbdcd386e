// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMainWindow>
#include <QPointer>
#include <cstdint>
#include <optional>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/widgets/preview_result.hpp"

class QAction;
class QActionGroup;
class QDockWidget;
class QGroupBox;
class QLabel;
class QMenu;
class QScrollArea;
class QSettings;
class QTabWidget;
class QToolBar;
class QToolButton;
class QCustomPlot;

namespace dualcrane {

class AnimationView;
struct CalibrationRecordSource;
class ComparisonTable;
class DesignPanel;
class DriveConsole;
class DriveStateChip;
class EmergencyKeyFilter;
class FieldEditor;
class ImpulseTable;
class IssueSink;
class LanguageSwitcher;
class MetricsPanel;
class MovePanel;
class ParameterPanel;
class PreviewController;
class RobustnessPanel;
class RecentFiles;
class SensitivityPlot;
class SwingPlot;
class TensionPlot;
class TrolleyPlot;

struct MainWindowOptions {
  QString settings_path;          // empty: the user's settings; else this INI file
  bool restore_session = true;    // window layout, language and the last config
  bool persist = true;            // write layout and session back on close
  QStringList translation_paths;  // searched after the embedded ":/i18n"
};

// The studio: the case on the left (crane, move, shaper design), plots in the centre, the
// chosen shaper's numbers and the comparison of all shapers on the right, the E-STOP always
// in the top right corner. Edits are checked by the core as they are typed; only valid input
// reaches the background preview, so the plots always show the last valid case.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(const MainWindowOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Without dialogs (the menu actions add them): false with the reason in *error.
  bool openConfig(const QString& path, QString* error = nullptr);
  bool saveConfig(const QString& path, QString* error = nullptr);
  bool exportPlot(QCustomPlot* plot, const QString& path, QString* error = nullptr);
  bool exportData(const QString& path, QString* error = nullptr);
  bool exportComparison(const QString& path, QString* error = nullptr);
  // The tandem lift plan of the case shown (main_window_files.cpp), in the studio's
  // language: the same document as `dualcrane lift-plan`.
  bool exportLiftPlan(const QString& path, QString* error = nullptr);
  // Who made the Calibrate page's commissioning record from what (the case's file, the drives).
  CalibrationRecordSource calibrationRecordSource() const;

  // Shows `c` in the editors and previews it (as if opened from a file).
  void setConfig(const Config& c);
  Config editedConfig() const;  // what the editors hold, valid or not
  bool editedConfigValid() const { return issues_.empty(); }
  const std::vector<ValidationIssue>& issues() const { return issues_; }
  std::optional<Config> lastValidConfig() const { return last_valid_; }
  QString currentFile() const { return file_; }
  // The preset the case was opened from (":/presets/…"), empty once it is saved to a file.
  QString currentPreset() const { return preset_; }
  // What a first start says above the case while no file was ever opened or saved.
  static QString firstStartHint();
  bool firstStartHintShown() const;

  PreviewController* previewController() const { return preview_; }
  PreviewPtr shownPreview() const { return shown_; }  // what plots and tables show now
  FieldEditor* fieldEditor(const QString& dotted_key) const;
  ParameterPanel* cranePanel() const { return crane_panel_; }
  DesignPanel* designPanel() const { return design_panel_; }
  MovePanel* movePanel() const { return move_panel_; }
  TrolleyPlot* trolleyPlot() const { return trolley_plot_; }
  SwingPlot* swingPlot() const { return swing_plot_; }
  TensionPlot* tensionPlot() const { return tension_plot_; }
  SensitivityPlot* sensitivityPlot() const { return sensitivity_plot_; }
  ComparisonTable* comparisonTable() const { return comparison_; }
  MetricsPanel* metricsPanel() const { return metrics_; }
  ImpulseTable* impulseTable() const { return impulses_; }
  AnimationView* animationView() const { return animation_; }
  RobustnessPanel* robustnessPanel() const { return robustness_; }
  DriveConsole* driveConsole() const { return drives_; }
  QTabWidget* tabs() const { return tabs_; }
  QCustomPlot* currentPlot() const;  // the plot on the current tab, if it is one
  QAction* emergencyStopAction() const { return estop_action_; }
  QString bannerText() const;
  QString validityText() const;
  QString periodsText() const;
  QSettings* settings() const { return settings_; }

  bool setLanguage(const QString& code);
  QString language() const;
  QMenu* createPopupMenu() override;

  // Why the case shown is not what the drives may be armed for (refused fields, typed values
  // not applied yet, a preview not computed yet), one reason per entry; empty when it is.
  QStringList caseReadiness() const;
  // While the drives are armed or moving the case and the files are locked: what is previewed
  // is what moves.
  bool caseLocked() const { return case_locked_; }

 public slots:
  void emergencyStop();

 signals:
  // After the plots, the comparison table and the metrics all show this preview.
  void previewShown(std::uint64_t generation);
  void emergencyStopTriggered();

 protected:
  void closeEvent(QCloseEvent* e) override;
  void changeEvent(QEvent* e) override;
  void showEvent(QShowEvent* e) override;

 private:
  // main_window.cpp: layout, actions, language
  void buildActions();
  void buildMenus();
  void buildToolBar();
  void buildDocks();
  void buildCaseDock();
  QWidget* buildCaseContent();
  void buildResultsDock();
  void buildCentral();
  void buildStatusBar();
  void fitDocks();
  void onTabChanged(int index);
  void clampToScreen();
  void updateReadiness();
  void setCaseLocked(bool locked);
  void retranslate();
  void retranslateMenus();
  void retranslateDocks();
  void retranslateTabs();
  void showShortcuts();
  void showAbout();
  // main_window_preview.cpp: edit -> check -> preview -> show
  void onEdited();
  void applyCalibration(const CraneParams& plant, double damping, ShaperType shaper);
  // The robust design's "Use as the case's shaper": shaper.type custom with these impulses,
  // through validate(Config); refused (case unchanged, the reason in the status bar) when
  // the case is locked or the result would not validate.
  void useDesignedShaper(const std::vector<double>& times, const std::vector<double>& amplitudes);
  // "crane.rope_length 10 m → 10.693 m; …": what an Apply changed, for the operator.
  static QString calibrationChanges(const Config& before, const Config& after);
  void applyIssues();
  // An issue in the UI language, named by its field's editor where there is one.
  QString issueText(const ValidationIssue& issue) const;
  void showPreview(const PreviewPtr& r);
  void onPreviewFailed(const QString& field, const QString& message);
  void updateStatus();
  void updateHiddenTabs();
  // main_window_files.cpp: files, export, presets, session
  void openDialog();
  bool saveDialog(bool save_as);
  void exportPlotDialog();
  void exportDataDialog();
  void exportComparisonDialog();
  void exportLiftPlanDialog();
  // Asks where to save `file_name` (in the last folder), writes it there with `write` and says
  // how that went; `title` names the dialogs.
  void exportCsvDialog(const QString& title, const QString& file_name,
                       bool (MainWindow::*write)(const QString&, QString*));
  bool maybeDiscard();
  void rebuildPresetsMenu();
  void updateTitle();
  void showFirstStartHint();
  void restoreSession();
  void saveSession();

  MainWindowOptions options_;
  QSettings* settings_ = nullptr;
  LanguageSwitcher* language_ = nullptr;
  EmergencyKeyFilter* estop_keys_ = nullptr;

  // Case editing
  Config base_;  // what the editors started from; keeps values no editor shows
  ParameterPanel* crane_panel_ = nullptr;
  DesignPanel* design_panel_ = nullptr;
  MovePanel* move_panel_ = nullptr;
  std::vector<IssueSink*> sinks_;
  std::vector<ValidationIssue> issues_;
  std::optional<Config> last_valid_;
  QString preview_error_;
  QString file_;
  QString preset_;

  // Preview
  PreviewController* preview_ = nullptr;
  PreviewPtr shown_;
  bool animation_dirty_ = false;
  bool drives_dirty_ = false;
  bool results_folded_ = false;  // hidden by the Drives tab, not by the user
  bool case_locked_ = false;
  bool clamped_once_ = false;
  QSize initial_size_;  // what the window chose for itself (not a caller's resize)

  // Layout
  QDockWidget* case_dock_ = nullptr;
  QDockWidget* results_dock_ = nullptr;
  QGroupBox* crane_group_ = nullptr;
  QGroupBox* move_group_ = nullptr;
  QGroupBox* design_group_ = nullptr;
  QGroupBox* metrics_group_ = nullptr;
  QGroupBox* table_group_ = nullptr;
  QLabel* banner_ = nullptr;
  QLabel* lock_label_ = nullptr;
  QLabel* hint_label_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  TrolleyPlot* trolley_plot_ = nullptr;
  SwingPlot* swing_plot_ = nullptr;
  TensionPlot* tension_plot_ = nullptr;
  SensitivityPlot* sensitivity_plot_ = nullptr;
  AnimationView* animation_ = nullptr;
  RobustnessPanel* robustness_ = nullptr;
  DriveConsole* drives_ = nullptr;
  ComparisonTable* comparison_ = nullptr;
  MetricsPanel* metrics_ = nullptr;
  ImpulseTable* impulses_ = nullptr;
  QGroupBox* impulses_group_ = nullptr;
  QToolBar* toolbar_ = nullptr;
  QToolButton* estop_button_ = nullptr;
  DriveStateChip* drive_chip_ = nullptr;
  QLabel* validity_label_ = nullptr;
  QLabel* periods_label_ = nullptr;
  QLabel* design_label_ = nullptr;
  QLabel* timing_label_ = nullptr;

  // Menus and actions
  QMenu* file_menu_ = nullptr;
  QMenu* presets_menu_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* export_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QMenu* language_menu_ = nullptr;
  QMenu* drives_menu_ = nullptr;
  QMenu* help_menu_ = nullptr;
  RecentFiles* recent_ = nullptr;
  QAction* open_action_ = nullptr;
  QAction* save_action_ = nullptr;
  QAction* save_as_action_ = nullptr;
  QAction* export_plot_action_ = nullptr;
  QAction* export_data_action_ = nullptr;
  QAction* export_table_action_ = nullptr;
  QAction* export_lift_plan_action_ = nullptr;
  QAction* quit_action_ = nullptr;
  QAction* estop_action_ = nullptr;
  QAction* focus_case_action_ = nullptr;
  QAction* reset_layout_action_ = nullptr;
  QAction* shortcuts_action_ = nullptr;
  QAction* about_action_ = nullptr;
  QActionGroup* language_group_ = nullptr;
  QList<QAction*> tab_actions_;
  QByteArray default_state_;
};

}  // namespace dualcrane
