// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/comparison_table.hpp"

#include <QEvent>
#include <QHeaderView>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QStyle>
#include <algorithm>

#include "display_names.hpp"
#include "dualcrane/shaper_registry.hpp"
#include "dualcrane/widgets/comparison_model.hpp"

namespace dualcrane {

ComparisonTable::ComparisonTable(QWidget* parent) : QTableView(parent) {
  setObjectName(QStringLiteral("comparisonTable"));
  model_ = new ComparisonModel(this);
  proxy_ = new QSortFilterProxyModel(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(ComparisonModel::SortRole);
  setModel(proxy_);
  setSortingEnabled(true);
  sortByColumn(ComparisonModel::kShaper, Qt::AscendingOrder);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setAlternatingRowColors(false);
  setShowGrid(false);
  setWordWrap(false);
  verticalHeader()->setVisible(false);
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
  horizontalHeader()->setHighlightSections(false);
  horizontalHeader()->setStretchLastSection(false);
  sizeColumns();
  showUtilisation(false);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  connect(this, &QAbstractItemView::activated, this, [this](const QModelIndex& i) {
    emit shaperActivated(static_cast<ShaperType>(i.data(ComparisonModel::ShaperRole).toInt()));
  });
}

void ComparisonTable::setPreview(PreviewPtr r) {
  const bool rated = r && r->config.crane.rating.rated_loads.has_value();
  model_->setPreview(std::move(r));
  showUtilisation(rated);
}

void ComparisonTable::showUtilisation(bool shown) {
  if (shown == utilisation_shown_) return;
  utilisation_shown_ = shown;
  for (int c : {ComparisonModel::kUse1, ComparisonModel::kUse2}) setColumnHidden(c, !shown);
  // Where the table scrolls to its utilisations the shaper column keeps its names: it
  // stretches only while every column fits (a stretched section shrinks to the minimum).
  fitShaperColumn();
  updateGeometry();
}

namespace {

// Room beside a cell's text and a header's: the margins the style itself keeps (an item
// view's text margin is the focus frame's plus one pixel), so the columns are no wider than
// what they show.
int cell_margin(const QWidget* w) {
  return 2 * (w->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, w) + 1);
}
int header_margin(const QHeaderView* h) {
  return 2 * (h->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, h) + 1);
}

}  // namespace

// Widths from the font, not from the contents: a table that reflowed on every edit would make
// the numbers jump sideways while the operator watches them. Each figure column is as wide as
// its header or the widest figure three significant digits give, whichever is wider; the
// shaper column as the longest shaper name in bold (the chosen row's) and no narrower, taking
// whatever room is left over.
void ComparisonTable::sizeColumns() {
  QFont bold = font();
  bold.setBold(true);
  const QFontMetrics fm(bold);
  QHeaderView* h = horizontalHeader();
  const int figure = fm.horizontalAdvance(QStringLiteral("0.00600")) + cell_margin(this);
  // A utilisation has one decimal of a percentage: "102.9" (beyond 9999.9 % the tooltip).
  const int percent = fm.horizontalAdvance(QStringLiteral("0000.0")) + cell_margin(this);
  // The sort arrow needs room beside the header of the column sorted by.
  const int arrow = style()->pixelMetric(QStyle::PM_HeaderMarkSize, nullptr, h);
  int shaper = 0;
  for (const ShaperInfo& info : kShaperRegistry)
    shaper = std::max(shaper, fm.horizontalAdvance(shaper_display_name(info.type)));
  shaper += cell_margin(this);
  h->setMinimumSectionSize(std::min(figure, shaper));
  for (int c = 0; c < ComparisonModel::kColumns; ++c) {
    int w = 0;
    for (const QString& line : model_->headerData(c, Qt::Horizontal, Qt::DisplayRole)
                                   .toString()
                                   .split(QLatin1Char('\n'))) {
      w = std::max(w, QFontMetrics(h->font()).horizontalAdvance(line) + header_margin(h) + arrow);
    }
    const bool use = c == ComparisonModel::kUse1 || c == ComparisonModel::kUse2;
    w = std::max(w, c == ComparisonModel::kShaper ? shaper : use ? percent : figure);
    widths_[static_cast<std::size_t>(c)] = w;
    h->setSectionResizeMode(c, QHeaderView::Fixed);
    h->resizeSection(c, w);
  }
  fitShaperColumn();
  // Never narrower than every column but the utilisations: the stretched shaper column would
  // give up its names and the last column would scroll out of sight (a 1280 px screen, issue
  // 12). The utilisations scroll into view where the screen has no room for them: the case's
  // editors keep theirs (MainWindow::fitDocks()).
  setMinimumWidth(columnsWidth(false));
}

void ComparisonTable::fitShaperColumn() {
  QHeaderView* h = horizontalHeader();
  const bool fits = preferredWidth() <= width();
  h->setSectionResizeMode(ComparisonModel::kShaper,
                          fits ? QHeaderView::Stretch : QHeaderView::Fixed);
  if (!fits)
    h->resizeSection(ComparisonModel::kShaper,
                     widths_[static_cast<std::size_t>(ComparisonModel::kShaper)]);
}

void ComparisonTable::resizeEvent(QResizeEvent* e) {
  QTableView::resizeEvent(e);
  fitShaperColumn();
}

int ComparisonTable::preferredWidth() const {
  return columnsWidth(utilisation_shown_);
}

int ComparisonTable::columnsWidth(bool with_utilisation) const {
  int w = verticalScrollBar()->sizeHint().width() + 2 * frameWidth();
  for (int c = 0; c < ComparisonModel::kColumns; ++c) {
    const bool use = c == ComparisonModel::kUse1 || c == ComparisonModel::kUse2;
    if (!use || with_utilisation) w += widths_[static_cast<std::size_t>(c)];
  }
  return w;
}

void ComparisonTable::changeEvent(QEvent* e) {
  QTableView::changeEvent(e);
  if (e->type() == QEvent::LanguageChange || e->type() == QEvent::FontChange) sizeColumns();
}

}  // namespace dualcrane
