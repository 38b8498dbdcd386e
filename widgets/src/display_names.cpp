// SPDX-License-Identifier: GPL-3.0-or-later
#include "display_names.hpp"

#include <QCoreApplication>

namespace dualcrane {

// Literal translate() calls, not a helper: lupdate reads the context from each call site.
QString shaper_display_name(ShaperType t) {
  switch (t) {
    case ShaperType::Unshaped:
      return QCoreApplication::translate("dualcrane::Names", "Unshaped");
    case ShaperType::ZV:
      return QCoreApplication::translate("dualcrane::Names", "ZV");
    case ShaperType::ZVD:
      return QCoreApplication::translate("dualcrane::Names", "ZVD");
    case ShaperType::ZVDD:
      return QCoreApplication::translate("dualcrane::Names", "ZVDD");
    case ShaperType::EI:
      return QCoreApplication::translate("dualcrane::Names", "EI");
    case ShaperType::EI2:
      return QCoreApplication::translate("dualcrane::Names", "2-hump EI");
    case ShaperType::EI3:
      return QCoreApplication::translate("dualcrane::Names", "3-hump EI");
    case ShaperType::MZV:
      return QCoreApplication::translate("dualcrane::Names", "MZV");
    case ShaperType::ThreeEqual:
      return QCoreApplication::translate("dualcrane::Names", "Three-equal");
    case ShaperType::Custom:
      return QCoreApplication::translate("dualcrane::Names", "Custom");
  }
  return QString::fromUtf8(to_string(t));
}

QString shaper_tooltip(ShaperType t) {
  switch (t) {
    case ShaperType::Unshaped:
      return QCoreApplication::translate("dualcrane::Names",
                                         "The reference trajectory as it is, without shaping.");
    case ShaperType::ZV:
      return QCoreApplication::translate(
          "dualcrane::Names",
          "Zero vibration: two impulses, the shortest delay (T/2), least robust.");
    case ShaperType::ZVD:
      return QCoreApplication::translate(
          "dualcrane::Names", "Zero vibration and derivative: three impulses over one period.");
    case ShaperType::ZVDD:
      return QCoreApplication::translate(
          "dualcrane::Names",
          "ZVD with a second derivative constraint: four impulses, 1.5 periods.");
    case ShaperType::EI:
      return QCoreApplication::translate("dualcrane::Names",
                                         "Extra insensitive: residual vibration allowed up to Vtol "
                                         "at the design frequency, for a wider band.");
    case ShaperType::EI2:
      return QCoreApplication::translate("dualcrane::Names",
                                         "Two-hump extra insensitive: wider band, 1.5 periods.");
    case ShaperType::EI3:
      return QCoreApplication::translate("dualcrane::Names",
                                         "Three-hump extra insensitive: widest band, two periods.");
    case ShaperType::MZV:
      return QCoreApplication::translate(
          "dualcrane::Names",
          "Modified zero vibration: three impulses, shorter than ZVD, less robust.");
    case ShaperType::ThreeEqual:
      return QCoreApplication::translate(
          "dualcrane::Names",
          "The paper's \"complex\" shaper: three equal impulses at 0, T/3 and 2T/3.");
    case ShaperType::Custom:
      return QCoreApplication::translate(
          "dualcrane::Names",
          "Impulses of your own (shaper.times, shaper.amplitudes), edited in the impulse "
          "table or from a file, e.g. one dualcrane design wrote. Chosen without any, it "
          "starts from the shaper shown.");
  }
  return {};
}

QString period_model_display_name(PeriodModel m) {
  switch (m) {
    case PeriodModel::Linearized:
      return QCoreApplication::translate("dualcrane::Names", "Exact (linearised model)");
    case PeriodModel::Formula16:
      return QCoreApplication::translate("dualcrane::Names", "Paper eq. 16");
    case PeriodModel::SinglePendulum:
      return QCoreApplication::translate("dualcrane::Names", "Single pendulum");
  }
  return QString::fromUtf8(to_string(m));
}

QString period_model_short_name(PeriodModel m) {
  switch (m) {
    case PeriodModel::Linearized:
      return QCoreApplication::translate("dualcrane::Names", "exact");
    case PeriodModel::Formula16:
      return QCoreApplication::translate("dualcrane::Names", "eq. 16");
    case PeriodModel::SinglePendulum:
      return QCoreApplication::translate("dualcrane::Names", "pendulum");
  }
  return QString::fromUtf8(to_string(m));
}

QString move_profile_display_name(MoveProfile p) {
  switch (p) {
    case MoveProfile::Exponential:
      return QCoreApplication::translate("dualcrane::Names", "Exponential (paper)");
    case MoveProfile::Trapezoid:
      return QCoreApplication::translate("dualcrane::Names", "Trapezoidal velocity");
    case MoveProfile::SCurve:
      return QCoreApplication::translate("dualcrane::Names", "S-curve (jerk-limited)");
  }
  return QString::fromUtf8(to_string(p));
}

std::vector<ShaperType> comparison_shaper_types() {
  std::vector<ShaperType> v{ShaperType::Unshaped};
  for (ShaperType t : all_shaper_types()) v.push_back(t);
  return v;
}

}  // namespace dualcrane
