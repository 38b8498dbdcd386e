// SPDX-License-Identifier: GPL-3.0-or-later
#include "display_names.hpp"

#include <QCoreApplication>
#include <cstddef>
#include <iterator>
#include <string_view>

#include "dualcrane/shaper_registry.hpp"

namespace dualcrane {

namespace {

constexpr const char* kContext = "dualcrane::Names";

// The studio's words for each shaper, a row per kShaperRegistry row. The names are the
// registry's (checked below) and only marked here, so lupdate collects them in this context;
// the tooltips are the studio's own.
struct ShaperTexts {
  ShaperType type;
  const char* name;
  const char* tooltip;
};
constexpr ShaperTexts kShaperTexts[] = {
    {ShaperType::Unshaped, QT_TRANSLATE_NOOP("dualcrane::Names", "Unshaped"),
     QT_TRANSLATE_NOOP("dualcrane::Names", "The reference trajectory as it is, without shaping.")},
    {ShaperType::ZV, QT_TRANSLATE_NOOP("dualcrane::Names", "ZV"),
     QT_TRANSLATE_NOOP("dualcrane::Names",
                       "Zero vibration: two impulses, the shortest delay (T/2), least robust.")},
    {ShaperType::ZVD, QT_TRANSLATE_NOOP("dualcrane::Names", "ZVD"),
     QT_TRANSLATE_NOOP("dualcrane::Names",
                       "Zero vibration and derivative: three impulses over one period.")},
    {ShaperType::ZVDD, QT_TRANSLATE_NOOP("dualcrane::Names", "ZVDD"),
     QT_TRANSLATE_NOOP("dualcrane::Names",
                       "ZVD with a second derivative constraint: four impulses, 1.5 periods.")},
    {ShaperType::EI, QT_TRANSLATE_NOOP("dualcrane::Names", "EI"),
     QT_TRANSLATE_NOOP("dualcrane::Names",
                       "Extra insensitive: residual vibration allowed up to Vtol at the design "
                       "frequency, for a wider band.")},
    {ShaperType::EI2, QT_TRANSLATE_NOOP("dualcrane::Names", "2-hump EI"),
     QT_TRANSLATE_NOOP("dualcrane::Names", "Two-hump extra insensitive: wider band, 1.5 periods.")},
    {ShaperType::EI3, QT_TRANSLATE_NOOP("dualcrane::Names", "3-hump EI"),
     QT_TRANSLATE_NOOP("dualcrane::Names",
                       "Three-hump extra insensitive: widest band, two periods.")},
    {ShaperType::MZV, QT_TRANSLATE_NOOP("dualcrane::Names", "MZV"),
     QT_TRANSLATE_NOOP("dualcrane::Names",
                       "Modified zero vibration: three impulses, shorter than ZVD, less robust.")},
    {ShaperType::ThreeEqual, QT_TRANSLATE_NOOP("dualcrane::Names", "Three-equal"),
     QT_TRANSLATE_NOOP("dualcrane::Names",
                       "The paper's \"complex\" shaper: three equal impulses at 0, T/3 and 2T/3.")},
    {ShaperType::Custom, QT_TRANSLATE_NOOP("dualcrane::Names", "Custom"),
     QT_TRANSLATE_NOOP("dualcrane::Names",
                       "Impulses of your own (shaper.times, shaper.amplitudes), edited in the "
                       "impulse table or from a file, e.g. one dualcrane design wrote. Chosen "
                       "without any, it starts from the shaper shown.")},
};

constexpr bool same_text(const char* a, const char* b) {
  return std::string_view(a) == std::string_view(b);
}
constexpr bool texts_follow_registry() {
  for (std::size_t i = 0; i < kShaperTypeCount; ++i)
    if (kShaperTexts[i].type != kShaperRegistry[i].type ||
        !same_text(kShaperTexts[i].name, kShaperRegistry[i].display_name))
      return false;
  return true;
}
static_assert(std::size(kShaperTexts) == kShaperTypeCount,
              "kShaperTexts needs a row per kShaperRegistry row");
static_assert(texts_follow_registry(),
              "kShaperTexts follows kShaperRegistry's order and display names");

}  // namespace

QString shaper_display_name(ShaperType t) {
  const ShaperInfo* info = find_shaper_info(t);
  if (!info) return QString::fromUtf8(to_string(t));
  return QCoreApplication::translate(kContext, info->display_name);
}

QString shaper_tooltip(ShaperType t) {
  if (!find_shaper_info(t)) return {};
  return QCoreApplication::translate(kContext, kShaperTexts[static_cast<std::size_t>(t)].tooltip);
}

// Literal translate() calls, not a helper: lupdate reads the context from each call site.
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
