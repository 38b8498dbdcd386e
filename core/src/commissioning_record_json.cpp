// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning record as JSON: written whole, read back field by field (each error names
// the field's path), then checked by the one validate(CommissioningRecord).
#include <cmath>
#include <nlohmann/json.hpp>

#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/files.hpp"
#include "dualcrane/json_document.hpp"
#include "dualcrane/messages.hpp"

namespace dualcrane {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxRecordFileBytes = std::size_t{16} << 20;

json opt_num_json(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

json file_json(const RecordFile& f) {
  return {{"name", f.name}, {"sha256", f.sha256}};
}

json identity_json(const RecordIdentity& id) {
  return {{"date", id.date},
          {"time", id.time},
          {"software_version", id.software_version},
          {"git_commit", id.git_commit},
          {"config", file_json(id.config)},
          {"drives", file_json(id.drives)},
          {"crane_name", id.crane_name}};
}

json fit_json(const RecordFit& f) {
  return {
      {"period_s", f.period_s},
      {"period_sigma_s", f.period_sigma_s},
      {"natural_period_s", f.natural_period_s},
      {"damping", f.damping},
      {"damping_sigma", f.damping_sigma},
      {"rope_length_m", f.rope_length_m},
      {"rope_length_sigma_m", f.rope_length_sigma_m},
      {"config_rope_length_m", f.config_rope_length_m},
      {"amplitude_deg", f.amplitude_deg},
      {"fit_rms_deg", f.fit_rms_deg},
      {"window_s", {f.window_start_s, f.window_end_s}},
      {"samples", f.samples},
      {"plot", {{"t_s", f.t_s}, {"measured_deg", f.measured_deg}, {"fitted_deg", f.fitted_deg}}}};
}

json ranking_json(const RecordRanking& r) {
  json rows = json::array();
  for (const RecordShaperRow& s : r.shapers) {
    rows.push_back({{"type", s.type},
                    {"ok", s.ok},
                    {"error", s.error},
                    {"residual_deg", s.residual_deg},
                    {"worst_residual_deg", s.worst_residual_deg},
                    {"delay_s", s.delay_s}});
  }
  return {{"period_s", r.period_s},
          {"period_range_s", {r.period_lo_s, r.period_hi_s}},
          {"threshold_deg", r.threshold_deg},
          {"shapers", rows},
          {"recommended", r.recommended.empty() ? json(nullptr) : json(r.recommended)},
          {"within_threshold", r.within_threshold},
          {"recommendation", r.recommendation}};
}

json change_json(const AppliedChange& c) {
  const bool text = !c.old_number && !c.new_number;
  return {{"field", c.field},
          {"unit", c.unit},
          {"old", text ? json(c.old_text) : opt_num_json(c.old_number)},
          {"new", text ? json(c.new_text) : opt_num_json(c.new_number)}};
}

json verification_run_json(const VerificationRun& v) {
  return {{"shaper", v.shaper},
          {"residual_deg", opt_num_json(v.residual_deg)},
          {"residual_sigma_deg", v.residual_sigma_deg},
          {"peak_swing_deg", opt_num_json(v.peak_swing_deg)},
          {"log", v.log}};
}

json verification_json(const std::optional<RecordVerification>& v) {
  if (!v) return nullptr;
  return {{"distance_m", v->distance_m},
          {"hold_s", v->hold_s},
          {"before", verification_run_json(v->before)},
          {"after", verification_run_json(v->after)}};
}

json setting_change_json(const SettingChange& c) {
  return {{"field", c.field},
          {"unit", c.unit},
          {"old", opt_num_json(c.old_value)},
          {"new", opt_num_json(c.new_value)},
          {"time", c.time}};
}

// Reads one object's fields, naming each by its path ("fit.damping") in errors.
class RecordObject {
 public:
  RecordObject(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) fail(path_, "must be an object");
  }
  bool has(const std::string& key) const { return j_.contains(key); }
  const json& at(const std::string& key) const {
    const auto it = j_.find(key);
    if (it == j_.end()) fail(name(key), "is missing");
    return *it;
  }
  std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  double number(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number()) fail(name(key), "must be a number");
    return v.get<double>();
  }
  std::optional<double> opt_number(const std::string& key) const {
    const json& v = at(key);
    if (v.is_null()) return std::nullopt;
    return number(key);
  }
  std::string text(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_string()) fail(name(key), "must be a string");
    return v.get<std::string>();
  }
  bool flag(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail(name(key), "must be true or false");
    return v.get<bool>();
  }
  RecordObject object(const std::string& key) const { return {at(key), name(key)}; }
  const json& array(const std::string& key, std::size_t size = 0) const {
    const json& v = at(key);
    if (!v.is_array() || (size && v.size() != size))
      fail(name(key), size ? "must be an array of " + std::to_string(size) : "must be an array");
    return v;
  }
  std::vector<double> numbers(const std::string& key) const {
    std::vector<double> out;
    const json& a = array(key);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_number()) fail(name(key) + "." + std::to_string(i), "must be a number");
      out.push_back(a[i].get<double>());
    }
    return out;
  }
  [[noreturn]] static void fail(const std::string& field, const std::string& what) {
    throw InputError(field, field + " " + what);
  }

 private:
  const json& j_;
  std::string path_;
};

