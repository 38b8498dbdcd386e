// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON config format (docs/cli.md, "Config files"): parsing with errors that name the source
// and the field, overrides applied to the JSON tree, validation, and pretty output that parses
// back.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "dualcrane/config.hpp"
#include "dualcrane/json_document.hpp"
#include "dualcrane/messages.hpp"
#include "enum_names.hpp"

namespace dualcrane {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr const char* kRatedLoads = "rated_loads";
constexpr const char* kTandemDerating = "tandem_derating";

// Past this many unknown keys a message gives only their number.
constexpr std::size_t kListedUnknownKeys = 10;

using Keys = std::vector<std::string>;
const Keys kTopKeys = {"crane", "design", "move", "shaper", "simulation"};
// The crane's keys in the file: crane_param_table()'s, an array's elements ("name.i") as the
// one key "name". A function, not a constant: crane_param_table() is another file's, maybe not
// yet built while this file's constants are.
const Keys& crane_keys() {
  static const Keys keys = [] {
    Keys k;
    for (const auto& info : crane_param_table()) {
      const std::string key = info.key.substr(0, info.key.find('.'));
      if (k.empty() || k.back() != key) k.push_back(key);
    }
    return k;
  }();
  return keys;
}

// A crane key that is one number (not an array element).
bool is_scalar(const ParamInfo& info) {
  return info.key.find('.') == std::string::npos;
}

// A crane key that is an array ("trolley_masses"): its elements' rows, in order.
struct CraneArray {
  std::string key;
  std::vector<const ParamInfo*> elements;
};
const std::vector<CraneArray>& crane_arrays() {
  static const std::vector<CraneArray> arrays = [] {
    std::vector<CraneArray> out;
    for (const auto& info : crane_param_table()) {
      if (is_scalar(info)) continue;
      const std::string key = info.key.substr(0, info.key.find('.'));
      if (out.empty() || out.back().key != key) out.push_back({key, {}});
      out.back().elements.push_back(&info);
    }
    return out;
  }();
  return arrays;
}
const CraneArray* find_crane_array(const std::string& key) {
  for (const auto& a : crane_arrays())
    if (a.key == key) return &a;
  return nullptr;
}

// "two numbers [m1, m2]": what an array key holds, by its elements' symbols.
std::string array_form(const CraneArray& a) {
  const std::size_t n = a.elements.size();
  std::string symbols;
  for (const ParamInfo* e : a.elements) symbols += (symbols.empty() ? "" : ", ") + e->symbol;
  return (n == 2 ? std::string("two") : std::to_string(n)) + " numbers [" + symbols + "]";
}

// Each crane's rope [l1, l2]: the alternative to rope_length (the equal-ropes shorthand), not a
// row of the table (both are the rope_length row's unit and range).
constexpr const char* kRopeLengths = "rope_lengths";
constexpr const char* kRopeLength = "rope_length";

// The keys a crane object may hold: the table's and rope_lengths.
const Keys& design_crane_keys() {
  static const Keys keys = [] {
    Keys k = crane_keys();
    k.push_back(kRopeLengths);
    return k;
  }();
  return keys;
}

// The plant's crane also carries its rating (the design is a model, it carries no load).
const Keys& plant_crane_keys() {
  static const Keys keys = [] {
    Keys k = design_crane_keys();
    k.insert(k.end(), {kRatedLoads, kTandemDerating});
    return k;
  }();
  return keys;
}
const Keys kShaperKeys = {"type",  "period_model", "damping",      "vtol",
                          "times", "amplitudes",   "rope_schedule"};
const Keys kHoistKeys = {"rope_lengths_to", "speed", "acceleration", "jerk", "start", "profile"};
const Keys kSimulationKeys = {"duration", "output_step", "tolerance"};
const Keys kExponentialKeys = {"alpha", "beta"};
const Keys kTrapezoidKeys = {"distance", "max_velocity", "max_acceleration"};
const Keys kScurveKeys = {"distance", "max_velocity", "max_acceleration", "max_jerk"};

std::string join(const Keys& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

std::string child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Levenshtein distance, for "did you mean" hints on misspelt keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string short_dump(const json& j) {
  return clipped(j.dump());
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw InputError(field, source_ + ": " + message);
  }

  json parse(const std::string& text) const {
    return parse_json_document(text, source_, {"config", "a config", IndexStyle::Dotted});
  }

  // An override's value: JSON when it parses as JSON, else the text itself (so shaper.type=ei
  // works without quotes); a number beyond double range is an error for the key.
  json override_value(const std::string& key, const std::string& text) const {
    try {
      if (auto v = parse_json_value(text, key)) return std::move(*v);
    } catch (const InputError& e) {
      fail(key, e.what());
    }
    return text;
  }

  void apply(json& root, const std::string& key, const std::string& text) const {
    const json value = override_value(key, text);
    json* node = &root;
    std::string path;
    std::size_t start = 0;
    for (;;) {
      const auto dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
      const bool last = dot == std::string::npos;
      path = child(path, part);
      if (node->is_object()) {
        json& next = (*node)[part];
        if (last) {
          next = value;
          return;
        }
        if (next.is_null()) next = json::object();
        node = &next;
      } else if (node->is_array() && !part.empty() && part.size() < 10 &&
                 part.find_first_not_of("0123456789") == std::string::npos &&
                 std::stoul(part) < node->size()) {
        json& next = (*node)[std::stoul(part)];
        if (last) {
          next = value;
          return;
        }
        node = &next;
      } else {
        fail(key, "--set " + clipped(key) + "=" + clipped(text) + ": \"" +
                      clipped(path.substr(0, path.size() - part.size() - 1)) + "\" is " +
                      node->type_name() + " " + short_dump(*node) + ", which has no \"" +
                      clipped(part) + "\"");
      }
      start = dot + 1;
    }
  }

  // Collects every unknown key in the document before converting anything, so one run names
  // all the typos at once.
  void check_keys(const json& root) const {
    std::vector<std::string> problems;
    std::vector<std::string> listed, allowed_lists;  // the objects with unknown keys
    std::string first;
    const auto check = [&](const json& obj, const std::string& path, const Keys& allowed) {
      if (!obj.is_object()) return;
      for (const auto& [k, v] : obj.items()) {
        if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
        const std::string full = child(path, clipped(k));
        if (first.empty()) first = full;
        // Past the listed ones only the count is reported: no need to rank their spellings.
        if (problems.size() >= kListedUnknownKeys) {
          problems.emplace_back();
          continue;
        }
        // The nearest allowed key, the first of equals ("rope_lenght": rope_length, not
        // rope_lengths).
        std::string hint;
        std::size_t nearest = std::string::npos;
        for (const auto& a : allowed) {
          const std::size_t near = std::max<std::size_t>(2, a.size() / 4);
          // The distance is at least the difference in length: a 4-MB key is no typo.
          const std::size_t longer = std::max(k.size(), a.size());
          if (longer - std::min(k.size(), a.size()) > near) continue;
          const std::size_t d = edit_distance(k, a);
          if (d <= near && d < nearest) {
            nearest = d;
            hint = "did you mean \"" + child(path, a) + "\"? ";
          }
        }
        problems.push_back("\"" + full + "\"" +
                           (hint.empty() ? "" : " (" + hint.substr(0, hint.size() - 1) + ")"));
        // Each object's allowed keys once, however many of its keys are unknown: repeated per
        // key, ten unknown keys outgrew the bounded message (fuzz_config found it).
        const std::string where = path.empty() ? "allowed" : "allowed in \"" + path + "\"";
        if (std::find(listed.begin(), listed.end(), path) == listed.end()) {
          listed.push_back(path);
          allowed_lists.push_back(where + ": " + join(allowed));
        }
      }
    };
    check(root, "", kTopKeys);
    if (root.contains("crane")) check(root["crane"], "crane", plant_crane_keys());
    if (root.contains("design")) check(root["design"], "design", design_crane_keys());
    if (root.contains("shaper")) check(root["shaper"], "shaper", kShaperKeys);
    if (root.contains("simulation")) check(root["simulation"], "simulation", kSimulationKeys);
    if (root.contains("move") && root["move"].is_object()) {
      const json& m = root["move"];
      Keys allowed = {"profile"};
      const auto add = [&](const Keys& k) { allowed.insert(allowed.end(), k.begin(), k.end()); };
      const std::string profile =
          m.contains("profile") && m["profile"].is_string() ? m["profile"].get<std::string>() : "";
      if (profile == "exponential") {
        add(kExponentialKeys);
      } else if (profile == "trapezoid") {
        add(kTrapezoidKeys);
      } else if (profile == "scurve") {
        add(kScurveKeys);
      } else {
        add(kExponentialKeys);
        add(kScurveKeys);
      }
      allowed.push_back("hoist");
      check(m, "move", allowed);
      if (m.contains("hoist") && m["hoist"].is_object())
        check(m["hoist"], "move.hoist", kHoistKeys);
    }
    if (problems.empty()) return;
    std::string msg = problems.size() == 1 ? "unknown key " : "unknown keys ";
    std::string allowed_text;
    for (const auto& a : allowed_lists) allowed_text += "; " + a;
    fail(first, msg + bounded_list(problems, "; ", kListedUnknownKeys) + allowed_text);
  }

  const json& object(const json& parent, const std::string& key, const std::string& path) const {
    const std::string full = child(path, key);
    if (!parent.contains(key)) fail(full, "missing key \"" + full + "\"");
    const json& j = parent[key];
    if (!j.is_object())
      fail(full, "\"" + full + "\" must be an object, got " + j.type_name() + " " + short_dump(j));
    return j;
  }

  double number(const json& obj, const std::string& key, const std::string& path) const {
    const std::string full = child(path, key);
    if (!obj.contains(key)) fail(full, "missing key \"" + full + "\"");
    return to_number(obj[key], full);
  }

  double number_or(const json& obj, const std::string& key, const std::string& path,
                   double fallback) const {
    return obj.contains(key) ? to_number(obj[key], child(path, key)) : fallback;
  }

  std::string text_or(const json& obj, const std::string& key, const std::string& path,
                      const std::string& fallback) const {
    if (!obj.contains(key)) return fallback;
    const json& j = obj[key];
    if (!j.is_string()) {
      const std::string full = child(path, key);
      fail(full, "\"" + full + "\" must be a string, got " + j.type_name() + " " + short_dump(j));
    }
    return j.get<std::string>();
  }

  // Reads the crane keys present in `obj` over `p`; `all_required` for the plant, where a
  // missing value would silently become a default.
  void crane(const json& obj, const std::string& path, CraneParams& p, bool all_required) const {
    const bool two_ropes = obj.contains(kRopeLengths);
    if (two_ropes && obj.contains(kRopeLength)) {
      const std::string full = child(path, kRopeLengths);
      fail(full, "\"" + full + "\" and \"" + child(path, kRopeLength) +
                     "\" are both given: give each crane's rope as " + kRopeLengths +
                     " [l1, l2] or both ropes as the one " + kRopeLength + ", not both");
    }
    for (const auto& info : crane_param_table()) {
      if (!is_scalar(info)) continue;
      if (two_ropes && info.key == kRopeLength) continue;
      if (obj.contains(info.key) || all_required) info.field(p) = number(obj, info.key, path);
      // rope_length stands for both ropes, also over a crane whose ropes differed.
      if (info.key == kRopeLength && obj.contains(info.key)) p.rope_length_2.reset();
    }
    if (two_ropes) read_rope_lengths(obj, path, p);
    for (const auto& a : crane_arrays()) {
      if (!obj.contains(a.key) && !all_required) continue;
      const std::string full = child(path, a.key);
      if (!obj.contains(a.key)) fail(full, "missing key \"" + full + "\"");
      const json& m = obj[a.key];
      if (!m.is_array() || m.size() != a.elements.size())
        fail(full, "\"" + full + "\" must be an array of " + array_form(a) + ", got " +
                       m.type_name() + " " + short_dump(m));
      for (std::size_t i = 0; i < a.elements.size(); ++i)
        a.elements[i]->field(p) = to_number(m[i], full + "." + std::to_string(i));
    }
  }

  // crane.rope_lengths [l1, l2]; their ranges are checked by validate() with the rest.
  void read_rope_lengths(const json& obj, const std::string& path, CraneParams& p) const {
    const std::string full = child(path, kRopeLengths);
    const json& m = obj[kRopeLengths];
    if (!m.is_array() || m.size() != 2)
      fail(full, "\"" + full + "\" must be an array of two numbers [l1, l2] in m, got " +
                     m.type_name() + " " + short_dump(m));
    set_rope_lengths(p, to_number(m[0], full + ".0"), to_number(m[1], full + ".1"));
  }

  // crane.rated_loads (optional pair) and crane.tandem_derating (default kept when absent).
  void rating(const json& obj, const std::string& path, CraneRating& r) const {
    r.tandem_derating = number_or(obj, kTandemDerating, path, r.tandem_derating);
    if (!obj.contains(kRatedLoads)) return;
    const std::string full = child(path, kRatedLoads);
    const json& m = obj[kRatedLoads];
    if (!m.is_array() || m.size() != 2)
      fail(full, "\"" + full + "\" must be an array of two numbers [R1, R2] in N, got " +
                     m.type_name() + " " + short_dump(m));
    r.rated_loads =
        std::array<double, 2>{to_number(m[0], full + ".0"), to_number(m[1], full + ".1")};
  }

  // move.hoist: the two targets, the profile's limits; absent limits are HoistSpec's defaults.
  HoistSpec hoist(const json& h) const {
    const std::string path = "move.hoist";
    HoistSpec out;
    const std::vector<double> to = numbers_or_empty(h, "rope_lengths_to", path);
    if (to.size() != 2)
      fail(path + ".rope_lengths_to", "\"" + path +
                                          ".rope_lengths_to\" must be an array of two rope "
                                          "lengths [L1, L2] in m, one per crane");
    out.rope_lengths_to = {to[0], to[1]};
    const std::string profile = text_or(h, "profile", path, "trapezoid");
    if (profile != "trapezoid" && profile != "scurve")
      fail(path + ".profile", not_allowed_text(path + ".profile", profile, "is not a hoist profile",
                                               "one of trapezoid, scurve"));
    out.scurve = profile == "scurve";
    out.speed = number_or(h, "speed", path, out.speed);
    out.acceleration = number_or(h, "acceleration", path, out.acceleration);
    out.jerk = number_or(h, "jerk", path, out.jerk);
    out.start = number_or(h, "start", path, out.start);
    return out;
  }

  // An array of numbers (shaper.times); absent = empty. Its length is checked with its values.
  std::vector<double> numbers_or_empty(const json& obj, const std::string& key,
                                       const std::string& path) const {
    std::vector<double> out;
    if (!obj.contains(key)) return out;
    const std::string full = child(path, key);
    const json& a = obj[key];
    if (!a.is_array())
      fail(full, "\"" + full + "\" must be an array of numbers, got " + a.type_name() + " " +
                     short_dump(a));
    out.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      out.push_back(to_number(a[i], full + "[" + std::to_string(i) + "]"));
    return out;
  }

  // InputErrors from the core's own validators carry their field; prefix the source name.
  template <class F>
  void validating(F&& f) const {
    try {
      f();
    } catch (const InputError& e) {
      fail(e.field(), e.what());
    }
  }

 private:
  double to_number(const json& j, const std::string& full) const {
    if (!j.is_number())
      fail(full, "\"" + full + "\" must be a number, got " + j.type_name() + " " + short_dump(j));
    return j.get<double>();
  }

  std::string source_;
};

MoveProfile profile_from(const Reader& r, const std::string& name) {
  if (const auto p = value_named(kMoveProfileNames, name)) return *p;
  r.fail("move.profile", not_allowed_text("move.profile", name, "is not a move profile",
                                          one_of(kMoveProfileNames)));
}

ojson crane_json(const CraneParams& p) {
  ojson j;
  for (const auto& key : crane_keys()) {
    // Equal ropes keep the paper's one rope_length, so its files round-trip byte for byte.
    if (key == kRopeLength && !equal_ropes(p)) {
      const auto l = dualcrane::rope_lengths(p);
      j[kRopeLengths] = ojson::array({l[0], l[1]});
      continue;
    }
    if (const CraneArray* a = find_crane_array(key)) {
      ojson values = ojson::array();
      for (const ParamInfo* e : a->elements) values.push_back(get_param(p, e->key));
      j[key] = std::move(values);
      continue;
    }
    j[key] = get_param(p, key);
  }
  return j;
}

}  // namespace

