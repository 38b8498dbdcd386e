// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/drive_console.hpp"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFile>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <string_view>

#include "data_export.hpp"
#include "display_names.hpp"
#include "drive_names.hpp"
#include "drive_settings_form.hpp"
#include "drive_speed_plot.hpp"
#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/drives_fields.hpp"
#include "dualcrane/drivers/plan_result.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/plant.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/widgets/background_job.hpp"
#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/calibration_verification.hpp"
#include "dualcrane/widgets/commissioning_box.hpp"
#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/driver_text.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/jog_panel.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/run_history_panel.hpp"
#include "dualcrane/widgets/soft_modal.hpp"
#include "dualcrane/widgets/target_panel.hpp"
#include "theme.hpp"
#include "wheel_guard.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

using namespace drivers;

namespace {

// How often the live part of the start check is judged again while the drives hold [ms].
constexpr qint64 kLiveRecheckMs = 250;

// The set bits of a drive's status word by number ("0 1 2 4 5 9").
QString statusBits(const drivers::DriveSnapshot& d) {
  QStringList bits;
  for (unsigned b = 0; b < 16; ++b)
    if (d.status_word & (1u << b)) bits << QString::number(b);
  return bits.join(QLatin1Char(' '));
}

QColor stateColor(cia402::State s) {
  switch (s) {
    case cia402::State::OperationEnabled:
      return theme::kOk;
    case cia402::State::Fault:
    case cia402::State::FaultReactionActive:
      return theme::kError;
    case cia402::State::QuickStopActive:
      return theme::kWarning;
    default:
      return theme::kMuted;
  }
}

QString deg(double rad) {
  return shown_number(rad * 180.0 / M_PI) + QStringLiteral("°");
}

QString fromStd(const std::string& s) {
  return QString::fromStdString(s);
}

// The built-in simulated drives carry swing sensors and hook loads (as the shipped sim.json
// does), so moves on them record the swing and the hook loads, and the calibration can run.
DrivesConfig with_sensors(DrivesConfig c) {
  for (auto& d : c.drives) {
    if (d.transport == Transport::Sim && !d.sensor) d.sensor = SwingSensor{};
    if (d.transport == Transport::Sim && !d.hook_load) d.hook_load = HookLoadSensor{};
  }
  return c;
}

// Room for `lines` lines of `l`'s text whether it has any or not, so a line that appears does
// not push what stands below it (a Connect click landed on Arm). A little over the font's line
// spacing: a Chinese fallback font sets taller lines than the Latin one it is measured by.
void reserve_lines(QLabel* l, int lines) {
  l->setMinimumHeight((l->fontMetrics().lineSpacing() + 2) * lines);
  l->setAlignment(Qt::AlignLeft | Qt::AlignTop);
}

const char* const kPlantLabels[5] = {
    QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Rope length [m]"),
    QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Spacing offset [m]"),
    QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Swing damping ζ"),
    QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Sensor noise σ [deg]"),
    QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Sensor bias [deg]")};

}  // namespace

DriveConsole::DriveConsole(QWidget* parent)
    : QWidget(parent),
      adapter_(new DriveAdapter(this)),
      base_(with_sensors(default_sim_config())),
      verdicts_(new BackgroundJob(this)) {
  install_wheel_guard();
  // The adapter starts from the same rig the form shows, so a controller an early E-STOP
  // builds is the one the first connect keeps (with its latch).
  adapter_->setDrivesConfig(base_);
  // Built in this order, which is also the order Tab visits their fields in.
  QWidget* scroll = buildLeftColumn();
  QLayout* right = buildRightColumn();

  auto* body = new QHBoxLayout;
  body->addWidget(scroll, 0);
  body->addLayout(right, 1);

  // The state of both drives, the controller's and why it stopped: always on top, never
  // scrolled away.
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(4, 4, 4, 4);
  lay->addWidget(buildStatus(), 0);
  lay->addLayout(body, 1);

  setupReplot();
  connectAdapter();
  loadIntoUi(base_);
  recheck();
}

// The scrolled column of what the operator acts on: the Move box, jog, targets, then the
// settings (edited while disconnected) below.
QWidget* DriveConsole::buildLeftColumn() {
  auto* left = new QWidget(this);
  auto* leftLay = new QVBoxLayout(left);
  leftLay->setContentsMargins(0, 0, 0, 0);
  leftLay->addWidget(buildControls());
  jog_ = new JogPanel(adapter_, this);
  leftLay->addWidget(jog_);
  connect(jog_, &JogPanel::jogCommand, this, &DriveConsole::jog);
  connect(jog_, &JogPanel::hoistJogCommand, this, &DriveConsole::jogHoists);
  connect(jog_, &JogPanel::logLine, this, &DriveConsole::appendLog);
  connect(jog_, &JogPanel::refused, this,
          [this](const QString& why) { appendLog(tr("Jog refused: %1.").arg(why), true); });
  target_ = new TargetPanel(adapter_, this);
  leftLay->addWidget(target_);
  connect(target_, &TargetPanel::logLine, this, &DriveConsole::appendLog);
  // Its buttons choose the next motion; the Move panel shows it and Start runs it.
  connect(target_, &TargetPanel::motionChosen, this, &DriveConsole::chooseMotion);
  settings_lock_ = wrapped_label(this, QStringLiteral("settingsLockLabel"));
  settings_lock_->setStyleSheet(theme::text_style(theme::kWarning, true));
  remember(settings_lock_,
           QT_TR_NOOP("The drive settings and the simulated plant are locked while the drives "
                      "are connected: Disconnect to change them."),
           Kind::Text);
  leftLay->addWidget(settings_lock_);
  commissioning_ = new CommissioningBox(this);
  connect(commissioning_, &CommissioningBox::logLine, this, &DriveConsole::appendLog);
  connect(commissioning_, &CommissioningBox::editableChanged, this,
          [this](bool editable) { settings_->setLimitsLocked(!editable); });
  leftLay->addWidget(commissioning_);
  leftLay->addWidget(buildSettings());
  leftLay->addWidget(buildSimFaults());
  leftLay->addWidget(buildSimPlant());
  leftLay->addStretch(1);
  auto* scroll = named<QScrollArea>(this, QStringLiteral("consoleScroll"));
  scroll->setWidget(left);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(left->sizeHint().width() + 18);
  return scroll;
}

// The live plot and the Calibrate page in tabs, the latest problem, then the event log.
QLayout* DriveConsole::buildRightColumn() {
  plot_ = named<QCustomPlot>(this, "livePlot");
  plot_->setMinimumHeight(160);
  setupPlot();
  retranslatePlot();
  QLayout* logHeader = buildLog();
  calibrate_ = new CalibrationPage(adapter_, this);
  views_ = named<QTabWidget>(this, QStringLiteral("driveViews"));
  views_->setDocumentMode(true);
  views_->addTab(plot_, QString());
  // A speed drive's reference and speed beside the live plot (shown for speed drives: recheck).
  views_->addTab(speed_traces_->plot(), QString());
  views_->setTabVisible(1, false);
  // Scrolled in its tab: its form would otherwise set the height of the whole console, and at
  // 1280×720 leave the event log half a line.
  auto* calibrateScroll = named<QScrollArea>(this, QStringLiteral("calibrateScroll"));
  calibrateScroll->setWidget(calibrate_);
  calibrateScroll->setWidgetResizable(true);
  calibrateScroll->setFrameShape(QFrame::NoFrame);
  views_->addTab(calibrateScroll, QString());
  // Scrolled in its tab too, for the same reason (its table and plot).
  history_ = new RunHistoryPanel(this);
  auto* historyScroll = named<QScrollArea>(this, QStringLiteral("runHistoryScroll"));
  historyScroll->setWidget(history_);
  historyScroll->setWidgetResizable(true);
  historyScroll->setFrameShape(QFrame::NoFrame);
  views_->addTab(historyScroll, QString());
  // Listed when it is looked at: the folder is the adapter's at that time (tests move it).
  connect(views_, &QTabWidget::currentChanged, this, [this, historyScroll](int tab) {
    if (views_->widget(tab) == historyScroll) history_->setDirectory(adapter_->runLogDirectory());
  });
  connect(calibrate_, &CalibrationPage::planned, this, [this](const MotionPlan& plan) {
    choosePlan(plan, calibrate_->plannedTitle(), calibrate_->plannedConfig());
  });
  connect(calibrate_, &CalibrationPage::settleRequested, this,
          [this] { chooseMotion(MotionPurpose::Settle, 0.0); });
  // Rest as the settle it offers sees it: the same readings, the same fit.
  calibrate_->verification()->setRestJudge(
      [this](const CraneParams& crane) { return target_->restCheck(crane); });
  connect(calibrate_, &CalibrationPage::logLine, this, &DriveConsole::appendLog);
  retranslatePlot();

  // The latest refusal or fault stays in view whatever the log shows: two lines reserved, so
  // nothing moves when the first one comes.
  last_problem_ = wrapped_label(this, QStringLiteral("lastProblemLabel"));
  last_problem_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  last_problem_->setStyleSheet(theme::text_style(theme::kError));
  reserve_lines(last_problem_, 2);
  last_problem_->setMaximumHeight(last_problem_->minimumHeight());

  auto* right = new QVBoxLayout;
  right->addWidget(views_, 3);
  right->addWidget(last_problem_);
  right->addLayout(logHeader);
  right->addWidget(log_, 1);
  return right;
}

// The event log and, above it, its title and Save button (returned, for the column to place).
QLayout* DriveConsole::buildLog() {
  log_ = named<QPlainTextEdit>(this, "eventLog");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  log_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  // Five lines at least: the tab fits a 1280×720 screen with them (half a line was left).
  log_->setMinimumHeight(log_->fontMetrics().lineSpacing() * 5 + 2 * log_->frameWidth() + 4);
  followLog();
  auto* saveLog = push(QT_TR_NOOP("Save event log…"));
  saveLog->setObjectName(QStringLiteral("saveLogButton"));
  tip(saveLog, QT_TR_NOOP("Write the whole event log to a text file"));
  connect(saveLog, &QPushButton::clicked, this, &DriveConsole::saveLogDialog);
  auto* logHeader = new QHBoxLayout;
  logHeader->addWidget(label(QT_TR_NOOP("Event log")), 1);
  logHeader->addWidget(saveLog);
  return logHeader;
}

// The live plot rescales at most every 40 ms, however fast the samples come.
void DriveConsole::setupReplot() {
  replot_.setSingleShot(true);
  replot_.setInterval(40);
  connect(&replot_, &QTimer::timeout, this, [this] {
    plot_->yAxis->rescale(true);
    plot_->yAxis2->rescale(true);
    plot_->yAxis->scaleRange(1.08);
    plot_->yAxis2->scaleRange(1.2);
    swing_rect_->axis(QCPAxis::atLeft)->rescale(true);
    swing_rect_->axis(QCPAxis::atLeft)->scaleRange(1.15);
    speed_traces_->rescale();
    plot_->replot(QCustomPlot::rpQueuedReplot);
  });
}

void DriveConsole::connectAdapter() {
  connect(adapter_, &DriveAdapter::stateChanged, this, &DriveConsole::onSnapshot);
  connect(adapter_, &DriveAdapter::controllerStateChanged, this, [this] { recheck(); });
  connect(adapter_, &DriveAdapter::samples, this, &DriveConsole::onSamples);
  connect(adapter_, &DriveAdapter::driveEvent, this, &DriveConsole::onEvent);
  connect(adapter_, &DriveAdapter::message, this, &DriveConsole::appendLog);
  connect(adapter_, &DriveAdapter::stopped, this, [this](StopReason r, const QString& why) {
    appendLog(tr("STOPPED (%1): %2").arg(stop_reason_name(r), why), true);
  });
  connect(adapter_, &DriveAdapter::commandFinished, this, [this] { recheck(); });
  connect(adapter_, &DriveAdapter::moveFinished, this, [this](const RunSummary& s) {
    showRunResult(s);
    // The chosen motion has run: the case's move is next again (the run's traces stay).
    if (running_next_) {
      running_next_ = false;
      next_ = NextMotion{};
      preview_pending_ = false;
    }
    recheck();
  });
}

DriveConsole::~DriveConsole() = default;

// No height of its own for a width: the studio's tab scrolls the console, and a scroll area
// gives a widget with one that height, the sum of what every part would like (916 px of a 570
// px tab at 1280×720, the event log below the fold). Without, the console fills the tab and
// scrolls only below its minimum height.
int DriveConsole::heightForWidth(int) const {
  return -1;
}

// The Drives box (DriveSettingsForm); the console keeps what it does not show and offers the
// drives files on its Load button.
QWidget* DriveConsole::buildSettings() {
  settings_ = new DriveSettingsForm(this);
  connect(settings_, &DriveSettingsForm::edited, this, [this](bool limit) {
    if (limit) defaults_ = false;
    settingsEdited();
  });
  connect(settings_, &DriveSettingsForm::saveRequested, this, [this] { saveDrivesFileDialog(); });
  // The shipped examples one click away; a file of one's own from where they are installed,
  // not from whatever folder the studio was started in.
  load_menu_ = new QMenu(settings_->loadButton());
  load_menu_->setObjectName(QStringLiteral("drivesFilesMenu"));
  settings_->loadButton()->setMenu(load_menu_);
  rebuildLoadMenu();
  return settings_;
}

void DriveConsole::saveDrivesFileDialog() {
  const QString path = save_file_name(this, tr("Save drives file"), QString(),
                                      tr("Drives files (*.json)"), nullptr, QStringLiteral("json"));
  if (path.isEmpty()) return;
  try {
    write_file_atomically(path.toStdString(), to_json_text(drivesConfig()));
    appendLog(tr("Drives file saved: %1").arg(path));
  } catch (const std::exception& e) {
    appendLog(tr("Drives file not saved: %1").arg(QString::fromStdString(e.what())), true);
  }
}

QWidget* DriveConsole::buildControls() {
  auto* box = group(QT_TR_NOOP("Move"));
  auto* lay = new QVBoxLayout(box);
  lay->addLayout(buildMoveButtons());
  addPlanLines(lay);
  lay->addLayout(buildSwingRow());
  lay->addWidget(buildResultLines());
  connectMoveButtons();
  return box;
}

// A Move box button: a click does not take the focus, so disabling the button afterwards
// does not throw the focus somewhere else (a field that would then scroll into view under the
// mouse).
QPushButton* DriveConsole::moveButton(const char* text, const char* name) {
  auto* b = push(text);
  b->setObjectName(QString::fromLatin1(name));
  b->setFocusPolicy(Qt::TabFocus);
  return b;
}

// Connect, disconnect, arm, disarm, start, stop, fault reset and the case's move, three rows.
QGridLayout* DriveConsole::buildMoveButtons() {
  connect_button_ = moveButton(QT_TR_NOOP("Connect"), "connectButton");
  disconnect_button_ = moveButton(QT_TR_NOOP("Disconnect"), "disconnectButton");
  arm_button_ = moveButton(QT_TR_NOOP("Arm"), "armButton");
  disarm_button_ = moveButton(QT_TR_NOOP("Disarm"), "disarmButton");
  start_button_ = moveButton(QT_TR_NOOP("Start move"), "startButton");
  stop_button_ = moveButton(QT_TR_NOOP("Stop"), "stopButton");
  reset_button_ = moveButton(QT_TR_NOOP("Fault reset"), "faultResetButton");
  start_button_->setStyleSheet(QStringLiteral("QPushButton:enabled { font-weight: bold; }"));
  case_button_ = moveButton(QT_TR_NOOP("Plan case move"), "caseMoveButton");
  tip(case_button_, QT_TR_NOOP("The case's move as the next motion again, instead of the one "
                               "chosen"));
  tip(disarm_button_,
      QT_TR_NOOP(
          "Both drives back to ready to switch on, without a quick stop (nothing is latched)"));
  tip(stop_button_,
      QT_TR_NOOP("Stop both trolleys: during a move or a jog a shaped stop to rest (the load "
                 "comes to rest with them), otherwise a quick stop; latches until Fault reset "
                 "when the drives were armed"));
  tip(reset_button_,
      QT_TR_NOOP(
          "Clears a latched stop: both drives through fault reset, confirmed by their status "
          "words"));
  auto* grid = new QGridLayout;
  grid->addWidget(connect_button_, 0, 0);
  grid->addWidget(disconnect_button_, 0, 1);
  grid->addWidget(reset_button_, 0, 2);
  grid->addWidget(arm_button_, 1, 0);
  grid->addWidget(disarm_button_, 1, 1);
  grid->addWidget(buildHoldField(), 1, 2);
  for (int c = 0; c < 3; ++c) grid->setColumnStretch(c, 1);  // the hold field no wider
  grid->addWidget(start_button_, 2, 0);
  grid->addWidget(stop_button_, 2, 1);
  grid->addWidget(case_button_, 2, 2);
  return grid;
}

// What comes of the next motion: readiness, the plan, its verdict and prediction, and the
// refusals, each with its room kept.
void DriveConsole::addPlanLines(QVBoxLayout* lay) {
  readiness_label_ = wrapped_label(this, QStringLiteral("readinessLabel"));
  plan_label_ = wrapped_label(this, QStringLiteral("planLabel"));
  verdict_label_ = wrapped_label(this, QStringLiteral("verdictLabel"));
  prediction_label_ = wrapped_label(this, QStringLiteral("predictionLabel"));
  violation_list_ = named<QListWidget>(this, QStringLiteral("violationList"));
  violation_list_->setWordWrap(true);
  violation_list_->setFixedHeight(violation_list_->fontMetrics().lineSpacing() * 3 + 8);
  violation_list_->setStyleSheet(theme::text_style(theme::kError));
  // Its room kept while it is hidden: the refusal appearing moves nothing below it.
  QSizePolicy keep = violation_list_->sizePolicy();
  keep.setRetainSizeWhenHidden(true);
  violation_list_->setSizePolicy(keep);
  // The lines that change with the plan keep their room too.
  reserve_lines(plan_label_, 2);
  reserve_lines(verdict_label_, 2);
  reserve_lines(prediction_label_, 3);
  lay->addWidget(readiness_label_);
  lay->addWidget(plan_label_);
  lay->addWidget(verdict_label_);
  lay->addWidget(prediction_label_);
  lay->addWidget(violation_list_);
}

// The swing the sensors measure now and both hook loads; a settle offered beside it when the
// load swings more than a start allows.
QHBoxLayout* DriveConsole::buildSwingRow() {
  swing_label_ = wrapped_label(this, QStringLiteral("measuredSwingLabel"));
  reserve_lines(swing_label_, 2);
  swing_settle_ = moveButton(QT_TR_NOOP("Plan settle"), "swingSettleButton");
  swing_settle_->setStyleSheet(QStringLiteral("QPushButton:enabled { font-weight: bold; }"));
  tip(swing_settle_, QT_TR_NOOP("The load swings more than a start allows: plan a settle move "
                                "that cancels it as the next motion"));
  auto* swingRow = new QHBoxLayout;
  swingRow->addWidget(swing_label_, 1);
  swingRow->addWidget(swing_settle_, 0, Qt::AlignTop);
  return swingRow;
}

void DriveConsole::connectMoveButtons() {
  connect(swing_settle_, &QPushButton::clicked, this, [this] { target_->settle(); });
  connect(connect_button_, &QPushButton::clicked, this, &DriveConsole::connectDrives);
  connect(disconnect_button_, &QPushButton::clicked, this, &DriveConsole::disconnectDrives);
  connect(arm_button_, &QPushButton::clicked, this, &DriveConsole::arm);
  connect(disarm_button_, &QPushButton::clicked, this, &DriveConsole::disarm);
  connect(start_button_, &QPushButton::clicked, this, &DriveConsole::startMove);
  connect(case_button_, &QPushButton::clicked, this, &DriveConsole::chooseCaseMove);
  connect(stop_button_, &QPushButton::clicked, this, &DriveConsole::stop);
  connect(reset_button_, &QPushButton::clicked, this, &DriveConsole::confirmFaultReset);
}

QWidget* DriveConsole::buildSimFaults() {
  sim_box_ = group(QT_TR_NOOP("Simulator faults (simulated drives, while connected)"));
  auto* grid = new QGridLayout(sim_box_);
  fault_code_ = new QSpinBox(this);
  fault_code_->setDisplayIntegerBase(16);
  fault_code_->setPrefix(QStringLiteral("0x"));
  fault_code_->setRange(0, 0xFFFF);
  fault_code_->setValue(0x2310);
  tip(fault_code_,
      QT_TR_NOOP("CiA 402 error code the drive reports (0x2310 continuous over-current)"));
  grid->addWidget(label(QT_TR_NOOP("Fault code")), 0, 0);
  grid->addWidget(fault_code_, 0, 1, 1, 2);
  const char* const actions[3] = {QT_TR_NOOP("Inject fault"), QT_TR_NOOP("Drop link"),
                                  QT_TR_NOOP("Stall")};
  for (int a = 0; a < 3; ++a) {
    grid->addWidget(label(actions[a]), a + 1, 0);
    for (int d = 0; d < 4; ++d) {
      const bool hoist = DrivesConfig::is_hoist(d);
      auto* b = hoist ? push(QT_TR_NOOP("Hoist %1"), QString::number(d - 1))
                      : push(QT_TR_NOOP("Trolley %1"), QString::number(d + 1));
      b->setObjectName(QStringLiteral("sim%1_%2").arg(a).arg(d + 1));
      b->setFocusPolicy(Qt::TabFocus);
      // The hoists' with hoist drives only (refreshSimFaults), as their panels.
      if (hoist) {
        b->setVisible(false);
        sim_hoist_buttons_.push_back(b);
      }
      grid->addWidget(b, a + 1, d + 1);
      connect(b, &QPushButton::clicked, this, [this, a, d] {
        a == 0 ? injectFault(d) : a == 1 ? dropLink(d) : stall(d);
      });
    }
  }
  return sim_box_;
}

QWidget* DriveConsole::buildStatus() {
  auto* w = named<QFrame>(this, QStringLiteral("driveStatusStrip"));
  auto* lay = new QHBoxLayout(w);
  lay->setContentsMargins(0, 0, 0, 0);
  auto* cbox = group(QT_TR_NOOP("Controller"));
  auto* cv = new QVBoxLayout(cbox);
  cv->setSpacing(2);
  controller_label_ = wrapped_label(this, QStringLiteral("controllerLabel"));
  stop_label_ = wrapped_label(this, QStringLiteral("stopReasonLabel"));
  stop_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  late_label_ = wrapped_label(this, QStringLiteral("lateCycleLabel"));
  // Space for every line the controller box can show, so the strip keeps its height.
  reserve_lines(controller_label_, 2);
  reserve_lines(stop_label_, 2);
  reserve_lines(late_label_, 2);
  cv->addWidget(controller_label_);
  cv->addWidget(stop_label_);
  cv->addWidget(late_label_);
  cv->addStretch(1);
  lay->addWidget(cbox, 4);
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const bool hoist = DrivesConfig::is_hoist(static_cast<int>(i));
    auto* box = hoist ? group(QT_TR_NOOP("Hoist %1"), QString::number(i - 1))
                      : group(QT_TR_NOOP("Trolley %1"), QString::number(i + 1));
    rows_[i].box = box;
    box->setObjectName(QStringLiteral("driveBox%1").arg(i + 1));
    box->setVisible(!hoist);  // the hoists with hoist drives only (refreshDrives)
    auto* v = new QVBoxLayout(box);
    v->setSpacing(2);
    rows_[i].state = named<QLabel>(this, QStringLiteral("state%1").arg(i + 1));
    QFont f = rows_[i].state->font();
    f.setPointSizeF(f.pointSizeF() * 1.2);
    f.setBold(true);
    rows_[i].state->setFont(f);
    rows_[i].detail = named<QLabel>(this, QStringLiteral("detail%1").arg(i + 1));
    rows_[i].detail->setTextInteractionFlags(Qt::TextSelectableByMouse);
    rows_[i].detail->setWordWrap(true);
    QFont df = rows_[i].detail->font();
    df.setPointSizeF(df.pointSizeF() * 0.9);
    rows_[i].detail->setFont(df);
    // Status word, fault, positions, tracking, missed replies: five lines.
    reserve_lines(rows_[i].state, 1);
    reserve_lines(rows_[i].detail, 5);
    v->addWidget(rows_[i].state);
    v->addWidget(rows_[i].detail);
    v->addStretch(1);
    lay->addWidget(box, hoist ? 2 : 3);
  }
  // Above the buttons: were it to grow with a status line, every button would move under the
  // pointer. Its height is what the reserved lines need, fixed.
  w->setFixedHeight(w->sizeHint().height());
  return w;
}