RecordFile read_file_identity(const RecordObject& o) {
  return {o.text("name"), o.text("sha256")};
}

RecordIdentity read_identity(const RecordObject& o) {
  RecordIdentity id;
  id.date = o.text("date");
  id.time = o.text("time");
  id.software_version = o.text("software_version");
  id.git_commit = o.text("git_commit");
  id.config = read_file_identity(o.object("config"));
  id.drives = read_file_identity(o.object("drives"));
  id.crane_name = o.text("crane_name");
  return id;
}

RecordTestMove read_test_move(const RecordObject& o) {
  return {o.number("distance_m"), o.number("max_velocity_m_s"), o.number("max_acceleration_m_s2"),
          o.number("record_s"), o.text("log")};
}

RecordFit read_fit(const RecordObject& o) {
  RecordFit f;
  f.period_s = o.number("period_s");
  f.period_sigma_s = o.number("period_sigma_s");
  f.natural_period_s = o.number("natural_period_s");
  f.damping = o.number("damping");
  f.damping_sigma = o.number("damping_sigma");
  f.rope_length_m = o.number("rope_length_m");
  f.rope_length_sigma_m = o.number("rope_length_sigma_m");
  f.config_rope_length_m = o.number("config_rope_length_m");
  f.amplitude_deg = o.number("amplitude_deg");
  f.fit_rms_deg = o.number("fit_rms_deg");
  const json& w = o.array("window_s", 2);
  if (!w[0].is_number() || !w[1].is_number())
    RecordObject::fail(o.name("window_s"), "must hold two numbers");
  f.window_start_s = w[0].get<double>();
  f.window_end_s = w[1].get<double>();
  const double samples = o.number("samples");
  if (!(samples >= 0 && samples <= 1e9 && samples == std::floor(samples)))
    RecordObject::fail(o.name("samples"), "must be a count");
  f.samples = static_cast<std::size_t>(samples);
  const RecordObject plot = o.object("plot");
  f.t_s = plot.numbers("t_s");
  f.measured_deg = plot.numbers("measured_deg");
  f.fitted_deg = plot.numbers("fitted_deg");
  return f;
}

RecordRanking read_ranking(const RecordObject& o) {
  RecordRanking r;
  r.period_s = o.number("period_s");
  const json& range = o.array("period_range_s", 2);
  if (!range[0].is_number() || !range[1].is_number())
    RecordObject::fail(o.name("period_range_s"), "must hold two numbers");
  r.period_lo_s = range[0].get<double>();
  r.period_hi_s = range[1].get<double>();
  r.threshold_deg = o.number("threshold_deg");
  const json& rows = o.array("shapers");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RecordObject s(rows[i], o.name("shapers") + "." + std::to_string(i));
    r.shapers.push_back({s.text("type"), s.flag("ok"), s.text("error"), s.number("residual_deg"),
                         s.number("worst_residual_deg"), s.number("delay_s")});
  }
  r.recommended = o.at("recommended").is_null() ? "" : o.text("recommended");
  r.within_threshold = o.flag("within_threshold");
  r.recommendation = o.text("recommendation");
  return r;
}

AppliedChange read_change(const RecordObject& o) {
  AppliedChange c;
  c.field = o.text("field");
  c.unit = o.text("unit");
  if (o.at("old").is_string() || o.at("new").is_string()) {
    c.old_text = o.text("old");
    c.new_text = o.text("new");
  } else {
    c.old_number = o.opt_number("old");
    c.new_number = o.opt_number("new");
  }
  return c;
}

VerificationRun read_verification_run(const RecordObject& o) {
  VerificationRun v;
  v.shaper = o.text("shaper");
  v.residual_deg = o.opt_number("residual_deg");
  v.residual_sigma_deg = o.number("residual_sigma_deg");
  v.peak_swing_deg = o.opt_number("peak_swing_deg");
  v.log = o.text("log");
  return v;
}

