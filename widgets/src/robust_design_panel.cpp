// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/robust_design_panel.hpp"

#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <atomic>
#include <chrono>
#include <cmath>

#include "display_names.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

constexpr int kKindPercent = 0;
constexpr int kKindAbsolute = 1;

// Trolley masses only change the drive forces, never the swing: no box over them.
bool boxable(const ParamInfo& info) {
  return info.key.rfind("trolley_masses", 0) != 0;
}

// The residual limit as a field like the case's; its range is the core's (check_options).
FieldSpec limit_spec() {
  FieldSpec s;
  s.key = QStringLiteral("max_residual_deg");
  s.label = QT_TRANSLATE_NOOP("dualcrane::RobustDesignPanel", "Residual limit");
  s.context = "dualcrane::RobustDesignPanel";
  s.unit = QStringLiteral("°");
  s.decimals = 3;
  s.min = 0;
  s.min_exclusive = true;
  s.max = 10;
  s.has_range = true;
  return s;
}

// The shortest text that reads back as the same double, so the spec carries the width exactly.
QString exact_number(double v) {
  return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

// The design's inputs other than the shaper: a design is for the case it was made on.
bool same_case_but_shaper(Config a, Config b) {
  a.shaper = b.shaper = ShaperSpec{};
  return to_json_text(a) == to_json_text(b);
}

// A table as tall as `rows` rows and its header: nothing scrolls inside the scrolled tab.
void fit_rows(QTableWidget* t, int rows) {
  const int row_h = t->verticalHeader()->defaultSectionSize();
  t->setFixedHeight(t->horizontalHeader()->sizeHint().height() + rows * row_h +
                    2 * t->frameWidth() + 2);
  t->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

QTableWidgetItem* cell(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  return item;
}

}  // namespace

RobustDesignPanel::RobustDesignPanel(QWidget* parent)
    : QWidget(parent), jobs_(new BackgroundJob(this)) {
  group_ = new QGroupBox(this);
  auto* lay = new QVBoxLayout(group_);
  intro_ = wrapped_label(group_);
  lay->addWidget(intro_);
  buildBoxEditor();
  lay->addWidget(rows_);
  auto* row_buttons = new QHBoxLayout;
  row_buttons->addWidget(add_button_);
  row_buttons->addWidget(remove_button_);
  row_buttons->addStretch(1);
  lay->addLayout(row_buttons);
  lay->addWidget(box_issue_);
  buildRunControls();
  auto* limit_row = new QHBoxLayout;
  limit_row->addWidget(limit_->label());
  limit_row->addWidget(limit_, 1);
  lay->addLayout(limit_row);
  auto* run = new QHBoxLayout;
  run->addWidget(design_button_);
  run->addWidget(cancel_button_);
  run->addWidget(progress_, 1);
  lay->addLayout(run);
  lay->addWidget(status_);
  buildResult();
  lay->addWidget(impulses_);
  lay->addWidget(result_table_);
  lay->addWidget(note_);
  lay->addWidget(use_button_, 0, Qt::AlignLeft);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(group_);
  addRow(0, true, 5.0);  // rope length ± 5 %, the CLI's example
  setBusy(false);
  retranslate();
}

RobustDesignPanel::~RobustDesignPanel() = default;

// The box: one row per uncertain parameter, its key, how the width is given, and the width.
void RobustDesignPanel::buildBoxEditor() {
  rows_ = named<QTableWidget>(this, "uncertaintyTable");
  rows_->setColumnCount(3);
  rows_->verticalHeader()->setVisible(false);
  rows_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  rows_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  rows_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  rows_->setSelectionBehavior(QAbstractItemView::SelectRows);
  fit_rows(rows_, static_cast<int>(kMaxUncertainties));
  add_button_ = named<QPushButton>(this, "addUncertainty");
  remove_button_ = named<QPushButton>(this, "removeUncertainty");
  box_issue_ = message_label(this, theme::kError);
  box_issue_->setObjectName("boxIssue");
  connect(add_button_, &QPushButton::clicked, this,
          [this] { addRow(std::min<int>(static_cast<int>(row_widgets_.size()), 3), true, 5.0); });
  connect(remove_button_, &QPushButton::clicked, this, &RobustDesignPanel::removeRow);
}

void RobustDesignPanel::buildRunControls() {
  limit_ = new FieldEditor(limit_spec(), this);
  limit_->setValue(RobustDesignOptions{}.max_residual_deg);
  connect(limit_, &FieldEditor::edited, this, [this] { limit_->setIssue({}); });
  design_button_ = named<QPushButton>(this, "designButton");
  cancel_button_ = named<QPushButton>(this, "cancelDesignButton");
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 100);
  progress_->setValue(0);
  status_ = wrapped_label(this, QStringLiteral("designStatus"));
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  connect(design_button_, &QPushButton::clicked, this, &RobustDesignPanel::design);
  connect(cancel_button_, &QPushButton::clicked, this, &RobustDesignPanel::cancel);
}

