// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualcrane/checked.hpp"

namespace dualcrane {

// Bad input from a user (config file, flag, GUI field). `field` names what was wrong so every
// front end can point at it; the message already contains field, value and allowed range. A
// number out of its range also carries them apart (value, unit, allowed), so a front end can
// say the same in its own language.
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(message), field_(std::move(field)) {}
  InputError(std::string field, const std::string& message, double value, std::string unit,
             std::string allowed)
      : std::runtime_error(message),
        field_(std::move(field)),
        value_(value),
        unit_(std::move(unit)),
        allowed_(std::move(allowed)) {}
  const std::string& field() const noexcept { return field_; }
  // NaN and empty when the error is not a number out of range.
  double value() const noexcept { return value_; }
  const std::string& unit() const noexcept { return unit_; }
  const std::string& allowed() const noexcept { return allowed_; }

 private:
  std::string field_;
  double value_ = std::nan("");
  std::string unit_, allowed_;
};

// One problem of an input, for a front end to show beside the field (the studio's editors) or
// as an error (InputError): the validators of every config type return these.
struct ValidationIssue {
  std::string field;    // the input's path: "crane.trolley_spacing", "drives[1].unit_id"
  double value;         // NaN where the problem is not one number (a rule across fields)
  std::string message;  // full sentence with field, value and allowed range
  // The parts of a range issue, for a front end's own sentence: `allowed` is bounds_text()
  // ("0 < value <= 500 m") or a rule in words; empty for issues that are not one range.
  std::string unit = {};
  std::string allowed = {};
};

// What each crane may carry in the tandem lift. Not part of the dynamics: it bounds the hook
// loads (rope tensions) the model predicts. JSON: crane.rated_loads [R1, R2] (optional) and
// crane.tandem_derating; ranges in crane_rating_table().
struct CraneRating {
  std::optional<std::array<double, 2>> rated_loads;  // [N], crane 1 and 2; none = not checked
  // Each crane is held to rating x derating in a tandem lift (common practice: 75-80 %), for
  // what the model leaves out: the share of the load moving with an unlevel payload, dynamic
  // amplification of the hoist, the two cranes' hoists not running in step.
  double tandem_derating = 0.8;
  bool operator==(const CraneRating&) const = default;
};
// The hook-load limit of crane `i` (0 or 1): rated load x derating; none when unrated.
std::optional<double> hook_load_limit(const CraneRating& r, int i);

// SI units throughout. Names match the "crane" object of the JSON config.
struct CraneParams {
  // l1 [m], crane 1's rope; also crane 2's unless rope_length_2 is set (the equal-ropes case,
  // JSON crane.rope_length). Read both through rope_lengths(), write both through
  // set_rope_lengths(): the two stay one value whenever the ropes are equal.
  double rope_length = 10.0;
  // l2 [m] when it differs from l1 (JSON crane.rope_lengths [l1, l2]); never equal to l1.
  std::optional<double> rope_length_2;
  double attachment_half_span = 1.0;                   // a [m], |A1A2| = 2a
  double com_offset = 1.0;                             // b [m], centre of mass below line A1A2
  double trolley_spacing = 6.0;                        // D = x2 - x1 [m] at rest
  double payload_mass = 1000.0;                        // m [kg]
  double payload_inertia = 0.0;                        // J about the centre of mass [kg m^2]
  std::array<double, 2> trolley_masses{500.0, 500.0};  // [kg], only for drive forces
  double gravity = 9.8;                                // [m/s^2]
  CraneRating rating;  // read from the plant's "crane" only; a design's copy is not used
  // Exact, field by field: "the same crane" for caches of what is computed from one.
  bool operator==(const CraneParams&) const = default;
};

// Each crane's rope length [l1, l2].
inline std::array<double, 2> rope_lengths(const CraneParams& p) {
  return {p.rope_length, p.rope_length_2.value_or(p.rope_length)};
}
inline bool equal_ropes(const CraneParams& p) {
  return !p.rope_length_2 || *p.rope_length_2 == p.rope_length;
}
// Sets both ropes; equal lengths are stored as the one rope_length (so they write back as
// crane.rope_length and compare equal to a crane given that way).
void set_rope_lengths(CraneParams& p, double l1, double l2);
// Throws InputError("<prefix>rope_lengths") naming `what` when the ropes differ: for the parts
// of the project that model one rope length for both cranes.
void require_equal_ropes(const CraneParams& p, const std::string& what,
                         const std::string& prefix = "crane.");
