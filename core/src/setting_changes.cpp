// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/setting_changes.hpp"

#include <chrono>
#include <ctime>

namespace dualcrane {

std::vector<SettingChange> rating_changes(const CraneRating& before, const CraneRating& after) {
  std::vector<SettingChange> out;
  for (const ParamInfo& info : crane_rating_table()) {
    const std::optional<double> a = rating_value(before, info.key);
    const std::optional<double> b = rating_value(after, info.key);
    if (a != b) out.push_back({"crane." + info.key, info.unit, a, b, {}});
  }
  return out;
}

void note_setting_changes(std::vector<SettingChange>& log,
                          const std::vector<SettingChange>& changes, const std::string& time) {
  for (SettingChange c : changes) {
    c.time = time;
    // One edit: only this field changed since its entry (this call's other fields would be
    // between them, hence the single change).
    if (changes.size() == 1 && !log.empty() && log.back().field == c.field) {
      SettingChange& last = log.back();
      last.new_value = c.new_value;
      last.time = time;
      if (last.new_value == last.old_value) log.pop_back();
      continue;
    }
    log.push_back(std::move(c));
  }
}

std::string setting_change_time_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace dualcrane