void RobustDesignPanel::buildResult() {
  impulses_ = named<QTableWidget>(this, "designedImpulses");
  impulses_->setColumnCount(2);
  result_table_ = named<QTableWidget>(this, "designComparison");
  result_table_->setColumnCount(4);
  for (QTableWidget* t : {impulses_, result_table_}) {
    t->verticalHeader()->setVisible(false);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setVisible(false);
  }
  note_ = wrapped_label(this, QStringLiteral("designNote"));
  note_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  use_button_ = named<QPushButton>(this, "useDesignButton");
  use_button_->setEnabled(false);
  connect(use_button_, &QPushButton::clicked, this, [this] {
    if (!result_) return;
    std::vector<double> t, a;
    for (const Impulse& i : result_->design.result.shaper.impulses) {
      t.push_back(i.time);
      a.push_back(i.amplitude);
    }
    emit useAsShaper(t, a);
  });
}

void RobustDesignPanel::addRow(int keyIndex, bool percent, double width) {
  if (row_widgets_.size() >= kMaxUncertainties) return;
  Row r;
  r.key = new QComboBox(rows_);
  for (const ParamInfo& info : crane_param_table())
    if (boxable(info)) r.key->addItem(QString(), QString::fromStdString(info.key));
  r.key->setCurrentIndex(std::clamp(keyIndex, 0, r.key->count() - 1));
  r.kind = new QComboBox(rows_);
  r.kind->addItem(QString(), kKindPercent);
  r.kind->addItem(QString(), kKindAbsolute);
  r.kind->setCurrentIndex(percent ? 0 : 1);
  r.width = new QDoubleSpinBox(rows_);
  r.width->setDecimals(3);
  r.width->setRange(0, 1e6);
  r.width->setValue(width);
  const int at = rows_->rowCount();
  rows_->insertRow(at);
  rows_->setCellWidget(at, 0, r.key);
  rows_->setCellWidget(at, 1, r.kind);
  rows_->setCellWidget(at, 2, r.width);
  row_widgets_.push_back(r);
  connect(r.key, &QComboBox::currentIndexChanged, this, [this] {
    retranslate();  // "± unit" follows the key
    checkRows();
  });
  connect(r.kind, &QComboBox::currentIndexChanged, this, &RobustDesignPanel::checkRows);
  connect(r.width, &QDoubleSpinBox::valueChanged, this, &RobustDesignPanel::checkRows);
  retranslate();
}

void RobustDesignPanel::removeRow() {
  if (row_widgets_.empty()) return;
  int at = rows_->currentRow();
  if (at < 0 || at >= static_cast<int>(row_widgets_.size()))
    at = static_cast<int>(row_widgets_.size()) - 1;
  rows_->removeRow(at);
  row_widgets_.erase(row_widgets_.begin() + at);
  checkRows();
}

bool RobustDesignPanel::addUncertainty(const QString& key, bool percent, double width) {
  const ParamInfo* info = find_param_info(key.toStdString());
  if (!info || !boxable(*info) || row_widgets_.size() >= kMaxUncertainties) return false;
  addRow(0, percent, width);
  Row& r = row_widgets_.back();
  r.key->setCurrentIndex(r.key->findData(QString::fromStdString(info->key)));
  checkRows();
  return true;
}

