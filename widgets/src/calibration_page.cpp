// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/calibration_page.hpp"

#include <qcustomplot.h>

#include <QBuffer>
#include <QEvent>
#include <QFileInfo>
#include <QGridLayout>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <sstream>

#include "data_export.hpp"
#include "display_names.hpp"
#include "drive_names.hpp"
#include "dualcrane/drivers/calibration.hpp"
#include "dualcrane/files.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/widgets/background_job.hpp"
#include "dualcrane/widgets/calibration_verification.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/driver_text.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/soft_modal.hpp"
#include "run_series.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

using namespace drivers;

namespace {

// The smallest predicted residual swing a test move is chosen for [deg], as the CLI's default.
constexpr double kMinSwingDeg = 1.0;

// The core's cautions and recommendation in the studio's words, from their figures.
QString cautionText(const SwingWarning& w) {
  switch (w.kind) {
    case SwingCaution::SkippedRows:
      return CalibrationPage::tr("%n row(s) without an angle reading skipped", nullptr,
                                 static_cast<int>(w.value));
    case SwingCaution::UnmodelledMotion:
      return CalibrationPage::tr(
                 "the fit leaves %1 times the sensor noise: another motion is mixed into the "
                 "swing")
          .arg(shown_number(w.value));
    case SwingCaution::PeriodsDisagree:
      return CalibrationPage::tr(
                 "the fitted and the zero-crossing periods differ by %1 %: the swing is not one "
                 "damped oscillation (two modes, sensor spikes, a disturbance or the move inside "
                 "the window)")
          .arg(shown_number(w.value));
    case SwingCaution::TrolleysMoveInside:
      return CalibrationPage::tr(
                 "the trolleys move inside the window (t = %1): the swing is not free there and "
                 "its period is biased")
          .arg(shown_number(w.value, QStringLiteral("s")));
  }
  return {};
}

// One drive's identified lag, and what to set in the drives file when it says otherwise.
QString lagLine(const drivers::DriveLagFinding& d, std::size_t i) {
  const QString name = QString::fromStdString(d.name).toHtmlEscaped();
  if (!d.fit) {
    return CalibrationPage::tr(
               "<b>%1</b>: lag not identified (the run log has no reference "
               "columns)")
        .arg(name);
  }
  if (!d.fit->excited) {
    return theme::coloured(
        CalibrationPage::tr("%1: the test move did not excite the lag enough to identify it")
            .arg(QString::fromStdString(d.name))
            .toHtmlEscaped(),
        theme::kWarning);
  }
  QString line = CalibrationPage::tr(
                     "<b>%1</b>: speed lag %2 ms, dead time %3 ms (fit RMS %4 %); "
                     "the drives file says %5 and %6 ms")
                     .arg(name, shown_number(d.lag_ms(), 3), shown_number(d.dead_ms(), 3),
                          shown_number(100 * d.fit->fit_rms, 2), shown_number(d.file_lag_ms),
                          shown_number(d.file_dead_ms));
  if (d.differs) {
    line += QStringLiteral("<br>") +
            theme::coloured(CalibrationPage::tr("set drives[%1].speed.speed_lag_ms = %2 and "
                                                "dead_time_ms = %3 in the drives file")
                                .arg(i)
                                .arg(std::round(d.lag_ms()))
                                .arg(std::round(d.dead_ms())),
                            theme::kWarning);
  }
  return line;
}

QString recommendationText(const ShaperRanking& r) {
  if (!r.recommended) return CalibrationPage::tr("No shaper could be evaluated on this plant.");
  const RankedShaper* pick = nullptr;
  for (const RankedShaper& s : r.shapers) {
    if (s.type == *r.recommended) pick = &s;
  }
  const QString name = shaper_display_name(*r.recommended);
  const QString worst = shown_number(pick ? pick->worst_residual_deg : NAN) + QStringLiteral("°");
  const QString bound = shown_number(r.threshold_deg) + QStringLiteral("°");
  if (r.within_threshold) {
    return CalibrationPage::tr(
               "%1: the shortest delay (%2) whose worst-case residual (%3) is within %4.")
        .arg(name, shown_number(pick ? pick->delay_s : NAN, QStringLiteral("s"), 4), worst, bound);
  }
  return CalibrationPage::tr(
             "No shaper keeps the worst case within %1; %2 leaves the least (%3): measure "
             "longer to narrow the period, or slow the move.")
      .arg(bound, name, worst);
}

}  // namespace

