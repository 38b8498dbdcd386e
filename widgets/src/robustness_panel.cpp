// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/robustness_panel.hpp"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>

#include "data_export.hpp"
#include "display_names.hpp"
#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "dualcrane/widgets/robust_design_panel.hpp"
#include "theme.hpp"
#include "wheel_guard.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

struct MetricInfo {
  const char* key;
  const char* label;
  const char* unit;
  double scale;  // from SI to the shown unit
};

// Tall enough to read the curves and the legend, short enough to leave its form on a 720 px
// screen.
constexpr int kMinPlotHeight = 260;
// The labels are marked for lupdate in the panel's context, where retranslate() looks them up.
#define DC_METRIC(text) QT_TRANSLATE_NOOP("dualcrane::RobustnessPanel", text)
const MetricInfo kMetrics[] = {
    {"theta1_res", DC_METRIC("Residual swing θ1res"), "°", kDegPerRad},
    {"theta1_max", DC_METRIC("Peak swing θ1max"), "°", kDegPerRad},
    {"theta3_res", DC_METRIC("Residual payload tilt θ3res"), "°", kDegPerRad},
    {"theta3_max", DC_METRIC("Peak payload tilt θ3max"), "°", kDegPerRad},
    {"tension_max", DC_METRIC("Peak rope tension"), "kN", 1e-3},
    {"tension_min", DC_METRIC("Lowest rope tension"), "kN", 1e-3},
};
#undef DC_METRIC

QColor shaperColor(ShaperType t) {
  constexpr int n = static_cast<int>(std::size(theme::kShaperColours));
  return theme::kShaperColours[static_cast<int>(t) % n];
}

// Trolley masses only change drive forces, never the swing, so a sweep over them is noise.
bool sweepable(const ParamInfo& info) {
  return info.key.rfind("trolley_masses", 0) != 0;
}

// Plot titles do not wrap by themselves, and the plot may be only 300 px wide between the
// docks: a long title goes on two lines, split at the space nearest its middle.
QString twoLines(QString t) {
  if (t.size() <= 40) return t;
  const int mid = static_cast<int>(t.size()) / 2;
  const int before = static_cast<int>(t.lastIndexOf(QLatin1Char(' '), mid));
  const int after = static_cast<int>(t.indexOf(QLatin1Char(' '), mid));
  const int at = before < 0  ? after
                 : after < 0 ? before
                             : (mid - before <= after - mid ? before : after);
  if (at > 0) t[at] = QLatin1Char('\n');
  return t;
}

QString cranePath(const QString& p) {
  return p.startsWith(QLatin1String("crane.")) ? p : QStringLiteral("crane.") + p;
}

// A vertical line across `plot` at x, in `pen`, and `text` in its colour beside the line's top,
// `below_top` (a fraction of the plot's height) down.
void markValue(QCustomPlot* plot, double x, const QPen& pen, double below_top,
               const QString& text) {
  auto* line = new QCPItemStraightLine(plot);
  line->point1->setCoords(x, 0.0);
  line->point2->setCoords(x, 1.0);
  line->setPen(pen);
  auto* label = new QCPItemText(plot);
  label->position->setTypeX(QCPItemPosition::ptPlotCoords);
  label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  label->position->setCoords(x, below_top);
  label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  label->setPadding(QMargins(4, 2, 4, 2));
  label->setText(text);
  label->setColor(pen.color());
}

QCPColorGradient colourMap() {
  QCPColorGradient g;
  g.clearColorStops();
  constexpr int n = static_cast<int>(std::size(theme::kMapStops));
  for (int i = 0; i < n; ++i) g.setColorStopAt(i / double(n - 1), theme::kMapStops[i]);
  g.setNanHandling(QCPColorGradient::nhNanColor);
  g.setNanColor(theme::kMapMissing);
  return g;
}

constexpr int kMinSteps = 2;
constexpr int kMaxSteps = 201;

// An axis's number of points: a field like the case's, committed by Enter or leaving it.
FieldSpec steps_spec(int axis) {
  FieldSpec s;
  s.key = QStringLiteral("sweep.axis%1.steps").arg(axis);
  s.label = QT_TRANSLATE_NOOP("dualcrane::RobustnessPanel", "steps");
  s.context = "dualcrane::RobustnessPanel";
  s.decimals = 0;
  s.min = kMinSteps;
  s.max = kMaxSteps;
  s.has_range = true;
  return s;
}

}  // namespace

RobustnessPanel::RobustnessPanel(QWidget* parent)
    : QWidget(parent), jobs_(new BackgroundJob(this)) {
  install_wheel_guard();
  // Built in this order, which is also the order of the keyboard focus.
  buildSweepForm();
  buildRunControls();
  buildPlots();

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(live_);
  buttons->addWidget(run_button_);
  buttons->addWidget(cancel_button_);
  buttons->addWidget(progress_, 1);
  auto* exports = new QHBoxLayout;
  exports->addStretch(1);
  exports->addWidget(export_csv_button_);
  exports->addWidget(export_image_button_);
  // Run and its outcome on top, the plot under them with the height, the form last: beside
  // the form the plot was pushed off the right edge between the two docks of a 1280×720 or
  // 1366×768 screen. Where the form does not fit below, it scrolls; the plot does not.
  auto* lay = new QVBoxLayout(this);
  lay->addLayout(buttons);
  lay->addWidget(status_);
  lay->addWidget(tabs_, 1);
  lay->addLayout(exports);
  // The sweep's form and the robust design side by side as tabs: one under the other, the
  // design was below the fold of a 1280×720 screen, where nobody found it.
  forms_ = named<QTabWidget>(this, QStringLiteral("robustnessForms"));
  forms_->addTab(sweep_box_, QString());
  design_ = new RobustDesignPanel(this);
  forms_->addTab(design_, QString());
  lay->addWidget(forms_, 0);
  connect(design_, &RobustDesignPanel::designShown, this, &RobustnessPanel::showDesigned);

  connectControls();
  setBusy(false);
  retranslate();
}