void RobustDesignPanel::clearUncertainties() {
  rows_->setRowCount(0);
  row_widgets_.clear();
  checkRows();
}

void RobustDesignPanel::setMaxResidual(double deg) {
  limit_->setValue(deg);
  limit_->setIssue({});
}

QString RobustDesignPanel::rowSpec(const Row& r) const {
  const bool percent = r.kind->currentData().toInt() == kKindPercent;
  return QStringLiteral("crane.%1=±%2%3")
      .arg(r.key->currentData().toString(), exact_number(r.width->value()),
           percent ? QStringLiteral("%") : QString());
}

QStringList RobustDesignPanel::specs() const {
  QStringList out;
  for (const Row& r : row_widgets_) out << rowSpec(r);
  return out;
}

// Each row through the CLI's parser on the case's crane: the first refusal, with the core's
// sentence (the field, the box's end and the parameter's range), is the error.
std::vector<Uncertainty> RobustDesignPanel::box(QString* error) const {
  std::vector<Uncertainty> out;
  error->clear();
  if (row_widgets_.empty()) {
    *error = tr("Add at least one uncertain parameter.");
    return out;
  }
  for (std::size_t i = 0; i < row_widgets_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (row_widgets_[i].key->currentData() == row_widgets_[j].key->currentData()) {
        *error = tr("Row %1: %2 is already in the box (each parameter once).")
                     .arg(i + 1)
                     .arg(row_widgets_[i].key->currentText());
        return {};
      }
    }
    try {
      out.push_back(
          parse_uncertainty(rowSpec(row_widgets_[i]).toStdString(), config_.crane, "uncertainty"));
    } catch (const InputError& e) {
      *error = tr("Row %1 refused: %2").arg(i + 1).arg(QString::fromStdString(e.what()));
      return {};
    }
  }
  return out;
}

RobustDesignOptions RobustDesignPanel::options() const {
  RobustDesignOptions opt;  // the CLI's defaults: threads 2, its refinement budget
  opt.max_residual_deg = limit_->value();
  return opt;
}

void RobustDesignPanel::checkRows() {
  QString error;
  (void)box(&error);
  box_issue_->setText(error);
  box_issue_->setVisible(!error.isEmpty());
  add_button_->setEnabled(row_widgets_.size() < kMaxUncertainties);
  remove_button_->setEnabled(!row_widgets_.empty());
  if (result_) use_button_->setEnabled(!running_ && same_case_but_shaper(result_->config, config_));
}

void RobustDesignPanel::setConfig(const Config& c) {
  config_ = c;
  have_config_ = true;
  checkRows();
}

QString RobustDesignPanel::statusText() const {
  return status_->text();
}

void RobustDesignPanel::design() {
  if (!have_config_) {
    setStatus(tr("No valid configuration yet: nothing to design for."), true);
    emit designFinished(false, statusText());
    return;
  }
  QString error;
  const std::vector<Uncertainty> b = box(&error);
  if (!error.isEmpty()) {
    checkRows();
    setStatus(tr("Not designed: %1").arg(error), true);
    emit designFinished(false, statusText());
    return;
  }
  setBusy(true);
  progress_->setValue(0);
  setStatus(tr("Designing over %1…").arg(specs().join(QStringLiteral(", "))));
  emit designStarted();
  emit progressChanged(0);
  auto report = [this](int pct) {
    progress_->setValue(pct);
    emit progressChanged(pct);
  };
  jobs_->submit(
      [c = config_, b, opt = options(), report](const BackgroundJob::Context& job) mutable {
        auto out = std::make_shared<Outcome>();
        out->config = c;
        out->limit_deg = opt.max_residual_deg;
        const auto posted = std::make_shared<std::atomic<int>>(-1);
        opt.cancel = job.stopFlag();
        opt.progress = [&job, posted, report](double f) {
          const int pct = static_cast<int>(std::floor(100 * f));
          if (pct > posted->load()) {
            *posted = pct;
            job.post([report, pct] { report(pct); });
          }
        };
        const auto t0 = std::chrono::steady_clock::now();
        try {
          out->design = design_robust_shaper(c, b, opt);
        } catch (const InputError& e) {
          out->error = QString::fromStdString(e.what());
          out->error_field = QString::fromStdString(e.field());
        } catch (const std::exception& e) {
          out->error = QString::fromStdString(e.what());
        }
        out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return out;
      },
      [this](const std::shared_ptr<Outcome>& out) { onFinished(out); });
}

