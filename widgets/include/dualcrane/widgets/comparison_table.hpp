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
  int preferredWidth() const;  // every column readable, the shaper names whole

 protected:
  void changeEvent(QEvent* e) override;

 signals:
  void shaperActivated(dualcrane::ShaperType type);

 private:
  void sizeColumns();
  ComparisonModel* model_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  std::array<int, ComparisonModel::kColumns> widths_{};  // what sizeColumns() chose
};

}  // namespace dualcrane
