// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QGroupBox>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "drive_state_chip.hpp"
#include "dualcrane/widgets/animation_view.hpp"
#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/commissioning_box.hpp"
#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/design_panel.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/impulse_table.hpp"
#include "dualcrane/widgets/language.hpp"
#include "dualcrane/widgets/metrics_panel.hpp"
#include "dualcrane/widgets/move_panel.hpp"
#include "dualcrane/widgets/parameter_panel.hpp"
#include "dualcrane/widgets/preview_controller.hpp"
#include "dualcrane/widgets/rating_group.hpp"
#include "dualcrane/widgets/recent_files.hpp"
#include "dualcrane/widgets/robust_design_panel.hpp"
#include "dualcrane/widgets/robustness_panel.hpp"
#include "dualcrane/widgets/sensitivity_plot.hpp"
#include "dualcrane/widgets/soft_modal.hpp"
#include "dualcrane/widgets/swing_plot.hpp"
#include "dualcrane/widgets/tension_plot.hpp"
#include "dualcrane/widgets/trolley_plot.hpp"
#include "emergency_key_filter.hpp"
#include "theme.hpp"
#include "wheel_guard.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

enum Tab {
  kTrolleyTab,
  kSwingTab,
  kTensionTab,
  kSensitivityTab,
  kAnimationTab,
  kRobustnessTab,
  kDrivesTab
};

QString estopStyle() {
  return QStringLiteral(
             "QToolButton { background: %1; color: white; font-weight: bold; font-size: 15px;"
             " border: 2px solid %3; border-radius: 6px; padding: 6px 18px; }"
             "QToolButton:hover { background: %2; }"
             "QToolButton:pressed { background: %3; }")
      .arg(theme::css(theme::kEstop), theme::css(theme::kEstopHover),
           theme::css(theme::kEstopDark));
}

// A notice above the case's panels, hidden until there is something to say: `ink` on `back` in a
// rounded `edge` frame.
QLabel* notice_label(QWidget* parent, const QString& name, const QColor& back, const QColor& ink,
                     const QColor& edge, bool bold = false) {
  QLabel* l = wrapped_label(parent, name);
  l->setVisible(false);
  l->setStyleSheet(QStringLiteral("QLabel { background: %1; color: %2; border: 1px solid %3;"
                                  " border-radius: 4px; padding: 6px;%4 }")
                       .arg(theme::css(back), theme::css(ink), theme::css(edge),
                            bold ? QStringLiteral(" font-weight: bold;") : QString()));
  return l;
}

QGroupBox* group(QWidget* content, QWidget* parent) {
  auto* g = new QGroupBox(parent);
  auto* l = new QVBoxLayout(g);
  l->setContentsMargins(8, 6, 8, 8);
  l->addWidget(content);
  return g;
}

}  // namespace

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  setObjectName(QStringLiteral("dualcraneStudio"));
  settings_ = options_.settings_path.isEmpty()
                  ? new QSettings(this)
                  : new QSettings(options_.settings_path, QSettings::IniFormat, this);
  language_ = new LanguageSwitcher(this);
  for (const QString& p : options_.translation_paths) language_->addSearchPath(p);
  preview_ = new PreviewController(this);

  buildActions();
  buildCentral();
  buildDocks();
  buildToolBar();
  buildMenus();
  buildStatusBar();

  connect(crane_panel_, &ParameterPanel::edited, this, &MainWindow::onEdited);
  connect(move_panel_, &MovePanel::edited, this, &MainWindow::onEdited);
  connect(design_panel_, &DesignPanel::edited, this, &MainWindow::onEdited);
  connect(preview_, &PreviewController::resultReady, this, &MainWindow::showPreview);
  connect(preview_, &PreviewController::failed, this, &MainWindow::onPreviewFailed);
  connect(preview_, &PreviewController::busyChanged, this, [this](bool) { updateStatus(); });
  // A table row changes the case: not while the drives follow it.
  connect(comparison_, &ComparisonTable::shaperActivated, this, [this](ShaperType t) {
    if (case_locked_) {
      statusBar()->showMessage(tr("The case is locked while the drives are armed or moving."),
                               5000);
      return;
    }
    design_panel_->setShaperType(t);
  });
  connect(preview_, &PreviewController::busyChanged, this, [this](bool) { updateReadiness(); });
  for (FieldEditor* e : case_dock_->findChildren<FieldEditor*>()) {
    connect(e, &FieldEditor::inputStateChanged, this, &MainWindow::updateReadiness);
  }
  connect(drives_, &DriveConsole::operatingChanged, this, &MainWindow::setCaseLocked);
  connect(drives_->calibrationPage(), &CalibrationPage::applyRequested, this,
          &MainWindow::applyCalibration);
  drives_->calibrationPage()->setRecordSource([this] { return calibrationRecordSource(); });
  // The rated loads are a commissioning engineer's, like the drive limits: locked outside
  // commissioning mode, each change there logged.
  RatingGroup* rating = crane_panel_->ratingGroup();
  rating->setLocked(!drives_->commissioning()->editable());
  connect(drives_->commissioning(), &CommissioningBox::editableChanged, rating,
          [rating](bool editable) { rating->setLocked(!editable); });
  connect(rating, &RatingGroup::ratingEdited, this,
          [this](const CraneRating& before, const CraneRating& after) {
            drives_->commissioning()->note(rating_changes(before, after));
          });
  connect(robustness_->robustDesign(), &RobustDesignPanel::useAsShaper, this,
          &MainWindow::useDesignedShaper);
  connect(tabs_, &QTabWidget::currentChanged, this, &MainWindow::onTabChanged);

  estop_keys_ = new EmergencyKeyFilter(this);
  qApp->installEventFilter(estop_keys_);
  // No field anywhere in the studio changes under a passing wheel.
  install_wheel_guard();
  connect(estop_keys_, &EmergencyKeyFilter::triggered, this, &MainWindow::emergencyStop);

  // Roomy where the screen allows it, never larger than the screen (1366×768 and 1280×720 are
  // common on operator panels): the E-STOP must be on screen.
  resize(1600, 1000);
  clampToScreen();
  initial_size_ = size();
  default_state_ = saveState();
  retranslate();
  restoreSession();
  updateReadiness();
}