Config parse_config(const std::string& json_text, const std::string& source_name,
                    const Overrides& overrides) {
  const Reader r(source_name);
  json root = r.parse(json_text);
  if (!root.is_object())
    r.fail("config",
           std::string("the top level must be a JSON object {...}, got ") + root.type_name());
  for (const auto& [key, value] : overrides) r.apply(root, key, value);
  r.check_keys(root);

  Config c;
  r.crane(r.object(root, "crane", ""), "crane", c.crane, true);
  r.rating(root["crane"], "crane", c.crane.rating);
  if (root.contains("design")) {
    c.design = c.crane;  // absent design keys are the plant's values
    r.crane(r.object(root, "design", ""), "design", *c.design, false);
  }

  const json& m = r.object(root, "move", "");
  if (!m.contains("profile")) r.fail("move.profile", "missing key \"move.profile\"");
  c.move.profile = profile_from(r, r.text_or(m, "profile", "move", ""));
  if (c.move.profile == MoveProfile::Exponential) {
    c.move.alpha = r.number(m, "alpha", "move");
    c.move.beta = r.number(m, "beta", "move");
  } else {
    c.move.distance = r.number(m, "distance", "move");
    c.move.max_velocity = r.number(m, "max_velocity", "move");
    c.move.max_acceleration = r.number(m, "max_acceleration", "move");
    if (c.move.profile == MoveProfile::SCurve) c.move.max_jerk = r.number(m, "max_jerk", "move");
  }
  if (m.contains("hoist")) c.move.hoist = r.hoist(r.object(m, "hoist", "move"));

  if (root.contains("shaper")) {
    const json& s = r.object(root, "shaper", "");
    const std::string type = r.text_or(s, "type", "shaper", to_string(c.shaper.type));
    const std::string model =
        r.text_or(s, "period_model", "shaper", to_string(c.shaper.period_model));
    r.validating([&] {
      c.shaper.type = shaper_type_from_string(type);
      c.shaper.period_model = period_model_from_string(model);
    });
    c.shaper.damping = r.number_or(s, "damping", "shaper", c.shaper.damping);
    c.shaper.vtol = r.number_or(s, "vtol", "shaper", c.shaper.vtol);
    c.shaper.times = r.numbers_or_empty(s, "times", "shaper");
    c.shaper.amplitudes = r.numbers_or_empty(s, "amplitudes", "shaper");
    const std::string schedule =
        r.text_or(s, "rope_schedule", "shaper", to_string(c.shaper.rope_schedule));
    r.validating([&] { c.shaper.rope_schedule = rope_schedule_from_string(schedule); });
  }
  if (root.contains("simulation")) {
    const json& s = r.object(root, "simulation", "");
    c.simulation.duration = r.number_or(s, "duration", "simulation", c.simulation.duration);
    c.simulation.output_step =
        r.number_or(s, "output_step", "simulation", c.simulation.output_step);
    c.simulation.tolerance = r.number_or(s, "tolerance", "simulation", c.simulation.tolerance);
  }

  if (const auto issues = validate(c); !issues.empty())
    r.fail(issues.front().field, issues.front().message);
  return c;
}

