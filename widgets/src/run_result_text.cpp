// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/run_result_text.hpp"

#include <QCoreApplication>
#include <QStringList>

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

QString result_cells(const QStringList& cells, const char* tag) {
  QString row = QStringLiteral("<tr>");
  for (const QString& c : cells) {
    row += QStringLiteral("<%1 align=right>&nbsp;%2&nbsp;</%1>").arg(QLatin1String(tag), c);
  }
  return row + QStringLiteral("</tr>");
}

template <class F>
auto result_pick(const std::optional<RunResult>& r, F f) -> decltype(f(*r)) {
  return r ? f(*r) : decltype(f(*r)){};
}

// The residual's heading: over how long a hold it was fitted, or that the hold was too short.
QString result_residual_heading(const std::optional<RunResult>& m) {
  if (m && !m->residual_swing_deg)
    return result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Residual (no hold)"));
  if (!m) return result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Residual"));
  return result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Residual over %1 s"))
      .arg(shown_number(m->hold_s));
}

// A crane's hook-load heading, with its limit (rated load × derating) when it is rated.
QString result_hook_heading(std::size_t i, const std::optional<double>& limit) {
  const QString crane = QString::number(i + 1);
  if (!limit) return result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Hook %1")).arg(crane);
  return result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Hook %1 ≤ %2"))
      .arg(crane, result_kn(limit));
}

}  // namespace

// Three lines (the headings, predicted, measured), so that the Move box keeps the event log
// beside it on a 1280×720 panel.
QString run_result_html(const QString& title, const std::optional<RunResult>& predicted,
                        const std::optional<RunResult>& measured) {
  if (!predicted && !measured) return {};
  const auto peak = [](const RunResult& r) { return r.peak_swing_deg; };
  const auto res = [](const RunResult& r) { return r.residual_swing_deg; };
  QStringList head = {QStringLiteral("<b>%1</b>").arg(title.toHtmlEscaped()),
                      result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Peak θ1")),
                      result_residual_heading(measured).toHtmlEscaped()};
  QStringList rows[2] = {
      {QStringLiteral("<i>%1</i>")
           .arg(result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "predicted"))),
       result_deg(result_pick(predicted, peak)), result_deg(result_pick(predicted, res))},
      {QStringLiteral("<i>%1</i>")
           .arg(result_tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "measured"))),
       result_deg(result_pick(measured, peak)), result_deg(result_pick(measured, res))}};
  for (std::size_t i = 0; i < 2; ++i) {
    const auto hook = [i](const RunResult& r) { return r.hook_peak_n[i]; };
    const auto lim = [i](const RunResult& r) { return r.hook_limit_n[i]; };
    const auto limit =
        result_pick(predicted, lim) ? result_pick(predicted, lim) : result_pick(measured, lim);
    head << result_hook_heading(i, limit).toHtmlEscaped();
    rows[0] << result_kn(result_pick(predicted, hook));
    rows[1] << result_kn(result_pick(measured, hook));
  }
  return QStringLiteral("<table cellspacing=0>") + result_cells(head, "th") +
         result_cells(rows[0], "td") + result_cells(rows[1], "td") + QStringLiteral("</table>");
}

}  // namespace dualcrane