MainWindow::~MainWindow() {
  qApp->removeEventFilter(estop_keys_);
}

void MainWindow::buildActions() {
  open_action_ = named<QAction>(this, QStringLiteral("openAction"));
  open_action_->setShortcut(QKeySequence::Open);
  connect(open_action_, &QAction::triggered, this, &MainWindow::openDialog);
  save_action_ = new QAction(this);
  save_action_->setShortcut(QKeySequence::Save);
  connect(save_action_, &QAction::triggered, this, [this] { saveDialog(false); });
  save_as_action_ = named<QAction>(this, QStringLiteral("saveAsAction"));
  // Spelled out: QKeySequence::SaveAs is empty outside KDE/GNOME (offscreen, bare X11 window
  // managers), where Ctrl+Shift+S then did nothing although F1 and the README list it.
  save_as_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  connect(save_as_action_, &QAction::triggered, this, [this] { saveDialog(true); });
  export_plot_action_ = new QAction(this);
  export_plot_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  connect(export_plot_action_, &QAction::triggered, this, &MainWindow::exportPlotDialog);
  export_data_action_ = new QAction(this);
  export_data_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  connect(export_data_action_, &QAction::triggered, this, &MainWindow::exportDataDialog);
  export_table_action_ = new QAction(this);
  connect(export_table_action_, &QAction::triggered, this, &MainWindow::exportComparisonDialog);
  export_lift_plan_action_ = new QAction(this);
  connect(export_lift_plan_action_, &QAction::triggered, this, &MainWindow::exportLiftPlanDialog);
  quit_action_ = new QAction(this);
  quit_action_->setShortcut(QKeySequence::Quit);
  quit_action_->setMenuRole(QAction::QuitRole);
  connect(quit_action_, &QAction::triggered, this, &QWidget::close);

  // Esc where the window has focus; F12 from anywhere, dialogs included (EmergencyKeyFilter).
  estop_action_ = named<QAction>(this, QStringLiteral("emergencyStop"));
  estop_action_->setShortcuts(
      {QKeySequence(Qt::Key_Escape), QKeySequence(EmergencyKeyFilter::kKey)});
  estop_action_->setShortcutContext(Qt::WindowShortcut);
  connect(estop_action_, &QAction::triggered, this, &MainWindow::emergencyStop);
  addAction(estop_action_);

  focus_case_action_ = new QAction(this);
  focus_case_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  connect(focus_case_action_, &QAction::triggered, this, [this] {
    case_dock_->show();
    case_dock_->raise();
    if (!crane_panel_->editors().isEmpty()) {
      crane_panel_->editors().first()->spinBox()->setFocus(Qt::ShortcutFocusReason);
    }
  });
  addAction(focus_case_action_);
  reset_layout_action_ = new QAction(this);
  connect(reset_layout_action_, &QAction::triggered, this, [this] {
    restoreState(default_state_);
    case_dock_->show();
    results_dock_->show();
  });
  shortcuts_action_ = new QAction(this);
  shortcuts_action_->setShortcut(QKeySequence::HelpContents);
  connect(shortcuts_action_, &QAction::triggered, this, &MainWindow::showShortcuts);
  about_action_ = new QAction(this);
  about_action_->setMenuRole(QAction::AboutRole);
  connect(about_action_, &QAction::triggered, this, &MainWindow::showAbout);

  language_group_ = new QActionGroup(this);
  language_group_->setExclusive(true);
  for (const QString& code : LanguageSwitcher::available()) {
    QAction* a = language_group_->addAction(LanguageSwitcher::nativeName(code));
    a->setCheckable(true);
    a->setData(code);
    a->setChecked(code == QLatin1String("en"));
  }
  connect(language_group_, &QActionGroup::triggered, this, [this](QAction* a) {
    if (!setLanguage(a->data().toString())) {
      show_warning(this, windowTitle(),
                   tr("The translation for %1 is not available.").arg(a->text()));
    }
  });
}