// What is swept: the two axes, the metric and the shaper.
void RobustnessPanel::buildSweepForm() {
  sweep_box_ = new QGroupBox(this);
  form_ = new QFormLayout(sweep_box_);
  auto* form = form_;
  buildAxisControls(ax1_, 3, 41);
  buildAxisControls(ax2_, 0, 21);
  ax1_.param->setObjectName("param1");
  ax2_.param->setObjectName("param2");
  range1_ = rangeRow(ax1_);
  range2_ = rangeRow(ax2_);
  form->addRow(QString(), ax1_.param);
  form->addRow(QString(), range1_);
  two_d_ = named<QCheckBox>(this, "twoD");
  form->addRow(two_d_);
  form->addRow(QString(), ax2_.param);
  form->addRow(QString(), range2_);

  metric_ = named<QComboBox>(this, "metric");
  for (const MetricInfo& m : kMetrics) metric_->addItem(QString(), QString::fromLatin1(m.key));
  metric_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  metric_->setMinimumContentsLength(12);
  form->addRow(QString(), metric_);
  shaper_ = named<QComboBox>(this, "shaper");
  shaper_->addItem(QString(), -1);
  shaper_->addItem(QString(), static_cast<int>(ShaperType::Unshaped));
  for (ShaperType t : all_shaper_types()) shaper_->addItem(QString(), static_cast<int>(t));
  shaper_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  shaper_->setMinimumContentsLength(12);
  form->addRow(QString(), shaper_);
}

// An axis's range and steps. Narrow enough for the space between the two docks of a 1280 px
// screen: the steps wrap below the range there rather than push the plot sideways out of view.
QGridLayout* RobustnessPanel::rangeRow(AxisControls& ax) {
  auto* row = new QGridLayout;
  row->setContentsMargins(0, 0, 0, 0);
  auto* span = new QHBoxLayout;
  span->addWidget(ax.from, 1);
  auto* to = new QLabel(this);
  span->addWidget(to);
  word_labels_.push_back({to, QT_TR_NOOP("to")});
  span->addWidget(ax.to, 1);
  row->addLayout(span, 0, 0);
  auto* steps = new QHBoxLayout;
  steps->addWidget(ax.steps->label(), 0, Qt::AlignTop);
  steps->addWidget(ax.steps);
  steps->addStretch(1);
  row->addLayout(steps, 1, 0);
  return row;
}

// Run, cancel, progress, status, live and the exports; the live refinement's timer.
void RobustnessPanel::buildRunControls() {
  run_button_ = named<QPushButton>(this, "runButton");
  cancel_button_ = named<QPushButton>(this, "cancelButton");
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 100);
  progress_->setValue(0);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  live_ = named<QCheckBox>(this, "live");
  live_->setChecked(true);
  export_csv_button_ = named<QPushButton>(this, "exportCsvButton");
  export_image_button_ = named<QPushButton>(this, "exportImageButton");
  refine_ = new QTimer(this);
  refine_->setSingleShot(true);
  refine_->setInterval(400);
  connect(refine_, &QTimer::timeout, this, [this] {
    if (live_->isChecked() && have_config_) startRun(false);
  });
}

void RobustnessPanel::buildPlots() {
  tabs_ = new QTabWidget(this);
  plot1_ = new QCustomPlot(this);
  plot2_ = new QCustomPlot(this);
  plot1_->setObjectName("sweepPlot");
  plot2_->setObjectName("mapPlot");
  tabs_->addTab(plot1_, QString());
  tabs_->addTab(plot2_, QString());
  setupPlots();
}

void RobustnessPanel::connectControls() {
  auto enable2 = [this](bool on) {
    for (QWidget* w : {static_cast<QWidget*>(ax2_.param), static_cast<QWidget*>(ax2_.from),
                       static_cast<QWidget*>(ax2_.to), static_cast<QWidget*>(ax2_.steps)}) {
      w->setEnabled(on);
    }
  };
  connect(two_d_, &QCheckBox::toggled, this, enable2);
  enable2(false);
  connect(metric_, &QComboBox::currentIndexChanged, this, [this] { replot(); });
  connect(run_button_, &QPushButton::clicked, this, &RobustnessPanel::run);
  connect(cancel_button_, &QPushButton::clicked, this, &RobustnessPanel::cancel);
  // Live: what the sweep covers is as much an edit as the case itself.
  for (AxisControls* ax : {&ax1_, &ax2_}) {
    connect(ax->param, &QComboBox::currentIndexChanged, this, [this] { scheduleLive(); });
    connect(ax->from, &QDoubleSpinBox::valueChanged, this, [this] { scheduleLive(); });
    connect(ax->to, &QDoubleSpinBox::valueChanged, this, [this] { scheduleLive(); });
    connect(ax->steps, &FieldEditor::edited, this, [this, ax] {
      checkSteps(*ax);
      scheduleLive();
    });
  }
  connect(two_d_, &QCheckBox::toggled, this, [this] { scheduleLive(); });
  connect(shaper_, &QComboBox::currentIndexChanged, this, [this] { scheduleLive(); });
  connect(live_, &QCheckBox::toggled, this, [this](bool on) {
    if (on) scheduleLive();
    if (!on) refine_->stop();
  });
  connect(export_csv_button_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export sweep as CSV"), QStringLiteral("sweep.csv"), tr("CSV files (*.csv)"));
    QString error;
    if (!path.isEmpty() && !exportCsv(path, &error)) setStatus(error, true);
  });
  connect(export_image_button_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export plot"), QStringLiteral("sweep.png"), tr("PNG or PDF (*.png *.pdf)"));
    QString error;
    if (!path.isEmpty() && !exportImage(path, &error)) setStatus(error, true);
  });
}

void RobustnessPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

// Every text the panel shows, in the current language: called once built and on every language
// change, so nothing stays in the language the window started in.
void RobustnessPanel::retranslate() {
  sweep_box_->setTitle(tr("Sweep (plant errors, design fixed at nominal)"));
  forms_->setTabText(0, tr("Sweep"));
  forms_->setTabText(1, tr("Robust design"));
  for (const auto& [label, word] : word_labels_) label->setText(tr(word));
  const auto rowLabel = [this](auto* field, const QString& text) {
    if (auto* l = qobject_cast<QLabel*>(form_->labelForField(field))) l->setText(text);
  };
  rowLabel(ax1_.param, tr("Parameter"));
  rowLabel(range1_, tr("Range"));
  rowLabel(ax2_.param, tr("Parameter 2"));
  rowLabel(range2_, tr("Range 2"));
  rowLabel(metric_, tr("Metric"));
  rowLabel(shaper_, tr("Shaper"));
  two_d_->setText(tr("Second parameter (2-D map)"));
  for (AxisControls* ax : {&ax1_, &ax2_}) {
    for (int i = 0; i < ax->param->count(); ++i)
      ax->param->setItemText(i, axisLabel(ax->param->itemData(i).toString()));
  }
  for (int i = 0; i < metric_->count(); ++i) {
    const MetricInfo& m = kMetrics[i];
    metric_->setItemText(i, QStringLiteral("%1 [%2]").arg(tr(m.label), QString::fromUtf8(m.unit)));
  }
  shaper_->setItemText(0, tr("All shapers (1-D)"));
  for (int i = 1; i < shaper_->count(); ++i) {
    const int t = shaper_->itemData(i).toInt();
    shaper_->setItemText(i, t == kDesignedChoice ? tr("Designed sequence")
                                                 : shaper_display_name(static_cast<ShaperType>(t)));
  }
  cancel_button_->setText(tr("Cancel"));
  live_->setText(tr("Live"));
  live_->setToolTip(
      tr("Recompute with every edit of the case or the sweep: a coarse grid "
         "at once, the full grid when you pause"));
  export_csv_button_->setText(tr("Export CSV…"));
  export_image_button_->setText(tr("Export image…"));
  tabs_->setTabText(0, tr("1-D sweep"));
  tabs_->setTabText(1, tr("2-D map"));
  setBusy(running_);
  setDefaultTitles();   // the plot no sweep has drawn on keeps its prompt
  if (last_) replot();  // titles, labels and the case stamp in the new words
  // A status from before the change is in the old language: say it again in the new one. A
  // live panel recomputes (its outcome reports in the new words); otherwise the prompt.
  if (!running_ && live_->isChecked() && have_config_ && isVisible()) {
    scheduleLive();
  } else if (!running_) {
    setStatus(last_ ? tr("Sweep shown; press Run to sweep again.")
                    : tr("Choose what to sweep and press Run."));
  }
}

RobustnessPanel::~RobustnessPanel() = default;

void RobustnessPanel::buildAxisControls(AxisControls& ax, int defaultIndex, int defaultSteps) {
  ax.param = new QComboBox(this);
  for (const ParamInfo& info : crane_param_table()) {
    if (!sweepable(info)) continue;
    ax.param->addItem(
        QStringLiteral("%1 %2 [%3]")
            .arg(QString::fromStdString(info.label), QString::fromStdString(info.symbol),
                 QString::fromStdString(info.unit)),
        QStringLiteral("crane.") + QString::fromStdString(info.key));
  }
  ax.param->setCurrentIndex(std::min(defaultIndex, ax.param->count() - 1));
  ax.param->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  ax.param->setMinimumContentsLength(12);
  ax.from = new QDoubleSpinBox(this);
  ax.to = new QDoubleSpinBox(this);
  ax.steps = new FieldEditor(steps_spec(&ax == &ax1_ ? 1 : 2), this);
  ax.steps->setValue(defaultSteps);
  applyParamLimits(ax);
  resetAutoRange(ax);
  connect(ax.param, &QComboBox::currentIndexChanged, this, [this, &ax] {
    ax.autoRange = true;
    applyParamLimits(ax);
    resetAutoRange(ax);
  });
  // Only the operator's own edits pin the range; programmatic ones arrive signal-blocked.
  for (QDoubleSpinBox* sb : {ax.from, ax.to}) {
    connect(sb, &QDoubleSpinBox::valueChanged, this, [&ax] { ax.autoRange = false; });
  }
}

// A count typed out of range is refused at the field with the range, never cut to what fits
// (typing 300 gave 30); a sweep is not run over it.
void RobustnessPanel::checkSteps(AxisControls& ax) {
  const double n = ax.steps->value();
  if (n >= kMinSteps && n <= kMaxSteps && n == std::round(n)) {
    ax.steps->setIssue({});
    return;
  }
  ValidationIssue issue;
  issue.field = ax.steps->key().toStdString();
  issue.value = n;
  issue.allowed =
      n == std::round(n) || !std::isfinite(n)
          ? bounds_text(kMinSteps, true, kMaxSteps, true)
          : tr("a whole number, %1")
                .arg(QString::fromStdString(bounds_text(kMinSteps, true, kMaxSteps, true)))
                .toStdString();
  issue.message = out_of_range_text(issue.field, n, {}, issue.allowed);
  ax.steps->setIssue(issue_text(issue, &ax.steps->spec()));
}

