// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QTableView>
#include <array>

#include "dualcrane/widgets/comparison_model.hpp"
#include "dualcrane/widgets/preview_result.hpp"

class QSortFilterProxyModel;

namespace dualcrane {

// The comparison table: sortable by any column; Enter or a double-click on a row makes that
// shaper the current one.
class ComparisonTable : public QTableView {
  Q_OBJECT

 public:
  explicit ComparisonTable(QWidget* parent = nullptr);
  void setPreview(PreviewPtr r);
  ComparisonModel* comparisonModel() const { return model_; }
  int preferredWidth() const;  // every column shown readable, the shaper names whole
  // The utilisation columns are shown for rated cranes only: blank, they would take a small
  // screen's room from the columns that have figures.
  bool utilisationShown() const { return utilisation_shown_; }

 protected:
  void changeEvent(QEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 signals:
  void shaperActivated(dualcrane::ShaperType type);

 private:
  void sizeColumns();
  void showUtilisation(bool shown);
  int columnsWidth(bool with_utilisation) const;
  void fitShaperColumn();
  ComparisonModel* model_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  std::array<int, ComparisonModel::kColumns> widths_{};  // what sizeColumns() chose
  bool utilisation_shown_ = true;
};

}  // namespace dualcrane