void MainWindow::buildCentral() {
  tabs_ = named<QTabWidget>(this, QStringLiteral("previewTabs"));
  tabs_->setDocumentMode(true);
  trolley_plot_ = new TrolleyPlot(tabs_);
  swing_plot_ = new SwingPlot(tabs_);
  tension_plot_ = new TensionPlot(tabs_);
  sensitivity_plot_ = new SensitivityPlot(tabs_);
  animation_ = new AnimationView(tabs_);
  robustness_ = new RobustnessPanel;
  drives_ = new DriveConsole;
  // The hook loads the drives measure go on the plot of the predicted ones, beside them.
  connect(drives_->adapter(), &DriveAdapter::samples, tension_plot_, &TensionPlot::addMeasured);
  // Forms this wide would set the whole window's minimum width; scrolled, they cannot.
  auto scrolled = [this](QWidget* w) {
    auto* area = new QScrollArea(tabs_);
    area->setWidget(w);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    return area;
  };
  for (QWidget* w :
       std::initializer_list<QWidget*>{trolley_plot_, swing_plot_, tension_plot_, sensitivity_plot_,
                                       animation_, scrolled(robustness_), scrolled(drives_)}) {
    tabs_->addTab(w, QString());
  }
  for (int i = 0; i < tabs_->count(); ++i) {
    auto* a = new QAction(this);
    a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
    connect(a, &QAction::triggered, this, [this, i] { tabs_->setCurrentIndex(i); });
    addAction(a);
    tab_actions_.append(a);
  }
  setCentralWidget(tabs_);
}

void MainWindow::buildDocks() {
  buildCaseDock();
  buildResultsDock();
}

// Left: the case, scrolled.
void MainWindow::buildCaseDock() {
  QWidget* content = buildCaseContent();
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  case_dock_ = named<QDockWidget>(this, QStringLiteral("caseDock"));
  case_dock_->setWidget(scroll);
  case_dock_->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea);
  addDockWidget(Qt::LeftDockWidgetArea, case_dock_);
}

// The notices (first-start hint, lock, refusals) above the crane, design and move panels.
QWidget* MainWindow::buildCaseContent() {
  auto* case_content = new QWidget;
  auto* case_layout = new QVBoxLayout(case_content);
  case_layout->setContentsMargins(6, 6, 6, 6);
  case_layout->setSpacing(8);
  banner_ = notice_label(case_content, QStringLiteral("issueBanner"), theme::kErrorBack,
                         theme::kError, theme::kErrorEdge);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  crane_panel_ = new ParameterPanel(QStringLiteral("crane."), case_content);
  // Created in the order they are shown: Tab walks crane, shaper design, move.
  design_panel_ = new DesignPanel(case_content);
  move_panel_ = new MovePanel(case_content);
  crane_group_ = group(crane_panel_, case_content);
  move_group_ = group(move_panel_, case_content);
  design_group_ = group(design_panel_, case_content);
  lock_label_ = notice_label(case_content, QStringLiteral("caseLockLabel"), theme::kWarningBack,
                             theme::kWarning, theme::kWarningEdge, true);
  // A first start says what to do: until a file or preset is opened or a case saved. It stays
  // while the operator edits, so no field moves under the pointer.
  hint_label_ = notice_label(case_content, QStringLiteral("firstStartHint"), theme::kSelectedBack,
                             theme::kInk, theme::kInfo);
  case_layout->addWidget(hint_label_);
  case_layout->addWidget(lock_label_);
  case_layout->addWidget(banner_);
  case_layout->addWidget(crane_group_);
  case_layout->addWidget(design_group_);
  case_layout->addWidget(move_group_);
  case_layout->addStretch(1);
  sinks_ = {crane_panel_, design_panel_, move_panel_};
  return case_content;
}