void RobustDesignPanel::cancel() {
  if (!running_) return;
  jobs_->cancel();  // the core stops after the batch in flight; its result never calls back
  setBusy(false);
  progress_->setValue(0);
  setStatus(tr("Design cancelled. The case is unchanged."));
  emit designFinished(false, statusText());
}

void RobustDesignPanel::onFinished(const std::shared_ptr<Outcome>& out) {
  setBusy(false);
  if (!out->error.isEmpty() || out->design.cancelled) {
    progress_->setValue(0);
    if (out->error_field == QLatin1String("max_residual_deg")) limit_->setIssue(out->error);
    setStatus(out->design.cancelled ? tr("Design cancelled. The case is unchanged.")
                                    : tr("Design failed: %1").arg(out->error),
              !out->design.cancelled);
    emit designFinished(false, statusText());
    return;
  }
  progress_->setValue(100);
  emit progressChanged(100);
  result_ = out;
  showResult(*out);
  emit designShown(out->design.box, out->design.result.shaper);
  emit designFinished(true, statusText());
}

void RobustDesignPanel::showResult(const Outcome& out) {
  const RobustDesign& d = out.design;
  const ShaperOnBox& r = d.result;
  impulses_->setRowCount(static_cast<int>(r.shaper.impulses.size()));
  for (int i = 0; i < impulses_->rowCount(); ++i) {
    const Impulse& imp = r.shaper.impulses[static_cast<std::size_t>(i)];
    impulses_->setItem(i, 0, cell(QString::number(imp.time, 'f', 5)));
    impulses_->setItem(i, 1, cell(QString::number(imp.amplitude, 'f', 6)));
  }
  fillResultTable(d);
  fit_rows(impulses_, impulses_->rowCount());
  fit_rows(result_table_, result_table_->rowCount());
  for (QTableWidget* t : {impulses_, result_table_}) t->setVisible(true);
  note_->setText(noteText(d, out.limit_deg));
  QString grid;
  for (int s : d.grid_steps)
    grid += (grid.isEmpty() ? QString() : QStringLiteral(" × ")) + QString::number(s);
  setStatus(tr("Designed in %1 s (%2 simulations): %3 impulses, %4 s, worst residual %5° on "
               "the %6 grid; the period spans %7 to %8 s over the box.")
                .arg(out.seconds, 0, 'f', 2)
                .arg(d.simulations)
                .arg(r.shaper.impulses.size())
                .arg(shown_number(r.duration_s, 4), shown_number(r.worst_residual_deg, 3), grid,
                     shown_number(d.period_min_s, 5), shown_number(d.period_max_s, 5)),
            !r.meets_limit);
  checkRows();
}

// The designed sequence first, then every classical shaper at the nominal plant, same grid.
void RobustDesignPanel::fillResultTable(const RobustDesign& d) {
  result_table_->setRowCount(static_cast<int>(d.classical.size()) + 1);
  const auto put = [this](int row, const QString& name, const ShaperOnBox& s) {
    result_table_->setItem(row, 0, cell(name));
    result_table_->setItem(row, 1, cell(s.ok ? shown_number(s.duration_s, 4) : QString()));
    result_table_->setItem(row, 2,
                           cell(s.ok ? shown_number(s.worst_residual_deg, 3) : tr("failed")));
    auto* held = cell(s.meets_limit ? tr("yes") : tr("no"));
    if (!s.meets_limit) held->setForeground(theme::kError);
    if (!s.ok) held->setToolTip(QString::fromStdString(s.error));
    result_table_->setItem(row, 3, held);
  };
  put(0, tr("Designed"), d.result);
  for (std::size_t i = 0; i < d.classical.size(); ++i) {
    const ShaperOnBox& k = d.classical[i];
    put(static_cast<int>(i) + 1, shaper_display_name(shaper_type_from_string(k.name)), k);
  }
}

