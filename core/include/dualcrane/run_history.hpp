// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/config.hpp"

// The runs folder as a history: beside each run log (<name>.csv) a small record of what ran
// (<name>.json): when, the case and its shaper, the motion, the measured and predicted residual
// and peak swing, and the case's config, whose crane replays the log against the model.
namespace dualcrane {

struct RunHistoryEntry {
  std::string log_path;   // the run log (CSV)
  std::string date;       // "2026-12-24 09:47:20" (from the record, else the log's name)
  std::string case_name;  // the case's file name; "" for an unsaved case
  std::string motion;     // what ran, in the studio's words ("Case move", "Jog", ...)
  std::string shaper;     // to_string(ShaperType): "zvd"; "" unknown
  std::optional<double> measured_residual_deg, predicted_residual_deg;
  std::optional<double> measured_peak_deg, predicted_peak_deg;
  std::optional<Config> config;  // the case the run was made with
  std::string problem;           // why the record could not be read ("" when it was, or none)
};

// "<dir>/<name>.json" for "<dir>/<name>.csv".
std::string run_record_path(const std::string& log_path);
// The record's JSON text (every field; null where none).
std::string run_record_text(const RunHistoryEntry& e);
// The entry of one run log: its record when there is one (a record that cannot be read leaves
// the fields empty, `problem` says why), the date from the log's name otherwise. Never throws.
RunHistoryEntry read_run_entry(const std::string& log_path);
// Every run log (*.csv) in `dir`, newest first (by name: the studio names them by date and
// time), at most `max` of them. A missing folder is an empty history.
inline constexpr std::size_t kMaxRunHistory = 500;
std::vector<RunHistoryEntry> list_run_history(const std::string& dir,
                                              std::size_t max = kMaxRunHistory);

}  // namespace dualcrane