// Right: the numbers.
void MainWindow::buildResultsDock() {
  // Right: the numbers.
  auto* results = new QWidget;
  auto* results_layout = new QVBoxLayout(results);
  results_layout->setContentsMargins(6, 6, 6, 6);
  results_layout->setSpacing(8);
  metrics_ = new MetricsPanel(results);
  comparison_ = new ComparisonTable(results);
  impulses_ = new ImpulseTable(results);
  metrics_group_ = group(metrics_, results);
  table_group_ = group(comparison_, results);
  impulses_group_ = group(impulses_, results);
  // Small screens scroll the tables; the window itself must still fit a 768 px laptop.
  comparison_->setMinimumHeight(120);
  impulses_->table()->setMinimumHeight(60);
  // Up to five impulses without scrolling (EI3 has four); the comparison table gets the rest.
  impulses_->table()->setMaximumHeight(
      impulses_->table()->horizontalHeader()->sizeHint().height() +
      5 * impulses_->table()->verticalHeader()->defaultSectionSize() + 4);
  results_layout->addWidget(metrics_group_);
  results_layout->addWidget(table_group_, 1);
  results_layout->addWidget(impulses_group_, 0);
  // Custom impulses are edited in the table and checked with every other field.
  sinks_.push_back(impulses_);
  connect(impulses_, &ImpulseTable::impulsesEdited, design_panel_, &DesignPanel::setCustomImpulses);
  results_dock_ = named<QDockWidget>(this, QStringLiteral("resultsDock"));
  results_dock_->setWidget(results);
  results_dock_->setAllowedAreas(Qt::LeftDockWidgetArea | Qt::RightDockWidgetArea |
                                 Qt::BottomDockWidgetArea);
  addDockWidget(Qt::RightDockWidgetArea, results_dock_);
  // Shown by hand while folded: it stays when the Drives tab is left.
  connect(results_dock_->toggleViewAction(), &QAction::triggered, this,
          [this] { results_folded_ = false; });
}

void MainWindow::fitDocks() {
  // Wide enough that no editor or table column is cut; the plots get the rest.
  auto* scroll = static_cast<QScrollArea*>(case_dock_->widget());
  const int left = scroll->widget()->minimumSizeHint().width() +
                   scroll->verticalScrollBar()->sizeHint().width() + 8;
  // Every column of the comparison table visible, where the window is wide enough; on a small
  // screen the editors keep their width and the table scrolls.
  const int results_min = results_dock_->widget()->minimumSizeHint().width();
  const int room = width() - left - tabs_->minimumSizeHint().width() - 24;
  const int right =
      std::clamp(comparison_->preferredWidth() + 40, results_min, std::max(results_min, room));
  resizeDocks({case_dock_, results_dock_}, {left, right}, Qt::Horizontal);
}

