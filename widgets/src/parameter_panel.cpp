// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/parameter_panel.hpp"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QToolButton>

#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/inertia_dialog.hpp"
#include "dualcrane/widgets/rating_group.hpp"
#include "dualcrane/widgets/soft_modal.hpp"

namespace dualcrane {

namespace {
const QString kInertiaKey = QStringLiteral("payload_inertia");
constexpr const char* kRope1 = "rope_lengths.0";
constexpr const char* kRope2 = "rope_lengths.1";
}  // namespace

ParameterPanel::ParameterPanel(const QString& prefix, QWidget* parent)
    : CasePanel(parent), prefix_(prefix) {
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  for (const ParamInfo& info : crane_param_table()) {
    auto* e = new FieldEditor(field_spec_from(info, prefix_), this);
    const std::string key = info.key;
    connect(e, &FieldEditor::edited, this, [this, key](const QString&, double v) {
      // With unequal ropes the rope length l is crane 1's (setting both would undo crane 2's).
      set_param(params_, key == "rope_length" && !equal_ropes(params_) ? kRope1 : key, v);
      emit edited();
    });
    if (QString::fromStdString(info.key) == kInertiaKey) {
      inertia_button_ = new QToolButton(e);
      inertia_button_->setObjectName(QStringLiteral("inertiaBlockButton"));
      connect(inertia_button_, &QToolButton::clicked, this, &ParameterPanel::openInertiaHelper);
      e->addTrailingWidget(inertia_button_);
    }
    form->addRow(e->label(), e);
    editors_.append(e);
    if (key == "rope_length") addRope2Row(form);
  }
  // The rating is the plant's (a design carries no load, CraneParams::rating).
  if (prefix_ == QLatin1String("crane.")) addRatingGroup(form);
  setParams(params_);
  retranslate();
}

// Crane 2's rope right below the rope length: equal to it until edited apart (issue 23).
void ParameterPanel::addRope2Row(QFormLayout* form) {
  auto* e = new FieldEditor(field_spec_from(rope_param_info(1), prefix_), this);
  e->setObjectName(QStringLiteral("rope2Editor"));
  connect(e, &FieldEditor::edited, this, [this](const QString&, double v) {
    set_param(params_, kRope2, v);
    emit edited();
  });
  form->addRow(e->label(), e);
  editors_.append(e);
}

void ParameterPanel::addRatingGroup(QFormLayout* form) {
  rating_ = new RatingGroup(prefix_, this);
  connect(rating_, &RatingGroup::edited, this, [this] {
    params_.rating = rating_->rating();
    emit edited();
  });
  form->addRow(rating_);
}

void ParameterPanel::setParams(const CraneParams& p) {
  params_ = p;
  if (rating_) rating_->setRating(p.rating);
  for (FieldEditor* e : editors_) {
    const std::string key = e->key().mid(prefix_.size()).toStdString();
    // rope_length reads crane 1's rope whether or not the ropes are equal.
    e->setValue(get_param(params_, key == "rope_length" ? kRope1 : key));
  }
}

FieldEditor* ParameterPanel::editor(const QString& dotted_key) const {
  for (FieldEditor* e : editors_) {
    if (e->key() == dotted_key) return e;
  }
  return rating_ ? rating_->editor(dotted_key) : nullptr;
}

void ParameterPanel::clearIssues() {
  for (FieldEditor* e : editors_) e->setIssue({});
  if (rating_) {
    for (FieldEditor* e : rating_->editors()) e->setIssue({});
  }
}

bool ParameterPanel::showIssue(const QString& field, const QString& message) {
  // Crane 1's own rope is edited in the rope length's field.
  const bool rope1 = field == prefix_ + QString::fromLatin1(kRope1) ||
                     field == prefix_ + QStringLiteral("rope_lengths");
  FieldEditor* e = editor(rope1 ? prefix_ + QStringLiteral("rope_length") : field);
  if (!e) return false;
  // Several rules can refuse one field; the operator needs all of them.
  e->setIssue(e->hasIssue() && !e->issue().contains(message)
                  ? e->issue() + QStringLiteral("\n") + message
                  : message);
  return true;
}

void ParameterPanel::openInertiaHelper() {
  InertiaDialog dlg(params_.payload_mass, 2.0 * params_.attachment_half_span,
                    2.0 * params_.com_offset, this);
  if (run_dialog(dlg) != QDialog::Accepted) return;
  FieldEditor* e = editor(prefix_ + kInertiaKey);
  if (!e) return;
  // The figure the dialog showed, not the 12 digits behind it: "666.666666667 kg·m²" is no
  // more true to a block measured in centimetres and does not fit the field.
  params_.payload_inertia = dlg.shownInertia();
  e->setValue(params_.payload_inertia);
  emit edited();
}

void ParameterPanel::retranslate() {
  if (inertia_button_) {
    inertia_button_->setText(tr("Block…"));
    inertia_button_->setToolTip(tr("Compute J for a rectangular block: J = m (w² + h²) / 12"));
    inertia_button_->setAccessibleName(tr("Inertia of a rectangular block"));
  }
}

}  // namespace dualcrane
