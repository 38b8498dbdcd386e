// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <optional>

namespace dualcrane {

// What an operator typed into a number field, read strictly: a sign, digits, one decimal
// separator and an optional exponent ("12.5", "-0.3", "1e1" = 10, "2.5E-3"). A decimal comma
// is read as a point ("12,5" = 12.5) unless it could also be a thousands separator ("1,000"
// is refused: 1 or 1000?). Group separators, two separators, letters and non-finite values are
// refused. Nothing is ever dropped or merged: a text is either this one number or refused.
struct NumberText {
  std::optional<double> value;  // set when the text is a number
  // Why not, when the text is complete but not a number; empty while the text could still
  // become one (e.g. "", "-", "1e", "12,").
  QString problem;
  bool incomplete() const { return !value && problem.isEmpty(); }
};

NumberText parse_number_text(const QString& text);

// How the studio shows a computed figure (a metric, a time, a tension): `significant` digits in
// plain decimal notation, trailing zeros kept so a column reads at one precision ("0.00614",
// "0.0140", "46.8", "1230"). Below 1e-9 and from 1e15 on it switches to an exponent. "—" for
// nan or inf. Not for values the user typed or for limits: those are shown exactly.
QString shown_number(double v, int significant = 3);
// shown_number(v) followed by " unit" when `unit` is not empty.
QString shown_number(double v, const QString& unit, int significant = 3);

}  // namespace dualcrane