void MainWindow::buildToolBar() {
  toolbar_ = named<QToolBar>(this, QStringLiteral("mainToolBar"));
  // The E-STOP lives here, so the bar can be neither moved nor hidden.
  toolbar_->setMovable(false);
  toolbar_->setFloatable(false);
  toolbar_->toggleViewAction()->setVisible(false);
  toolbar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  toolbar_->addAction(open_action_);
  toolbar_->addAction(save_action_);
  toolbar_->addSeparator();
  toolbar_->addAction(export_plot_action_);
  toolbar_->addAction(export_data_action_);
  auto* spacer = new QWidget(toolbar_);
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  toolbar_->addWidget(spacer);
  drive_chip_ = new DriveStateChip(toolbar_);
  connect(drive_chip_, &QToolButton::clicked, this, [this] { tabs_->setCurrentIndex(kDrivesTab); });
  connect(drives_->adapter(), &DriveAdapter::stateChanged, drive_chip_,
          &DriveStateChip::setSnapshot);
  toolbar_->addWidget(drive_chip_);
  estop_button_ = new QToolButton(toolbar_);
  estop_button_->setObjectName(QStringLiteral("estopButton"));
  estop_button_->setDefaultAction(estop_action_);
  estop_button_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  estop_button_->setMinimumSize(170, 42);
  estop_button_->setFocusPolicy(Qt::NoFocus);
  estop_button_->setStyleSheet(estopStyle());
  // Takes clicks while a dialog is open (soft_modal.hpp) and is never disabled.
  set_always_live(estop_button_);
  set_always_live(estop_action_);
  toolbar_->addWidget(estop_button_);
  addToolBar(Qt::TopToolBarArea, toolbar_);
}

void MainWindow::buildMenus() {
  file_menu_ = menuBar()->addMenu(QString());
  file_menu_->addAction(open_action_);
  presets_menu_ = file_menu_->addMenu(QString());
  presets_menu_->setObjectName(QStringLiteral("presetsMenu"));
  recent_menu_ = file_menu_->addMenu(QString());
  recent_menu_->setObjectName(QStringLiteral("recentMenu"));
  recent_ = new RecentFiles(settings_, recent_menu_, this);
  connect(recent_, &RecentFiles::openRequested, this, [this](const QString& path) {
    if (case_locked_ || !maybeDiscard()) return;
    QString error;
    if (!openConfig(path, &error)) {
      show_warning(this, tr("Open configuration"), error);
      if (!case_locked_) recent_->remove(path);
    }
  });
  file_menu_->addSeparator();
  file_menu_->addAction(save_action_);
  file_menu_->addAction(save_as_action_);
  file_menu_->addSeparator();
  export_menu_ = file_menu_->addMenu(QString());
  export_menu_->addAction(export_plot_action_);
  export_menu_->addAction(export_data_action_);
  export_menu_->addAction(export_table_action_);
  export_menu_->addAction(export_lift_plan_action_);
  file_menu_->addSeparator();
  file_menu_->addAction(quit_action_);
  rebuildPresetsMenu();

  view_menu_ = menuBar()->addMenu(QString());
  view_menu_->addAction(case_dock_->toggleViewAction());
  view_menu_->addAction(results_dock_->toggleViewAction());
  view_menu_->addAction(focus_case_action_);
  view_menu_->addSeparator();
  for (QAction* a : tab_actions_) view_menu_->addAction(a);
  view_menu_->addSeparator();
  language_menu_ = view_menu_->addMenu(QString());
  language_menu_->addActions(language_group_->actions());
  view_menu_->addAction(reset_layout_action_);

  drives_menu_ = menuBar()->addMenu(QString());
  drives_menu_->addAction(estop_action_);

  help_menu_ = menuBar()->addMenu(QString());
  help_menu_->addAction(shortcuts_action_);
  help_menu_->addAction(about_action_);
}

void MainWindow::buildStatusBar() {
  validity_label_ = named<QLabel>(this, QStringLiteral("validityLabel"));
  periods_label_ = named<QLabel>(this, QStringLiteral("periodsLabel"));
  design_label_ = named<QLabel>(this, QStringLiteral("designLabel"));
  timing_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(periods_label_);
  statusBar()->addPermanentWidget(design_label_);
  statusBar()->addPermanentWidget(timing_label_);
  statusBar()->addPermanentWidget(validity_label_);
}

void MainWindow::onTabChanged(int index) {
  // The drive console needs the width of the window: the results make room while it is in
  // front and come back after, unless the user closed them meanwhile.
  if (index == kDrivesTab && !results_dock_->isHidden() && !results_dock_->isFloating()) {
    results_dock_->hide();
    results_folded_ = true;
  } else if (index != kDrivesTab && results_folded_) {
    results_dock_->show();
    results_folded_ = false;
  }
  updateHiddenTabs();
}

QMenu* MainWindow::createPopupMenu() {
  // The tool bar holds the E-STOP; offering to hide it would be a trap.
  QMenu* m = new QMenu(this);
  m->addAction(case_dock_->toggleViewAction());
  m->addAction(results_dock_->toggleViewAction());
  return m;
}

QCustomPlot* MainWindow::currentPlot() const {
  return qobject_cast<QCustomPlot*>(tabs_->currentWidget());
}

