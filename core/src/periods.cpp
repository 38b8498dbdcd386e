// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/periods.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"
#include "enum_names.hpp"
#include "small_swing.hpp"

namespace dualcrane {

namespace {

// Beyond these eq. 16 is still computed, but the note says why it should not be trusted.
constexpr double kLargeAngleRad = 10.0 * std::numbers::pi / 180.0;
constexpr double kNotableDeviation = 0.01;

std::string percent_text(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.2f %%", 100 * fraction);
  return buf;
}

// The reason both ways: structured for the studio, in words for the CLI.
void append(Periods& out, Formula16Caveat kind, double value, const std::string& part) {
  out.formula16_notes.push_back({kind, value});
  out.formula16_note += (out.formula16_note.empty() ? "" : "; ") + part;
}

}  // namespace

const char* to_string(PeriodModel m) {
  return name_of(kPeriodModelNames, m, "?");
}

PeriodModel period_model_from_string(const std::string& s) {
  if (const auto m = value_named(kPeriodModelNames, s)) return *m;
  throw InputError("shaper.period_model",
                   not_allowed_text("shaper.period_model", s, "is not a period model",
                                    one_of(kPeriodModelNames)));
}

Periods compute_periods(const CraneParams& p) {
  return compute_periods(check(p));
}

Periods compute_periods(const Checked<CraneParams>& checked) {
  const CraneParams& p = *checked;
  // The paper's eq. 16 and the single pendulum know one rope length: with unequal ropes they are
  // evaluated with the mean, l1 + l2 = 2l (exact for equal ropes), and the note says so.
  const auto [l1, l2] = rope_lengths(p);
  const double l = 0.5 * (l1 + l2), a = p.attachment_half_span, b = p.com_offset;
  const double g = p.gravity;
  Periods out;
  const detail::SmallSwing s = detail::small_swing(p);
  out.theta1_eq_rad = s.theta1d;
  out.theta2_eq_rad = s.theta2d;
  out.theta3_eq_rad = s.theta3d;
  if (!equal_ropes(p)) {
    out.formula16_note =
        "eq. 16 and the single pendulum assume equal ropes: evaluated with "
        "their mean length " +
        number_text(l, "m");
  }
  out.single_pendulum_s = kTwoPi * std::sqrt(l / g);
  out.linearized_s = kTwoPi / std::sqrt(s.omega2);

  // Eq. 16 with d = D/2. Its numerator is the payload centre's lever arm about the instantaneous
  // centre of rotation; where it is <= 0 that centre is at or above P and the formula's implied
  // square root of a square has lost its sign.
  const double u = 0.5 * p.trolley_spacing - a;
  const double root_arg = l * l - u * u;
  const double stiff_arg = g * (l + (u / a) * (u / a) * b);
  if (root_arg < 0 || stiff_arg <= 0) {
    out.formula16_valid = false;
    out.formula16_s = std::nan("");
    append(out, Formula16Caveat::NoRealRoot, 0,
           "eq. 16 takes the square root of a negative number here (l^2 - "
           "(d-a)^2 = " +
               figure_text(root_arg) + " m^2, g (l + ((d-a)/a)^2 b) = " + figure_text(stiff_arg) +
               " m^2/s^2)");
    return out;
  }
  const double numer = std::sqrt(root_arg) - u * b / a;
  if (numer <= 0) {
    out.formula16_valid = false;
    out.formula16_s = std::nan("");
    append(out, Formula16Caveat::CentreBeyondRotation, numer,
           "eq. 16's numerator sqrt(l^2 - (d-a)^2) - (d-a) b/a = " + figure_text(numer) +
               " m is <= 0: the centre of mass lies at or beyond the payload's instantaneous "
               "centre of rotation, where the formula has no meaning (use the linearised "
               "period)");
    return out;
  }
  out.formula16_s = kTwoPi * numer / std::sqrt(stiff_arg);

  const double deg = 180.0 / std::numbers::pi;
  if (std::abs(s.theta1d) > kLargeAngleRad) {
    append(out, Formula16Caveat::LargeAngle, s.theta1d * deg,
           "eq. 16 assumes small rope angles, but theta1d = " + figure_text(s.theta1d * deg) +
               " deg (|D - 2a| = " + figure_text(std::abs(2 * u)) +
               " m against 2l = " + figure_text(2 * l) + " m)");
  }
  if (p.payload_inertia > 0) {
    append(out, Formula16Caveat::IgnoresInertia, p.payload_inertia,
           "eq. 16 ignores the payload's moment of inertia J = " + number_text(p.payload_inertia) +
               " kg m^2");
  }
  const double rel = out.formula16_s / out.linearized_s - 1;
  if (std::abs(rel) > kNotableDeviation) {
    append(out, Formula16Caveat::Deviates, rel,
           "eq. 16 gives " + figure_text(out.formula16_s) + " s, the exact linearised model " +
               figure_text(out.linearized_s) + " s (" + percent_text(rel) + ")");
  }
  return out;
}

double period(const CraneParams& p, PeriodModel model) {
  const Periods ps = compute_periods(p);
  switch (model) {
    case PeriodModel::Linearized:
      if (!(ps.linearized_s > 0) || !std::isfinite(ps.linearized_s)) {
        throw InputError("shaper.period_model",
                         "shaper.period_model = linearized has no period here: the payload "
                         "centre sits at its instantaneous centre of rotation and J = 0, so the "
                         "linearised swing has no inertia");
      }
      return ps.linearized_s;
    case PeriodModel::Formula16:
      if (!ps.formula16_valid) {
        throw InputError("shaper.period_model",
                         "shaper.period_model = formula16 cannot be used: " + ps.formula16_note);
      }
      return ps.formula16_s;
    case PeriodModel::SinglePendulum:
      return ps.single_pendulum_s;
  }
  return ps.linearized_s;
}

}  // namespace dualcrane
