// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGroupBox>
#include <QList>
#include <array>

#include "dualcrane/params.hpp"

class QCheckBox;

namespace dualcrane {

class FieldEditor;

// "Ratings": each crane's rated load (crane.rated_loads) and the tandem derating, editors from
// crane_rating_table() (labels, units, ranges). The rated loads are optional: with "Cranes
// rated" unchecked the crane has none (no hook load is held against a limit) and the loads
// stay here for checking it again. Values are checked by the config's validate(), not here.
class RatingGroup : public QGroupBox {
  Q_OBJECT

 public:
  explicit RatingGroup(const QString& prefix, QWidget* parent = nullptr);

  void setRating(const CraneRating& r);  // emits nothing
  CraneRating rating() const;

  QCheckBox* ratedBox() const { return rated_; }
  FieldEditor* editor(const QString& dotted_key) const;
  const QList<FieldEditor*>& editors() const { return editors_; }

 signals:
  void edited();

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void updateEnabled();

  QString prefix_;
  QCheckBox* rated_ = nullptr;
  QList<FieldEditor*> editors_;
  std::array<double, 2> loads_{};
  double derating_ = CraneRating{}.tandem_derating;
};

}  // namespace dualcrane
