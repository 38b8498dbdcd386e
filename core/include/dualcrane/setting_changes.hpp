// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dualcrane/params.hpp"

// The settings a commissioning engineer owns (issue 24): the drive limits, the swing limits and
// the cranes' rated loads. The studio edits them only in its commissioning mode, and logs each
// change with its old and new value and the time, for the commissioning record. Which drive
// numbers are such limits is their table's (drivers/drives_fields.cpp, `commissioning`); the
// crane's are its rating table (crane_rating_table()).
namespace dualcrane {

struct SettingChange {
  std::string field;  // the file's path: "crane.rated_loads.0", "drives[1].limits.travel_max_m"
  std::string unit;
  std::optional<double> old_value, new_value;  // none: not set (unrated, a supervision off)
  std::string time;                            // when it was made: "2026-12-24T16:40:03Z"
  bool operator==(const SettingChange&) const = default;
};

// Every rating number that differs between `before` and `after`, in the rating table's order
// ("crane.rated_loads.0", "crane.rated_loads.1", "crane.tandem_derating"); no time set.
std::vector<SettingChange> rating_changes(const CraneRating& before, const CraneRating& after);

// Appends `changes` to `log`, stamped `time`. A field changed again with nothing else changed
// in between is one edit (a spin box stepped 0.5, 0.6, 0.7): its last entry takes the new value
// and time, and goes when the value is back where the entry started.
void note_setting_changes(std::vector<SettingChange>& log,
                          const std::vector<SettingChange>& changes, const std::string& time);

// "now" as the log stamps it, 2026-12-24T16:40:03Z (UTC): for the shells that read the clock.
std::string setting_change_time_now();

}  // namespace dualcrane