std::string to_json_text(const Config& c) {
  ojson j;
  j["crane"] = crane_json(c.crane);
  // Written only when rated or changed, so other files keep the documented crane keys.
  if (c.crane.rating.rated_loads)
    j["crane"][kRatedLoads] =
        ojson::array({(*c.crane.rating.rated_loads)[0], (*c.crane.rating.rated_loads)[1]});
  if (c.crane.rating.rated_loads || c.crane.rating.tandem_derating != CraneRating{}.tandem_derating)
    j["crane"][kTandemDerating] = c.crane.rating.tandem_derating;
  if (c.design) j["design"] = crane_json(*c.design);
  ojson m;
  m["profile"] = to_string(c.move.profile);
  if (c.move.profile == MoveProfile::Exponential) {
    m["alpha"] = c.move.alpha;
    m["beta"] = c.move.beta;
  } else {
    m["distance"] = c.move.distance;
    m["max_velocity"] = c.move.max_velocity;
    m["max_acceleration"] = c.move.max_acceleration;
    if (c.move.profile == MoveProfile::SCurve) m["max_jerk"] = c.move.max_jerk;
  }
  if (c.move.hoist) {
    const HoistSpec& h = *c.move.hoist;
    ojson o;
    o["rope_lengths_to"] = ojson::array({h.rope_lengths_to[0], h.rope_lengths_to[1]});
    o["profile"] = h.scurve ? "scurve" : "trapezoid";
    o["speed"] = h.speed;
    o["acceleration"] = h.acceleration;
    if (h.scurve) o["jerk"] = h.jerk;
    o["start"] = h.start;
    m["hoist"] = o;
  }
  j["move"] = m;
  j["shaper"] = {{"type", to_string(c.shaper.type)},
                 {"period_model", to_string(c.shaper.period_model)},
                 {"damping", c.shaper.damping},
                 {"vtol", c.shaper.vtol}};
  // Written only when there are impulses, so other files keep the four-key form.
  if (!c.shaper.times.empty()) j["shaper"]["times"] = c.shaper.times;
  if (!c.shaper.amplitudes.empty()) j["shaper"]["amplitudes"] = c.shaper.amplitudes;
  // Written only with hoisting or when changed, so other files keep the four-key form.
  if (c.move.hoist || c.shaper.rope_schedule != ShaperSpec{}.rope_schedule)
    j["shaper"]["rope_schedule"] = to_string(c.shaper.rope_schedule);
  ojson s = {{"duration", c.simulation.duration}, {"output_step", c.simulation.output_step}};
  // Written only when changed, so saved files keep the two-key form of the documented format.
  if (c.simulation.tolerance != SimOptions{}.tolerance) s["tolerance"] = c.simulation.tolerance;
  j["simulation"] = s;
  return j.dump(2) + "\n";
}

}  // namespace dualcrane
