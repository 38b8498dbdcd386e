// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/run_result_text.hpp"

#include <QCoreApplication>

#include "dualcrane/widgets/number_text.hpp"

namespace dualcrane {
namespace {

QString result_tr(const char* text) {
  return QCoreApplication::translate("dualcrane::DriveConsole", text);
}

QString result_deg(const std::optional<double>& v) {
  return v ? shown_number(*v) + QStringLiteral("°") : QStringLiteral("—");
}

QString result_kn(const std::optional<double>& v) {
  return v ? QString::number(*v * 1e-3, 'f', 2) + QStringLiteral(" kN") : QStringLiteral("—");
}

QString result_row(const QString& what, const QString& p, const QString& m,
                   const QString& extra = {}) {
  return QStringLiteral(
             "<tr><td>%1</td><td align=right>&nbsp;%2&nbsp;</td>"
             "<td align=right>&nbsp;%3&nbsp;</td><td>%4</td></tr>")
      .arg(what, p, m, extra);
}

template <class F>
auto result_pick(const std::optional<RunResult>& r, F f) -> decltype(f(*r)) {
  return r ? f(*r) : decltype(f(*r)){};
}

// The residual's note: over how long a hold it was fitted, or why there is none.
QString result_residual_note(const std::optional<RunResult>& m) {
  if (!m) return {};
  if (!m->residual_swing_deg)
    return result_tr(
        QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "no hold of half a swing period: set a hold"));
  return result_tr(
             QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "fitted over %1 s after the motion"))
      .arg(shown_number(m->hold_s));
}

}  // namespace

QString run_result_html(const QString& title, const std::optional<RunResult>& predicted,
                        const std::optional<RunResult>& measured) {
  if (!predicted && !measured) return {};
  const auto peak = [](const RunResult& r) { return r.peak_swing_deg; };
  const auto res = [](const RunResult& r) { return r.residual_swing_deg; };
  QString html = QStringLiteral("<b>%1</b><table cellspacing=0>")
                     .arg(result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole",
                                                      "Result of the last motion (%1)"))
                              .arg(title.toHtmlEscaped()));
  html += result_row(QString(),
                     QStringLiteral("<i>%1</i>")
                         .arg(result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "predicted"))),
                     QStringLiteral("<i>%1</i>")
                         .arg(result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "measured"))));
  html +=
      result_row(result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Peak swing θ1")),
                 result_deg(result_pick(predicted, peak)), result_deg(result_pick(measured, peak)));
  html +=
      result_row(result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Residual swing")),
                 result_deg(result_pick(predicted, res)), result_deg(result_pick(measured, res)),
                 result_residual_note(measured).toHtmlEscaped());
  for (std::size_t i = 0; i < 2; ++i) {
    const auto hook = [i](const RunResult& r) { return r.hook_peak_n[i]; };
    const auto lim = [i](const RunResult& r) { return r.hook_limit_n[i]; };
    const auto limit =
        result_pick(predicted, lim) ? result_pick(predicted, lim) : result_pick(measured, lim);
    html += result_row(
        result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Hook load crane %1")).arg(i + 1),
        result_kn(result_pick(predicted, hook)), result_kn(result_pick(measured, hook)),
        limit ? result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "limit %1"))
                    .arg(result_kn(limit))
              : QString());
  }
  return html + QStringLiteral("</table>");
}

}  // namespace dualcrane