void DriveConsole::setupPlot() {
  const std::array<QColor, 2> colors{theme::kTrolley1, theme::kTrolley2};
  for (int i = 0; i < 2; ++i) {
    QCPGraph* cmd = plot_->addGraph();
    cmd->setPen(QPen(colors[static_cast<std::size_t>(i)], 1.5, theme::kPredictionStyle));
    QCPGraph* act = plot_->addGraph();
    act->setPen(QPen(colors[static_cast<std::size_t>(i)], 2, theme::kMeasuredStyle));
  }
  QCPGraph* sp = plot_->addGraph(plot_->xAxis, plot_->yAxis2);
  sp->setPen(QPen(theme::kSpacingError, 1.5));
  // Below the positions, on the same time axis: trolley 1's rope swing, the preview's
  // prediction and what its sensor measures (drives with a sensor only).
  swing_rect_ = new QCPAxisRect(plot_);
  plot_->plotLayout()->addElement(1, 0, swing_rect_);
  swing_rect_->setRangeDrag(Qt::Horizontal);
  connect(plot_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
          swing_rect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
  QCPGraph* pred =
      plot_->addGraph(swing_rect_->axis(QCPAxis::atBottom), swing_rect_->axis(QCPAxis::atLeft));
  pred->setPen(QPen(theme::kTrolley1, 1.5, theme::kPredictionStyle));
  QCPGraph* meas =
      plot_->addGraph(swing_rect_->axis(QCPAxis::atBottom), swing_rect_->axis(QCPAxis::atLeft));
  meas->setPen(QPen(theme::kMarker, 2, theme::kMeasuredStyle));
  auto* margins = new QCPMarginGroup(plot_);
  plot_->axisRect()->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
  swing_rect_->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
  swing_rect_->axis(QCPAxis::atRight)->setVisible(true);
  swing_rect_->axis(QCPAxis::atRight)->setTickLabels(false);
  plot_->yAxis2->setVisible(true);
  plot_->legend->setVisible(true);
  QFont lf = font();
  lf.setPointSizeF(lf.pointSizeF() * 0.85);
  plot_->legend->setFont(lf);
  plot_->legend->setBrush(theme::kLegendBack);
  // Below the axes, in one row: inside the data area every corner is crossed by a trace (x2
  // starts high on the left, x1 ends low on the right, the spacing error wanders).
  plot_->axisRect()->insetLayout()->take(plot_->legend);
  auto* below = new QCPLayoutGrid;
  plot_->plotLayout()->addElement(2, 0, below);
  below->setMargins(QMargins(5, 0, 5, 4));
  below->addElement(0, 0, plot_->legend);
  // Two to a row: in one row the legend alone would widen the console past a 1280 px screen.
  plot_->legend->setWrap(2);
  plot_->legend->setFillOrder(QCPLegend::foColumnsFirst);
  plot_->legend->setBorderPen(Qt::NoPen);
  plot_->plotLayout()->setRowStretchFactor(1, 0.6);
  plot_->plotLayout()->setRowStretchFactor(2, 0.001);
  plot_->xAxis->setRange(0, 10);
  plot_->yAxis->setRange(0, 10);
  plot_->yAxis2->setRange(-1, 1);
  speed_traces_ = std::make_unique<SpeedTraces>(this, plot_);  // its legend like this one
}

bool DriveConsole::speedPanelShown() const {
  return speed_traces_->shown();
}

QCPGraph* DriveConsole::speedGraph(int i, bool reference) const {
  return speed_traces_->graph(i, reference);
}

void DriveConsole::retranslatePlot() {
  for (int i = 0; i < 2; ++i) {
    plot_->graph(2 * i)->setName(tr("x%1 commanded").arg(i + 1));
    plot_->graph(2 * i + 1)->setName(tr("x%1 actual").arg(i + 1));
  }
  plot_->graph(4)->setName(tr("spacing error"));
  plot_->xAxis->setLabel(tr("time into the move [s]"));
  plot_->yAxis->setLabel(tr("trolley position [m]"));
  plot_->yAxis2->setLabel(tr("spacing error [mm]"));
  plot_->graph(predictedSwingGraph())->setName(tr("θ1 predicted"));
  plot_->graph(measuredSwingGraph())->setName(tr("θ1 measured"));
  speed_traces_->retranslate();
  swing_rect_->axis(QCPAxis::atLeft)->setLabel(tr("θ1 swing [deg]"));
  if (views_) {
    views_->setTabText(0, tr("Live plot"));
    views_->setTabText(1, tr("Speeds"));
    views_->setTabToolTip(1, tr("Each converter's speed reference, as the controller sends it "
                                "(dashed), beside the speed it reports (solid)"));
    views_->setTabText(2, tr("Calibrate"));
    views_->setTabToolTip(2, tr("Commissioning: a test move, the free swing identified, every "
                                "shaper ranked on the crane as it is"));
    views_->setTabText(3, tr("Runs"));
    views_->setTabToolTip(3, tr("The run logs with their date, case, shaper and measured "
                                "residual; open one to replay it against the model"));
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

QLabel* DriveConsole::label(const char* text, const QString& arg) {
  auto* l = new QLabel(this);
  remember(l, text, Kind::Text, arg);
  return l;
}

QPushButton* DriveConsole::push(const char* text, const QString& arg) {
  auto* b = new QPushButton(this);
  remember(b, text, Kind::Text, arg);
  return b;
}

QGroupBox* DriveConsole::group(const char* title, const QString& arg) {
  auto* g = new QGroupBox(this);
  remember(g, title, Kind::Title, arg);
  return g;
}

void DriveConsole::tip(QWidget* w, const char* text) {
  remember(w, text, Kind::ToolTip);
}

void DriveConsole::comboItem(QComboBox* c, const char* text, const QVariant& value) {
  c->addItem(tr(text), value);
  texts_.push_back({c, text, QString(), Kind::ComboItem, c->count() - 1});
}

void DriveConsole::remember(QObject* o, const char* text, Kind kind, const QString& arg) {
  texts_.push_back({o, text, arg, kind, -1});
  applyText(texts_.back());
}

void DriveConsole::applyText(const Text& t) {
  if (!t.object) return;
  const QString text = t.arg.isEmpty() ? tr(t.source) : tr(t.source).arg(t.arg);
  switch (t.kind) {
    case Kind::Text:
      if (auto* l = qobject_cast<QLabel*>(t.object)) l->setText(text);
      if (auto* b = qobject_cast<QAbstractButton*>(t.object)) b->setText(text);
      break;
    case Kind::Title:
      static_cast<QGroupBox*>(t.object.data())->setTitle(text);
      break;
    case Kind::ToolTip:
      static_cast<QWidget*>(t.object.data())->setToolTip(text);
      break;
    case Kind::Placeholder:
      static_cast<QLineEdit*>(t.object.data())->setPlaceholderText(text);
      break;
    case Kind::Prefix:
      static_cast<QSpinBox*>(t.object.data())->setPrefix(text);
      break;
    case Kind::ComboItem:
      static_cast<QComboBox*>(t.object.data())->setItemText(t.index, text);
      break;
  }
}

bool DriveConsole::loadDrivesFile(const QString& path) {
  const bool embedded = path.startsWith(QLatin1String(":/"));
  const QString shown = embedded ? QFileInfo(path).fileName() : QDir::toNativeSeparators(path);
  try {
    const DrivesConfig cfg = embedded
                                 ? parse_drives_config(read_text_file(path).toStdString(),
                                                       QFileInfo(path).fileName().toStdString())
                                 : load_drives_config(QFile::encodeName(path).toStdString());
    QString error;
    if (!setDrivesConfig(cfg, &error)) {
      appendLog(tr("Drives file not loaded: %1").arg(error), true);
      return false;
    }
    appendLog(tr("Drives file loaded: %1").arg(shown));
    return true;
  } catch (const std::exception& e) {
    appendLog(tr("Drives file not loaded: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
}

void DriveConsole::rebuildLoadMenu() {
  load_menu_->clear();
  for (const Preset& p : builtin_drives_files()) {
    QAction* a = load_menu_->addAction(p.title);
    a->setData(p.path);
    const QString path = p.path;
    connect(a, &QAction::triggered, this, [this, path] { loadDrivesFile(path); });
  }
  load_menu_->addSeparator();
  QAction* other = load_menu_->addAction(tr("&Other drives file…"));
  other->setObjectName(QStringLiteral("otherDrivesFile"));
  connect(other, &QAction::triggered, this, [this] {
    const QString path = open_file_name(this, tr("Load drives file"), drives_files_folder(),
                                        tr("Drives files (*.json)"));
    if (!path.isEmpty()) loadDrivesFile(path);
  });
}

void DriveConsole::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) {
    rebuildLoadMenu();
    for (const Text& t : texts_) applyText(t);
    retranslatePlot();
    recheck();  // every text made from the state: verdict, readiness, drives, controller
  }
  QWidget::changeEvent(e);
}

void DriveConsole::loadIntoUi(const DrivesConfig& cfg) {
  base_ = cfg;
  settings_->load(cfg);
}

DrivesConfig DriveConsole::drivesConfig() const {
  return settings_->applied(base_);
}

bool DriveConsole::setDrivesConfig(const DrivesConfig& cfg, QString* error) {
  if (adapter_->snapshot().state != ControllerState::Disconnected) {
    if (error) *error = tr("Disconnect the drives before changing their settings.");
    return false;
  }
  defaults_ = false;
  loadIntoUi(cfg);
  recheck();
  return true;
}

void DriveConsole::settingsEdited() {
  const DrivesConfig before = base_;
  base_ = drivesConfig();
  commissioning_->note(drivers::locked_setting_changes(before, base_));
  settings_->follow(base_);
  recheck();
}

void DriveConsole::setPlan(const Config& c, TrajectoryPtr shaped_displacement,
                           const SimMetrics& predicted, std::optional<RopeSchedule> ropes) {
  config_ = c;
  calibrate_->setCase(c);
  // Unchecked, the plant is the case's crane: the fields show it.
  if (!plant_differs_->isChecked()) plant_fields_[0]->setValue(c.crane.rope_length);
  shaped_ = std::move(shaped_displacement);
  ropes_ = c.move.hoist ? std::move(ropes) : std::nullopt;
  predicted_ = predicted;
  // A settle or a test move was planned for the case before: not the one to run now.
  if (next_.plan) {
    if (next_.purpose == MotionPurpose::Calibration) calibrate_->planDropped();
    next_ = NextMotion{};
  }
  preview_pending_ = true;
  target_cache_.reset();  // the case's move and shaper make the go-to plans
  // Jogs, operator stops and target moves are shaped with the case's designed shaper.
  try {
    shaper_ = design_for(c);
  } catch (const std::exception& e) {
    shaper_ = Shaper{};
    appendLog(tr("Jogs and stops stay unshaped: %1").arg(fromStd(e.what())), true);
  }
  adapter_->setShaper(shaper_, c.crane);
  target_->setCase(c, shaper_);
  followCaseOnBuiltInRig(c);
  recheck();
}

void DriveConsole::followCaseOnBuiltInRig(const Config& c) {
  // Hoist drives turned on on the form hang the simulated ropes where the case has them.
  const std::array<double, 2> ropes = rope_lengths(c.crane);
  settings_->setNewHoistRopes(ropes);
  // The built-in rig is set up for the crane's spacing so trolley 2 stands where the plan
  // expects it, and its hoists, if any, for the case's ropes; a drives file describes a real
  // rig and is never moved.
  if (defaults_ && adapter_->snapshot().state == ControllerState::Disconnected) {
    DrivesConfig d = drivesConfig();
    const DrivesConfig fresh = default_sim_config(c.crane.trolley_spacing);
    for (std::size_t i = 0; i < 2; ++i) {
      d.drives[i].limits = fresh.drives[i].limits;
      d.drives[i].sim = fresh.drives[i].sim;
    }
    for (std::size_t k = 0; d.hoists && k < 2; ++k) {
      HoistDrive& h = (*d.hoists)[k];
      if (h.drive.transport == Transport::Sim)
        h.drive.sim.initial_position_m = h.rope.position(ropes[k]);
    }
    loadIntoUi(d);
  }
}

void DriveConsole::setCaseReadiness(const QStringList& reasons) {
  if (reasons == case_reasons_) return;
  case_reasons_ = reasons;
  calibrate_->setCaseReadiness(reasons);
  refresh();
}

std::optional<MotionPlan> DriveConsole::currentPlan() const {
  return nextPlan(nullptr);
}

void DriveConsole::recheck() {
  const DrivesConfig shown = adapter_->snapshot().state == ControllerState::Disconnected
                                 ? drivesConfig()
                                 : adapter_->drivesConfig();
  if (target_) target_->setDrives(shown);
  if (jog_) jog_->setHoists(shown.hoists.has_value());
  speed_traces_->setSpeedDrives(
      {shown.drives[0].speed_reference(), shown.drives[1].speed_reference()});
  if (views_) views_->setTabVisible(1, speed_traces_->shown());
  violations_.clear();
  plan_problem_.clear();
  load_refusals_.clear();
  verdict_pending_ = false;
  QString unplanned;
  const auto plan = nextPlan(&unplanned);
  // The drives file's own check, for settings made here (e.g. travel min above travel max).
  const auto settings = validate(drivesConfig());
  settings_->showIssues(settings);
  if (!settings.empty()) {
    plan_problem_ = tr("The drive settings are refused: %1").arg(issue_text(settings.front()));
  } else if (!plan && !next_.isCase()) {
    plan_problem_ = tr("%1 cannot be planned: %2").arg(next_motion_title(next_), unplanned);
  } else if (!plan) {
    plan_problem_ = tr("No plan yet: a valid preview provides one.");
  } else {
    try {
      const bool idle = adapter_->snapshot().state == ControllerState::Disconnected;
      verdict_pending_ =
          !takeVerdict(*plan, idle ? drivesConfig() : adapter_->drivesConfig(), !idle);
    } catch (const std::exception& e) {
      plan_problem_ = tr("The plan cannot be checked: %1").arg(fromStd(e.what()));
    }
  }
  // The preview's prediction is the case move's; another motion has its own (admit's check).
  if (next_.isCase() && predicted_ && (predicted_->slack_rope || predicted_->tension_min <= 0)) {
    load_refusals_ << tr("the preview predicts a slack rope (a hook load falls to %1 kN)")
                          .arg(shown_number(predicted_->tension_min * 1e-3));
  }
  showVerdict();
  refresh();
}

namespace {

// Where the trolleys stand is read anew at every recheck; a real drive's encoder moves by a
// count or two while it holds. A verdict stays the plan's within this: the plan it checked is
// the one Start sends (its setpoints, not the reading, are what the check passed), and the
// start check on the controller compares that with where the trolleys actually stand.
constexpr double kSameStart_m = 1e-4;

bool same_plan(const MotionPlan& a, const MotionPlan& b) {
  return a.purpose == b.purpose && a.displacement == b.displacement &&
         std::abs(a.start_m[0] - b.start_m[0]) <= kSameStart_m &&
         std::abs(a.start_m[1] - b.start_m[1]) <= kSameStart_m &&
         a.nominal_spacing_m == b.nominal_spacing_m && a.hold_s == b.hold_s && a.crane == b.crane &&
         a.initial_swing.dtheta1 == b.initial_swing.dtheta1 &&
         a.initial_swing.theta1_dot == b.initial_swing.theta1_dot &&
         a.measured_swing_deg == b.measured_swing_deg;
}

}  // namespace

bool DriveConsole::takeVerdict(const MotionPlan& plan, const DrivesConfig& cfg, bool live) {
  const std::string key = to_json_text(cfg);
  if (verdict_ && verdict_->cfg == key && same_plan(verdict_->plan, plan)) {
    if (!verdict_->checked) {
      plan_problem_ = tr("The plan cannot be checked: %1").arg(verdict_->error);
    } else {
      // Only the live part (positions, the swing now) runs here: it reads no simulation.
      violations_ =
          live ? adapter_->checkPlan(*verdict_->checked) : verdict_->checked->violations();
    }
    return true;
  }
  if (!checking_ || checking_->cfg != key || !same_plan(checking_->plan, plan))
    requestVerdict(plan, key, cfg);
  return false;
}

void DriveConsole::requestVerdict(const MotionPlan& plan, const std::string& cfg_key,
                                  const DrivesConfig& cfg) {
  if (checking_) ++verdicts_dropped_;  // the plan it checks was replaced: never shown
  checking_ = Verdict{plan, cfg_key, std::nullopt, {}, {}, {}};
  // admit() predicts the hook loads (a simulation of the move): never on the GUI thread. A
  // check still running is superseded, its verdict dropped.
  verdicts_->submit(
      [v = *checking_, cfg](const BackgroundJob::Context&) mutable {
        try {
          v.checked = admit(cfg, v.plan);
        } catch (const std::exception& e) {
          v.error = QString::fromStdString(e.what());
        }
        // What the live plot and the Move panel show for it: θ1 and both hook loads, and
        // the result a run of it should measure.
        v.prediction = predict_plan(v.plan);
        try {
          v.result = predict_plan_result(cfg, v.plan);
        } catch (const std::exception&) {
          v.result.reset();  // the prediction's own error is shown from v.prediction
        }
        return v;
      },
      [this](Verdict v) { onVerdict(std::move(v)); });
}

void DriveConsole::onVerdict(Verdict v) {
  if (!checking_) return;  // the lane delivers only the latest request's verdict
  verdict_ = std::move(v);
  checking_.reset();
  ++verdicts_shown_;
  recheck();
}

QString DriveConsole::planSummary(const MotionPlan& plan) {
  const double dur = plan.duration_s();
  return tr("x1 %1 → %2 m, x2 %3 → %4 m, %5 s")
      .arg(plan.commanded_position(0, 0.0), 0, 'f', 3)
      .arg(plan.commanded_position(0, dur), 0, 'f', 3)
      .arg(plan.commanded_position(1, 0.0), 0, 'f', 3)
      .arg(plan.commanded_position(1, dur), 0, 'f', 3)
      .arg(dur, 0, 'f', 1);
}

QString DriveConsole::predictionText() const {
  if (!next_.isCase()) {
    const PlanPrediction* p = shownPrediction();
    return p ? prediction_line(*p) : tr("Predicted swing and hook loads: computing…");
  }
  if (!predicted_ || !config_) return tr("Predicted swing and hook loads: no preview yet.");
  const SimMetrics& m = *predicted_;
  const QString numbers =
      tr("θ1max %1, residual %2, hook load %3 … %4 kN")
          .arg(deg(m.theta1_max), deg(m.theta1_res), shown_number(m.tension_min * 1e-3),
               shown_number(m.tension_max * 1e-3));
  const QString shaper = shaper_display_name(config_->shaper.type);
  if (!load_refusals_.isEmpty()) {
    return tr("Load check (%1): REFUSED, predicted slack rope. %2. Start is locked.")
        .arg(shaper, numbers);
  }
  return tr("Load check (%1): passed, no slack rope. %2.").arg(shaper, numbers);
}

void DriveConsole::showVerdict() {
  violation_list_->clear();
  plan_label_->setText(planText());
  plan_label_->setStyleSheet(next_.isCase() ? QString() : theme::text_style(theme::kOk, true));
  if (!plan_problem_.isEmpty()) {
    verdict_label_->setText(tr("Limit check: not possible. %1").arg(plan_problem_));
    verdict_label_->setStyleSheet(theme::text_style(theme::kWarning));
  } else if (verdict_pending_) {
    verdict_label_->setText(
        tr("Limit check: checking… (limits, predicted hook loads). Start is locked until the "
           "verdict is in."));
    verdict_label_->setStyleSheet(theme::text_style(theme::kWarning));
  } else if (violations_.empty()) {
    verdict_label_->setText(
        tr("Limit check: passed. Every setpoint is within travel, speed "
           "and acceleration limits."));
    verdict_label_->setStyleSheet(theme::text_style(theme::kOk, true));
  } else {
    verdict_label_->setText(tr("Limit check: REFUSED, %n violation(s). Start is locked.", nullptr,
                               static_cast<int>(violations_.size())));
    verdict_label_->setStyleSheet(theme::text_style(theme::kError, true));
    for (const Violation& v : violations_) violation_list_->addItem(violation_text(v));
  }
  violation_list_->setVisible(!violations_.empty());
  const PlanPrediction* p = shownPrediction();
  prediction_label_->setText(next_.isCase() && p && p->ok()
                                 ? predictionText() + QLatin1Char('\n') + prediction_line(*p)
                                 : predictionText());
  showPlanPreview();
  prediction_label_->setStyleSheet(
      !next_.isCase()            ? theme::text_style(p && p->ok() ? theme::kOk : theme::kWarning)
      : !predicted_              ? theme::text_style(theme::kWarning)
      : load_refusals_.isEmpty() ? theme::text_style(theme::kOk, true)
                                 : theme::text_style(theme::kError, true));
}

bool DriveConsole::canConnect() const {
  return adapter_->permission(Command::Connect).ok;
}

bool DriveConsole::canDisconnect() const {
  return adapter_->permission(Command::Disconnect).ok;
}

bool DriveConsole::canArm(QString* whyNot) const {
  QStringList why;
  const Permission p = adapter_->permission(Command::Arm);
  const drivers::Text& nr = adapter_->snapshot().not_ready_text;
  if (!p.ok) why << permission_text(p.why);
  // The table's refusal is said once, whether the adapter or the snapshot gives it.
  const bool same = nr.kind == drivers::Text::Kind::Permission && nr.plain == p.why;
  if (!nr.empty() && !same) why << driver_text(nr);
  why << case_reasons_;
  if (whyNot) *whyNot = why.join(QStringLiteral("; "));
  return why.isEmpty();
}

bool DriveConsole::canDisarm() const {
  return adapter_->permission(Command::Disarm).ok;
}

bool DriveConsole::canStart(QString* whyNot) const {
  QStringList why;
  const Permission p = adapter_->permission(Command::Start);
  if (!p.ok) why << permission_text(p.why);
  why << case_reasons_;
  if (!plan_problem_.isEmpty()) {
    why << plan_problem_;
  } else if (verdict_pending_) {
    why << tr("the plan's check is still running");
  } else if (!violations_.empty()) {
    why << tr("the plan fails its limit check (%n violation(s))", nullptr,
              static_cast<int>(violations_.size()));
  }
  why << load_refusals_;
  if (whyNot) *whyNot = why.join(QStringLiteral("; "));
  return why.isEmpty();
}

bool DriveConsole::canStop() const {
  return adapter_->permission(Command::Stop).ok;
}

bool DriveConsole::canFaultReset() const {
  return adapter_->permission(Command::FaultReset).ok;
}

bool DriveConsole::operating() const {
  return drivers::operating(adapter_->snapshot().state);
}

QString DriveConsole::readinessText() const {
  QString why;
  switch (adapter_->snapshot().state) {
    case ControllerState::Arming:
      return tr("Arming both drives…");
    case ControllerState::Running:
      return tr("Moving: the drives follow the plan shown.");
    case ControllerState::Stopping:
      return tr("Stopping both trolleys…");
    case ControllerState::Jogging:
      return tr("Jogging: both trolleys follow the jog command.");
    case ControllerState::Decelerating:
      return tr("Shaped stop: both trolleys coming to rest…");
    case ControllerState::Armed:
      return canStart(&why) ? tr("Ready to start") : tr("Not ready to start: %1").arg(why);
    default:
      return canArm(&why) ? tr("Ready to arm") : tr("Not ready to arm: %1").arg(why);
  }
}

QString DriveConsole::lateCycleText() const {
  const Snapshot& s = snap_;
  const DrivesConfig& cfg = adapter_->drivesConfig();
  const double watchdog =
      std::min(cfg.drives[0].comm_loss_timeout_ms, cfg.drives[1].comm_loss_timeout_ms);
  QStringList parts;
  // A late cycle now and then is harmless (the drives extrapolate the last setpoint); one in a
  // hundred is a machine too busy for its control loop.
  if (s.late_cycles >= 5 && s.late_cycles * 100 >= s.cycles) {
    parts << tr("%1 of %2 cycles of this move ran late").arg(s.late_cycles).arg(s.cycles);
  }
  // Idle polling may wake late harmlessly; with the drives enabled their watchdog counts.
  const double threshold = std::max(cfg.cycle_period_ms, 0.25 * watchdog);
  if (operating() && s.cycle_lateness_ms > threshold) {
    parts << tr("the latest cycle woke %1 ms late").arg(s.cycle_lateness_ms, 0, 'f', 1);
  }
  // The controller's own warning (a cycle a period late, a watchdog half-way to tripping),
  // shown for a while after it came.
  if (!late_warning_.isEmpty() && late_warning_at_.isValid() &&
      late_warning_at_.secsTo(QDateTime::currentDateTime()) < 15) {
    parts << late_warning_;
  }
  if (parts.isEmpty()) return {};
  return tr("⚠ Controller cycles late: %1. A drive quick-stops itself when no setpoint arrives "
            "for %2 ms (its watchdog).")
      .arg(parts.join(QStringLiteral("; ")))
      .arg(watchdog, 0, 'f', 0);
}

void DriveConsole::refresh() {
  const Snapshot& s = snap_;
  const ControllerState st = s.state;
  QString why;
  connect_button_->setEnabled(canConnect());
  connect_button_->setToolTip(permission_text(adapter_->permission(Command::Connect).why));
  disconnect_button_->setEnabled(canDisconnect());
  disconnect_button_->setToolTip(permission_text(adapter_->permission(Command::Disconnect).why));
  arm_button_->setEnabled(canArm(&why));
  arm_button_->setToolTip(why.isEmpty() ? tr("Enable both drives; they hold where they stand")
                                        : tr("Locked: %1").arg(why));
  disarm_button_->setEnabled(canDisarm());
  start_button_->setEnabled(canStart(&why));
  start_button_->setToolTip(
      why.isEmpty() ? tr("Send the plan shown (%1) to both drives").arg(next_motion_title(next_))
                    : tr("Locked: %1").arg(why));
  case_button_->setEnabled(!next_.isCase() && st != ControllerState::Running &&
                           st != ControllerState::Stopping);
  stop_button_->setEnabled(canStop());
  reset_button_->setEnabled(canFaultReset());
  settings_->setEnabled(st == ControllerState::Disconnected);
  plant_box_->setEnabled(st == ControllerState::Disconnected);
  settings_lock_->setVisible(st != ControllerState::Disconnected);
  refreshSimFaults(st);

  const QString ready = readinessText();
  readiness_label_->setText(ready);
  const bool blocked = st == ControllerState::Armed ? !canStart()
                       : drivers::operating(st)     ? false
                                                    : !canArm();
  readiness_label_->setStyleSheet(theme::text_style(blocked ? theme::kWarning : theme::kOk, true));
  refreshDrives(s);
  refreshController(s);
  refreshSwing(s);

  const bool op = operating();
  commissioning_->setDrivesState(st == ControllerState::Disconnected, op);
  if (op != operating_) {
    operating_ = op;
    emit operatingChanged(op);
  }
}

void DriveConsole::refreshSimFaults(ControllerState st) {
  const DrivesConfig& shown =
      st == ControllerState::Disconnected ? base_ : adapter_->drivesConfig();
  for (QPushButton* b : sim_hoist_buttons_) b->setVisible(shown.hoists.has_value());
  bool anySim = false;
  for (int i = 0; i < shown.drive_count(); ++i) anySim = anySim || adapter_->simModel(i);
  sim_box_->setEnabled(anySim && st != ControllerState::Disconnected);
}

void DriveConsole::refreshDrives(const Snapshot& s) {
  const ControllerState st = s.state;
  const DrivesConfig& shown =
      st == ControllerState::Disconnected ? base_ : adapter_->drivesConfig();
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    DriveRow& r = rows_[i];
    const bool hoist = DrivesConfig::is_hoist(static_cast<int>(i));
    const bool exists = static_cast<int>(i) < shown.drive_count();
    r.box->setVisible(exists);
    if (!exists) continue;
    if (st == ControllerState::Disconnected || (hoist && s.hoists.size() <= i - 2)) {
      r.state->setText(tr("Not connected"));
      r.state->setStyleSheet(theme::text_style(theme::kMuted));
      const QString transport =
          hoist ? DriveSettingsForm::transportName(shown.drive(static_cast<int>(i)).transport)
                : settings_->transportText(i);
      r.detail->setText(tr("%1 drive").arg(transport));
      continue;
    }
    const DriveSnapshot& d = hoist ? s.hoists[i - 2] : s.drives[i];
    QString words = d.link_up ? drive_state_name(d.state) : tr("LINK DOWN");
    if (d.fault_code != 0) words = tr("Fault 0x%1").arg(d.fault_code, 4, 16, QLatin1Char('0'));
    r.state->setText(words);
    r.state->setStyleSheet(theme::text_style(d.link_up ? stateColor(d.state) : theme::kError));
    QStringList lines;
    // The status word and the fault in the operator's words (state_text and fault_text are the
    // drivers' English); before the first reply the drivers' own "no reply yet".
    const bool answered = d.state != drivers::cia402::State::Unknown || d.status_word != 0;
    // The word with its set bits by number (the same in every language; what each means under
    // the drive's profile is in docs/drives.md); before the first reply the drivers' own "no
    // reply yet".
    // A hoist's box is narrower: its word without the bits, its rope with its position.
    lines << (answered && !hoist
                  ? tr("status word %1, bits %2")
                        .arg(driver_text(drivers::Text::status(d.status_word)), statusBits(d))
              : answered
                  ? tr("status word %1").arg(driver_text(drivers::Text::status(d.status_word)))
                  : tr("status word %1").arg(fromStd(d.state_text)));
    if (d.fault_code != 0) lines << driver_text(drivers::Text::fault(d.fault_code));
    if (hoist) {
      lines << tr("rope %1 m; hoist at %2 m, commanded %3 m")
                   .arg(d.rope_length_m ? QString::number(*d.rope_length_m, 'f', 3)
                                        : QStringLiteral("—"))
                   .arg(d.actual_position_m, 0, 'f', 3)
                   .arg(d.commanded_position_m, 0, 'f', 3);
    } else {
      lines << tr("actual %1 m, commanded %2 m")
                   .arg(d.actual_position_m, 0, 'f', 4)
                   .arg(d.commanded_position_m, 0, 'f', 4);
    }
    // Against our own setpoints only: before arming there are none to be off from.
    const QString tracking = s.tracking_valid ? tr("%1 mm").arg(d.tracking_error_m * 1e3, 0, 'f', 1)
                                              : QStringLiteral("—");
    // A speed drive's reference beside its speed: the lead and the trim show as their difference.
    lines << (d.speed_reference_m_s ? tr("tracking error %1, speed %2 m/s (reference %3 m/s)")
                                          .arg(tracking)
                                          .arg(d.actual_velocity_m_s, 0, 'f', 3)
                                          .arg(*d.speed_reference_m_s, 0, 'f', 3)
                                    : tr("tracking error %1, speed %2 m/s")
                                          .arg(tracking)
                                          .arg(d.actual_velocity_m_s, 0, 'f', 3));
    if (d.missed_replies > 0) lines << tr("missed replies: %1").arg(d.missed_replies);
    r.detail->setText(lines.join(QLatin1Char('\n')));
  }
}

void DriveConsole::refreshController(const Snapshot& s) {
  const ControllerState st = s.state;
  QStringList c;
  c << tr("<b>%1</b>").arg(controller_state_name(st).toHtmlEscaped());
  if (adapter_->stopLatched()) {
    c << theme::coloured(tr("<b>%1 latched</b>: Fault reset to go on")
                             .arg(s.estop_latched ? tr("E-STOP") : tr("Stop")),
                         theme::kError);
  }
  if (st == ControllerState::Jogging || st == ControllerState::Decelerating) {
    c << tr("t = %1 s, jog command %2 %")
             .arg(s.plan_time_s, 0, 'f', 1)
             .arg(s.jog_command * 100, 0, 'f', 0);
  } else if (st == ControllerState::Running || st == ControllerState::Stopping) {
    c << tr("t = %1 / %2 s").arg(s.plan_time_s, 0, 'f', 1).arg(s.plan_duration_s, 0, 'f', 1);
  }
  if (st != ControllerState::Disconnected) {
    c << (s.tracking_valid ? tr("spacing error %1 mm (max %2)")
                                 .arg(s.spacing_error_m * 1e3, 0, 'f', 1)
                                 .arg(s.max_spacing_error_m * 1e3, 0, 'f', 1)
                           : tr("spacing error —"));
  }
  controller_label_->setText(c.join(QStringLiteral(" · ")));
  if (s.stop_reason != StopReason::None) {
    stop_label_->setText(
        tr("Stop reason: %1. %2").arg(stop_reason_name(s.stop_reason), driver_text(s.stop_text)));
    stop_label_->setStyleSheet(theme::text_style(theme::kError, true));
  } else {
    stop_label_->clear();
  }
  // The reserved room may clip a long line: the whole of it is one hover away.
  stop_label_->setToolTip(stop_label_->text());
  const QString late = lateCycleText();
  late_label_->setText(late);
  late_label_->setToolTip(late);
  late_label_->setStyleSheet(theme::text_style(theme::kWarning, true));
}

void DriveConsole::onSnapshot(const Snapshot& s) {
  snap_ = s;
  // A new move counts from zero again.
  if (s.late_cycles < late_seen_) late_logged_ = 0;
  late_seen_ = s.late_cycles;
  worst_lateness_ms_ = std::max(worst_lateness_ms_, s.cycle_lateness_ms);
  // Logged once the label shows it, then again at ten times as many.
  const bool many = s.late_cycles >= 5 && s.late_cycles * 100 >= s.cycles;
  if (many && s.late_cycles >= std::max<std::uint64_t>(1, late_logged_ * 10)) {
    late_logged_ = s.late_cycles;
    appendLog(tr("Warning: %1 controller cycles late so far in this move (latest %2 ms late). "
                 "Late cycles delay setpoints; a drive's watchdog stops it when they stay away "
                 "too long.")
                  .arg(s.late_cycles)
                  .arg(s.cycle_lateness_ms, 0, 'f', 1),
              true);
  }
  // The live part of the start check (the swing watched for a period, where the trolleys
  // stand) changes while the drives hold, without a state change: judged again a few times a
  // second while connected or armed. Cheap: the plan's own verdict is kept, no simulation runs.
  if ((s.state == ControllerState::Connected || s.state == ControllerState::Armed) &&
      (!live_recheck_.isValid() || live_recheck_.elapsed() >= kLiveRecheckMs)) {
    live_recheck_.start();
    recheck();  // refreshes too
    return;
  }
  refresh();
}

void DriveConsole::onSamples(const QVector<DriveSample>& batch) {
  for (const DriveSample& d : batch) {
    for (int i = 0; i < 2; ++i) {
      plot_->graph(2 * i)->addData(d.t_s, d.commanded_m[static_cast<std::size_t>(i)]);
      plot_->graph(2 * i + 1)->addData(d.t_s, d.actual_m[static_cast<std::size_t>(i)]);
    }
    plot_->graph(4)->addData(d.t_s, d.spacing_error_m * 1e3);
    speed_traces_->add(d);
    // About the swing's centre before the move (prepareRun; else the move's first reading): a
    // sensor's bias and the rope's inclination at rest drop out, a swing already there shows.
    const double th = d.theta_meas_deg[0];
    if (std::isfinite(th)) {
      if (!have_theta0_) {
        theta0_ = th;
        have_theta0_ = true;
      }
      plot_->graph(measuredSwingGraph())->addData(d.t_s, th - theta0_);
    }
  }
  // A jog has no end known beforehand: the time axis grows with it.
  if (!batch.isEmpty() && batch.back().t_s > plot_->xAxis->range().upper)
    plot_->xAxis->setRange(0, batch.back().t_s * 1.25);
  if (!replot_.isActive()) replot_.start();
}

namespace {

// The cycle's lateness warnings (warn_late in the controller), alone or joined.
bool late_warning(const drivers::Text& t) {
  namespace texts = drivers::texts;
  if (t.kind != drivers::Text::Kind::Pattern) return false;
  if (t.pattern == texts::kBoth.english)
    return std::any_of(t.args.begin(), t.args.end(), late_warning);
  return t.pattern == texts::kCycleLate.english || t.pattern == texts::kNoSetpointAck.english;
}

}  // namespace

void DriveConsole::onEvent(const Event& e) {
  // An event made without its structured text (make_event) shows its sentence as it came.
  const QString what = e.text.empty() ? fromStd(e.message) : driver_text(e.text);
  if (e.kind == EventKind::Warning && late_warning(e.text)) {
    late_warning_ = what;
    late_warning_at_ = QDateTime::currentDateTime();
  }
  const bool problem =
      e.kind == EventKind::Fault || e.kind == EventKind::Stop || e.kind == EventKind::Warning;
  // The drive an event is about leads the line, unless its sentence begins by naming it.
  const bool named = e.text.kind == drivers::Text::Kind::Pattern && !e.text.args.empty() &&
                     e.text.args.front().kind == drivers::Text::Kind::Drive &&
                     e.text.args.front().value == e.drive &&
                     std::string_view(e.text.pattern).substr(0, 3) == "{0}";
  // Named as the studio names drives everywhere, so a hoist's event is not "trolley 3".
  const QString who = e.drive >= 0 && !named
                          ? tr("%1: ").arg(driver_text(drivers::Text::drive(e.drive, {})))
                          : QString();
  appendLog(QStringLiteral("[%1] %2%3").arg(event_kind_name(e.kind), who, what), problem);
}

// The log follows new lines while it is scrolled to its end, and stays where the operator
// scrolled it otherwise. Kept here rather than left to QPlainTextEdit, which judges "at the
// end" before the new line is laid out: a log filled while hidden, or by a wrapped line, stopped
// following for good.
void DriveConsole::followLog() {
  QScrollBar* bar = log_->verticalScrollBar();
  // The operator's scrolling only (drag, wheel, page keys): while the log lays out new lines
  // the bar's value passes through other values of its own.
  connect(bar, &QScrollBar::actionTriggered, this,
          [this, bar] { log_follows_ = bar->sliderPosition() >= bar->maximum(); });
  connect(bar, &QScrollBar::rangeChanged, this, [this, bar](int, int max) {
    if (log_follows_) bar->setValue(max);
  });
}

void DriveConsole::appendLog(const QString& text, bool problem) {
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss.zzz"));
  const QString line = QStringLiteral("%1  %2%3")
                           .arg(stamp, problem ? QStringLiteral("! ") : QStringLiteral("  "), text);
  log_->appendPlainText(line);
  if (problem) last_problem_->setText(QStringLiteral("⚠ ") + line);
  emit logMessage(line);
}

QString DriveConsole::logText() const {
  return log_->toPlainText();
}

bool DriveConsole::saveLog(const QString& path, QString* error) const {
  try {
    write_text_atomically(path, (logText() + QLatin1Char('\n')).toStdString());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

void DriveConsole::saveLogDialog() {
  const QString stamp =
      QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd'T'HH-mm-ss"));
  const QString path = save_file_name(
      this, tr("Save event log"),
      QDir(adapter_->runLogDirectory()).filePath(QStringLiteral("events-%1.txt").arg(stamp)),
      tr("Text files (*.txt);;All files (*)"), nullptr, QStringLiteral("txt"));
  if (path.isEmpty()) return;
  QString error;
  if (saveLog(path, &error)) {
    appendLog(tr("Event log saved: %1").arg(QDir::toNativeSeparators(path)));
  } else {
    appendLog(tr("Event log not saved: %1").arg(error), true);
  }
}

void DriveConsole::connectDrives() {
  if (!canConnect()) {
    appendLog(
        tr("Connect refused: %1").arg(permission_text(adapter_->permission(Command::Connect).why)),
        true);
    return;
  }
  // The form's settings apply to a connect from Disconnected; a reconnect (after a link loss)
  // keeps the drives it has.
  QString error;
  if (adapter_->snapshot().state == ControllerState::Disconnected) {
    DrivesConfig cfg = drivesConfig();
    // A plant whose trolleys hang at another spacing than the case's: trolley 2 of the
    // built-in rig stands that much further out.
    if (plant_differs_->isChecked() && cfg.drives[1].transport == Transport::Sim)
      cfg.drives[1].sim.initial_position_m += plant_fields_[1]->value();
    try {
      adapter_->setSimPlant(simPlant());
    } catch (const std::exception& e) {
      appendLog(tr("Connect refused: the simulated plant: %1").arg(fromStd(e.what())), true);
      return;
    }
    if (!adapter_->setDrivesConfig(cfg, &error)) {
      appendLog(tr("Connect refused: %1").arg(error), true);
      return;
    }
  }
  worst_lateness_ms_ = 0;
  adapter_->connectDrives();
  refresh();
}

void DriveConsole::disconnectDrives() {
  adapter_->disconnectDrives();
}

void DriveConsole::arm() {
  QString why;
  if (!canArm(&why)) {
    appendLog(tr("Arm refused: %1.").arg(why), true);
    return;
  }
  adapter_->arm();
}

void DriveConsole::disarm() {
  adapter_->disarm();
}

void DriveConsole::startMove() {
  recheck();  // actual positions may have changed since the verdict was shown
  QString why;
  if (!canStart(&why)) {
    appendLog(tr("Start refused: %1.").arg(why), true);
    for (const Violation& v : violations_)
      appendLog(QStringLiteral("    ") + violation_text(v), true);
    return;
  }
  if (next_.purpose == MotionPurpose::Settle) {
    startSettle();
    return;
  }
  // The plan the verdict was made for, checked once: no second simulation before it goes.
  const PlanPrediction& p = verdict_->prediction;
  const bool own = p.ok() || !next_.isCase() || predicted_t_.isEmpty();
  prepareRun(verdict_->plan, own ? p.t_s : predicted_t_, own ? p.theta1_deg : predicted_theta_);
  running_next_ = !next_.isCase();
  if (next_.purpose == MotionPurpose::Calibration) calibrate_->planStarted();
  noteRunStarted(next_motion_title(next_), verdict_->result);
  run_config_ = next_.config;
  adapter_->startChecked(*verdict_->checked);
}

void DriveConsole::prepareRun(const MotionPlan& plan, const QVector<double>& t_s,
                              const QVector<double>& theta1_deg) {
  for (int g = 0; g < plot_->graphCount(); ++g) plot_->graph(g)->data()->clear();
  speed_traces_->clear();
  plot_->graph(predictedSwingGraph())->setData(t_s, theta1_deg);
  // The centre of the readings of the last swing period: the rope's rest angle as the sensor
  // sees it (the load swings about it), so a swing the load already has is drawn as such.
  const LiveState live = live_state(adapter_->snapshot());
  const auto& window = live.swing[0];
  have_theta0_ = window.has_value();
  if (window) theta0_ = 0.5 * (window->min_deg + window->max_deg);
  plot_->xAxis->setRange(0, std::max(1.0, plan.duration_s()));
  swing_rect_->axis(QCPAxis::atLeft)->rescale(true);
  plot_->replot();
  appendLog(tr("Start: %1 — %2").arg(next_motion_title(next_), planSummary(plan)));
  target_->noteRunStart(plan.start_m);
}

void DriveConsole::setPredictedSwing(const QVector<double>& t_s,
                                     const QVector<double>& theta1_deg) {
  predicted_t_ = t_s;
  predicted_theta_ = theta1_deg;
}

QWidget* DriveConsole::buildSimPlant() {
  plant_box_ = group(QT_TR_NOOP("Simulated plant (applied at the next connect)"));
  plant_box_->setObjectName(QStringLiteral("simPlantBox"));
  auto* grid = new QGridLayout(plant_box_);
  plant_differs_ = named<QCheckBox>(this, QStringLiteral("plantDiffersCheck"));
  remember(plant_differs_, QT_TR_NOOP("Plant differs from the case"), Kind::Text);
  tip(plant_differs_,
      QT_TR_NOOP("The built-in simulated crane as it really is, unlike the case (as "
                 "dualcrane-drivesim's --set, --swing-damping, --sensor-noise-deg and "
                 "--sensor-bias-deg): what a calibration should find"));
  grid->addWidget(plant_differs_, 0, 0, 1, 2);
  struct Range {
    double lo, hi, step;
    int decimals;
  };
  const Range ranges[5] = {{0.5, 100.0, 0.1, 3},
                           {-5.0, 5.0, 0.05, 3},
                           {0.0, kMaxSwingDamping, 0.005, 3},
                           {0.0, kMaxSensorNoiseDeg, 0.01, 3},
                           {-kMaxSensorBiasDeg, kMaxSensorBiasDeg, 0.1, 3}};
  for (std::size_t k = 0; k < 5; ++k) {
    auto* sb = named<QDoubleSpinBox>(this, QStringLiteral("plantField%1").arg(k));
    sb->setRange(ranges[k].lo, ranges[k].hi);
    sb->setSingleStep(ranges[k].step);
    sb->setDecimals(ranges[k].decimals);
    sb->setValue(k == 0 ? CraneParams{}.rope_length : 0.0);
    plant_fields_[k] = sb;
    grid->addWidget(label(kPlantLabels[k]), static_cast<int>(k) + 1, 0);
    grid->addWidget(sb, static_cast<int>(k) + 1, 1);
  }
  auto enable = [this] {
    for (QDoubleSpinBox* sb : plant_fields_) sb->setEnabled(plant_differs_->isChecked());
  };
  connect(plant_differs_, &QCheckBox::toggled, this, enable);
  enable();
  return plant_box_;
}

SimPlant DriveConsole::simPlant() const {
  SimPlant p;
  if (config_) p.crane = config_->crane;
  if (plant_differs_->isChecked()) {
    p.crane.rope_length = plant_fields_[0]->value();
    p.options.swing_damping = plant_fields_[2]->value();
    p.sensor_noise_deg = plant_fields_[3]->value();
    p.sensor_bias_deg = plant_fields_[4]->value();
  }
  return p;
}

void DriveConsole::jog(double command) {
  jogRunStarts(command != 0.0);
  adapter_->jog(command);
}

void DriveConsole::jogHoists(double crane1, double crane2) {
  jogRunStarts(crane1 != 0.0 || crane2 != 0.0);
  adapter_->jogHoists({crane1, crane2});
}

void DriveConsole::jogRunStarts(bool moves) {
  // A jog from Armed is a new run: the live plot starts over, without a prediction.
  if (moves && adapter_->snapshot().state == ControllerState::Armed &&
      adapter_->permission(Command::Jog).ok) {
    for (int g = 0; g < plot_->graphCount(); ++g) plot_->graph(g)->data()->clear();
    speed_traces_->clear();
    have_theta0_ = false;
    // A settle or a test move planned before the jog starts elsewhere than the trolleys will
    // stand: the case's move is next again.
    if (next_.plan) {
      if (next_.purpose == MotionPurpose::Calibration) calibrate_->planDropped();
      next_ = NextMotion{};
      preview_pending_ = false;
    }
    plot_->xAxis->setRange(0, 10);
    plot_->replot(QCustomPlot::rpQueuedReplot);
    target_->noteRunStart(trolleys_stand(
        *adapter_, adapter_->drivesConfig(),
        config_ ? config_->crane.trolley_spacing : base_.drives[1].sim.initial_position_m));
  }
}

void DriveConsole::stop() {
  adapter_->stop();
}

void DriveConsole::emergencyStop() {
  adapter_->emergencyStop();
  refresh();
}

void DriveConsole::faultReset() {
  adapter_->faultReset();
}

void DriveConsole::confirmFaultReset() {
  // Clearing a latched stop is the step back towards motion: asked, never by accident. The
  // question is no modal dialog; the E-STOP stays live meanwhile.
  if (adapter_->stopLatched()) {
    const Snapshot& s = adapter_->snapshot();
    const QString what = s.stop_reason != StopReason::None ? stop_reason_name(s.stop_reason)
                         : s.estop_latched                 ? stop_reason_name(StopReason::EStop)
                                                           : tr("stop");
    const auto answer =
        ask_question(this, tr("Fault reset"),
                     tr("Clear the latched stop (%1) of both drives? Arming is possible again "
                        "afterwards: make sure the cause is gone and nobody is under the load.")
                         .arg(what),
                     QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
    if (answer != QMessageBox::Yes) return;
  }
  faultReset();
}

void DriveConsole::injectFault(int drive) {
  adapter_->injectFault(drive, static_cast<std::uint16_t>(fault_code_->value()));
}

void DriveConsole::dropLink(int drive) {
  adapter_->dropLink(drive);
}

void DriveConsole::stall(int drive) {
  adapter_->stall(drive);
}

}  // namespace dualcrane