namespace {

QString csv_number(double v) {
  return QString::number(v, 'g', 10);
}

}  // namespace

CalibrationPage::CalibrationPage(DriveAdapter* adapter, QWidget* parent)
    : QWidget(parent), adapter_(adapter), jobs_(new BackgroundJob(this)) {
  run_ = named<QPushButton>(this, QStringLiteral("calibrateRunButton"));
  run_->setFocusPolicy(Qt::TabFocus);
  apply_ = named<QPushButton>(this, QStringLiteral("calibrateApplyButton"));
  csv_ = named<QPushButton>(this, QStringLiteral("calibrateCsvButton"));
  report_ = named<QPushButton>(this, QStringLiteral("calibrateReportButton"));
  record_ = named<QPushButton>(this, QStringLiteral("calibrateRecordButton"));
  status_label_ = wrapped_label(this, QStringLiteral("calibrateStatus"));
  result_label_ = wrapped_label(this, QStringLiteral("calibrateResult"));
  result_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  apply_label_ = wrapped_label(this, QStringLiteral("calibrateApplyStatus"));
  verify_ = new CalibrationVerification(adapter_, this);
  table_ = new QTableWidget(0, 4, this);
  table_->setObjectName(QStringLiteral("calibrateShaperTable"));
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  plot_ = named<QCustomPlot>(this, QStringLiteral("calibratePlot"));
  plot_->setMinimumHeight(140);
  QCPGraph* predicted = plot_->addGraph();
  predicted->setPen(QPen(theme::kReference, 1.5, theme::kPredictionStyle));
  QCPGraph* measured = plot_->addGraph();
  measured->setPen(QPen(theme::kTrolley1, 1.5, theme::kMeasuredStyle));
  QCPGraph* fitted = plot_->addGraph();
  fitted->setPen(QPen(theme::kMarker, 2, Qt::DashDotLine));
  plot_->legend->setVisible(true);
  QFont lf = font();
  lf.setPointSizeF(lf.pointSizeF() * 0.85);
  plot_->legend->setFont(lf);
  plot_->legend->setBrush(theme::kLegendBack);
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

  // Narrow: it shares the console's right column with the live plot on a 1280 px screen.
  auto* buttons = new QGridLayout;
  buttons->addWidget(run_, 0, 0);
  buttons->addWidget(apply_, 0, 1);
  buttons->addWidget(csv_, 1, 0);
  buttons->addWidget(report_, 1, 1);
  buttons->addWidget(record_, 2, 0, 1, 2);
  for (QLabel* l : {status_label_, result_label_, apply_label_})
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  table_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);
  plot_->setMinimumWidth(200);
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(4, 4, 4, 4);
  lay->addLayout(buttons);
  lay->addWidget(status_label_);
  lay->addWidget(apply_label_);
  lay->addWidget(verify_);
  lay->addWidget(plot_, 3);
  lay->addWidget(result_label_);
  lay->addWidget(table_, 2);

  connect(run_, &QPushButton::clicked, this, &CalibrationPage::runTestMove);
  connect(apply_, &QPushButton::clicked, this, &CalibrationPage::apply);
  connect(csv_, &QPushButton::clicked, this, &CalibrationPage::exportCsvDialog);
  connect(report_, &QPushButton::clicked, this, &CalibrationPage::exportReportDialog);
  connect(record_, &QPushButton::clicked, this, &CalibrationPage::exportRecordDialog);
  connect(adapter_, &DriveAdapter::samples, this, &CalibrationPage::onSamples);
  connect(adapter_, &DriveAdapter::stateChanged, this, &CalibrationPage::refresh);
  connect(verify_, &CalibrationVerification::planned, this, &CalibrationPage::planned);
  connect(verify_, &CalibrationVerification::logLine, this, &CalibrationPage::logLine);
  connect(verify_, &CalibrationVerification::settleRequested, this,
          &CalibrationPage::settleRequested);
  connect(adapter_, &DriveAdapter::moveFinished, this, [this](const RunSummary& s) {
    const QString why = s.stop_reason == StopReason::None
                            ? driver_text(s.stop_text)
                            : QStringLiteral("%1: %2").arg(stop_reason_name(s.stop_reason),
                                                           driver_text(s.stop_text));
    verify_->runFinished(s, why);
    onMoveFinished(s.completed, why, QString::fromStdString(s.log_path));
  });
  retranslate();
}

