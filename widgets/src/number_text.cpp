// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/number_text.hpp"

#include <QCoreApplication>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace dualcrane {

namespace {

bool digit(QChar c) {
  return c >= QLatin1Char('0') && c <= QLatin1Char('9');
}

}  // namespace

NumberText parse_number_text(const QString& typed) {
  NumberText out;
  const QString t = typed.trimmed();
  // The grammar, walked once: [sign] digits [sep digits] [e [sign] digits].
  int i = 0;
  const int n = static_cast<int>(t.size());
  if (i < n && (t[i] == QLatin1Char('+') || t[i] == QLatin1Char('-'))) ++i;
  int int_digits = 0, frac_digits = 0, exp_digits = 0;
  while (i < n && digit(t[i])) ++i, ++int_digits;
  QChar sep;
  if (i < n && (t[i] == QLatin1Char('.') || t[i] == QLatin1Char(','))) {
    sep = t[i++];
    while (i < n && digit(t[i])) ++i, ++frac_digits;
  }
  bool has_exp = false;
  if (i < n && (t[i] == QLatin1Char('e') || t[i] == QLatin1Char('E')) &&
      int_digits + frac_digits > 0) {
    has_exp = true;
    ++i;
    if (i < n && (t[i] == QLatin1Char('+') || t[i] == QLatin1Char('-'))) ++i;
    while (i < n && digit(t[i])) ++i, ++exp_digits;
  }
  if (i < n) {
    const QChar c = t[i];
    if (c == QLatin1Char(',') || c == QLatin1Char('.') || c.isSpace() || c == QChar(0x2009) ||
        c == QChar(0x00a0) || c == QLatin1Char('\'')) {
      out.problem = QCoreApplication::translate(
                        "dualcrane::NumberText",
                        "“%1” has more than one separator: type the number without thousands "
                        "separators, with one decimal point (e.g. 1234.5)")
                        .arg(t);
    } else {
      out.problem =
          QCoreApplication::translate("dualcrane::NumberText", "“%1” is not a number").arg(t);
    }
    return out;
  }
  if (int_digits + frac_digits == 0 || (has_exp && exp_digits == 0)) return out;  // incomplete
  if (sep == QLatin1Char(',') && frac_digits == 3) {
    out.problem = QCoreApplication::translate(
                      "dualcrane::NumberText",
                      "“%1” is ambiguous: is the comma a decimal point or a thousands separator? "
                      "Type it with a point (e.g. %2) or without separators (e.g. %3)")
                      .arg(t, QString(t).replace(QLatin1Char(','), QLatin1Char('.')),
                           QString(t).remove(QLatin1Char(',')));
    return out;
  }
  std::string s = t.toStdString();
  if (sep == QLatin1Char(',')) s[s.find(',')] = '.';
  if (!s.empty() && s.front() == '+') s.erase(0, 1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    out.problem =
        QCoreApplication::translate("dualcrane::NumberText", "“%1” is out of range").arg(t);
    return out;
  }
  out.value = v;
  return out;
}

QString shown_number(double v, int significant) {
  if (!std::isfinite(v)) return QStringLiteral("—");
  if (v == 0.0) return QStringLiteral("0");
  significant = std::clamp(significant, 1, 15);
  const double a = std::abs(v);
  if (a < 1e-9 || a >= 1e15) return QString::number(v, 'e', significant - 1);
  // The exponent after rounding to `significant` digits: 9.996 at 3 digits is 10.0, not 9.996.
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*e", significant - 1, v);
  const char* e = std::strchr(buf, 'e');
  const int exponent = e ? std::atoi(e + 1) : 0;
  return QString::number(v, 'f', std::max(0, significant - 1 - exponent));
}

QString shown_number(double v, const QString& unit, int significant) {
  const QString n = shown_number(v, significant);
  return unit.isEmpty() ? n : n + QLatin1Char(' ') + unit;
}

}  // namespace dualcrane