void RobustnessPanel::applyParamLimits(AxisControls& ax) {
  const ParamInfo* info = find_param_info(ax.param->currentData().toString().mid(6).toStdString());
  if (!info) return;
  const QSignalBlocker b1(ax.from), b2(ax.to);
  for (QDoubleSpinBox* sb : {ax.from, ax.to}) {
    sb->setDecimals(info->decimals);
    sb->setRange(info->min, info->max);
    sb->setSingleStep(std::pow(10.0, -std::min(info->decimals, 2)));
    sb->setSuffix(QStringLiteral(" ") + QString::fromStdString(info->unit));
  }
}

void RobustnessPanel::resetAutoRange(AxisControls& ax) {
  const QString path = ax.param->currentData().toString();
  const ParamInfo* info = find_param_info(path.mid(6).toStdString());
  if (!info) return;
  const double nom = nominal(path);
  // ±25 % covers the errors a site survey leaves; zero-valued nominals (e.g. J = 0) need an
  // absolute span instead.
  double span = 0.25 * std::abs(nom);
  if (span == 0.0) span = std::max(1.0, 0.1 * std::min(info->max, 1e3));
  const double lo = std::max(nom - span, info->min_exclusive ? info->min + span * 0.02 : info->min);
  const double hi = std::min(nom + span, info->max);
  const QSignalBlocker b1(ax.from), b2(ax.to);
  ax.from->setValue(lo);
  ax.to->setValue(hi);
}

double RobustnessPanel::nominal(const QString& path) const {
  const CraneParams base = have_config_ ? config_.design_or_plant() : CraneParams{};
  try {
    return get_param(base, path.mid(6).toStdString());
  } catch (const std::exception&) {
    return 0.0;
  }
}

void RobustnessPanel::setConfig(const Config& c) {
  config_ = c;
  have_config_ = true;
  design_->setConfig(c);
  for (AxisControls* ax : {&ax1_, &ax2_}) {
    if (ax->autoRange) resetAutoRange(*ax);
  }
  if (live_->isChecked()) {
    scheduleLive();
  } else if (last_ && !running_) {
    setStatus(tr("The configuration changed: press Run to sweep it."));
  }
}

void RobustnessPanel::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (live_stale_) scheduleLive();
}

void RobustnessPanel::setLive(bool on) {
  live_->setChecked(on);
}

bool RobustnessPanel::isLive() const {
  return live_->isChecked();
}

void RobustnessPanel::setRefineDelay(int ms) {
  refine_->setInterval(ms);
}

int RobustnessPanel::refineDelay() const {
  return refine_->interval();
}

void RobustnessPanel::scheduleLive() {
  if (!live_ || !live_->isChecked() || !have_config_) return;
  refine_->stop();
  // Hidden, the panel only notes the edit: the sweep costs the previews' cores for nothing
  // nobody sees, and it runs when the panel is shown.
  if (!isVisible()) {
    live_stale_ = true;
    return;
  }
  live_stale_ = false;
  if (running_ && running_coarse_) {
    live_pending_ = true;  // the latest config starts when this coarse pass ends
    return;
  }
  startRun(true);  // a full-grid run in flight is superseded (its results dropped)
}

bool RobustnessPanel::setAxis1(const QString& param, double from, double to, int steps) {
  return setAxis(ax1_, param, from, to, steps);
}

bool RobustnessPanel::setAxis2(const QString& param, double from, double to, int steps) {
  return setAxis(ax2_, param, from, to, steps);
}

bool RobustnessPanel::setAxis(AxisControls& ax, const QString& param, double from, double to,
                              int steps) {
  const int i = ax.param->findData(cranePath(param));
  if (i < 0) return false;
  ax.param->setCurrentIndex(i);
  const QSignalBlocker b1(ax.from), b2(ax.to);
  ax.from->setValue(from);
  ax.to->setValue(to);
  ax.steps->setValue(steps);
  checkSteps(ax);
  ax.autoRange = false;
  scheduleLive();
  return true;
}

void RobustnessPanel::setTwoDimensional(bool on) {
  two_d_->setChecked(on);
}

bool RobustnessPanel::setMetric(const QString& key) {
  const int i = metric_->findData(key);
  if (i < 0) return false;
  metric_->setCurrentIndex(i);
  return true;
}

void RobustnessPanel::setShaper(std::optional<ShaperType> type) {
  shaper_->setCurrentIndex(std::max(0, shaper_->findData(type ? static_cast<int>(*type) : -1)));
}

QStringList RobustnessPanel::metricKeys() {
  QStringList keys;
  for (const MetricInfo& m : kMetrics) keys << QString::fromLatin1(m.key);
  return keys;
}

QString RobustnessPanel::statusText() const {
  return status_->text();
}

std::optional<SweepAxis> RobustnessPanel::axisFrom(const AxisControls& ax, QString* error) const {
  SweepAxis a;
  a.param = ax.param->currentData().toString().toStdString();
  a.from = ax.from->value();
  a.to = ax.to->value();
  if (ax.steps->hasIssue()) {
    *error = ax.steps->issue();
    return std::nullopt;
  }
  a.steps = static_cast<int>(std::lround(ax.steps->value()));
  if (!(a.from < a.to)) {
    *error = tr("%1: the range must go from a lower to a higher value (%2 to %3).")
                 .arg(ax.param->currentText())
                 .arg(a.from)
                 .arg(a.to);
    return std::nullopt;
  }
  return a;
}

