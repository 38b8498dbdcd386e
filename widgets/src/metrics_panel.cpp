// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/metrics_panel.hpp"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "display_names.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "run_series.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

constexpr double kKiloNewton = 1e-3;
// Below this a residual constraint error is round-off; above it the numbers deserve doubt.
constexpr double kResidualWarning = 1e-6;

double metric_value(const SimMetrics& m, const CraneRating& rating, int which) {
  switch (which) {
    case MetricsPanel::kTheta1Max:
      return m.theta1_max * kDegPerRad;
    case MetricsPanel::kTheta1Res:
      return m.theta1_res * kDegPerRad;
    case MetricsPanel::kTheta3Max:
      return m.theta3_max * kDegPerRad;
    case MetricsPanel::kTheta3Res:
      return m.theta3_res * kDegPerRad;
    case MetricsPanel::kMoveEnd:
      return m.move_end;
    case MetricsPanel::kLoadMin:
      return m.tension_min * kKiloNewton;
    case MetricsPanel::kLoadMax:
      return m.tension_max * kKiloNewton;
    case MetricsPanel::kUtil1:
    case MetricsPanel::kUtil2: {
      const int i = which - MetricsPanel::kUtil1;
      const auto u = hook_utilisation(rating, m.hook_load_max[static_cast<std::size_t>(i)], i);
      return u ? 100 * *u : std::nan("");
    }
    default:
      return std::nan("");
  }
}

QString unit(int which) {
  switch (which) {
    case MetricsPanel::kMoveEnd:
      return QStringLiteral(" s");
    case MetricsPanel::kLoadMin:
    case MetricsPanel::kLoadMax:
      return QStringLiteral(" kN");
    case MetricsPanel::kUtil1:
    case MetricsPanel::kUtil2:
      return QStringLiteral(" %");
    default:
      return QStringLiteral("°");
  }
}

QLabel* cell(QWidget* parent, Qt::Alignment a = Qt::AlignRight | Qt::AlignVCenter) {
  auto* l = new QLabel(parent);
  l->setAlignment(a);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return l;
}

}  // namespace

MetricsPanel::MetricsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("metricsPanel"));
  auto* grid = new QGridLayout;
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setHorizontalSpacing(12);
  grid->setVerticalSpacing(3);
  head_unshaped_ = cell(this);
  head_shaped_ = cell(this);
  head_change_ = cell(this);
  for (QLabel* h : {head_unshaped_, head_shaped_, head_change_}) {
    QFont f = h->font();
    f.setBold(true);
    h->setFont(f);
  }
  grid->addWidget(head_unshaped_, 0, 1);
  grid->addWidget(head_shaped_, 0, 2);
  grid->addWidget(head_change_, 0, 3);
  for (int i = 0; i < kCount; ++i) {
    Row& r = rows_[static_cast<std::size_t>(i)];
    r.name = cell(this, Qt::AlignLeft | Qt::AlignVCenter);
    r.unshaped = cell(this);
    r.shaped = cell(this);
    r.change = cell(this);
    QFont f = r.shaped->font();
    f.setBold(true);
    r.shaped->setFont(f);
    for (QLabel* l : {r.name, r.unshaped, r.shaped, r.change}) l->setVisible(i < kUtil1);
    grid->addWidget(r.name, i + 1, 0);
    grid->addWidget(r.unshaped, i + 1, 1);
    grid->addWidget(r.shaped, i + 1, 2);
    grid->addWidget(r.change, i + 1, 3);
  }
  grid->setColumnStretch(0, 1);

  warnings_ = new QLabel(this);
  warnings_->setWordWrap(true);
  warnings_->setTextFormat(Qt::RichText);
  stale_ = message_label(this, theme::kWarning);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(grid);
  layout->addWidget(stale_);
  layout->addWidget(warnings_);
  for (Row& r : rows_) {
    r.unshaped->setText(QStringLiteral("—"));
    r.shaped->setText(QStringLiteral("—"));
  }
  retranslate();
}