// The lane, a child, waits for a computation still running; it touches only its copies.
CalibrationPage::~CalibrationPage() = default;

void CalibrationPage::setCase(const Config& c) {
  case_ = c;
  refresh();
}

bool CalibrationPage::busy() const {
  return phase_ != Phase::Idle || verify_->busy();
}

QString CalibrationPage::plannedTitle() const {
  return verify_->isPlanned() ? verify_->moveTitle() : QString();
}

std::optional<Config> CalibrationPage::plannedConfig() const {
  return verify_->isPlanned() ? std::optional<Config>(verify_->moveConfig()) : std::nullopt;
}

void CalibrationPage::setCaseReadiness(const QStringList& reasons) {
  case_reasons_ = reasons;
  refresh();
}

bool CalibrationPage::canRun(QString* whyNot) const {
  QStringList why;
  // A planned test move not yet started may be planned again (from where the trolleys stand).
  if (busy() && phase_ != Phase::Planned) why << tr("a calibration is in progress");
  const Permission p = adapter_->permission(Command::Start);
  if (!p.ok) why << tr("the drives must be armed (%1)").arg(permission_text(p.why));
  if (!case_) why << tr("no valid case yet");
  why << case_reasons_;
  const DrivesConfig& d = adapter_->drivesConfig();
  if (!d.drives[0].sensor) {
    why << tr(
        "trolley 1 has no swing sensor configured, so the swing cannot be measured (the "
        "built-in simulated drives and the shipped drivesim files have one)");
  }
  if (whyNot) *whyNot = why.join(QStringLiteral("; "));
  return why.isEmpty();
}

bool CalibrationPage::canApply(QString* whyNot) const {
  QStringList why;
  if (busy()) why << tr("a calibration is in progress");
  if (!result_) {
    why << tr("no calibration result yet");
  } else if (!result_->ranking.recommended) {
    why << tr("no shaper could be evaluated on the identified plant");
  }
  switch (adapter_->snapshot().state) {
    case ControllerState::Arming:
    case ControllerState::Armed:
    case ControllerState::Running:
    case ControllerState::Stopping:
    case ControllerState::Jogging:
    case ControllerState::Decelerating:
      why << tr("the case is locked while the drives are armed or moving: disarm first");
      break;
    default:
      break;
  }
  if (whyNot) *whyNot = why.join(QStringLiteral("; "));
  return why.isEmpty();
}

void CalibrationPage::showApplied(const QString& changes) {
  applied_ = tr("Applied to the case: %1.").arg(changes);
  refresh();
}

QString CalibrationPage::statusText() const {
  return status_;
}

void CalibrationPage::refresh() {
  QString why;
  const bool ok = canRun(&why);
  run_->setEnabled(ok);
  run_->setToolTip(ok ? tr("Plans an unshaped test move as the next motion (Start in the Move "
                           "panel runs it), then the free swing recorded and identified")
                      : tr("Locked: %1").arg(why));
  QString applyWhy;
  const bool applicable = canApply(&applyWhy);
  apply_->setEnabled(applicable);
  apply_->setToolTip(applicable ? tr("Set the case's crane and design to the identified one: rope "
                                     "length, swing damping and the recommended shaper")
                                : tr("Locked: %1").arg(applyWhy));
  // The reason in sight, not only in a tooltip, once there is something to apply.
  const bool showWhy = result_ && !applicable;
  apply_label_->setText(showWhy ? tr("Apply is locked: %1.").arg(applyWhy) : applied_);
  apply_label_->setVisible(!apply_label_->text().isEmpty());
  apply_label_->setStyleSheet(theme::text_style(showWhy ? theme::kWarning : theme::kOk));
  csv_->setEnabled(result_.has_value());
  report_->setEnabled(result_.has_value());
  record_->setEnabled(result_.has_value() && record_source_ != nullptr);
  QString text = status_;
  if (text.isEmpty()) {
    text = ok ? tr("Ready: the test move can run.") : tr("Not ready to calibrate: %1").arg(why);
  }
  status_label_->setText(text);
  status_label_->setStyleSheet(theme::text_style(
      status_problem_ || (!ok && status_.isEmpty()) ? theme::kWarning : theme::kOk));
}

void CalibrationPage::fail(const QString& why) {
  phase_ = Phase::Idle;
  status_ = why;
  status_problem_ = true;
  emit logLine(tr("Calibration: %1").arg(why), true);
  refresh();
  emit finished(false);
}