void RobustnessPanel::run() {
  refine_->stop();
  live_pending_ = false;
  startRun(false);
}

void RobustnessPanel::startRun(bool coarse) {
  if (!have_config_) {
    setStatus(tr("No valid configuration yet: nothing to sweep."), true);
    emit sweepFinished(false, statusText());
    return;
  }
  std::optional<SweepAxis> a1, a2;
  if (!readAxes(a1, a2)) return;
  std::optional<SweepAxis> c1 = a1, c2 = a2;
  if (coarse) {
    c1->steps = std::min(c1->steps, kCoarseSteps);
    if (c2) c2->steps = std::min(c2->steps, kCoarseSteps);
    // A coarse pass that would be the full grid anyway is the full grid.
    coarse = c1->steps != a1->steps || (c2 && c2->steps != a2->steps);
  }
  const std::vector<ShaperType> types = sweptShapers(a2.has_value());

  setBusy(true);
  running_coarse_ = coarse;
  progress_->setValue(0);
  const auto n_points = types.size() * static_cast<std::size_t>(c1->steps) *
                        static_cast<std::size_t>(c2 ? c2->steps : 1);
  setStatus(coarse ? tr("Sweeping a coarse grid of %1 point(s)…").arg(n_points)
                   : tr("Sweeping %1 point(s)…").arg(n_points));
  emit sweepStarted();
  emit progressChanged(0);

  // A run still in flight is superseded: it stops at its next point, its results dropped. The
  // progress callback is only ever called on the GUI thread (posted through the lane).
  auto report = [this](int percent) { onProgress(percent); };
  Config base = config_;
  const bool designed = shaper_->currentData().toInt() == kDesignedChoice && designed_;
  if (designed) {
    base.shaper.times = designed_->times;
    base.shaper.amplitudes = designed_->amplitudes;
  }
  jobs_->submit(
      [base, a1 = *c1, a2 = c2, types, coarse, report,
       designed](const BackgroundJob::Context& job) {
        auto out = sweepShapers(job, base, a1, a2, types, coarse, report);
        out->designed = designed;
        return out;
      },
      [this](const std::shared_ptr<Outcome>& out) { onFinished(out); });
}

// The form's axes; false, with the reason shown and reported, when they cannot be swept.
bool RobustnessPanel::readAxes(std::optional<SweepAxis>& a1, std::optional<SweepAxis>& a2) {
  QString error;
  a1 = axisFrom(ax1_, &error);
  if (a1 && two_d_->isChecked()) {
    a2 = axisFrom(ax2_, &error);
    if (a2 && a2->param == a1->param) {
      error = tr("The two sweep parameters must differ.");
      a2.reset();
    }
    if (!a2) error = error.isEmpty() ? tr("Invalid second parameter.") : error;
  }
  if (!a1 || (two_d_->isChecked() && !a2)) {
    setStatus(error, true);
    emit sweepFinished(false, error);
    return false;
  }
  return true;
}

// The shapers a run sweeps: the one chosen, the case's for a colour map, or else all of them.
std::vector<ShaperType> RobustnessPanel::sweptShapers(bool map) const {
  std::vector<ShaperType> types;
  const int choice = shaper_->currentData().toInt();
  if (choice == kDesignedChoice) {
    types.push_back(ShaperType::Custom);
  } else if (choice >= 0) {
    types.push_back(static_cast<ShaperType>(choice));
  } else if (map) {
    types.push_back(config_.shaper.type);  // a colour map shows one shaper
  } else {
    types = all_shaper_types();
    // A custom sequence (e.g. from `dualcrane design`) is what this case runs: compared with
    // the classical shapers, over the same axis.
    if (config_.shaper.type == ShaperType::Custom) types.push_back(ShaperType::Custom);
  }
  return types;
}

