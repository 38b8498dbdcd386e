// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFont>
#include <QPainter>
#include <QString>
#include <QTranslator>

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

// A figure with `decimals` digits after the point, "." in every language: "10.000".
QString fixed(double v, int decimals);

}  // namespace dualcrane::liftplan
