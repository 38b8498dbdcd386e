// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "dualcrane/config.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/rope_shaping.hpp"

namespace dualcrane {

// An enum's names in config files and on the command line, one table per enum: writing a value,
// reading it back and the list of what is allowed come from the same rows and cannot disagree.
template <class E>
struct EnumName {
  E value;
  const char* name;
};

inline constexpr EnumName<MoveProfile> kMoveProfileNames[] = {
    {MoveProfile::Exponential, "exponential"},
    {MoveProfile::Trapezoid, "trapezoid"},
    {MoveProfile::SCurve, "scurve"},
};

inline constexpr EnumName<PeriodModel> kPeriodModelNames[] = {
    {PeriodModel::Linearized, "linearized"},
    {PeriodModel::Formula16, "formula16"},
    {PeriodModel::SinglePendulum, "single_pendulum"},
};

inline constexpr EnumName<RopeScheduleMode> kRopeScheduleNames[] = {
    {RopeScheduleMode::Phase, "phase"},
    {RopeScheduleMode::Warp, "warp"},
    {RopeScheduleMode::Fixed, "fixed"},
};

// The name of `value`; `unknown` for a value outside the enum (a cast integer).
template <class E, std::size_t N>
const char* name_of(const EnumName<E> (&names)[N], E value, const char* unknown) {
  for (const EnumName<E>& n : names) {
    if (n.value == value) return n.name;
  }
  return unknown;
}

// The value spelled `name` exactly; none for anything else.
template <class E, std::size_t N>
std::optional<E> value_named(const EnumName<E> (&names)[N], std::string_view name) {
  for (const EnumName<E>& n : names) {
    if (name == n.name) return n.value;
  }
  return std::nullopt;
}

// What a refusal lists as allowed: "one of exponential, trapezoid, scurve".
template <class E, std::size_t N>
std::string one_of(const EnumName<E> (&names)[N]) {
  std::string out = "one of ";
  for (std::size_t i = 0; i < N; ++i) out += (i == 0 ? "" : ", ") + std::string(names[i].name);
  return out;
}

}  // namespace dualcrane