// A run's sweeps, one per shaper, on the lane's worker: the panel hears of it only through
// the job's posts, which a newer run (or a cancel) makes stale.
std::shared_ptr<RobustnessPanel::Outcome> RobustnessPanel::sweepShapers(
    const BackgroundJob::Context& job, const Config& base, const SweepAxis& a1,
    const std::optional<SweepAxis>& a2, const std::vector<ShaperType>& types, bool coarse,
    const std::function<void(int)>& report) {
  auto out = std::make_shared<Outcome>();
  out->config = base;
  out->refined = !coarse;
  out->types = types;
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t k_total = types.size();
  std::atomic<int> posted{-1};
  try {
    for (std::size_t k = 0; k < k_total && !job.stopRequested(); ++k) {
      Config c = base;
      c.shaper.type = types[k];
      auto progress = [&, k](std::size_t done, std::size_t total) {
        if (total == 0) return;
        const double frac =
            (static_cast<double>(k) + static_cast<double>(done) / static_cast<double>(total)) /
            static_cast<double>(k_total);
        const int pct = static_cast<int>(std::floor(100.0 * frac));
        // Post only whole-percent steps so a fast sweep cannot flood the GUI's event queue.
        if (pct > posted.load()) {
          posted = pct;
          job.post([report, pct] { report(pct); });
        }
      };
      out->results.push_back(sweep(c, a1, a2, progress, job.stopFlag()));
      if (out->results.back().cancelled) break;
    }
  } catch (const std::exception& e) {
    out->error = QString::fromStdString(e.what());
  }
  out->cancelled = job.stopRequested();
  out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void RobustnessPanel::cancel() {
  if (!running_) return;
  // The sweep stops at its next point and its result is dropped: the cancel is reported now.
  jobs_->cancel();
  auto out = std::make_shared<Outcome>();
  out->cancelled = true;
  onFinished(out);
}

void RobustnessPanel::onProgress(int percent) {
  progress_->setValue(percent);
  emit progressChanged(percent);
}

// The latest run's outcome, or a cancel's.
void RobustnessPanel::onFinished(const std::shared_ptr<Outcome>& out) {
  setBusy(false);
  // Live: the latest edit's coarse pass, else the full grid once the edits pause.
  auto continueLive = [this, out] {
    if (!live_->isChecked()) return;
    if (live_pending_) {
      live_pending_ = false;
      startRun(true);
    } else if (!out->refined && out->error.isEmpty() && !out->cancelled) {
      refine_->start();
    }
  };
  if (!out->error.isEmpty()) {
    progress_->setValue(0);
    setStatus(tr("Sweep failed: %1").arg(out->error), true);
    emit sweepFinished(false, statusText());
    continueLive();
    return;
  }
  if (out->cancelled) {
    progress_->setValue(0);
    setStatus(tr("Cancelled. The plots still show the previous sweep."));
    emit sweepFinished(false, statusText());
    continueLive();
    return;
  }
  progress_->setValue(100);
  emit progressChanged(100);
  int failed = 0;
  QString firstError;
  for (const SweepResult& r : out->results) {
    for (const SweepPoint& pt : r.points) {
      if (pt.ok) continue;
      if (failed++ == 0) firstError = QString::fromStdString(pt.error);
    }
  }
  last_ = out;
  replot();
  tabs_->setCurrentWidget(isMap(*out) ? plot2_ : plot1_);
  std::size_t points = 0;
  for (const SweepResult& r : out->results) points += r.points.size();
  QString msg =
      tr("%n point(s) in %1 s.", nullptr, static_cast<int>(points)).arg(out->seconds, 0, 'f', 2);
  if (!out->refined)
    msg += QLatin1Char(' ') + tr("Coarse grid: the full grid follows when you pause.");
  if (failed > 0) {
    msg += QLatin1Char(' ') +
           tr("%n point(s) could not be simulated (left blank), e.g.: %1", nullptr, failed)
               .arg(firstError);
  }
  setStatus(msg, failed > 0);
  emit sweepFinished(true, msg);
  if (live_->isChecked()) emit liveResultShown(out->refined);
  continueLive();
}

void RobustnessPanel::setBusy(bool busy) {
  running_ = busy;
  cancel_button_->setEnabled(busy);
  run_button_->setText(busy ? tr("Restart sweep") : tr("Run sweep"));
}

void RobustnessPanel::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? theme::text_style(theme::kError) : QString());
}

double RobustnessPanel::plantValue(const Config& c, const QString& path) const {
  try {
    return get_param(c.crane, path.mid(6).toStdString());
  } catch (const std::exception&) {
    return 0.0;
  }
}

QString RobustnessPanel::caseStamp(const Config& c) {
  auto params = [](const CraneParams& p) {
    QStringList parts;
    for (const ParamInfo& info : crane_param_table()) {
      if (!sweepable(info)) continue;
      parts << QStringLiteral("%1 = %2 %3")
                   .arg(QString::fromStdString(info.symbol))
                   .arg(get_param(p, info.key))
                   .arg(QString::fromStdString(info.unit));
    }
    return parts.join(QStringLiteral(", "));
  };
  QString move;
  try {
    move = QString::fromStdString(make_trajectory(c.move)->describe());
  } catch (const std::exception& e) {
    move = QString::fromStdString(e.what());
  }
  QString text = tr("Plant: %1").arg(params(c.crane));
  if (c.design) text += QStringLiteral("; ") + tr("design: %1").arg(params(*c.design));
  text += QStringLiteral("; ") +
          tr("move: %1; shaper: %2").arg(move, shaper_display_name(c.shaper.type));
  return text;
}