SettingChange read_setting_change(const RecordObject& o) {
  return {o.text("field"), o.text("unit"), o.opt_number("old"), o.opt_number("new"),
          o.text("time")};
}

CommissioningRecord read_record(const RecordObject& o) {
  const std::string format = o.text("format");
  if (format != kCommissioningRecordFormat)
    throw InputError("format",
                     not_allowed_text("format", format, "is not a commissioning record",
                                      std::string("\"") + kCommissioningRecordFormat + "\""));
  const double version = o.number("version");
  if (version != kCommissioningRecordVersion)
    throw InputError("version",
                     out_of_range_text("version", version, "", "1 (this build's format)"), version,
                     "", "1");
  CommissioningRecord r;
  r.identity = read_identity(o.object("identity"));
  r.test_move = read_test_move(o.object("test_move"));
  r.fit = read_fit(o.object("fit"));
  r.ranking = read_ranking(o.object("ranking"));
  const json& applied = o.array("applied");
  for (std::size_t i = 0; i < applied.size(); ++i)
    r.applied.push_back(read_change(RecordObject(applied[i], "applied." + std::to_string(i))));
  r.written = o.at("written").is_null() ? "" : o.text("written");
  if (!o.at("verification").is_null()) {
    const RecordObject v = o.object("verification");
    r.verification = RecordVerification{v.number("distance_m"), v.number("hold_s"),
                                        read_verification_run(v.object("before")),
                                        read_verification_run(v.object("after"))};
  }
  // Optional: records made before commissioning mode, or without a change in it, have none.
  if (o.has("settings_changed")) {
    const json& changes = o.array("settings_changed");
    for (std::size_t i = 0; i < changes.size(); ++i)
      r.settings_changed.push_back(
          read_setting_change(RecordObject(changes[i], "settings_changed." + std::to_string(i))));
  }
  return r;
}

}  // namespace

std::string to_json_text(const CommissioningRecord& r) {
  json applied = json::array();
  for (const AppliedChange& c : r.applied) applied.push_back(change_json(c));
  const RecordTestMove& m = r.test_move;
  json j = {{"format", kCommissioningRecordFormat},
            {"version", kCommissioningRecordVersion},
            {"identity", identity_json(r.identity)},
            {"test_move",
             {{"distance_m", m.distance_m},
              {"max_velocity_m_s", m.max_velocity_m_s},
              {"max_acceleration_m_s2", m.max_acceleration_m_s2},
              {"record_s", m.record_s},
              {"log", m.log}}},
            {"fit", fit_json(r.fit)},
            {"ranking", ranking_json(r.ranking)},
            {"applied", applied},
            {"written", r.written.empty() ? json(nullptr) : json(r.written)},
            {"verification", verification_json(r.verification)}};
  if (!r.settings_changed.empty()) {
    json changes = json::array();
    for (const SettingChange& c : r.settings_changed) changes.push_back(setting_change_json(c));
    j["settings_changed"] = changes;
  }
  return j.dump(2) + "\n";
}

CommissioningRecord parse_commissioning_record(const std::string& text, const std::string& source) {
  const json j =
      parse_json_document(text, source, {"record", "a commissioning record", IndexStyle::Dotted});
  CommissioningRecord r;
  try {
    r = read_record(RecordObject(j, ""));
  } catch (const InputError& e) {
    // The file named, as the other readers name theirs.
    throw InputError(e.field(), source + ": " + e.what(), e.value(), e.unit(), e.allowed());
  }
  const std::vector<ValidationIssue> issues = validate(r);
  if (!issues.empty()) {
    const ValidationIssue& i = issues.front();
    throw InputError(i.field, source + ": " + i.message, i.value, i.unit, i.allowed);
  }
  return r;
}

CommissioningRecord read_commissioning_record(const std::string& path, const std::string& field) {
  const std::string text =
      read_regular_file(path, kMaxRecordFileBytes, field, "commissioning record");
  return parse_commissioning_record(text, path);
}

void save_commissioning_record(const std::string& path, const CommissioningRecord& r,
                               const OutputFile& o) {
  // What could not be read back is never written.
  const std::vector<ValidationIssue> issues = validate(r);
  if (!issues.empty()) throw InputError(issues.front().field, issues.front().message);
  write_file_atomically(path, to_json_text(r), o);
}

}  // namespace dualcrane
