// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/comparison_model.hpp"

#include <QBrush>
#include <QFont>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "display_names.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "run_series.hpp"
#include "theme.hpp"

namespace dualcrane {

namespace {
constexpr double kKiloNewton = 1e-3;
// Significant digits, not decimals: with two decimals 0.006° and 0.014° both read 0.01.
constexpr int kDigits = 3;
}  // namespace

ComparisonModel::ComparisonModel(QObject* parent) : QAbstractTableModel(parent) {}

void ComparisonModel::setPreview(PreviewPtr r) {
  beginResetModel();
  preview_ = std::move(r);
  best_.assign(kColumns, -1);
  if (preview_) {
    // Best is what the operator can see is best: the one smallest figure as shown. Rows that
    // read alike are alike to the reader, so a tie marks none of them.
    for (int c : {kTheta1Max, kTheta1Res, kTheta3Max}) {
      double smallest = std::numeric_limits<double>::infinity();
      int at = -1, count = 0;
      for (std::size_t i = 0; i < preview_->comparison.size(); ++i) {
        const ComparisonRow& row = preview_->comparison[i];
        if (!row.ok) continue;
        const double shown = shown_number(value(row, c), kDigits).toDouble();
        if (shown < smallest) {
          smallest = shown;
          at = static_cast<int>(i);
          count = 1;
        } else if (shown == smallest) {
          ++count;
        }
      }
      if (count == 1) best_[static_cast<std::size_t>(c)] = at;
    }
  }
  endResetModel();
}

int ComparisonModel::rowOf(ShaperType t) const {
  if (!preview_) return -1;
  for (std::size_t i = 0; i < preview_->comparison.size(); ++i) {
    if (preview_->comparison[i].type == t) return static_cast<int>(i);
  }
  return -1;
}

bool ComparisonModel::isBest(int row, int column) const {
  if (column < 0 || column >= kColumns || !preview_) return false;
  const int at = best_[static_cast<std::size_t>(column)];
  // The unshaped move is the yardstick, not a candidate.
  return at >= 0 && at == row &&
         preview_->comparison.at(static_cast<std::size_t>(row)).type != ShaperType::Unshaped;
}

int ComparisonModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !preview_ ? 0 : static_cast<int>(preview_->comparison.size());
}

int ComparisonModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumns;
}

double ComparisonModel::value(const ComparisonRow& row, int column) const {
  const SimMetrics& m = row.metrics;
  switch (column) {
    case kTheta1Max:
      return m.theta1_max * kDegPerRad;
    case kTheta1Res:
      return m.theta1_res * kDegPerRad;
    case kTheta3Max:
      return m.theta3_max * kDegPerRad;
    case kDelay:
      return row.added_delay_s;
    case kLoadMin:
      return m.tension_min * kKiloNewton;
    case kLoadMax:
      return m.tension_max * kKiloNewton;
    case kUse1:
    case kUse2:
      return utilisation(row, column - kUse1).value_or(std::nan("")) * 100;
    default:
      return std::nan("");
  }
}

std::optional<double> ComparisonModel::utilisation(const ComparisonRow& row, int crane) const {
  if (!preview_ || !row.ok) return std::nullopt;
  return hook_utilisation(preview_->config.crane.rating,
                          row.metrics.hook_load_max[static_cast<std::size_t>(crane)], crane);
}

QVariant ComparisonModel::utilisationToolTip(const ComparisonRow& row, int crane) const {
  const CraneRating& r = preview_->config.crane.rating;
  const auto limit = hook_load_limit(r, crane);
  if (!limit) return tr("Not rated: give the cranes' rated loads in the case's Ratings.");
  const auto i = static_cast<std::size_t>(crane);
  return tr("Crane %1: peak hook load %2 kN ÷ (rated load %3 kN × derating %4) = %5 %")
      .arg(crane + 1)
      .arg(shown_number(row.metrics.hook_load_max[i] * kKiloNewton, 4),
           shown_number((*r.rated_loads)[i] * kKiloNewton, 4), shown_number(r.tandem_derating, 3),
           QString::number(value(row, kUse1 + crane), 'f', 1));
}