FieldEditor* MainWindow::fieldEditor(const QString& dotted_key) const {
  if (FieldEditor* e = crane_panel_->editor(dotted_key)) return e;
  if (FieldEditor* e = design_panel_->designParameters()->editor(dotted_key)) return e;
  if (FieldEditor* e = move_panel_->editor(dotted_key)) return e;
  if (dotted_key == design_panel_->dampingEditor()->key()) return design_panel_->dampingEditor();
  if (dotted_key == design_panel_->vtolEditor()->key()) return design_panel_->vtolEditor();
  return nullptr;
}

QString MainWindow::bannerText() const {
  return banner_->isVisible() ? banner_->text() : QString();
}
QString MainWindow::validityText() const {
  return validity_label_->text();
}
QString MainWindow::periodsText() const {
  return periods_label_->text();
}

void MainWindow::emergencyStop() {
  const drivers::Snapshot before = drives_->adapter()->snapshot();
  drives_->emergencyStop();
  const QString at = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
  QString text;
  if (before.state == drivers::ControllerState::Disconnected) {
    text = tr("E-STOP (%1): nothing connected, nothing was moving; latched for the next connect")
               .arg(at);
  } else if (!before.drives[0].link_up || !before.drives[1].link_up) {
    text = tr("E-STOP (%1): quick stop sent; a drive whose link is down is left to its own "
              "watchdog")
               .arg(at);
  } else {
    text = tr("E-STOP (%1): quick stop sent to both drives").arg(at);
  }
  statusBar()->showMessage(text, 10000);
  emit emergencyStopTriggered();
}

QStringList MainWindow::caseReadiness() const {
  QStringList why;
  const auto name = [](const FieldEditor* e) {
    return e->key().startsWith(QLatin1String("design.")) ? tr("%1 (design)").arg(e->labelText())
                                                         : e->labelText();
  };
  const auto editors = case_dock_->findChildren<FieldEditor*>();
  for (const FieldEditor* e : editors) {
    if (e->hasPendingEdit()) {
      why << tr("%1: typed value not applied yet (Enter applies it)").arg(name(e));
    } else if (!e->inputProblem().isEmpty()) {
      why << tr("%1: typed text refused").arg(name(e));
    }
  }
  for (const ValidationIssue& i : issues_) {
    const QString key = QString::fromStdString(i.field);
    const FieldEditor* e = fieldEditor(key);
    const QString item = tr("%1 refused").arg(e ? name(e) : key);
    if (!why.contains(item)) why << item;
  }
  if (!preview_error_.isEmpty()) {
    why << tr("the preview failed");
  } else if (!shown_) {
    why << tr("no preview yet");
  } else if (issues_.empty() && shown_->generation != preview_->requestedGeneration()) {
    why << tr("the preview of the edited case is still being computed");
  }
  return why;
}

void MainWindow::updateReadiness() {
  if (!drives_ || !case_dock_) return;
  drives_->setCaseReadiness(caseReadiness());
}

void MainWindow::setCaseLocked(bool locked) {
  if (locked == case_locked_) return;
  case_locked_ = locked;
  // What the drives follow was previewed from this case: it stays as it is until they are
  // disarmed or stopped. Opening a file, a preset or a recent file would replace it.
  for (QWidget* w : {static_cast<QWidget*>(crane_group_), static_cast<QWidget*>(design_group_),
                     static_cast<QWidget*>(move_group_)}) {
    w->setEnabled(!locked);
  }
  open_action_->setEnabled(!locked);
  presets_menu_->setEnabled(!locked);
  recent_menu_->setEnabled(!locked);
  lock_label_->setVisible(locked);
}

void MainWindow::clampToScreen() {
  const QScreen* sc = screen();
  if (!sc) return;
  const QRect avail = sc->availableGeometry();
  // Room for the window manager's frame, which is not known before the first show.
  const QMargins frame = isVisible() ? QMargins(geometry().left() - frameGeometry().left(),
                                                geometry().top() - frameGeometry().top(),
                                                frameGeometry().right() - geometry().right(),
                                                frameGeometry().bottom() - geometry().bottom())
                                     : QMargins(4, 30, 4, 4);
  const QSize room(avail.width() - frame.left() - frame.right(),
                   avail.height() - frame.top() - frame.bottom());
  const QSize size = this->size().boundedTo(room).expandedTo(minimumSizeHint().boundedTo(room));
  if (size != this->size()) resize(size);
  QRect f(frameGeometry().topLeft(), size.grownBy(frame));
  if (!avail.contains(f)) {
    f.moveLeft(
        std::clamp(f.left(), avail.left(), std::max(avail.left(), avail.right() - f.width() + 1)));
    f.moveTop(
        std::clamp(f.top(), avail.top(), std::max(avail.top(), avail.bottom() - f.height() + 1)));
    move(f.topLeft());
  }
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  // Once the window manager's frame is known; a size set by the caller stays as it is.
  if (!clamped_once_) {
    clamped_once_ = true;
    if (size() == initial_size_) clampToScreen();
  }
}

