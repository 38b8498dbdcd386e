// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/rating_group.hpp"

#include <QCheckBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>

#include "dualcrane/widgets/field_editor.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

RatingGroup::RatingGroup(const QString& prefix, QWidget* parent)
    : QGroupBox(parent), prefix_(prefix) {
  setObjectName(prefix + QStringLiteral("rating"));
  set_rating_value(edit_, "rated_loads.0", find_rating_info("rated_loads.0")->default_value);
  auto* form = new QFormLayout(this);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setContentsMargins(6, 4, 6, 4);
  rated_ = named<QCheckBox>(this, prefix + QStringLiteral("rated_loads"));
  form->addRow(rated_);
  // One editor per row of the core's rating table: its label, unit, range and decimals.
  for (const ParamInfo& info : crane_rating_table()) {
    auto* e = new FieldEditor(field_spec_from(info, prefix), this);
    const std::string key = info.key;
    connect(e, &FieldEditor::edited, this, [this, key](const QString&, double v) {
      set_rating_value(edit_, key, v);
      changed();
    });
    e->label()->setWordWrap(true);
    form->addRow(e->label(), e);
    editors_.append(e);
  }
  connect(rated_, &QCheckBox::toggled, this, [this] {
    updateEnabled();
    changed();
  });
  setRating(CraneRating{});
  retranslate();
}

void RatingGroup::changed() {
  const CraneRating now = rating();
  emit ratingEdited(shown_, now);
  shown_ = now;
  emit edited();
}

void RatingGroup::setLocked(bool locked) {
  locked_ = locked;
  updateEnabled();
  retranslate();
}

FieldEditor* RatingGroup::editor(const QString& dotted_key) const {
  for (FieldEditor* e : editors_) {
    if (e->key() == dotted_key) return e;
  }
  return nullptr;
}

void RatingGroup::setRating(const CraneRating& r) {
  const QSignalBlocker block(rated_);
  // Unrated, the loads last shown stay, for checking the box again.
  if (r.rated_loads) edit_.rated_loads = r.rated_loads;
  edit_.tandem_derating = r.tandem_derating;
  rated_->setChecked(r.rated_loads.has_value());
  for (const ParamInfo& info : crane_rating_table())
    editor(prefix_ + QString::fromStdString(info.key))->setValue(*rating_value(edit_, info.key));
  shown_ = rating();
  updateEnabled();
}

CraneRating RatingGroup::rating() const {
  CraneRating r = edit_;
  if (!rated_->isChecked()) r.rated_loads.reset();
  return r;
}

void RatingGroup::updateEnabled() {
  rated_->setEnabled(!locked_);
  for (FieldEditor* e : editors_) {
    // The derating applies whether or not the loads are given; the loads only when rated.
    const bool load = !rating_value(CraneRating{}, e->key().mid(prefix_.size()).toStdString());
    const bool on = !locked_ && (!load || rated_->isChecked());
    e->setEnabled(on);
    e->label()->setEnabled(on);
  }
}

void RatingGroup::retranslate() {
  setTitle(tr("Ratings"));
  rated_->setText(tr("Cranes rated"));
  rated_->setToolTip(
      tr("Checked: each crane's rated load (crane.rated_loads) holds its hook load to rated "
         "load × derating in the plots, the comparison table and the checks before a move. "
         "Unchecked: the cranes are not rated and no hook load is checked."));
  setToolTip(tr("What each crane may carry in the tandem lift: its rated load and the tandem "
                "derating.") +
             (locked_ ? QStringLiteral("\n") +
                            tr("Locked: changed only in commissioning mode (Drives tab), with the "
                               "drives disconnected; each change is recorded.")
                      : QString()));
}

void RatingGroup::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(e);
}

}  // namespace dualcrane
