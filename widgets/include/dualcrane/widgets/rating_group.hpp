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

  // Locked outside commissioning mode (the Drives tab's CommissioningBox): nothing editable.
  void setLocked(bool locked);
  bool locked() const { return locked_; }

  QCheckBox* ratedBox() const { return rated_; }
  FieldEditor* editor(const QString& dotted_key) const;
  const QList<FieldEditor*>& editors() const { return editors_; }

 signals:
  void edited();
  // The same edit, as the rating before and after it (for the commissioning log).
  void ratingEdited(const dualcrane::CraneRating& before, const dualcrane::CraneRating& after);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void updateEnabled();
  void changed();

  QString prefix_;
  QCheckBox* rated_ = nullptr;
  QList<FieldEditor*> editors_;
  // What the editors show: rated loads always set (an unrated crane keeps the last ones shown,
  // for checking the box again); rating() drops them when the box is unchecked.
  CraneRating edit_;
  CraneRating shown_;    // as last set or edited: the "before" of the next edit
  bool locked_ = false;  // the studio locks it at start (MainWindow)
};

}  // namespace dualcrane
