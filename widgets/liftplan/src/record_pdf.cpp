// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning record's PDF: the documents' A4 pages (render_a4_pdf), the text, then the
// fit plot, each page's footer naming the record (date, crane, config hash).
#include <QPainter>
#include <vector>

#include "dualcrane/files.hpp"
#include "dualcrane/liftplan/commissioning_document.hpp"
#include "record_html.hpp"

namespace dualcrane::liftplan {
namespace {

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
  std::vector<PagePainter> plots;
  if (!r.fit.t_s.empty()) {
    plots.push_back([&](QPainter& p, const QSizeF& page) {
      paint_record_fit(p, QRectF(0, 0, page.width(), page.height() * 0.6), r.fit, t);
    });
  }
  return render_a4_pdf(t, t(QT_TRANSLATE_NOOP("LiftPlan", "Commissioning record")),
                       r.identity.software_version, record_document_html(r, t), record_footer(r),
                       plots);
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