struct CalibrationPage::TestMoveChoice {
  QString error;  // none could be chosen: why
  MoveSpec move;
  MotionPlan plan;
  double record_s = 0;
  QVector<double> t, th;  // the predicted swing [s, deg from rest]
  bool reached = true;    // the move is predicted to leave kMinSwingDeg
};

void CalibrationPage::runTestMove() {
  QString why;
  if (!canRun(&why)) {
    fail(tr("not started: %1").arg(why));
    return;
  }
  clearForChoosing();
  const Snapshot& s = adapter_->snapshot();
  const std::array<double, 2> x{s.drives[0].actual_position_m, s.drives[1].actual_position_m};
  // Up to sixty simulations for the distance and one recorded for the prediction: not on the
  // GUI thread. A newer job (another calibration) drops this one's result.
  jobs_->submit([x, c = *case_, d = adapter_->drivesConfig()](
                    const BackgroundJob::Context&) { return chooseTestMove(c, d, x); },
                [this](const TestMoveChoice& m) {
                  if (phase_ == Phase::Choosing) takeTestMove(m);
                });
}

void CalibrationPage::clearForChoosing() {
  phase_ = Phase::Choosing;
  result_.reset();
  applied_.clear();
  verify_->clear();
  status_ = tr("Choosing the test move…");
  status_problem_ = false;
  for (int g = 0; g < plot_->graphCount(); ++g) plot_->graph(g)->data()->clear();
  table_->setRowCount(0);
  result_label_->clear();
  refresh();
}

// The test distance, its plan and its predicted swing (the case's crane, unshaped).
CalibrationPage::TestMoveChoice CalibrationPage::chooseTestMove(const Config& c,
                                                                const DrivesConfig& d,
                                                                const std::array<double, 2>& x) {
  TestMoveChoice m;
  try {
    const TestDistance td = choose_test_distance(c, d, x, kMinSwingDeg, "calibration");
    m.reached = td.reaches_min_swing;
    m.move = test_move(d, td.distance_m);
    m.record_s = calibration_record_s(c.crane);
    m.plan = calibration_plan(m.move, x, c.crane, m.record_s);
    Config e = c;
    e.move = m.move;
    e.shaper.type = ShaperType::Unshaped;
    e.design.reset();
    const CaseResult r = run_case(e);
    const double eq = r.sim.equilibrium.theta1;
    m.t = run_times(r.sim);
    m.th = run_column(r.sim, [eq](const SimSample& k) { return (k.theta1 - eq) * kDegPerRad; });
  } catch (const std::exception& ex) {
    m.error = QString::fromStdString(ex.what());
  }
  return m;
}

void CalibrationPage::takeTestMove(const TestMoveChoice& m) {
  if (!m.error.isEmpty()) {
    fail(tr("no test move: %1").arg(m.error));
    return;
  }
  if (!adapter_->permission(Command::Start).ok) {
    fail(tr("not started: the drives are no longer armed"));
    return;
  }
  move_ = m.move;
  record_s_ = m.record_s;
  have_theta0_ = false;
  phase_ = Phase::Planned;
  status_ = tr("Test move planned: unshaped trapezoid, %1 m at %2 m/s, %3 m/s²; then %4 s "
               "of free swing recorded. Review it in the Move panel and press Start.")
                .arg(shown_number(m.move.distance, 4), shown_number(m.move.max_velocity),
                     shown_number(m.move.max_acceleration), shown_number(m.record_s));
  if (!m.reached) {
    status_ +=
        QLatin1Char(' ') + tr("(no test move within the travel is predicted to leave %1°; the "
                              "identification may refuse)")
                               .arg(shown_number(kMinSwingDeg));
  }
  plot_->graph(0)->setData(m.t, m.th);
  plot_->xAxis->setRange(0, m.plan.duration_s());
  plot_->yAxis->rescale();
  plot_->replot(QCustomPlot::rpQueuedReplot);
  emit logLine(tr("Calibration: %1").arg(status_), false);
  refresh();
  emit planned(m.plan, m.t, m.th);
}

void CalibrationPage::planStarted() {
  verify_->planStarted();
  if (phase_ != Phase::Planned) return;
  phase_ = Phase::Moving;
  status_ = tr("Test move running: %1 m, then %2 s of free swing recorded…")
                .arg(shown_number(move_.distance, 4), shown_number(record_s_));
  emit logLine(tr("Calibration: %1").arg(status_), false);
  refresh();
}

