// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/impulse_table.hpp"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "display_names.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {
// Shown to 0.1 ms and six decimals: enough to reproduce a shaper on a drive without
// re-deriving it.
constexpr int kTimeDecimals = 4;
constexpr int kAmplitudeDecimals = 6;
// What the editor takes: more digits than shown, so a sum of exactly 1 can be typed.
constexpr int kEditDecimals = 9;
// Wide enough that it is the core's check, not the editor, that refuses a value.
constexpr double kEditLimit = 1e9;
// A new impulse goes this far after the last one; its amplitude is the user's to give.
constexpr double kNewImpulseGap_s = 1.0;

int decimals(int column) {
  return column == 0 ? kTimeDecimals : kAmplitudeDecimals;
}

// Edits a cell's exact value (ValueRole) with a spin box; the table writes the rounded text.
class ImpulseDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&,
                        const QModelIndex&) const override {
    auto* e = new QDoubleSpinBox(parent);
    e->setFrame(false);
    e->setDecimals(kEditDecimals);
    e->setRange(-kEditLimit, kEditLimit);
    e->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return e;
  }
  void setEditorData(QWidget* editor, const QModelIndex& index) const override {
    static_cast<QDoubleSpinBox*>(editor)->setValue(index.data(ImpulseTable::ValueRole).toDouble());
  }
  void setModelData(QWidget* editor, QAbstractItemModel* model,
                    const QModelIndex& index) const override {
    auto* e = static_cast<QDoubleSpinBox*>(editor);
    e->interpretText();
    model->setData(index, e->value(), ImpulseTable::ValueRole);
  }
};

}  // namespace

ImpulseTable::ImpulseTable(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("impulseTable"));
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  table_ = new QTableWidget(0, 2, this);
  table_->setObjectName(QStringLiteral("impulseCells"));
  table_->verticalHeader()->setVisible(true);
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setShowGrid(false);
  table_->setItemDelegate(new ImpulseDelegate(table_));
  add_ = named<QPushButton>(this, QStringLiteral("addImpulseButton"));
  remove_ = named<QPushButton>(this, QStringLiteral("removeImpulseButton"));
  issue_ = message_label(this, theme::kError);
  issue_->setObjectName(QStringLiteral("impulseIssue"));
  auto* buttons = new QHBoxLayout;
  buttons->setContentsMargins(0, 0, 0, 0);
  buttons->addWidget(add_);
  buttons->addWidget(remove_);
  buttons->addStretch(1);
  auto* l = new QVBoxLayout(this);
  l->setContentsMargins(0, 0, 0, 0);
  l->addWidget(summary_);
  l->addWidget(table_, 1);
  l->addLayout(buttons);
  l->addWidget(issue_);
  add_->setVisible(false);
  remove_->setVisible(false);

  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (filling_) return;
    // The rounded text follows the exact value the editor wrote.
    filling_ = true;
    item->setText(QString::number(item->data(ValueRole).toDouble(), 'f', decimals(item->column())));
    filling_ = false;
    emitEdited();
  });
  connect(add_, &QPushButton::clicked, this, [this] {
    std::vector<double> t = column(0), a = column(1);
    t.push_back(t.empty() ? 0.0 : t.back() + kNewImpulseGap_s);
    a.push_back(0.0);
    fill(t, a);
    table_->setCurrentCell(table_->rowCount() - 1, 1);
    emitEdited();
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (table_->rowCount() == 0) return;
    const int row = table_->currentRow() >= 0 ? table_->currentRow() : table_->rowCount() - 1;
    table_->removeRow(row);
    emitEdited();
  });
  retranslate();
}

void ImpulseTable::setCell(int row, int column, double value) {
  auto* item = new QTableWidgetItem(QString::number(value, 'f', decimals(column)));
  item->setData(ValueRole, value);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  if (refused_[static_cast<std::size_t>(column)]) item->setBackground(theme::kErrorBack);
  table_->setItem(row, column, item);
}

