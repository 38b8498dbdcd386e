// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/run_history.hpp"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

#include "dualcrane/files.hpp"
#include "dualcrane/json_document.hpp"

namespace dualcrane {
namespace {

namespace fs = std::filesystem;

// A record is a few hundred bytes with its config; this bounds what a stray file can cost.
constexpr std::size_t kMaxRunRecordFile = std::size_t{1} << 20;

nlohmann::json opt_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::optional<double> number_at(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

std::string string_at(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// "2026-12-24T09-47-20" (the studio's run log name) as "2026-12-24 09:47:20"; else "".
std::string date_from_name(const std::string& stem) {
  if (stem.size() < 19 || stem[10] != 'T') return {};
  std::string d = stem.substr(0, 19);
  d[10] = ' ';
  d[13] = ':';
  d[16] = ':';
  return d;
}

}  // namespace

std::string run_record_path(const std::string& log_path) {
  fs::path p(log_path);
  p.replace_extension(".json");
  return p.string();
}

std::string run_record_text(const RunHistoryEntry& e) {
  nlohmann::json j = {{"date", e.date},
                      {"case", e.case_name},
                      {"motion", e.motion},
                      {"shaper", e.shaper},
                      {"measured_residual_deg", opt_number(e.measured_residual_deg)},
                      {"predicted_residual_deg", opt_number(e.predicted_residual_deg)},
                      {"measured_peak_deg", opt_number(e.measured_peak_deg)},
                      {"predicted_peak_deg", opt_number(e.predicted_peak_deg)}};
  j["config"] = e.config ? nlohmann::json::parse(to_json_text(*e.config)) : nullptr;
  return j.dump(2) + "\n";
}

RunHistoryEntry read_run_entry(const std::string& log_path) {
  RunHistoryEntry e;
  e.log_path = log_path;
  e.date = date_from_name(fs::path(log_path).stem().string());
  const std::string record = run_record_path(log_path);
  std::error_code ec;
  if (!fs::is_regular_file(record, ec)) return e;
  try {
    const std::string text = read_regular_file(record, kMaxRunRecordFile, "record", "run record");
    const nlohmann::json j =
        parse_json_document(text, record, {"record", "a run record", IndexStyle::Dotted});
    if (const std::string d = string_at(j, "date"); !d.empty()) e.date = d;
    e.case_name = string_at(j, "case");
    e.motion = string_at(j, "motion");
    e.shaper = string_at(j, "shaper");
    e.measured_residual_deg = number_at(j, "measured_residual_deg");
    e.predicted_residual_deg = number_at(j, "predicted_residual_deg");
    e.measured_peak_deg = number_at(j, "measured_peak_deg");
    e.predicted_peak_deg = number_at(j, "predicted_peak_deg");
    if (const auto c = j.find("config"); c != j.end() && c->is_object())
      e.config = parse_config(c->dump(), record);
  } catch (const std::exception& x) {
    e.problem = x.what();  // the log is still listed, and still opens as a log
  }
  return e;
}

std::vector<RunHistoryEntry> list_run_history(const std::string& dir, std::size_t max) {
  std::vector<std::string> logs;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".csv" && it->is_regular_file(ec))
      logs.push_back(it->path().string());
  }
  std::sort(logs.rbegin(), logs.rend());
  if (logs.size() > max) logs.resize(max);
  std::vector<RunHistoryEntry> out;
  out.reserve(logs.size());
  for (const std::string& l : logs) out.push_back(read_run_entry(l));
  return out;
}

}  // namespace dualcrane
