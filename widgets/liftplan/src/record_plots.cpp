// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning record's fit plot: what the swing sensor measured after the test move, the
// damped cosine fitted to it, and the difference between them (a fit that misses a second
// motion shows it there).
#include "plot_axes.hpp"
#include "record_html.hpp"

namespace dualcrane::liftplan {

void paint_record_fit(QPainter& p, const QRectF& area, const RecordFit& f, const PlanText& t) {
  if (f.t_s.empty()) return;
  const double unit = area.width() / 800;
  const QColor c1(31, 119, 180), c2(214, 39, 40), grey(90, 90, 90);
  std::vector<double> t_rel(f.t_s.size()), residual(f.t_s.size());
  for (std::size_t k = 0; k < f.t_s.size(); ++k) {
    t_rel[k] = f.t_s[k] - f.window_start_s;
    residual[k] = f.measured_deg[k] - f.fitted_deg[k];
  }
  const QString x_label = t(QT_TRANSLATE_NOOP("LiftPlan", "time after the test move [s]"));
  const Axes swing{
      t(QT_TRANSLATE_NOOP("LiftPlan", "Free swing: measured and fitted")),
      x_label,
      QStringLiteral("°"),
      {{&t_rel, f.measured_deg, c1, t(QT_TRANSLATE_NOOP("LiftPlan", "measured θ1"))},
       {&t_rel, f.fitted_deg, c2, t(QT_TRANSLATE_NOOP("LiftPlan", "fitted")), Qt::DashLine}}};
  const Axes resid{t(QT_TRANSLATE_NOOP("LiftPlan", "Residuals (measured − fitted)")),
                   x_label,
                   QStringLiteral("°"),
                   {{&t_rel, residual, grey, t(QT_TRANSLATE_NOOP("LiftPlan", "residual"))}}};
  const double h = area.height() / 2;
  draw_axes(p, QRectF(area.left(), area.top(), area.width(), h * 0.94), swing, unit);
  draw_axes(p, QRectF(area.left(), area.top() + h, area.width(), h * 0.94), resid, unit);
}

}  // namespace dualcrane::liftplan