// The core's note (RobustDesign::note) in the UI's language, from the same figures.
QString RobustDesignPanel::noteText(const RobustDesign& d, double limit) const {
  const ShaperOnBox* shortest = nullptr;
  for (const ShaperOnBox& k : d.classical)
    if (k.meets_limit && (!shortest || k.duration_s < shortest->duration_s)) shortest = &k;
  const ShaperOnBox& r = d.result;
  if (!r.meets_limit)
    return tr("No sequence found keeps the worst residual within %1° on the grid; the best "
              "reaches %2°.")
        .arg(shown_number(limit, 3), shown_number(r.worst_residual_deg, 3));
  if (!shortest)
    return tr("The designed sequence (%1 s) meets %2°; no classical shaper does on this box.")
        .arg(shown_number(r.duration_s, 4), shown_number(limit, 3));
  const QString name = shaper_display_name(shaper_type_from_string(shortest->name));
  return (d.shorter_than_classical
              ? tr("%1 s: shorter than the shortest classical shaper within the limit, %2 "
                   "(%3 s, worst %4°).")
              : tr("%1 s: none is shorter than the shortest classical shaper within the limit, "
                   "%2 (%3 s, worst %4°)."))
      .arg(shown_number(r.duration_s, 4), name, shown_number(shortest->duration_s, 4),
           shown_number(shortest->worst_residual_deg, 3));
}

void RobustDesignPanel::setBusy(bool busy) {
  running_ = busy;
  cancel_button_->setEnabled(busy);
  design_button_->setText(busy ? tr("Restart design") : tr("Design"));
  if (busy) use_button_->setEnabled(false);
  if (!busy) checkRows();
}

void RobustDesignPanel::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? theme::text_style(theme::kError) : QString());
}

void RobustDesignPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

QString RobustDesignPanel::keyLabel(const QString& key) const {
  const ParamInfo* info = find_param_info(key.toStdString());
  if (!info) return key;
  // The unit is in the next column ("± m"): the label and symbol fit the narrow tab.
  return QStringLiteral("%1 %2").arg(
      QCoreApplication::translate("dualcrane::ParamTable", info->label.c_str()),
      QString::fromStdString(info->symbol));
}

void RobustDesignPanel::retranslate() {
  group_->setTitle(tr("Robust design"));
  intro_->setText(
      tr("The shortest impulse sequence whose residual swing stays within the limit anywhere "
         "in the box, checked on the full model with the case's move."));
  rows_->setHorizontalHeaderLabels({tr("Parameter"), tr("Given as"), tr("Width")});
  for (Row& r : row_widgets_) {
    for (int i = 0; i < r.key->count(); ++i)
      r.key->setItemText(i, keyLabel(r.key->itemData(i).toString()));
    r.kind->setItemText(0, tr("± %"));
    const ParamInfo* info = find_param_info(r.key->currentData().toString().toStdString());
    r.kind->setItemText(1, info && !info->unit.empty()
                               ? QStringLiteral("± ") + QString::fromStdString(info->unit)
                               : tr("± absolute"));
    r.kind->setToolTip(
        tr("The width as a percentage of the case's value, or absolute in the "
           "parameter's unit"));
    r.key->setToolTip(r.key->currentText());
  }
  add_button_->setText(tr("Add parameter"));
  remove_button_->setText(tr("Remove parameter"));
  cancel_button_->setText(tr("Cancel"));
  use_button_->setText(tr("Use as the case's shaper"));
  impulses_->setHorizontalHeaderLabels({tr("Time [s]"), tr("Amplitude")});
  result_table_->setHorizontalHeaderLabels(
      {tr("Shaper"), tr("Duration [s]"), tr("Worst [°]"), tr("≤ limit")});
  result_table_->setToolTip(
      tr("Worst: the largest residual swing θ1 on the verification grid of the box; every "
         "classical shaper designed at the case's values, on the same grid"));
  setBusy(running_);
  if (status_->text().isEmpty() || !result_)
    setStatus(tr("Choose the uncertain parameters and press Design."));
  else
    showResult(*result_);
}

}  // namespace dualcrane