void ImpulseTable::fill(const std::vector<double>& times, const std::vector<double>& amplitudes) {
  filling_ = true;
  table_->setRowCount(static_cast<int>(std::max(times.size(), amplitudes.size())));
  for (int i = 0; i < table_->rowCount(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    // A file may hold more times than amplitudes (the core says so): the cell stays empty.
    if (k < times.size()) {
      setCell(i, 0, times[k]);
    } else {
      delete table_->takeItem(i, 0);
    }
    if (k < amplitudes.size()) {
      setCell(i, 1, amplitudes[k]);
    } else {
      delete table_->takeItem(i, 1);
    }
  }
  filling_ = false;
}

std::vector<double> ImpulseTable::column(int c) const {
  std::vector<double> out;
  for (int i = 0; i < table_->rowCount(); ++i) {
    if (const QTableWidgetItem* item = table_->item(i, c))
      out.push_back(item->data(ValueRole).toDouble());
  }
  return out;
}

void ImpulseTable::emitEdited() {
  emit impulsesEdited(column(0), column(1));
}

void ImpulseTable::showPreview(const PreviewResult& r) {
  const Shaper& s = r.shaped.shaper;
  type_ = r.config.shaper.type;
  period_ = r.shaped.design_period_s;
  reference_period_ = r.shaped.reference_period_s;
  vibration_at_reference_ = r.vibration_at_reference;
  duration_ = s.duration();
  insensitivity_ = r.insensitivity;
  vtol_ = r.config.shaper.vtol;
  impulse_count_ = s.impulses.size();
  shown_ = s.impulses;
  have_ = true;
  // Custom rows are the edited case's, which may be ahead of the last valid preview.
  if (!custom_) {
    std::vector<double> t, a;
    for (const Impulse& imp : shown_) {
      t.push_back(imp.time);
      a.push_back(imp.amplitude);
    }
    fill(t, a);
  }
  retranslate();
}

void ImpulseTable::setShaperSpec(const ShaperSpec& s) {
  const bool custom = s.type == ShaperType::Custom;
  if (custom) {
    // Rebuilt only when they differ, so a cell being edited is not replaced by itself.
    if (!custom_ || column(0) != s.times || column(1) != s.amplitudes) fill(s.times, s.amplitudes);
  } else if (custom_) {
    std::vector<double> t, a;
    for (const Impulse& imp : shown_) {
      t.push_back(imp.time);
      a.push_back(imp.amplitude);
    }
    fill(t, a);
  }
  custom_ = custom;
  table_->setEditTriggers(custom ? QAbstractItemView::DoubleClicked |
                                       QAbstractItemView::EditKeyPressed |
                                       QAbstractItemView::AnyKeyPressed
                                 : QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(custom ? QAbstractItemView::SelectItems
                                      : QAbstractItemView::SelectRows);
  add_->setVisible(custom);
  remove_->setVisible(custom);
  retranslate();
}

QString ImpulseTable::summaryText() const {
  return summary_->text();
}

QString ImpulseTable::issueText() const {
  return issue_->isVisible() ? issue_->text() : QString();
}

void ImpulseTable::markColumn(int c, bool refused) {
  refused_[static_cast<std::size_t>(c)] = refused;
  const QSignalBlocker block(table_);
  for (int i = 0; i < table_->rowCount(); ++i) {
    if (QTableWidgetItem* item = table_->item(i, c))
      item->setBackground(refused ? QBrush(theme::kErrorBack) : QBrush());
  }
}

void ImpulseTable::clearIssues() {
  markColumn(0, false);
  markColumn(1, false);
  issue_->clear();
  issue_->setVisible(false);
}

bool ImpulseTable::showIssue(const QString& field, const QString& message) {
  // The column's own issues (a count, the sum) or one element's ("shaper.times[2]").
  const auto is = [&](QLatin1String column) {
    return field == column || field.startsWith(QString(column) + QLatin1Char('['));
  };
  const int c = is(QLatin1String("shaper.times"))        ? 0
                : is(QLatin1String("shaper.amplitudes")) ? 1
                                                         : -1;
  if (c < 0) return false;
  markColumn(c, true);
  issue_->setText(QStringLiteral("⚠ ") + message);
  issue_->setVisible(true);
  return true;
}

void ImpulseTable::retranslate() {
  table_->setHorizontalHeaderLabels({tr("Time [s]"), tr("Amplitude")});
  add_->setText(tr("Add impulse"));
  add_->setToolTip(tr("Append an impulse %1 s after the last one; give it its amplitude (the "
                      "amplitudes must sum to 1).")
                       .arg(kNewImpulseGap_s));
  remove_->setText(tr("Remove impulse"));
  remove_->setToolTip(tr("Remove the selected impulse (the last one when none is selected)."));
  table_->setToolTip(custom_ ? tr("Double-click a cell to edit it: times ascending from 0 s, "
                                  "amplitudes positive and summing to 1.")
                             : QString());
  if (!have_) {
    summary_->setText(QStringLiteral("—"));
    return;
  }
  if (type_ == ShaperType::Unshaped) {
    summary_->setText(tr("Unshaped: one impulse of 1 at t = 0, no delay."));
    return;
  }
  const int n = static_cast<int>(impulse_count_);
  if (type_ == ShaperType::Custom) {
    // Designed for no period of this case: named with the one it is judged against.
    if (!(reference_period_ > 0)) {
      summary_->setText(
          tr("%1: %n impulse(s), duration %2 s; no period to judge it against", nullptr, n)
              .arg(shaper_display_name(type_))
              .arg(duration_, 0, 'f', 3));
    } else if (insensitivity_ == 0 && vibration_at_reference_ > vtol_) {
      // I(Vtol) = 0 is true here but would read as a measured width: say why there is no band.
      summary_->setText(tr("%1 judged against T = %2 s: %n impulse(s), duration %3 s, V = %4 % "
                           "there, above %5 %: no insensitivity band",
                           nullptr, n)
                            .arg(shaper_display_name(type_))
                            .arg(reference_period_, 0, 'f', 3)
                            .arg(duration_, 0, 'f', 3)
                            .arg(vibration_at_reference_ * 100, 0, 'f', 2)
                            .arg(vtol_ * 100, 0, 'g', 3));
    } else {
      summary_->setText(tr("%1 judged against T = %2 s: %n impulse(s), duration %3 s, "
                           "insensitivity I(%4 %) = %5",
                           nullptr, n)
                            .arg(shaper_display_name(type_))
                            .arg(reference_period_, 0, 'f', 3)
                            .arg(duration_, 0, 'f', 3)
                            .arg(vtol_ * 100, 0, 'g', 3)
                            .arg(insensitivity_, 0, 'f', 3));
    }
    return;
  }
  summary_->setText(
      tr("%1 for T = %2 s: %n impulse(s), duration %3 s, insensitivity I(%4 %) = %5", nullptr, n)
          .arg(shaper_display_name(type_))
          .arg(period_, 0, 'f', 3)
          .arg(duration_, 0, 'f', 3)
          .arg(vtol_ * 100, 0, 'g', 3)
          .arg(insensitivity_, 0, 'f', 3));
}

void ImpulseTable::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

}  // namespace dualcrane
