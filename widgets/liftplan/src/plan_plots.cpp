// SPDX-License-Identifier: GPL-3.0-or-later
// The plan's plots, drawn with QPainter as paths and text (vector graphics in the PDF): the
// trolley trajectory, the swing, the hook loads against their limits, the shaper's sensitivity.
#include "plan_plots.hpp"

#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plot_axes.hpp"

namespace dualcrane::liftplan {
namespace {

// A step of 1, 2 or 5 x 10^k giving about `ticks` intervals over span.
double tick_step(double span, int ticks) {
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

struct Range {
  double lo, hi;
};
Range range_of(const std::vector<Curve>& cs, bool x) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Curve& c : cs)
    for (double v : x ? *c.x : c.y) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(hi > lo)) {
    lo -= 1;
    hi += 1;
  }
  if (!x) {  // a little room above and below the curves
    const double pad = 0.06 * (hi - lo);
    lo -= pad;
    hi += pad;
  }
  return {lo, hi};
}

void draw_ticks(QPainter& p, const QRectF& box, Range xr, Range yr, double unit) {
  const auto px = [&](double v) {
    return box.left() + (v - xr.lo) / (xr.hi - xr.lo) * box.width();
  };
  const auto py = [&](double v) {
    return box.bottom() - (v - yr.lo) / (yr.hi - yr.lo) * box.height();
  };
  const QPen grid(QColor(220, 220, 220), unit * 0.6);
  const double xs = tick_step(xr.hi - xr.lo, 8), ys = tick_step(yr.hi - yr.lo, 5);
  const QFontMetricsF fm(p.font(), p.device());
  for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi + 1e-9 * xs; v += xs) {
    p.setPen(grid);
    p.drawLine(QPointF(px(v), box.top()), QPointF(px(v), box.bottom()));
    p.setPen(Qt::black);
    const QString s = QString::number(std::fabs(v) < 1e-12 ? 0 : v, 'g', 6);
    p.drawText(QPointF(px(v) - fm.horizontalAdvance(s) / 2, box.bottom() + fm.ascent() + unit), s);
  }
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys) {
    p.setPen(grid);
    p.drawLine(QPointF(box.left(), py(v)), QPointF(box.right(), py(v)));
    p.setPen(Qt::black);
    const QString s = QString::number(std::fabs(v) < 1e-12 ? 0 : v, 'g', 6);
    p.drawText(QPointF(box.left() - fm.horizontalAdvance(s) - 2 * unit, py(v) + fm.ascent() / 2.5),
               s);
  }
}

void draw_curves(QPainter& p, const QRectF& box, Range xr, Range yr, const Axes& a, double unit) {
  p.save();
  p.setClipRect(box);
  for (const Curve& c : a.curves) {
    QPainterPath path;
    for (std::size_t k = 0; k < c.y.size(); ++k) {
      const QPointF q(box.left() + ((*c.x)[k] - xr.lo) / (xr.hi - xr.lo) * box.width(),
                      box.bottom() - (c.y[k] - yr.lo) / (yr.hi - yr.lo) * box.height());
      if (k == 0)
        path.moveTo(q);
      else
        path.lineTo(q);
    }
    p.setPen(QPen(c.colour, unit * 1.2, c.style));
    p.drawPath(path);
  }
  p.restore();
}

// The curves' names at the top right, on white so that no curve runs through them.
void draw_legend(QPainter& p, const QRectF& box, const Axes& a, double unit) {
  const QFontMetricsF fm(p.font(), p.device());
  double width = 0;
  for (const Curve& c : a.curves) width = std::max(width, fm.horizontalAdvance(c.label));
  const double line = 14 * unit, gap = 5 * unit;
  const QRectF frame(box.right() - width - line - 4 * gap, box.top() + gap, width + line + 3 * gap,
                     fm.height() * static_cast<double>(a.curves.size()) + gap);
  p.setPen(QPen(QColor(160, 160, 160), unit * 0.6));
  p.setBrush(Qt::white);
  p.drawRect(frame);
  p.setBrush(Qt::NoBrush);
  double y = frame.top() + gap / 2 + fm.ascent();
  for (const Curve& c : a.curves) {
    const double x = frame.left() + gap, mid = y - fm.ascent() / 3;
    p.setPen(QPen(c.colour, unit * 1.2, c.style));
    p.drawLine(QPointF(x, mid), QPointF(x + line, mid));
    p.setPen(Qt::black);
    p.drawText(QPointF(x + line + gap, y), c.label);
    y += fm.height();
  }
}

}  // namespace