// "l = 10 m" for equal ropes, "l1 = 10 m and l2 = 9 m" otherwise: for messages.
std::string rope_lengths_text(const CraneParams& p);

// FactSystem-style metadata: GUI editors, CLI validation and docs all read this one table.
struct ParamInfo {
  std::string key;     // JSON key inside "crane", e.g. "rope_length"
  std::string label;   // human label, e.g. "Rope length"
  std::string symbol;  // paper symbol, e.g. "l"
  std::string unit;    // e.g. "m"
  double min;          // allowed range (inclusive unless min_exclusive)
  double max;
  bool min_exclusive;  // true for strictly positive quantities
  double default_value;
  int decimals;
  std::string description;
  // Where the value lives in a CraneParams: set in crane_param_table() only, whose rows are
  // the crane's numbers (the rating and move tables describe numbers kept elsewhere).
  double& (*field)(CraneParams&) = nullptr;
};
// The crane's numbers, in their file order: a key "name.i" is element i of the array "name".
// Adding a crane parameter is a member of CraneParams and a row here; reading and writing
// config files, get_param/set_param and the editors follow it.
const std::vector<ParamInfo>& crane_param_table();
const ParamInfo* find_param_info(const std::string& key);
// The rope_length row as the row of crane i's own rope ("rope_lengths.i", i = 0 or 1): its
// unit and range, labelled for that crane.
ParamInfo rope_param_info(int i);
// The rating's keys inside "crane" ("rated_loads.0", "rated_loads.1", "tandem_derating"): a
// table of their own because they are limits, not plant parameters (nothing sweeps, designs
// for or identifies them, and rated_loads may be absent). validate() checks them from here.
const std::vector<ParamInfo>& crane_rating_table();
const ParamInfo* find_rating_info(const std::string& key);
// The rating's number under a key of that table; none for an unrated crane's load (or a key the
// table does not have).
std::optional<double> rating_value(const CraneRating& r, const std::string& key);
// Sets it; a rated load set on an unrated crane rates both, the other at its table default.
// Throws std::invalid_argument for a key the table does not have.
void set_rating_value(CraneRating& r, const std::string& key, double v);
// The move's numbers, keys as in the "move" object ("alpha", "distance", ...). A signed entry
// (min < 0: alpha, distance) must also be non-zero.
const std::vector<ParamInfo>& move_param_table();
const ParamInfo* find_move_param_info(const std::string& key);
// Throws InputError("move.<key>") when value is outside the table's range (or zero for a
// signed distance).
void require_move_param(const std::string& key, double value);

// Read/write a parameter by its JSON key ("rope_length", "trolley_masses.0", ...). Each rope on
// its own is "rope_lengths.0" / "rope_lengths.1" (the rope_length row's unit and range); setting
// "rope_length", which stands for both ropes, is refused while they differ.
double get_param(const CraneParams& p, const std::string& key);
// Throws InputError on unknown key.
void set_param(CraneParams& p, const std::string& key, double value);

// An InputError as an issue (value NaN when it carries none).
ValidationIssue issue_of(const InputError& e);

// Checks ranges, finiteness, reachable geometry (|D - 2a| < l1 + l2) and a stable equilibrium.
// `prefix` is prepended to field names ("crane." or "design.").
std::vector<ValidationIssue> validate(const CraneParams& p, const std::string& prefix = "crane.");
// Throws InputError for the first issue.
void require_valid(const CraneParams& p, const std::string& prefix = "crane.");
// The checked value (checked.hpp): require_valid, then admitted.
Checked<CraneParams> check(const CraneParams& p, const std::string& prefix = "crane.");
namespace detail {
// How many times validate(CraneParams) ran on this thread: the test that a case validates its
// parameters once reads it.
unsigned long long crane_validations() noexcept;
}  // namespace detail

// One table entry's range, in the sentence shape of dualcrane/messages.hpp:
// allowed_text = "> 0 m and <= 500 m"; range_issue = nullopt when finite and inside.
std::string allowed_text(const ParamInfo& info);
std::optional<ValidationIssue> range_issue(const ParamInfo& info, double value,
                                           const std::string& prefix);

}  // namespace dualcrane
