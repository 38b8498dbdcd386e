// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/setting_changes.hpp"

// The numbers of the drives file, one table per JSON object. The reader (parse_drives_config),
// the writer (to_json_text), validate() and the studio's Drives tab all walk these tables, so a
// new number is one row of its table in drives_fields.cpp: its key, where it lives, its range
// and, when the tab shows it, its label. (Strings, integers and register maps keep their own code
// in drives_config.cpp.)
namespace dualcrane::drivers {

// Where the studio's Drives tab shows a number: not at all, once in each drive's column (the
// trolleys' page, and the hoists' for the tables a hoist drive has), or once for the pair.
enum class DriveTabPlace { None, PerTrolley, Pair };

// A row's way to its number: field_ref<&DriveLimits::max_speed_m_s>. (Functions, not member
// pointers: GCC 12 -O3 reports a write through the unused kind's null member pointer.)
template <class M>
struct MemberOf;
template <class C, class V>
struct MemberOf<V C::*> {
  using Owner = C;
};
template <auto M>
auto* field_ref(typename MemberOf<decltype(M)>::Owner& o) {
  return &(o.*M);
}

template <class Owner>
struct NumberField {
  const char* key = nullptr;                             // the JSON key within its object
  double* (*value)(Owner&) = nullptr;                    // a setting with a default, or
  std::optional<double>* (*optional)(Owner&) = nullptr;  // one set (and written) only when given
  const NumberRange* range = nullptr;                    // allowed values and unit
  DriveTabPlace tab = DriveTabPlace::None;
  // The tab's label: English source text, translated in context "dualcrane::DriveNames"
  // (drive_field_label()); its entries are in the .ts files by hand, as lupdate sees no
  // translate() call with this literal.
  const char* label = nullptr;
  int decimals = 3;  // 0: a whole number, shown in an integer box
  double step = 0;   // the tab's spin step
  // A limit the commissioning engineer owns (issue 24): the studio edits it only in its
  // commissioning mode and logs each change (locked_setting_changes()).
  bool commissioning = false;

  std::optional<double> get(const Owner& o) const {
    Owner& m = const_cast<Owner&>(o);  // the accessors only take the address
    return value ? std::optional<double>(*value(m)) : *optional(m);
  }
  void set(Owner& o, double v) const {
    if (value)
      *value(o) = v;
    else
      *optional(o) = v;
  }
};

namespace fields {

// The file's top level (the pair's settings). The tab's rows for the pair follow this order.
extern const std::span<const NumberField<DrivesConfig>> kTop;

// drives[i]: the numbers of every transport (turnaround_ms, RTU only, is the transport's).
extern const std::span<const NumberField<DriveConfig>> kDrive;

// drives[i].limits. The tab's per-trolley rows follow this order (their widgets are named
// "limit<row>_<trolley>").
extern const std::span<const NumberField<DriveLimits>> kLimits;

// drives[i].sim (transport "sim" only).
extern const std::span<const NumberField<SimDriveParams>> kSim;

// drives[i].sim.faults (fault_code, an integer, is read beside them).
extern const std::span<const NumberField<FaultInjection>> kFaults;

// drives[i].speed (speed-reference profiles).
extern const std::span<const NumberField<SpeedDrive>> kSpeed;

// drives[i].position_sensor (beside its register layout and direction).
extern const std::span<const NumberField<PositionSensor>> kPositionSensor;

// drives[i].rope_length (a hoist drive's, beside its direction).
extern const std::span<const NumberField<RopeMapping>> kRopeMapping;

}  // namespace fields

// Every number of the tables marked `commissioning` that differs between `before` and `after`,
// named by its path in the file ("swing_limit_deg", "drives[1].limits.travel_max_m"): the pair's
// first, then hoist drives added or removed ("hoists": 0 -> 2 drives, or 2 -> 0), then each
// drive's (the hoists' too, where both have them, with their rope mapping's direction). No time
// set.
std::vector<SettingChange> locked_setting_changes(const DrivesConfig& before,
                                                  const DrivesConfig& after);

}  // namespace dualcrane::drivers