bool RobustnessPanel::exportCsv(const QString& path, QString* error) const {
  if (!last_) {
    *error = tr("Nothing to export yet: no sweep has finished.");
    return false;
  }
  const SweepResult& first = last_->results.front();
  std::string csv = "# dualcrane robustness sweep (design fixed at nominal)\n# case: " +
                    caseStamp(last_->config).toStdString() + "\n";
  // Appended piece by piece: GCC 12's -Wrestrict misfires on `"," + std::string` at -O3.
  const auto field = [&csv](const std::string& text) {
    csv += ',';
    csv += text;
  };
  csv += first.axis1.param;
  if (first.axis2) field(first.axis2->param);
  csv += ",shaper,ok";
  for (const MetricInfo& m : kMetrics)
    field(std::string(m.key) + (m.scale == 1e-3 ? "_kN" : "_deg"));
  csv += ",error\n";
  for (std::size_t k = 0; k < last_->results.size(); ++k) {
    const std::string shaper = to_string(last_->types[k]);
    for (const SweepPoint& pt : last_->results[k].points) {
      csv += number_text(pt.value1);
      if (first.axis2) field(number_text(pt.value2));
      field(shaper);
      field(pt.ok ? "1" : "0");
      const SimMetrics& m = pt.metrics;
      for (double v :
           {m.theta1_res * kDegPerRad, m.theta1_max * kDegPerRad, m.theta3_res * kDegPerRad,
            m.theta3_max * kDegPerRad, m.tension_max * 1e-3, m.tension_min * 1e-3}) {
        field(pt.ok ? number_text(v) : std::string());
      }
      std::string why = pt.error;
      std::replace(why.begin(), why.end(), '"', '\'');
      csv += ",\"";
      csv += why;
      csv += "\"\n";
    }
  }
  try {
    write_text_atomically(path, csv);
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool RobustnessPanel::exportImage(const QString& path, QString* error) {
  if (!last_) {
    *error = tr("Nothing to export yet: no sweep has finished.");
    return false;
  }
  return export_plot(isMap(*last_) ? plot2_ : plot1_, path, error);
}

void RobustnessPanel::addStamp(QCustomPlot* plot, QCPTextElement*& stamp) {
  // Under the axes: the case a plot shows travels with it into every export.
  plot->plotLayout()->insertRow(plot->plotLayout()->rowCount());
  stamp = new QCPTextElement(plot, QString(), QFont(font().family(), 7));
  stamp->setTextColor(theme::kReference);
  plot->plotLayout()->addElement(plot->plotLayout()->rowCount() - 1, 0, stamp);
}

QString RobustnessPanel::axisLabel(const QString& path) const {
  const ParamInfo* info = find_param_info(path.mid(6).toStdString());
  if (!info) return path;
  // The parameter table's label as the editors show it (param_table_tr.cpp marks them).
  return QStringLiteral("%1 %2 [%3]")
      .arg(QCoreApplication::translate("dualcrane::ParamTable", info->label.c_str()),
           QString::fromStdString(info->symbol), QString::fromStdString(info->unit));
}

QString RobustnessPanel::shaperName(const Outcome& out, ShaperType t) const {
  return out.designed && t == ShaperType::Custom ? tr("Designed sequence") : shaper_display_name(t);
}

void RobustnessPanel::showDesigned(const std::vector<Uncertainty>& box, const Shaper& designed) {
  if (box.empty()) return;
  ShaperSpec spec;
  set_impulses(spec, designed);
  designed_ = spec;
  if (shaper_->findData(kDesignedChoice) < 0) {
    shaper_->addItem(tr("Designed sequence"), kDesignedChoice);
  }
  const bool map = box.size() >= 2;
  const auto steps = map ? 21 : 41;
  setAxis1(QString::fromStdString(box[0].key), box[0].lo, box[0].hi, steps);
  if (map) setAxis2(QString::fromStdString(box[1].key), box[1].lo, box[1].hi, steps);
  setMetric(QStringLiteral("theta1_res"));
  setTwoDimensional(map);
  shaper_->setCurrentIndex(shaper_->findData(kDesignedChoice));
  if (!live_->isChecked()) run();
}

QString RobustnessPanel::metricLabel() const {
  return metric_->currentText();
}

double RobustnessPanel::metricValue(const SweepPoint& pt) const {
  if (!pt.ok) return std::numeric_limits<double>::quiet_NaN();
  const QString key = metric_->currentData().toString();
  const SimMetrics& m = pt.metrics;
  const double raw = key == QLatin1String("theta1_res")    ? m.theta1_res
                     : key == QLatin1String("theta1_max")  ? m.theta1_max
                     : key == QLatin1String("theta3_res")  ? m.theta3_res
                     : key == QLatin1String("theta3_max")  ? m.theta3_max
                     : key == QLatin1String("tension_max") ? m.tension_max
                                                           : m.tension_min;
  for (const MetricInfo& mi : kMetrics) {
    if (key == QLatin1String(mi.key)) return raw * mi.scale;
  }
  return raw;
}

void RobustnessPanel::setupPlots() {
  for (QCustomPlot* plot : {plot1_, plot2_}) {
    plot->setMinimumSize(280, kMinPlotHeight);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot->plotLayout()->insertRow(0);
    auto* title = new QCPTextElement(plot, QString(), QFont(font().family(), 10, QFont::Bold));
    plot->plotLayout()->addElement(0, 0, title);
    (plot == plot1_ ? title1_ : title2_) = title;
  }
  setDefaultTitles();
  plot1_->legend->setVisible(false);
  plot1_->legend->setBrush(theme::kLegendBack);
  plot1_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

  addStamp(plot1_, stamp1_);
  addStamp(plot2_, stamp2_);
  scale2_ = new QCPColorScale(plot2_);
  plot2_->plotLayout()->addElement(1, 1, scale2_);
  scale2_->setType(QCPAxis::atRight);
  scale2_->setGradient(colourMap());
  // Keeps the colour scale exactly as tall as the map it explains.
  auto* group = new QCPMarginGroup(plot2_);
  plot2_->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
  scale2_->setMarginGroup(QCP::msBottom | QCP::msTop, group);
  scale2_->setVisible(false);
}

void RobustnessPanel::setDefaultTitles() {
  title1_->setText(twoLines(tr("Run a sweep to see how each shaper copes with plant errors")));
  title2_->setText(twoLines(tr("Tick “Second parameter” and run a sweep for a 2-D map")));
}

bool RobustnessPanel::isMap(const Outcome& out) {
  return !out.results.empty() && out.results.front().axis2.has_value();
}

void RobustnessPanel::replot() {
  if (!last_) return;
  isMap(*last_) ? plot2D(*last_) : plot1D(*last_);
}

void RobustnessPanel::plot1D(const Outcome& out) {
  plot1_->clearGraphs();
  plot1_->clearItems();
  if (out.results.empty()) return;
  const SweepAxis& a1 = out.results.front().axis1;
  for (std::size_t k = 0; k < out.results.size(); ++k) {
    QVector<double> x, y;
    for (const SweepPoint& pt : out.results[k].points) {
      x << pt.value1;
      y << metricValue(pt);
    }
    QCPGraph* g = plot1_->addGraph();
    g->setName(shaperName(out, out.types[k]));
    g->setPen(QPen(shaperColor(out.types[k]), 2));
    if (x.size() <= 60) g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
    g->setData(x, y, true);
  }
  plot1_->xAxis->setLabel(axisLabel(QString::fromStdString(a1.param)));
  plot1_->yAxis->setLabel(metricLabel());
  plot1_->rescaleAxes();
  plot1_->xAxis->setRange(a1.from, a1.to);
  const QCPRange yr = plot1_->yAxis->range();
  plot1_->yAxis->setRange(std::min(0.0, yr.lower), yr.upper + 0.08 * std::max(yr.size(), 1e-9));

  const double nom = nominal(QString::fromStdString(a1.param));
  const double plant = plantValue(out.config, QString::fromStdString(a1.param));
  const bool same = std::abs(plant - nom) <= 1e-12 * std::max(1.0, std::abs(nom));
  markValue(plot1_, nom, QPen(theme::kReference, 1, Qt::DashLine), 0.0,
            same ? tr("design = plant %1").arg(nom) : tr("design %1").arg(nom));
  if (!same) {  // the actual plant: where the crane really is on this curve
    markValue(plot1_, plant, QPen(theme::kError, 1.5, Qt::DotLine), 0.08,
              tr("plant %1").arg(plant));
  }
  stamp1_->setText(twoLines(caseStamp(out.config)));

  plot1_->legend->setVisible(true);
  title1_->setText(twoLines(tr("%1 vs %2 (design at nominal)")
                                .arg(metricLabel(), axisLabel(QString::fromStdString(a1.param)))));
  plot1_->replot();
}

void RobustnessPanel::plot2D(const Outcome& out) {
  plot2_->clearPlottables();
  plot2_->clearItems();
  const SweepResult& r = out.results.front();
  const SweepAxis& a1 = r.axis1;
  const SweepAxis& a2 = *r.axis2;
  auto* map = new QCPColorMap(plot2_->xAxis, plot2_->yAxis);
  map->data()->setSize(a1.steps, a2.steps);
  map->data()->setRange(QCPRange(a1.from, a1.to), QCPRange(a2.from, a2.to));
  for (int i1 = 0; i1 < a1.steps; ++i1) {
    for (int i2 = 0; i2 < a2.steps; ++i2) {
      const auto idx = static_cast<std::size_t>(i1) * static_cast<std::size_t>(a2.steps) +
                       static_cast<std::size_t>(i2);
      if (idx < r.points.size()) map->data()->setCell(i1, i2, metricValue(r.points[idx]));
    }
  }
  map->setInterpolate(false);  // one cell per simulated point: no invented detail between them
  map->setGradient(colourMap());
  map->setColorScale(scale2_);
  map->rescaleDataRange(true);
  scale2_->setVisible(true);
  scale2_->axis()->setLabel(metricLabel());

  const double n1 = nominal(QString::fromStdString(a1.param));
  const double n2 = nominal(QString::fromStdString(a2.param));
  const double p1 = plantValue(out.config, QString::fromStdString(a1.param));
  const double p2 = plantValue(out.config, QString::fromStdString(a2.param));
  const bool same = std::abs(p1 - n1) <= 1e-12 * std::max(1.0, std::abs(n1)) &&
                    std::abs(p2 - n2) <= 1e-12 * std::max(1.0, std::abs(n2));
  if (!same) {  // the actual plant, drawn first so the design's mark stays on top
    for (const auto& [color, width] :
         {std::pair{QColor(Qt::black), 3.5}, {QColor(Qt::white), 1.5}}) {
      QCPGraph* real = plot2_->addGraph();
      real->setName(tr("plant"));
      real->setLineStyle(QCPGraph::lsNone);
      real->setScatterStyle(
          QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(color, width), Qt::NoBrush, 12));
      real->setData({p1}, {p2});
    }
    auto* tag = new QCPItemText(plot2_);
    tag->position->setCoords(p1, p2);
    tag->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    tag->setPadding(QMargins(10, 8, 0, 0));
    tag->setText(tr("plant"));
    tag->setColor(Qt::white);
    tag->setFont(QFont(font().family(), 9, QFont::Bold));
  }
  // Two strokes so the mark stays visible on both ends of the colour scale.
  for (const auto& [color, width] : {std::pair{QColor(Qt::black), 3.5}, {QColor(Qt::white), 1.5}}) {
    QCPGraph* mark = plot2_->addGraph();
    mark->setLineStyle(QCPGraph::lsNone);
    mark->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QPen(color, width), Qt::NoBrush, 14));
    mark->setName(tr("design"));
    mark->setData({n1}, {n2});
  }
  auto* label = new QCPItemText(plot2_);
  label->position->setCoords(n1, n2);
  label->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
  label->setPadding(QMargins(10, 0, 0, 8));
  label->setText(same ? tr("design = plant") : tr("design"));
  label->setColor(Qt::white);
  label->setFont(QFont(font().family(), 9, QFont::Bold));

  plot2_->xAxis->setLabel(axisLabel(QString::fromStdString(a1.param)));
  plot2_->yAxis->setLabel(axisLabel(QString::fromStdString(a2.param)));
  plot2_->rescaleAxes();
  title2_->setText(twoLines(out.designed
                                ? tr("%1, designed sequence").arg(metricLabel())
                                : tr("%1, %2 shaper (design at nominal)")
                                      .arg(metricLabel(), shaperName(out, out.types.front()))));
  stamp2_->setText(twoLines(caseStamp(out.config)));
  plot2_->replot();
}

}  // namespace dualcrane
