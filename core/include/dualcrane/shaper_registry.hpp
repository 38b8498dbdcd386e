// SPDX-License-Identifier: GPL-3.0-or-later
// Every shaper type, once: its file-format key, what it is designed from and its English name.
// Adding a shaper is a new enumerator in shaper.hpp, its design function below and its row in
// kShaperRegistry; the names, the lists of shapers and design_shaper() all read this table.
#pragma once

#include <cstddef>
#include <iterator>

#include "dualcrane/shaper.hpp"

namespace dualcrane {

// One shaper's impulses for the undamped natural period `period_s`; the inputs are already
// checked by design_shaper(). Defined in shaper_design.cpp.
using ShaperDesignFn = Shaper (*)(double period_s, const ShaperOptions& opt);

namespace shaper_designs {
Shaper unshaped(double period_s, const ShaperOptions& opt);
Shaper zv(double period_s, const ShaperOptions& opt);
Shaper zvd(double period_s, const ShaperOptions& opt);
Shaper zvdd(double period_s, const ShaperOptions& opt);
Shaper ei(double period_s, const ShaperOptions& opt);
Shaper ei2(double period_s, const ShaperOptions& opt);
Shaper ei3(double period_s, const ShaperOptions& opt);
Shaper mzv(double period_s, const ShaperOptions& opt);
Shaper three_equal(double period_s, const ShaperOptions& opt);
Shaper custom(double period_s, const ShaperOptions& opt);  // throws: its impulses are given
}  // namespace shaper_designs

struct ShaperInfo {
  ShaperType type;
  const char* key;           // file format and command line: "zv"
  bool classical;            // designed from a period (all_shaper_types() lists these)
  bool uses_vtol;            // designed for a tolerable vibration (the EI family)
  bool uses_damping;         // designed for a damping ratio
  ShaperDesignFn design;     // called by design_shaper()
  const char* display_name;  // English, for people; the studio translates it
};

// In the enumerators' order, so a ShaperType indexes it (checked below).
inline constexpr ShaperInfo kShaperRegistry[] = {
    {ShaperType::Unshaped, "unshaped", false, false, false, shaper_designs::unshaped, "Unshaped"},
    {ShaperType::ZV, "zv", true, false, true, shaper_designs::zv, "ZV"},
    {ShaperType::ZVD, "zvd", true, false, true, shaper_designs::zvd, "ZVD"},
    {ShaperType::ZVDD, "zvdd", true, false, true, shaper_designs::zvdd, "ZVDD"},
    {ShaperType::EI, "ei", true, true, true, shaper_designs::ei, "EI"},
    {ShaperType::EI2, "ei2", true, true, true, shaper_designs::ei2, "2-hump EI"},
    {ShaperType::EI3, "ei3", true, true, true, shaper_designs::ei3, "3-hump EI"},
    {ShaperType::MZV, "mzv", true, false, true, shaper_designs::mzv, "MZV"},
    {ShaperType::ThreeEqual, "three_equal", true, false, true, shaper_designs::three_equal,
     "Three-equal"},
    // A custom sequence is used as given: nothing in it is derived from a damping ratio.
    {ShaperType::Custom, "custom", false, false, false, shaper_designs::custom, "Custom"},
};

inline constexpr std::size_t kShaperTypeCount = std::size(kShaperRegistry);

namespace shaper_registry_check {
constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < kShaperTypeCount; ++i)
    if (static_cast<std::size_t>(kShaperRegistry[i].type) != i) return false;
  return true;
}
}  // namespace shaper_registry_check
// Custom is the last enumerator (shaper.hpp), so a row per enumerator means this many rows.
static_assert(kShaperTypeCount == static_cast<std::size_t>(ShaperType::Custom) + 1,
              "kShaperRegistry needs one row per ShaperType");
static_assert(shaper_registry_check::in_enum_order(),
              "kShaperRegistry's rows go in the order of the ShaperType enumerators");

// The row of `t`, or nullptr for a value outside the enumeration (a bad cast).
constexpr const ShaperInfo* find_shaper_info(ShaperType t) {
  const auto i = static_cast<std::size_t>(t);
  return i < kShaperTypeCount ? &kShaperRegistry[i] : nullptr;
}

}  // namespace dualcrane