void draw_axes(QPainter& p, const QRectF& area, const Axes& a, double unit) {
  const QFontMetricsF fm(p.font(), p.device());
  const QRectF box = area.adjusted(fm.horizontalAdvance(QStringLiteral("-00000")) + 4 * unit,
                                   fm.height() * 1.6, -2 * unit, -fm.height() * 2.4);
  const Range xr = range_of(a.curves, true), yr = range_of(a.curves, false);
  p.setPen(Qt::black);
  QFont bold = p.font();
  bold.setBold(true);
  p.save();
  p.setFont(bold);
  p.drawText(QPointF(box.left(), area.top() + fm.ascent()),
             a.title + QStringLiteral("  [") + a.y_label + QStringLiteral("]"));
  p.restore();
  draw_ticks(p, box, xr, yr, unit);
  draw_curves(p, box, xr, yr, a, unit);
  p.setPen(QPen(Qt::black, unit * 0.8));
  p.drawRect(box);
  p.drawText(
      QPointF(box.center().x() - fm.horizontalAdvance(a.x_label) / 2, area.bottom() - fm.descent()),
      a.x_label);
  draw_legend(p, box, a, unit);
}

namespace {

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [k](double x) { return x * k; });
  return out;
}

}  // namespace

void paint_plots(QPainter& p, const QRectF& page, const LiftPlan& plan, const PlanText& t) {
  const double unit = page.width() / 800;  // a line's width: about 0.2 mm on A4
  const LiftPlanSeries& s = plan.series;
  const QColor c1(31, 119, 180), c2(214, 39, 40), grey(90, 90, 90);

  Axes trajectory{t(QT_TRANSLATE_NOOP("LiftPlan", "Trolley trajectory")),
                  t(QT_TRANSLATE_NOOP("LiftPlan", "time [s]")),
                  QStringLiteral("m"),
                  {{&s.t_s, s.x1_m, c1, t(QT_TRANSLATE_NOOP("LiftPlan", "shaped"))},
                   {&s.t_s, s.x1_reference_m, grey, t(QT_TRANSLATE_NOOP("LiftPlan", "unshaped")),
                    Qt::DashLine}}};
  Axes swing{t(QT_TRANSLATE_NOOP("LiftPlan", "Swing")),
             t(QT_TRANSLATE_NOOP("LiftPlan", "time [s]")),
             QStringLiteral("°"),
             {{&s.t_s, s.theta1_deg, c1, QStringLiteral("θ1 − θ1d")},
              {&s.t_s, s.theta3_deg, c2, QStringLiteral("θ3")}}};
  Axes loads{
      t(QT_TRANSLATE_NOOP("LiftPlan", "Hook loads and limits")),
      t(QT_TRANSLATE_NOOP("LiftPlan", "time [s]")),
      QStringLiteral("kN"),
      {{&s.t_s, scaled(s.load_n[0], 1e-3), c1, t(QT_TRANSLATE_NOOP("LiftPlan", "Crane 1"))},
       {&s.t_s, scaled(s.load_n[1], 1e-3), c2, t(QT_TRANSLATE_NOOP("LiftPlan", "Crane 2"))}}};
  for (std::size_t i = 0; i < 2; ++i) {
    const CranePlan& c = plan.cranes[i];
    const QString label = (i == 0 ? t(QT_TRANSLATE_NOOP("LiftPlan", "limit, crane 1"))
                                  : t(QT_TRANSLATE_NOOP("LiftPlan", "limit, crane 2")));
    std::vector<double> limit(s.t_s.size(), c.rated_load_n * c.derating * 1e-3);
    loads.curves.push_back(
        {&s.t_s, std::move(limit), i == 0 ? c1 : c2, label, i == 0 ? Qt::DashLine : Qt::DotLine});
  }
  std::vector<double> ratio, vibration;
  for (const SensitivityPoint& q : plan.sensitivity) {
    ratio.push_back(q.frequency_ratio);
    vibration.push_back(q.vibration * 100);
  }
  const std::vector<double> vtol(ratio.size(), plan.config.shaper.vtol * 100);
  Axes sensitivity{t(QT_TRANSLATE_NOOP("LiftPlan", "Shaper sensitivity")),
                   t(QT_TRANSLATE_NOOP("LiftPlan", "frequency ratio ω/ωd")),
                   QStringLiteral("%"),
                   {{&ratio, vibration, c1, t(QT_TRANSLATE_NOOP("LiftPlan", "residual vibration"))},
                    {&ratio, vtol, grey, QStringLiteral("Vtol"), Qt::DashLine}}};

  const double h = page.height() / 4;
  const Axes* plots[] = {&trajectory, &swing, &loads, &sensitivity};
  for (int k = 0; k < 4; ++k) {
    if (plots[k]->curves.front().y.empty()) continue;
    draw_axes(p, QRectF(page.left(), page.top() + k * h, page.width(), h * 0.94), *plots[k], unit);
  }
}

}  // namespace dualcrane::liftplan
