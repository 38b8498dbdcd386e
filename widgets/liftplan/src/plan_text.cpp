// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_text.hpp"

#include <stdexcept>

namespace dualcrane::liftplan {

PlanText::PlanText(const QString& language) : chinese_(language == QLatin1String("zh_CN")) {
  if (language == QLatin1String("en")) return;
  // A language asked for must be there: a plan half in English would pass for a translation.
  if (!translator_.load(QStringLiteral("dualcrane_liftplan_") + language,
                        QStringLiteral(":/i18n/liftplan")))
    throw std::runtime_error("the lift plan's catalogue for " + language.toStdString() +
                             " is not in this build");
}

QString PlanText::operator()(const char* source) const {
  const QString s = translator_.translate("LiftPlan", source);
  return s.isEmpty() ? QString::fromUtf8(source) : s;
}

QString fixed(double v, int decimals) {
  return QString::number(v, 'f', decimals);
}

QString esc(const std::string& s) {
  return QString::fromStdString(s).toHtmlEscaped();
}

QString hash_html(const std::string& sha256) {
  return QStringLiteral("<tt><span style=\"font-size:7.5pt\">") + esc(sha256) +
         QStringLiteral("</span></tt>");
}

void Rows::add(const QString& label, const QString& value) {
  html_ += QStringLiteral("<tr><td width=\"%1%\">").arg(label_percent_) + label +
           QStringLiteral("</td><td>") + value + QStringLiteral("</td></tr>");
}

QString Rows::table() const {
  return QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\">") +
         html_ + QStringLiteral("</table>");
}

}  // namespace dualcrane::liftplan