QVariant ComparisonModel::data(const QModelIndex& index, int role) const {
  if (!preview_ || !index.isValid()) return {};
  const ComparisonRow& row = preview_->comparison.at(static_cast<std::size_t>(index.row()));
  const int col = index.column();
  const bool current = row.type == preview_->config.shaper.type;
  switch (role) {
    case Qt::DisplayRole:
      if (col == kShaper) return shaper_display_name(row.type);
      if (!row.ok && col != kDelay) return QStringLiteral("—");
      if (col == kUse1 || col == kUse2) {
        // Blank when not rated; one decimal of a percentage, the lift plan's 1.029 as 102.9.
        const auto u = utilisation(row, col - kUse1);
        return u ? QString::number(*u * 100, 'f', 1) : QString();
      }
      return shown_number(value(row, col), kDigits);
    case SortRole:
      if (col == kShaper) return index.row();
      if (!row.ok && col != kDelay) return std::numeric_limits<double>::infinity();
      return std::isnan(value(row, col)) ? std::numeric_limits<double>::infinity()
                                         : value(row, col);
    case ShaperRole:
      return static_cast<int>(row.type);
    case Qt::TextAlignmentRole:
      return col == kShaper ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                            : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::FontRole:
      if (current) {
        QFont f;
        f.setBold(true);
        return f;
      }
      return {};
    case Qt::BackgroundRole:
      if (current) return QBrush(theme::kSelectedBack);
      return {};
    case Qt::ForegroundRole:
      if (isBest(index.row(), col)) return QBrush(theme::kOk);
      if (row.ok && row.metrics.slack_rope && (col == kLoadMin)) return QBrush(theme::kError);
      if ((col == kUse1 || col == kUse2) && utilisation(row, col - kUse1).value_or(0) > 1)
        return QBrush(theme::kError);
      return {};
    case Qt::ToolTipRole:
      if (!row.ok) return tr("Could not be simulated: %1").arg(QString::fromStdString(row.error));
      if (col == kShaper) return shaper_tooltip(row.type);
      if (col == kLoadMin && row.metrics.slack_rope) return tr("A rope goes slack (tension ≤ 0).");
      if (col == kUse1 || col == kUse2) return utilisationToolTip(row, col - kUse1);
      return {};
    default:
      return {};
  }
}

QVariant ComparisonModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal) return {};
  if (role == Qt::DisplayRole) {
    switch (section) {
      case kShaper:
        return tr("Shaper");
      case kTheta1Max:
        return tr("θ1max\n[°]");
      case kTheta1Res:
        return tr("θ1res\n[°]");
      case kTheta3Max:
        return tr("θ3max\n[°]");
      case kDelay:
        return tr("Delay\n[s]");
      // Short, so that every column fits a small screen: the tooltip names the hook load.
      case kLoadMin:
        return tr("F min\n[kN]");
      case kLoadMax:
        return tr("F max\n[kN]");
      case kUse1:
        return tr("U1\n[%]");
      case kUse2:
        return tr("U2\n[%]");
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case kShaper:
        return tr(
            "The input shaper; the chosen one in bold. Double-click or press Enter on a "
            "row to use that shaper.");
      case kTheta1Max:
        return tr("Largest |θ1 − θ1d| over the whole run.");
      case kTheta1Res:
        return tr("Largest |θ1 − θ1d| once both trolleys have stopped (speed ≤ 1 mm/s).");
      case kTheta3Max:
        return tr("Largest payload tilt |θ3| over the whole run.");
      case kDelay:
        return tr("Time the shaper adds to the move: its last impulse time.");
      case kLoadMin:
        return tr("F min: the smallest hook load (rope tension) of either crane.");
      case kLoadMax:
        return tr("F max: the largest hook load (rope tension) of either crane.");
      case kUse1:
      case kUse2:
        return tr("U%1: crane %1's utilisation, its largest hook load ÷ (rated load × tandem "
                  "derating), as the lift plan gives it; above 100 % it exceeds its limit. Blank "
                  "when the cranes are not rated.")
            .arg(section - kUse1 + 1);
      default:
        return {};
    }
  }
  return {};
}

std::string ComparisonModel::toCsv() const {
  std::ostringstream s;
  s << std::setprecision(10);
  s << "shaper,ok,theta1_max_deg,theta1_res_deg,theta3_max_deg,theta3_res_deg,added_delay_s,"
       "move_end_s,rope_tension_min_n,rope_tension_max_n,slack_rope,hook_load_max_1_n,"
       "hook_load_max_2_n,utilisation_1,utilisation_2,error\n";
  if (!preview_) return s.str();
  for (const ComparisonRow& row : preview_->comparison) {
    const SimMetrics& m = row.metrics;
    std::string err = row.error;
    for (char& ch : err) {
      if (ch == '"' || ch == '\n') ch = '\'';
    }
    s << to_string(row.type) << ',' << (row.ok ? 1 : 0) << ',' << m.theta1_max * kDegPerRad << ','
      << m.theta1_res * kDegPerRad << ',' << m.theta3_max * kDegPerRad << ','
      << m.theta3_res * kDegPerRad << ',' << row.added_delay_s << ',' << m.move_end << ','
      << m.tension_min << ',' << m.tension_max << ',' << (m.slack_rope ? 1 : 0) << ','
      << m.hook_load_max[0] << ',' << m.hook_load_max[1] << ',';
    // Blank when not rated, as in the table.
    for (int i = 0; i < 2; ++i) {
      if (const auto u = utilisation(row, i)) s << *u;
      s << ',';
    }
    s << '"' << err << "\"\n";
  }
  return s.str();
}

}  // namespace dualcrane
