// SPDX-License-Identifier: GPL-3.0-or-later
// The lift plan's PDF: A4, the text pages laid out by QTextDocument, then the plots.
#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <cmath>

#include "dualcrane/files.hpp"
#include "dualcrane/liftplan/lift_plan_document.hpp"
#include "plan_html.hpp"
#include "plan_plots.hpp"
#include "record_html.hpp"

namespace dualcrane::liftplan {
// Chinese text needs a CJK face first: a Latin face first would take the digits and letters
// and leave the Chinese to a fallback of the platform's choosing.
QFont plan_font(const PlanText& t, double points) {
  QFont f;
  f.setFamilies(
      t.chinese()
          ? QStringList{QStringLiteral("WenQuanYi Micro Hei"), QStringLiteral("DejaVu Sans")}
          : QStringList{QStringLiteral("DejaVu Sans"), QStringLiteral("WenQuanYi Micro Hei")});
  f.setPointSizeF(points);
  return f;
}

void paint_footer_text(QPainter& p, const QSizeF& page, const QString& s) {
  p.save();
  QFont f = p.font();
  f.setPointSizeF(7);
  p.setFont(f);
  p.setPen(QColor(110, 110, 110));
  p.drawText(QRectF(0, page.height() + 2, page.width(), 60), Qt::AlignRight | Qt::AlignTop, s);
  p.restore();
}

constexpr int kPlanDpi = 300;

QByteArray render_a4_pdf(const PlanText& t, const QString& title, const std::string& version,
                         const QString& html, const QString& footer,
                         const std::vector<PagePainter>& plots) {
  QByteArray bytes;
  QBuffer buf(&bytes);
  buf.open(QIODevice::WriteOnly);
  QPdfWriter w(&buf);
  w.setPageSize(QPageSize(QPageSize::A4));
  w.setResolution(kPlanDpi);
  // The bottom margin holds the footer below the text area.
  w.setPageMargins(QMarginsF(15, 15, 15, 18), QPageLayout::Millimeter);
  w.setTitle(title);
  w.setCreator(QStringLiteral("dualcrane ") + QString::fromStdString(version));
  const QRect area = w.pageLayout().paintRectPixels(kPlanDpi);
  // The footer's band: 5 mm of the bottom margin.
  const QSizeF page(area.width(), area.height() - std::lround(5.0 / 25.4 * kPlanDpi));

  QPainter p(&w);
  p.setFont(plan_font(t, 8));
  QTextDocument doc;
  doc.documentLayout()->setPaintDevice(&w);
  doc.setDefaultFont(plan_font(t, 9));
  doc.setHtml(html);
  doc.setPageSize(page);
  for (int i = 0; i < doc.pageCount(); ++i) {
    if (i > 0) w.newPage();
    p.save();
    p.translate(0, -i * page.height());
    doc.drawContents(&p, QRectF(0, i * page.height(), page.width(), page.height()));
    p.restore();
    paint_footer_text(p, page, footer);
  }
  for (const PagePainter& plot : plots) {
    w.newPage();
    plot(p, page);
    paint_footer_text(p, page, footer);
  }
  p.end();
  buf.close();
  return bytes;
}

QByteArray render_lift_plan_pdf(const PlanDocument& d) {
  const PlanText t(d.language);
  // Each page's footer names the plan it belongs to: its date, config file and the start of the
  // config's hash (a page that comes loose still says which plan it is of).
  const QString footer = QString::fromStdString(d.identity.date + "  " + d.identity.config.name +
                                                "  " + d.identity.config.sha256.substr(0, 16));
  std::vector<PagePainter> plots{[&](QPainter& p, const QSizeF& page) {
    paint_plots(p, QRectF(QPointF(0, 0), page), *d.plan, t);
  }};
  if (d.record && !d.record->fit.t_s.empty()) {
    plots.push_back([&](QPainter& p, const QSizeF& page) {
      paint_record_fit(p, QRectF(0, 0, page.width(), page.height() * 0.6), d.record->fit, t);
    });
  }
  if (d.plan->robustness.available) {
    plots.push_back([&](QPainter& p, const QSizeF& page) {
      paint_robustness(p, QRectF(QPointF(0, 0), page), *d.plan, t);
    });
  }
  return render_a4_pdf(t, t(QT_TRANSLATE_NOOP("LiftPlan", "Tandem lift plan")),
                       d.identity.software_version, plan_html(d, t), footer, plots);
}

void write_lift_plan_pdf(const PlanDocument& d, const std::string& path,
                         const std::vector<std::string>& inputs) {
  const OutputFile out{"--out", inputs};
  check_output_file(path, out);
  const QByteArray pdf = render_lift_plan_pdf(d);
  write_file_atomically(path, pdf.toStdString(), out);
}

}  // namespace dualcrane::liftplan
