// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QAbstractTableModel>
#include <optional>

#include "dualcrane/widgets/preview_result.hpp"

namespace dualcrane {

// Every shaper for the current case, like the paper's Table 1: swing, residual swing, payload
// tilt, the delay shaping adds, the hook loads and each crane's utilisation (hook_utilisation(),
// blank when the cranes are not rated, the error colour above 100 %). Display role shows three
// significant digits with the unit in the header; SortRole holds the exact number.
class ComparisonModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    kShaper,
    kTheta1Max,
    kTheta1Res,
    kTheta3Max,
    kDelay,
    kLoadMin,
    kLoadMax,
    kUse1,  // crane 1's utilisation [%]: peak hook load / (rated load x derating)
    kUse2,
    kColumns
  };
  static constexpr int SortRole = Qt::UserRole + 1;
  static constexpr int ShaperRole = Qt::UserRole + 2;

  explicit ComparisonModel(QObject* parent = nullptr);

  void setPreview(PreviewPtr r);
  PreviewPtr preview() const { return preview_; }
  int rowOf(ShaperType t) const;
  // Marked green: the one shaper whose shown swing figure is strictly the smallest (θ1max,
  // θ1res, θ3max); false on a tie at the shown precision and for the unshaped row.
  bool isBest(int row, int column) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;

  // The CSV the "Export table" action writes: SI-derived units in the header, full precision.
  std::string toCsv() const;

 private:
  double value(const ComparisonRow& row, int column) const;
  // Crane i's utilisation in the row's run; none when the case's cranes are not rated.
  std::optional<double> utilisation(const ComparisonRow& row, int crane) const;
  QVariant utilisationToolTip(const ComparisonRow& row, int crane) const;
  PreviewPtr preview_;
  std::vector<int> best_;  // per column, the row whose shown figure alone is smallest; -1: none
};

}  // namespace dualcrane