bool MainWindow::setLanguage(const QString& code) {
  if (!language_->setLanguage(code)) return false;
  for (QAction* a : language_group_->actions()) a->setChecked(a->data().toString() == code);
  return true;
}

QString MainWindow::language() const {
  return language_->language();
}

void MainWindow::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(e);
}

void MainWindow::retranslate() {
  // A transient message ("Opened …") in the language just left would stay until it times out.
  statusBar()->clearMessage();
  retranslateMenus();
  retranslateDocks();
  retranslateTabs();
  recent_->retranslate();
  applyIssues();  // the field errors are sentences of the UI language too
  rebuildPresetsMenu();
  updateTitle();
  updateStatus();
}

// The menus and their actions.
void MainWindow::retranslateMenus() {
  file_menu_->setTitle(tr("&File"));
  presets_menu_->setTitle(tr("Open &preset"));
  recent_menu_->setTitle(tr("Open &recent"));
  export_menu_->setTitle(tr("&Export"));
  view_menu_->setTitle(tr("&View"));
  language_menu_->setTitle(tr("&Language"));
  drives_menu_->setTitle(tr("&Drives"));
  help_menu_->setTitle(tr("&Help"));
  open_action_->setText(tr("&Open…"));
  open_action_->setToolTip(tr("Open a configuration (the CLI's JSON format) — %1")
                               .arg(open_action_->shortcut().toString(QKeySequence::NativeText)));
  save_action_->setText(tr("&Save"));
  save_action_->setToolTip(tr("Save the configuration — %1")
                               .arg(save_action_->shortcut().toString(QKeySequence::NativeText)));
  save_as_action_->setText(tr("Save &as…"));
  export_plot_action_->setText(tr("Export &plot…"));
  export_plot_action_->setToolTip(tr("Save the plot on the current tab as PNG or PDF"));
  export_data_action_->setText(tr("Export &data (CSV)…"));
  export_data_action_->setToolTip(tr("Save both simulated runs sample by sample as CSV"));
  export_table_action_->setText(tr("Export comparison &table (CSV)…"));
  export_lift_plan_action_->setText(tr("Export &lift plan (PDF)…"));
  quit_action_->setText(tr("&Quit"));
  // The menu shows the first shortcut (Esc) beside the text itself; the button has no such
  // column and spells both keys.
  estop_action_->setText(tr("&E-STOP (F12 works anywhere)"));
  estop_action_->setIconText(tr("E-STOP   Esc · F12"));
  estop_action_->setToolTip(
      tr("Emergency stop: quick-stops both trolleys at once.\nEsc in this window, F12 anywhere "
         "in the application (also in dialogs)."));
  focus_case_action_->setText(tr("Go to the &parameters"));
  reset_layout_action_->setText(tr("Reset la&yout"));
  shortcuts_action_->setText(tr("&Keyboard shortcuts"));
  about_action_->setText(tr("&About dualcrane studio"));
}

// The docks, their groups and notices.
void MainWindow::retranslateDocks() {
  case_dock_->setWindowTitle(tr("Case"));
  // After the title, which the dock copies into its action: the menu entry gets a mnemonic.
  case_dock_->toggleViewAction()->setText(tr("&Case"));
  lock_label_->setText(
      tr("Case locked while the drives are armed or moving: the preview is "
         "what they follow. Disarm, or stop, to edit."));
  hint_label_->setText(firstStartHint());
  results_dock_->setWindowTitle(tr("Results"));
  results_dock_->toggleViewAction()->setText(tr("R&esults"));
  crane_group_->setTitle(tr("Crane (plant)"));
  design_group_->setTitle(tr("Shaper design"));
  move_group_->setTitle(tr("Move and simulation"));
  metrics_group_->setTitle(tr("Chosen shaper against the unshaped move"));
  table_group_->setTitle(tr("All shapers for this case (cf. paper Table 1)"));
  impulses_group_->setTitle(tr("Impulses of the chosen shaper"));
  comparison_->setToolTip(tr("Double-click or press Enter on a row to use that shaper."));
}

