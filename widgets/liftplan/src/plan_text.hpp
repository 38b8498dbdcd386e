// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QFont>
#include <QPainter>
#include <QString>
#include <QTranslator>
#include <functional>
#include <string>
#include <vector>

// The plan's texts in its own language, whatever language the program around it shows: the
// catalogue ":/i18n/liftplan/dualcrane_liftplan_<code>.qm", context "LiftPlan". Sources mark
// each text with QT_TRANSLATE_NOOP("LiftPlan", ...) so lupdate finds it.
namespace dualcrane::liftplan {

class PlanText {
 public:
  explicit PlanText(const QString& language);
  QString operator()(const char* source) const;
  bool chinese() const { return chinese_; }

 private:
  QTranslator translator_;
  bool chinese_ = false;
};

// The documents' face at `points`: a CJK face first for Chinese (lift_plan_pdf.cpp).
QFont plan_font(const PlanText& t, double points);
// A page's footer line, right-aligned below the text area `page` (lift_plan_pdf.cpp).
void paint_footer_text(QPainter& p, const QSizeF& page, const QString& s);
// Paints one page of plots into the text area `page`.
using PagePainter = std::function<void(QPainter& p, const QSizeF& page)>;
// The documents' A4 PDF (lift_plan_pdf.cpp): `html` laid out by QTextDocument in the plan's
// fonts and margins, then each of `plots` on a page of its own, `footer` at every page's foot.
QByteArray render_a4_pdf(const PlanText& t, const QString& title, const std::string& version,
                         const QString& html, const QString& footer,
                         const std::vector<PagePainter>& plots);

// The documents' HTML pieces (plan_text.cpp), for the lift plan and the record alike.
QString esc(const std::string& s);  // the text, HTML-escaped
// A SHA-256 in full on one line: 64 hex digits fit the value column at 7.5 pt.
QString hash_html(const std::string& sha256);
// A two-column table of label and value, the labels `label_percent` of its width.
class Rows {
 public:
  explicit Rows(int label_percent = 30) : label_percent_(label_percent) {}
  void add(const QString& label, const QString& value);
  QString table() const;

 private:
  int label_percent_;
  QString html_;
};

// A figure with `decimals` digits after the point, "." in every language: "10.000".
QString fixed(double v, int decimals);

}  // namespace dualcrane::liftplan
