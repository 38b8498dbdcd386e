// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning record's PDF: A4, the text pages laid out by QTextDocument, then the fit
// plot, each page's footer naming the record (date, crane, config hash).
#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <cmath>

#include "dualcrane/files.hpp"
#include "dualcrane/liftplan/commissioning_document.hpp"
#include "record_html.hpp"

namespace dualcrane::liftplan {
namespace {

constexpr int kRecordDpi = 300;

QString record_footer(const CommissioningRecord& r) {
  const RecordIdentity& id = r.identity;
  return QString::fromStdString(id.date + "  " +
                                (id.crane_name.empty() ? "" : id.crane_name + "  ") +
                                id.config.name + "  " + id.config.sha256.substr(0, 16));
}

QString record_document_html(const CommissioningRecord& r, const PlanText& t) {
  return QStringLiteral("<html><body><h1>") +
         t(QT_TRANSLATE_NOOP("LiftPlan", "Commissioning record")) + QStringLiteral("</h1>") +
         record_sections_html(r, t, QStringLiteral("h3")) + record_signoff_html(t) +
         QStringLiteral("</body></html>");
}

}  // namespace

QByteArray render_commissioning_record_pdf(const CommissioningRecord& r, const QString& language) {
  const PlanText t(language);
  QByteArray bytes;
  QBuffer buf(&bytes);
  buf.open(QIODevice::WriteOnly);
  QPdfWriter w(&buf);
  w.setPageSize(QPageSize(QPageSize::A4));
  w.setResolution(kRecordDpi);
  w.setPageMargins(QMarginsF(15, 15, 15, 18), QPageLayout::Millimeter);
  w.setTitle(t(QT_TRANSLATE_NOOP("LiftPlan", "Commissioning record")));
  w.setCreator(QStringLiteral("dualcrane ") + QString::fromStdString(r.identity.software_version));
  const QRect area = w.pageLayout().paintRectPixels(kRecordDpi);
  const QSizeF page(area.width(), area.height() - std::lround(5.0 / 25.4 * kRecordDpi));
  const QString footer = record_footer(r);

  QPainter p(&w);
  p.setFont(plan_font(t, 8));
  QTextDocument doc;
  doc.documentLayout()->setPaintDevice(&w);
  doc.setDefaultFont(plan_font(t, 9));
  doc.setHtml(record_document_html(r, t));
  doc.setPageSize(page);
  for (int i = 0; i < doc.pageCount(); ++i) {
    if (i > 0) w.newPage();
    p.save();
    p.translate(0, -i * page.height());
    doc.drawContents(&p, QRectF(0, i * page.height(), page.width(), page.height()));
    p.restore();
    paint_footer_text(p, page, footer);
  }
  if (!r.fit.t_s.empty()) {
    w.newPage();
    paint_record_fit(p, QRectF(0, 0, page.width(), page.height() * 0.6), r.fit, t);
    paint_footer_text(p, page, footer);
  }
  p.end();
  buf.close();
  return bytes;
}

void write_commissioning_record_pdf(const CommissioningRecord& r, const QString& language,
                                    const std::string& path, const std::vector<std::string>& inputs,
                                    const std::string& field) {
  const OutputFile out{field, inputs};
  check_output_file(path, out);
  const QByteArray pdf = render_commissioning_record_pdf(r, language);
  write_file_atomically(path, pdf.toStdString(), out);
}

}  // namespace dualcrane::liftplan
