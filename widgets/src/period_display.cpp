// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/period_display.hpp"

#include <QEvent>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "display_names.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

constexpr std::array<PeriodModel, 3> kModels{PeriodModel::Linearized, PeriodModel::Formula16,
                                             PeriodModel::SinglePendulum};

std::size_t slot(PeriodModel m) {
  for (std::size_t i = 0; i < kModels.size(); ++i) {
    if (kModels[i] == m) return i;
  }
  return 0;
}

double pick(const Periods& p, PeriodModel m) {
  switch (m) {
    case PeriodModel::Linearized:
      return p.linearized_s;
    case PeriodModel::Formula16:
      return p.formula16_valid ? p.formula16_s : std::nan("");
    case PeriodModel::SinglePendulum:
      return p.single_pendulum_s;
  }
  return std::nan("");
}

QString seconds(double v) {
  return std::isfinite(v) ? QStringLiteral("%1 s").arg(v, 0, 'f', 3)
                          : PeriodDisplay::tr("n/a", "no period");
}

}  // namespace

PeriodDisplay::PeriodDisplay(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->setSpacing(4);
  auto* row = new QHBoxLayout;
  row->setSpacing(6);
  for (Card& c : cards_) {
    c.frame = named<QFrame>(this, QStringLiteral("periodCard"));
    auto* col = new QVBoxLayout(c.frame);
    col->setContentsMargins(6, 4, 6, 4);
    col->setSpacing(0);
    c.title = new QLabel(c.frame);
    QFont tf = c.title->font();
    tf.setPointSizeF(tf.pointSizeF() * 0.85);
    c.title->setFont(tf);
    c.title->setAlignment(Qt::AlignCenter);
    c.value = new QLabel(QStringLiteral("—"), c.frame);
    QFont vf = c.value->font();
    vf.setBold(true);
    vf.setPointSizeF(vf.pointSizeF() * 1.15);
    c.value->setFont(vf);
    c.value->setAlignment(Qt::AlignCenter);
    c.value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    col->addWidget(c.title);
    col->addWidget(c.value);
    row->addWidget(c.frame, 1);
  }
  outer->addLayout(row);
  note_ = message_label(this, theme::kWarning);
  outer->addWidget(note_);
  retranslate();
  restyle();
}

QString PeriodDisplay::noteText(const Periods& p) {
  QStringList parts;
  for (const Formula16Note& n : p.formula16_notes) {
    switch (n.kind) {
      case Formula16Caveat::NoRealRoot:
        parts << tr("eq. 16 has no real value here (a square root of a negative number)");
        break;
      case Formula16Caveat::CentreBeyondRotation:
        parts << tr("eq. 16 has no meaning here: its numerator is %1 m ≤ 0 (the centre of mass "
                    "is at or beyond the payload's centre of rotation); use the exact period")
                     .arg(shown_number(n.value));
        break;
      case Formula16Caveat::LargeAngle:
        parts << tr("eq. 16 assumes small rope angles, but θ1 = %1° at rest")
                     .arg(shown_number(n.value));
        break;
      case Formula16Caveat::IgnoresInertia:
        parts << tr("eq. 16 ignores the payload inertia J = %1")
                     .arg(shown_number(n.value, QStringLiteral("kg·m²")));
        break;
      case Formula16Caveat::Deviates:
        parts << tr("eq. 16 gives %1, the exact period %2 (%3 %)")
                     .arg(shown_number(p.formula16_s, QStringLiteral("s"), 4),
                          shown_number(p.linearized_s, QStringLiteral("s"), 4),
                          QString::asprintf("%+.2f", 100 * n.value));
        break;
    }
  }
  return parts.join(tr("; ", "between the reasons of the eq. 16 note"));
}

void PeriodDisplay::setPeriods(const Periods& plant, const std::optional<Periods>& design) {
  plant_ = plant;
  design_ = design;
  showPeriods();
}

void PeriodDisplay::showPeriods() {
  if (!plant_) return;
  const Periods& plant = *plant_;
  for (PeriodModel m : kModels) {
    Card& c = cards_[slot(m)];
    QString text = seconds(pick(plant, m));
    if (design_) text += QStringLiteral("\n") + tr("design %1").arg(seconds(pick(*design_, m)));
    c.value->setText(text);
  }
  const Periods& shown = design_ ? *design_ : plant;
  QString note = noteText(shown);
  if (note.isEmpty() && !plant.formula16_valid) note = noteText(plant);
  note_->setText(note);
  note_->setVisible(!note.isEmpty());
  cards_[slot(PeriodModel::Formula16)].value->setToolTip(note);
}

void PeriodDisplay::clear() {
  plant_.reset();
  design_.reset();
  for (Card& c : cards_) c.value->setText(QStringLiteral("—"));
  note_->clear();
  note_->setVisible(false);
}

QString PeriodDisplay::valueText(PeriodModel m) const {
  return cards_[slot(m)].value->text();
}

void PeriodDisplay::setSelected(PeriodModel m) {
  selected_ = m;
  restyle();
}

void PeriodDisplay::restyle() {
  for (PeriodModel m : kModels) {
    Card& c = cards_[slot(m)];
    const bool on = m == selected_;
    c.frame->setStyleSheet(
        on ? QStringLiteral("QFrame#periodCard { border: 2px solid %1; border-radius: 4px;"
                            " background: %2; }")
                 .arg(theme::css(theme::kInfo), theme::css(theme::kSelectedBack))
           : QStringLiteral("QFrame#periodCard { border: 1px solid %1; border-radius: 4px; }")
                 .arg(theme::css(theme::kEdge)));
  }
}

void PeriodDisplay::retranslate() {
  cards_[slot(PeriodModel::Linearized)].title->setText(tr("Exact (linearised)"));
  cards_[slot(PeriodModel::Formula16)].title->setText(tr("Paper eq. 16"));
  cards_[slot(PeriodModel::SinglePendulum)].title->setText(tr("Single pendulum"));
  cards_[slot(PeriodModel::Linearized)].frame->setToolTip(
      tr("Small-swing period of the full one-degree-of-freedom model, linearised about its "
         "equilibrium; includes the payload inertia J."));
  cards_[slot(PeriodModel::Formula16)].frame->setToolTip(
      tr("The paper's approximation (eq. 16): equal trolley speeds, θ1 ≈ −θ2, θ3 ≈ 0, J = 0."));
  cards_[slot(PeriodModel::SinglePendulum)].frame->setToolTip(
      tr("2π √(l/g): what a single-crane shaper would assume."));
  showPeriods();  // the values' "design" line and the note
}

void PeriodDisplay::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

}  // namespace dualcrane