void CalibrationPage::planDropped() {
  verify_->planDropped();
  if (phase_ != Phase::Planned) return;
  phase_ = Phase::Idle;
  status_ = tr("The test move was not run: another motion was chosen.");
  status_problem_ = true;
  refresh();
}

void CalibrationPage::onSamples(const QVector<DriveSample>& batch) {
  if (phase_ != Phase::Moving) return;
  for (const DriveSample& d : batch) {
    const double th = d.theta_meas_deg[0];
    if (!std::isfinite(th)) continue;
    if (!have_theta0_) {
      theta0_ = th;
      have_theta0_ = true;
    }
    plot_->graph(1)->addData(d.t_s, th - theta0_);
  }
  plot_->yAxis->rescale();
  plot_->yAxis->scaleRange(1.1);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void CalibrationPage::onMoveFinished(bool completed, const QString& why, const QString& log) {
  if (phase_ != Phase::Moving) return;
  if (!completed) {
    fail(tr("the test move did not complete (%1): nothing identified").arg(why));
    return;
  }
  if (log.isEmpty()) {
    fail(tr("the test move wrote no run log: nothing to identify"));
    return;
  }
  phase_ = Phase::Identifying;
  status_ = tr("Identifying the swing and ranking the shapers…");
  refresh();
  CalibrationResult base;
  base.config = *case_;
  base.move = move_;
  base.record_s = record_s_;
  base.log_path = log;
  base.drives = adapter_->drivesConfig();
  jobs_->submit([base](const BackgroundJob::Context&) { return identify(base); },
                [this](const Identified& r) {
                  if (phase_ != Phase::Identifying) return;
                  if (!r.error.isEmpty()) {
                    fail(tr("nothing identified: %1").arg(r.error));
                    return;
                  }
                  phase_ = Phase::Idle;
                  result_ = r.result;
                  applied_changes_.clear();
                  status_problem_ = false;
                  showResult();
                  emit finished(true);
                });
}

// The swing identified in the run log and the shapers ranked on the plant that explains it.
CalibrationPage::Identified CalibrationPage::identify(const CalibrationResult& base) {
  Identified out{base, {}};
  CalibrationResult& r = out.result;
  try {
    const RunRecord rec = read_run_record(base.log_path.toStdString(), "log");
    if (!rec.has_theta1()) {
      throw InputError("log", "the run log has no sensor column: trolley 1 has no swing sensor");
    }
    r.id = identify_swing(rec, IdentifyOptions{}, "log");
    r.plant = base.config.crane;
    r.plant.rope_length = rope_length_for_period(base.config.crane, r.id.natural_period_s);
    r.lags = drivers::identify_drive_lags(rec, base.drives);
    ShaperRankOptions ro;
    ro.drive_lag = drivers::ranking_lags(r.lags, base.drives);
    r.ranking = rank_shapers(base.config, r.plant, r.id.period_uncertainty_s, ro);
    for (std::size_t i = 0; i < rec.rows(); ++i) {
      r.t_s.append(rec.t_s[i]);
      r.theta1_deg.append(rec.theta1_deg[i]);
    }
  } catch (const std::exception& ex) {
    out.error = QString::fromStdString(ex.what());
  }
  return out;
}

void CalibrationPage::showResult() {
  const CalibrationResult& r = *result_;
  const SwingIdentification& id = r.id;
  status_ =
      r.ranking.recommended && r.ranking.within_threshold
          ? tr("Identified. Recommended: %1.").arg(shaper_display_name(*r.ranking.recommended))
          : tr("Identified; no shaper meets the threshold.");
  // The record over the fit, from the free swing's start.
  QCPGraph* rec = plot_->graph(1);
  rec->data()->clear();
  QVector<double> ft, fy;
  for (qsizetype i = 0; i < r.t_s.size(); ++i) {
    if (!std::isfinite(r.theta1_deg[i])) continue;
    rec->addData(r.t_s[i], r.theta1_deg[i] - id.offset_deg);
    if (r.t_s[i] >= id.window_start_s && r.t_s[i] <= id.window_end_s) {
      ft.append(r.t_s[i]);
      fy.append(id.fitted(r.t_s[i]) - id.offset_deg);
    }
  }
  plot_->graph(2)->setData(ft, fy);
  // The prediction stays: against the record it shows how far the case's model is off.
  plot_->rescaleAxes();
  plot_->yAxis->scaleRange(1.1);
  plot_->replot();

  QStringList lines;
  lines << tr("<b>Period</b> %1 ± %2 s (natural %3 s; the case's model: %4 s)")
               .arg(shown_number(id.period_s, 5), shown_number(id.period_uncertainty_s, 2),
                    shown_number(id.natural_period_s, 5),
                    shown_number(compute_periods(r.config.crane).linearized_s, 5));
  lines << tr("<b>Damping</b> ζ = %1 ± %2")
               .arg(shown_number(id.damping, 3), shown_number(id.damping_uncertainty, 2));
  lines << tr("<b>Rope length</b> %1 m explains it (the case: %2 m)")
               .arg(shown_number(r.plant.rope_length, 5),
                    shown_number(r.config.crane.rope_length, 4));
  lines << tr("Amplitude %1°, fit RMS %2°, %3 readings from %4 s to %5 s")
               .arg(shown_number(id.amplitude_deg), shown_number(id.fit_rms_deg, 2))
               .arg(id.samples)
               .arg(shown_number(id.window_start_s), shown_number(id.window_end_s));
  for (const SwingWarning& w : id.cautions)
    lines << theme::coloured(cautionText(w).toHtmlEscaped(), theme::kWarning);
  for (std::size_t i = 0; i < r.lags.size(); ++i) {
    if (r.lags[i].speed_drive) lines << lagLine(r.lags[i], i);
  }
  lines << recommendationText(r.ranking).toHtmlEscaped();
  result_label_->setText(lines.join(QStringLiteral("<br>")));

  table_->setRowCount(static_cast<int>(r.ranking.shapers.size()));
  int row = 0;
  for (const RankedShaper& s : r.ranking.shapers) {
    const bool best = r.ranking.recommended && *r.ranking.recommended == s.type;
    QString name = shaper_display_name(s.type);
    if (best) name = tr("%1 ✔ recommended").arg(name);
    QStringList cells{name};
    if (s.ok) {
      cells << shown_number(s.residual_deg) + QStringLiteral("°")
            << shown_number(s.worst_residual_deg) + QStringLiteral("°")
            << shown_number(s.delay_s, QStringLiteral("s"));
    } else {
      cells << QString::fromStdString(s.error) << QString() << QString();
    }
    for (int col = 0; col < 4; ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (best) {
        item->setForeground(theme::kOk);
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
      }
      table_->setItem(row, col, item);
    }
    ++row;
  }
  emit logLine(
      tr("Calibration: %1 Rope length %2 m explains the period %3 s.")
          .arg(status_, shown_number(r.plant.rope_length, 5), shown_number(id.natural_period_s, 5)),
      false);
  refresh();
}

void CalibrationPage::apply() {
  QString why;
  if (!canApply(&why)) {
    emit logLine(tr("Calibration not applied: %1.").arg(why), true);
    refresh();
    return;
  }
  emit applyRequested(result_->plant, result_->id.damping, *result_->ranking.recommended);
}

void CalibrationPage::retranslate() {
  run_->setText(tr("Plan test move"));
  apply_->setText(tr("Apply to the case"));
  csv_->setText(tr("Export CSV…"));
  report_->setText(tr("Export report…"));
  record_->setText(tr("Save commissioning record…"));
  record_->setToolTip(
      tr("The dated record of this calibration (JSON, and a PDF beside it): who "
         "and what, the test move, the fit, the shaper table, the recommendation "
         "and what Apply changed"));
  table_->setHorizontalHeaderLabels(
      {tr("Shaper"), tr("Residual"), tr("Worst over ± period"), tr("Delay")});
  plot_->graph(0)->setName(tr("θ1 predicted by the case's model"));
  plot_->graph(1)->setName(tr("θ1 measured"));
  plot_->graph(2)->setName(tr("θ1 fitted (free swing)"));
  plot_->xAxis->setLabel(tr("time into the test move [s]"));
  plot_->yAxis->setLabel(tr("θ1 swing [deg]"));
  plot_->replot(QCustomPlot::rpQueuedReplot);
  if (result_) {
    showResult();
  } else {
    refresh();
  }
}

void CalibrationPage::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

bool CalibrationPage::exportCsv(const QString& path, QString* error) const {
  if (!result_) {
    if (error) *error = tr("There is no calibration result to export yet.");
    return false;
  }
  const CalibrationResult& r = *result_;
  const SwingIdentification& id = r.id;
  QString out;
  auto row = [&out](const QString& key, const QString& value) {
    out += key + QLatin1Char(',') + value + QLatin1Char('\n');
  };
  out += QStringLiteral("section,key,value\n");
  auto kv = [&row](const char* section, const char* key, double v) {
    row(QLatin1String(section) + QLatin1Char(',') + QLatin1String(key), csv_number(v));
  };
  for (const ParamInfo& info : crane_param_table())
    kv("case", ("crane." + info.key).c_str(), get_param(r.config.crane, info.key));
  kv("case", "linearized_period_s", compute_periods(r.config.crane).linearized_s);
  kv("test_move", "distance_m", r.move.distance);
  kv("test_move", "max_velocity_m_s", r.move.max_velocity);
  kv("test_move", "max_acceleration_m_s2", r.move.max_acceleration);
  kv("test_move", "record_s", r.record_s);
  kv("identified", "period_s", id.period_s);
  kv("identified", "period_uncertainty_s", id.period_uncertainty_s);
  kv("identified", "natural_period_s", id.natural_period_s);
  kv("identified", "damping", id.damping);
  kv("identified", "damping_uncertainty", id.damping_uncertainty);
  kv("identified", "amplitude_deg", id.amplitude_deg);
  kv("identified", "offset_deg", id.offset_deg);
  kv("identified", "fit_rms_deg", id.fit_rms_deg);
  kv("identified", "window_start_s", id.window_start_s);
  kv("identified", "window_end_s", id.window_end_s);
  kv("identified", "rope_length_m", r.plant.rope_length);
  out += QStringLiteral("\nshaper,ok,residual_deg,worst_residual_deg,delay_s,recommended\n");
  for (const RankedShaper& s : r.ranking.shapers) {
    const bool best = r.ranking.recommended && *r.ranking.recommended == s.type;
    out += QString::fromLatin1(to_string(s.type)) + QLatin1Char(',') +
           (s.ok ? QStringLiteral("1,") + csv_number(s.residual_deg) + QLatin1Char(',') +
                       csv_number(s.worst_residual_deg) + QLatin1Char(',') + csv_number(s.delay_s)
                 : QStringLiteral("0,,,")) +
           QLatin1Char(',') + (best ? QStringLiteral("1") : QStringLiteral("0")) +
           QLatin1Char('\n');
  }
  try {
    check_output_file(path.toStdString(),
                      OutputFile{"calibration CSV", {r.log_path.toStdString()}});
    write_text_atomically(path, out.toStdString());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

bool CalibrationPage::exportReport(const QString& path, QString* error) const {
  if (!result_) {
    if (error) *error = tr("There is no calibration result to export yet.");
    return false;
  }
  const CalibrationResult& r = *result_;
  const bool pdf = QFileInfo(path).suffix().compare(QLatin1String("pdf"), Qt::CaseInsensitive) == 0;
  try {
    check_output_file(path.toStdString(), OutputFile{"report", {r.log_path.toStdString()}});
    write_text_atomically(path, renderReport(pdf).toStdString());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

// The report's page as a PDF document or a PNG image, A4 at 150 dpi.
QByteArray CalibrationPage::renderReport(bool pdf) const {
  const int w = 1240, h = 1754;
  QByteArray bytes;
  QBuffer buf(&bytes);
  buf.open(QIODevice::WriteOnly);
  if (pdf) {
    QPdfWriter writer(&buf);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setResolution(150);
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    QPainter p(&writer);
    paintReport(p, w, h);
    p.end();
  } else {
    QImage img(w, h, QImage::Format_RGB32);
    QPainter p(&img);
    paintReport(p, w, h);
    p.end();
    img.save(&buf, "PNG");
  }
  buf.close();
  return bytes;
}

// Top to bottom: the title and what was found, the recorded swing, the shapers ranked, the
// recommendation.
void CalibrationPage::paintReport(QPainter& p, int w, int h) const {
  QFont body = p.font();  // the painter's own, before the head sets its fonts
  body.setPixelSize(20);
  int y = paintReportHead(p, w, h);
  y += 16;
  p.drawPixmap(60, y, plot_->toPixmap(w - 120, 640, 1.0));
  y += 660;
  y = paintReportRanking(p, y, body);
  p.setPen(Qt::black);
  p.setFont(body);
  y += 10;
  p.drawText(QRect(60, y, w - 120, h - y - 40), Qt::TextWordWrap | Qt::AlignLeft,
             recommendationText(result_->ranking));
}

// The title, the case, the test move, what was identified; returns the y below them.
int CalibrationPage::paintReportHead(QPainter& p, int w, int h) const {
  const CalibrationResult& r = *result_;
  p.fillRect(QRect(0, 0, w, h), Qt::white);
  QFont title = p.font();
  title.setPixelSize(34);
  title.setBold(true);
  QFont body = p.font();
  body.setPixelSize(20);
  int y = 40;
  p.setFont(title);
  p.drawText(QRect(60, y, w - 120, 44), Qt::AlignLeft | Qt::AlignVCenter, tr("Calibration report"));
  y += 60;
  p.setFont(body);
  auto line = [&](const QString& s, bool bold = false) {
    QFont f = body;
    f.setBold(bold);
    p.setFont(f);
    p.drawText(QRect(60, y, w - 120, 30), Qt::AlignLeft | Qt::AlignVCenter, s);
    y += 32;
  };
  line(tr("Case: rope length %1 m, trolley spacing %2 m, period %3 s")
           .arg(shown_number(r.config.crane.rope_length, 4),
                shown_number(r.config.crane.trolley_spacing, 4),
                shown_number(compute_periods(r.config.crane).linearized_s, 5)));
  line(tr("Test move: %1 m at %2 m/s, %3 m/s², then %4 s of free swing")
           .arg(shown_number(r.move.distance, 4), shown_number(r.move.max_velocity),
                shown_number(r.move.max_acceleration), shown_number(r.record_s)));
  line(tr("Identified: period %1 ± %2 s, damping %3 ± %4")
           .arg(shown_number(r.id.period_s, 5), shown_number(r.id.period_uncertainty_s, 2),
                shown_number(r.id.damping, 3), shown_number(r.id.damping_uncertainty, 2)),
       true);
  line(tr("Plant: rope length %1 m explains the natural period %2 s")
           .arg(shown_number(r.plant.rope_length, 5), shown_number(r.id.natural_period_s, 5)),
       true);
  return y;
}

// The ranking table as the page shows it, the recommended shaper in bold; returns the y below.
int CalibrationPage::paintReportRanking(QPainter& p, int y, const QFont& body) const {
  const int cols[4] = {60, 420, 640, 900};
  QFont hf = body;
  hf.setBold(true);
  p.setFont(hf);
  const QStringList head{tr("Shaper"), tr("Residual"), tr("Worst over ± period"), tr("Delay")};
  for (int c = 0; c < 4; ++c) p.drawText(cols[c], y + 22, head[c]);
  y += 34;
  for (int row = 0; row < table_->rowCount(); ++row) {
    const bool best =
        table_->item(row, 0) && table_->item(row, 0)->foreground().color() == theme::kOk;
    QFont f = body;
    f.setBold(best);
    p.setFont(f);
    p.setPen(best ? theme::kOk : QColor(Qt::black));
    for (int c = 0; c < 4; ++c) {
      if (auto* it = table_->item(row, c)) p.drawText(cols[c], y + 22, it->text());
    }
    y += 30;
  }
  return y;
}

void CalibrationPage::exportCsvDialog() {
  const QString path = save_file_name(this, tr("Export calibration CSV"), QString(),
                                      tr("CSV files (*.csv)"), nullptr, QStringLiteral("csv"));
  if (path.isEmpty()) return;
  QString error;
  if (exportCsv(path, &error)) {
    emit logLine(tr("Calibration CSV written: %1").arg(path), false);
  } else {
    emit logLine(tr("Calibration CSV not written: %1").arg(error), true);
  }
}

void CalibrationPage::exportReportDialog() {
  QString selected;
  const QString path = save_file_name(this, tr("Export calibration report"), QString(),
                                      tr("PDF document (*.pdf);;PNG image (*.png)"), &selected,
                                      QStringLiteral("pdf"));
  if (path.isEmpty()) return;
  QString error;
  if (exportReport(path, &error)) {
    emit logLine(tr("Calibration report written: %1").arg(path), false);
  } else {
    emit logLine(tr("Calibration report not written: %1").arg(error), true);
  }
}

}  // namespace dualcrane
