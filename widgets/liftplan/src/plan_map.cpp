// SPDX-License-Identifier: GPL-3.0-or-later
// The robustness map: theta1res over rope length x trolley spacing, each grid point a cell
// coloured by its value and labelled with it, and the box's worst cases in words.
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "dualcrane/liftplan/lift_plan_document.hpp"
#include "plan_plots.hpp"

namespace dualcrane::liftplan {
namespace {

// White at 0 to a dark red at the box's worst; grey where the plant could not be simulated.
QColor cell_colour(double v, double worst) {
  if (!std::isfinite(v)) return QColor(200, 200, 200);
  const double k = worst > 0 ? std::clamp(v / worst, 0.0, 1.0) : 0.0;
  return QColor::fromRgbF(static_cast<float>(1.0 - 0.25 * k), static_cast<float>(1.0 - 0.8 * k),
                          static_cast<float>(1.0 - 0.8 * k));
}

void paint_cells(QPainter& p, const QRectF& box, const RobustnessMap& m) {
  const int n = kMapSteps;
  const double w = box.width() / n, h = box.height() / n;
  QFont small = p.font();
  small.setPointSizeF(6);
  p.save();
  p.setFont(small);
  for (int i = 0; i < n; ++i) {    // rope length, bottom to top
    for (int j = 0; j < n; ++j) {  // spacing, left to right
      const double v = m.theta1_res_deg[static_cast<std::size_t>(i * n + j)];
      const QRectF cell(box.left() + j * w, box.bottom() - (i + 1) * h, w, h);
      p.fillRect(cell, cell_colour(v, m.worst_theta1_res_deg));
      p.setPen(QColor(120, 120, 120));
      p.drawRect(cell);
      p.setPen(Qt::black);
      p.drawText(cell, Qt::AlignCenter, std::isfinite(v) ? fixed(v, 3) : QStringLiteral("–"));
    }
  }
  p.restore();
}

void paint_axes(QPainter& p, const QRectF& box, const RobustnessMap& m, const PlanText& t) {
  const int n = kMapSteps;
  const QFontMetricsF fm(p.font(), p.device());
  const double w = box.width() / n, h = box.height() / n;
  for (int j = 0; j < n; ++j) {
    const QString s = fixed(m.spacing_m[static_cast<std::size_t>(j)], 3);
    p.drawText(QPointF(box.left() + (j + 0.5) * w - fm.horizontalAdvance(s) / 2,
                       box.bottom() + fm.height()),
               s);
  }
  for (int i = 0; i < n; ++i) {
    const QString s = fixed(m.rope_m[static_cast<std::size_t>(i)], 3);
    p.drawText(QPointF(box.left() - fm.horizontalAdvance(s) - fm.height() / 3,
                       box.bottom() - (i + 0.5) * h + fm.ascent() / 2.5),
               s);
  }
  const QString x = t(QT_TRANSLATE_NOOP("LiftPlan", "trolley spacing D [m]"));
  p.drawText(
      QPointF(box.center().x() - fm.horizontalAdvance(x) / 2, box.bottom() + 2.2 * fm.height()), x);
  p.save();
  p.translate(box.left() - fm.horizontalAdvance(QStringLiteral("00.000")) - 1.6 * fm.height(),
              box.center().y());
  p.rotate(-90);
  const QString y = t(QT_TRANSLATE_NOOP("LiftPlan", "rope length l [m]"));
  p.drawText(QPointF(-fm.horizontalAdvance(y) / 2, 0), y);
  p.restore();
}

QStringList worst_lines(const LiftPlan& plan, const PlanText& t) {
  const RobustnessMap& m = plan.robustness;
  return {
      t(QT_TRANSLATE_NOOP("LiftPlan",
                          "Box: rope length %1 … %2 m (± %3 %), trolley spacing %4 … %5 m "
                          "(± %6 m); the shaper as designed for the nominal plant."))
          .arg(fixed(m.rope_range_m[0], 3), fixed(m.rope_range_m[1], 3),
               fixed(m.uncertainty.rope_fraction * 100, 1), fixed(m.spacing_range_m[0], 3),
               fixed(m.spacing_range_m[1], 3), fixed(m.uncertainty.spacing_m, 3)),
      t(QT_TRANSLATE_NOOP("LiftPlan", "Worst θ1res over the box: %1° at l = %2 m, D = %3 m."))
          .arg(fixed(m.worst_theta1_res_deg, 4), fixed(m.worst_theta1_res_at[0], 3),
               fixed(m.worst_theta1_res_at[1], 3)),
      t(QT_TRANSLATE_NOOP("LiftPlan", "Largest hook load over the box: %1 at l = %2 m, D = %3 m."))
          .arg(kn_text(m.worst_hook_load_n), fixed(m.worst_hook_load_at[0], 3),
               fixed(m.worst_hook_load_at[1], 3)),
  };
}

}  // namespace

void paint_robustness(QPainter& p, const QRectF& page, const LiftPlan& plan, const PlanText& t) {
  const RobustnessMap& m = plan.robustness;
  if (!m.available) return;
  const QFontMetricsF fm(p.font(), p.device());
  QFont bold = p.font();
  bold.setBold(true);
  p.save();
  p.setFont(bold);
  p.drawText(QPointF(page.left(), page.top() + fm.ascent()),
             t(QT_TRANSLATE_NOOP("LiftPlan", "Robustness map: θ1res [°]")));
  p.restore();
  const double side = std::min(page.width() * 0.8, page.height() * 0.55);
  const QRectF box(page.left() + (page.width() - side) / 2 + 2 * fm.height(),
                   page.top() + 2 * fm.height(), side, side);
  paint_cells(p, box, m);
  paint_axes(p, box, m, t);
  double y = box.bottom() + 4 * fm.height();
  for (const QString& line : worst_lines(plan, t)) {
    const QRectF r(page.left(), y, page.width(), 3 * fm.height());
    QRectF used;
    p.drawText(r, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, line, &used);
    y += used.height() + fm.height() / 2;
  }
}

}  // namespace dualcrane::liftplan
