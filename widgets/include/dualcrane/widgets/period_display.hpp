// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>
#include <array>
#include <optional>

#include "dualcrane/periods.hpp"

class QFrame;
class QLabel;

namespace dualcrane {

// The three period models side by side, the one the shaper uses outlined, so the gap between
// eq. 16, the single pendulum and the exact period is visible at a glance.
class PeriodDisplay : public QWidget {
  Q_OBJECT

 public:
  explicit PeriodDisplay(QWidget* parent = nullptr);

  // `design` only when the design values differ from the plant.
  void setPeriods(const Periods& plant, const std::optional<Periods>& design);
  void setSelected(PeriodModel m);
  void clear();  // values unknown (invalid input): dashes, never stale numbers
  QString valueText(PeriodModel m) const;
  // Why eq. 16 should not be trusted for `p`, in the studio's words (empty when it can be).
  static QString noteText(const Periods& p);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  struct Card {
    QFrame* frame = nullptr;
    QLabel* title = nullptr;
    QLabel* value = nullptr;
  };
  void retranslate();
  void restyle();
  void showPeriods();  // the values and the note of the periods last set, in the current language

  std::array<Card, 3> cards_;
  QLabel* note_ = nullptr;
  PeriodModel selected_ = PeriodModel::Linearized;
  std::optional<Periods> plant_, design_;
};

}  // namespace dualcrane