void MainWindow::retranslateTabs() {
  // Mnemonics unique across the tabs, the menu bar (Alt+D is the Drives menu, Alt+H Help) and
  // the View menu, which lists the tabs too.
  const QString tab_names[] = {tr("&Trolley"),     tr("&Swing"),     tr("Hoo&k loads"),
                               tr("Se&nsitivity"), tr("&Animation"), tr("&Robustness"),
                               tr("Dr&ives")};
  for (int i = 0; i < tabs_->count(); ++i) {
    tabs_->setTabText(i, tab_names[i]);
    tab_actions_[i]->setText(tab_names[i]);
  }
  tabs_->setTabToolTip(kTrolleyTab,
                       tr("Trolley position, velocity and acceleration, unshaped and shaped"));
  tabs_->setTabToolTip(kSwingTab,
                       tr("Rope angles and payload tilt, as deviations from equilibrium"));
  tabs_->setTabToolTip(kTensionTab, tr("Rope tensions: each crane's hook load"));
  tabs_->setTabToolTip(kSensitivityTab,
                       tr("Residual vibration of the shaper against frequency error"));
  tabs_->setTabToolTip(kAnimationTab,
                       tr("The two trolleys, ropes and payload to scale, playing the simulation"));
  tabs_->setTabToolTip(kRobustnessTab,
                       tr("Sweeps of plant-parameter errors against a fixed design"));
  tabs_->setTabToolTip(kDrivesTab,
                       tr("Connect, arm and run the move on the drives (simulated by default)"));
}

void MainWindow::showShortcuts() {
  const QString rows =
      tr("<table cellpadding='3'>"
         "<tr><td><b>Esc</b>, <b>F12</b></td><td>E-STOP: quick-stop both trolleys (F12 works in "
         "dialogs too)</td></tr>"
         "<tr><td><b>Ctrl+O</b> / <b>Ctrl+S</b> / <b>Ctrl+Shift+S</b></td><td>Open / save / save "
         "as</td></tr>"
         "<tr><td><b>Ctrl+E</b></td><td>Export the current plot (PNG, PDF)</td></tr>"
         "<tr><td><b>Ctrl+Shift+E</b></td><td>Export the data (CSV)</td></tr>"
         "<tr><td><b>Ctrl+1</b> … <b>Ctrl+7</b></td><td>Trolley, swing, hook loads, sensitivity, "
         "animation, robustness, drives</td></tr>"
         "<tr><td><b>Ctrl+L</b></td><td>Go to the parameters</td></tr>"
         "<tr><td><b>Tab</b>, <b>↑</b>/<b>↓</b>, <b>PgUp</b>/<b>PgDn</b></td><td>Next field, step "
         "the value, step ×10</td></tr>"
         "<tr><td><b>Enter</b> on a table row</td><td>Use that shaper</td></tr>"
         "<tr><td>Double-click a plot</td><td>Fit it again after zooming (wheel) or panning "
         "(drag)</td></tr>"
         "<tr><td><b>F1</b></td><td>This list</td></tr>"
         "</table>");
  show_rich_text(this, tr("Keyboard shortcuts"), rows);
}

void MainWindow::showAbout() {
  show_rich_text(
      this, tr("About dualcrane studio"),
      tr("<h3>dualcrane studio %1</h3><p>Moves one heavy payload with two overhead cranes, "
         "with input shaping after Lu, Wu, Fang and Sun (2018).</p><p>Licensed under the GNU "
         "GPL, version 3 or later.</p>")
          .arg(QCoreApplication::applicationVersion()));
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (drives_->operating()) {
    // Closing would quick-stop a moving rig behind the operator's back; an armed one should be
    // disarmed on purpose.
    e->ignore();
    const QString why =
        tr("Not closed: the drives are armed or moving. Stop or disarm them "
           "first.");
    statusBar()->showMessage(why, 10000);
    drives_->note(why, true);
    return;
  }
  if (!maybeDiscard()) {
    e->ignore();
    return;
  }
  saveSession();
  QMainWindow::closeEvent(e);
}

}  // namespace dualcrane
