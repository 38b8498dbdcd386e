// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/inertia_dialog.hpp"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "dualcrane/messages.hpp"
#include "dualcrane/widgets/block_inertia.hpp"
#include "dualcrane/widgets/number_text.hpp"

namespace dualcrane {

namespace {
// Widths and heights come in millimetres at best: six digits of J are more than they carry.
constexpr int kDigits = 6;
}  // namespace

InertiaDialog::InertiaDialog(double mass, double width, double height, QWidget* parent)
    : QDialog(parent), mass_(mass) {
  setWindowTitle(tr("Payload inertia from a rectangular block"));
  auto* form = new QFormLayout;
  auto make = [this](double v) {
    auto* s = new QDoubleSpinBox(this);
    s->setRange(0.0, 1e4);
    s->setDecimals(3);
    s->setSingleStep(0.1);
    s->setSuffix(QStringLiteral(" m"));
    s->setValue(v);
    connect(s, &QDoubleSpinBox::valueChanged, this, &InertiaDialog::update);
    return s;
  };
  width_ = make(width);
  height_ = make(height);
  form->addRow(tr("Mass <i>m</i>"),
               new QLabel(QString::fromStdString(number_text(mass_, "kg")), this));
  form->addRow(tr("&Width <i>w</i> (along the rail)"), width_);
  form->addRow(tr("&Height <i>h</i>"), height_);
  result_ = new QLabel(this);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(tr("<i>J</i> = <i>m</i>(<i>w</i>² + <i>h</i>²)/12"), result_);

  auto* hint = new QLabel(
      tr("Proposed: ropes fastened at the block's top corners, so w = 2a and h = 2b."), this);
  hint->setWordWrap(true);
  hint->setEnabled(false);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(hint);
  layout->addWidget(buttons);
  update();
}

double InertiaDialog::width() const {
  return width_->value();
}
double InertiaDialog::height() const {
  return height_->value();
}
double InertiaDialog::inertia() const {
  return block_inertia(mass_, width(), height());
}
double InertiaDialog::shownInertia() const {
  return shown_number(inertia(), kDigits).toDouble();
}

void InertiaDialog::update() {
  result_->setText(
      QStringLiteral("<b>%1</b>").arg(shown_number(inertia(), QStringLiteral("kg·m²"), kDigits)));
}

}  // namespace dualcrane