void MetricsPanel::showPreview(const PreviewResult& r) {
  shaper_ = r.config.shaper.type;
  const SimMetrics& u = r.unshaped.sim.metrics;
  const SimMetrics& s = r.shaped.sim.metrics;
  const CraneRating& rating = r.config.crane.rating;
  for (int i = 0; i < kCount; ++i) {
    Row& row = rows_[static_cast<std::size_t>(i)];
    const double vu = metric_value(u, rating, i), vs = metric_value(s, rating, i);
    if (i >= kUtil1) {
      // Unrated cranes have no utilisation: no row. Over the limit is said in red.
      for (QLabel* l : {row.name, row.unshaped, row.shaped, row.change})
        l->setVisible(rating.rated_loads.has_value());
      row.unshaped->setStyleSheet(vu > 100 ? theme::text_style(theme::kError) : QString());
      row.shaped->setStyleSheet(vs > 100 ? theme::text_style(theme::kError, true) : QString());
    }
    // Significant digits: with fixed decimals a residual of 0.006° and one of 0.014° read
    // alike. Times to the hundredth of a second over a move of tens of seconds.
    const int digits = i == kMoveEnd ? 4 : 3;
    row.unshaped->setText(shown_number(vu, digits) + unit(i));
    row.shaped->setText(shown_number(vs, digits) + unit(i));
    QString change;
    if (i <= kTheta3Res && vu > 0) {
      change = QStringLiteral("%1 %").arg(100.0 * (vs - vu) / vu, 0, 'f', 0);
    } else if (i == kMoveEnd) {
      change = (vs >= vu ? QStringLiteral("+") : QString()) + shown_number(vs - vu, 3) +
               QStringLiteral(" s");
    }
    row.change->setText(change);
  }

  footer_ = Footer{s.slack_rope || u.slack_rope, std::max(s.residual_max, u.residual_max),
                   r.shaped.shaper.duration(), r.compute_ms};
  retranslate();
}

void MetricsPanel::showFooter() {
  if (!footer_) return;
  QStringList w;
  const auto warn = [&w](const QString& text) {
    w << theme::coloured(QStringLiteral("⚠ ") + text.toHtmlEscaped(), theme::kError);
  };
  if (footer_->slack) warn(tr("A rope goes slack (tension ≤ 0): the model no longer holds."));
  if (footer_->residual_m > kResidualWarning) {
    warn(tr("Constraint residual %1 m: the simulation is not trustworthy.")
             .arg(shown_number(footer_->residual_m)));
  }
  w << tr("Max constraint residual %1 m · shaper adds %2 s · preview %3 ms")
           .arg(shown_number(footer_->residual_m, 2), shown_number(footer_->shaper_s))
           .arg(footer_->compute_ms, 0, 'f', 0);
  warnings_->setText(w.join(QStringLiteral("<br>")));
}

void MetricsPanel::setStale(bool stale) {
  stale_->setVisible(stale);
}

QString MetricsPanel::shapedText(Metric m) const {
  return rows_[static_cast<std::size_t>(m)].shaped->text();
}
QString MetricsPanel::unshapedText(Metric m) const {
  return rows_[static_cast<std::size_t>(m)].unshaped->text();
}
QString MetricsPanel::warningsText() const {
  return warnings_->text();
}

void MetricsPanel::retranslate() {
  head_unshaped_->setText(tr("Unshaped"));
  head_shaped_->setText(shaper_display_name(shaper_));
  head_change_->setText(tr("Change"));
  const QString names[kCount] = {tr("Swing θ1max"),    tr("Residual θ1res"), tr("Tilt θ3max"),
                                 tr("Residual θ3res"), tr("Move ends"),      tr("Hook load min"),
                                 tr("Hook load max"),  tr("Utilisation U1"), tr("Utilisation U2")};
  for (int i = 0; i < kCount; ++i) rows_[static_cast<std::size_t>(i)].name->setText(names[i]);
  stale_->setText(
      tr("Showing the last valid input: the edited values are refused (see the marked fields)."));
  showFooter();
}

void MetricsPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

}  // namespace dualcrane
