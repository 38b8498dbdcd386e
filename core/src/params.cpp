// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dualcrane/messages.hpp"
#include "small_swing.hpp"

namespace dualcrane {

namespace {

template <double CraneParams::*M>
double& member(CraneParams& p) {
  return p.*M;
}
template <std::size_t I>
double& trolley_mass(CraneParams& p) {
  return p.trolley_masses[I];
}

// Upper bounds are generous sanity limits (largest real cranes are well inside them); they
// exist so a typo of a few orders of magnitude is caught before it reaches the integrator.
// Where the model divides by a value, its lower bound is physical too: a payload of 5e-324 kg
// (a subnormal m g) made the linkage's equations infinite mid-simulation, and a gravity of
// 1e-4 m/s^2 passed only to be refused as a 1278 s simulation.duration.
const std::vector<ParamInfo> kTable = {
    {"rope_length", "Rope length", "l", "m", 0.0, 500.0, true, 10.0, 3,
     "Length of each of the two hoist ropes, trolley to attachment point.",
     &member<&CraneParams::rope_length>},
    {"attachment_half_span", "Attachment half-span", "a", "m", 0.0, 100.0, true, 1.0, 3,
     "Half the distance between the two rope attachment points A1, A2 on the payload.",
     &member<&CraneParams::attachment_half_span>},
    // Signed on purpose: a centre of mass on the trolleys' side of A1A2 (b < 0) is physical and
    // can still hang stably; the stability check, not the range, decides.
    {"com_offset", "Centre-of-mass offset", "b", "m", -100.0, 100.0, false, 1.0, 3,
     "Distance of the payload's centre of mass from the line A1A2, positive away from the "
     "trolleys (below the line when the payload is level).",
     &member<&CraneParams::com_offset>},
    {"trolley_spacing", "Trolley spacing", "D", "m", 0.0, 1000.0, true, 6.0, 3,
     "Distance x2 - x1 between the two trolleys at rest.", &member<&CraneParams::trolley_spacing>},
    // 100 g, the smallest laboratory model load, to the sanity bound.
    {"payload_mass", "Payload mass", "m", "kg", 0.1, 1e6, false, 1000.0, 1,
     "Mass of the payload carried by both cranes.", &member<&CraneParams::payload_mass>},
    {"payload_inertia", "Payload moment of inertia", "J", "kg m^2", 0.0, 1e9, false, 0.0, 1,
     "Moment of inertia of the payload about its centre of mass (the paper's model has J = 0).",
     &member<&CraneParams::payload_inertia>},
    {"trolley_masses.0", "Trolley 1 mass", "m1", "kg", 0.0, 1e6, true, 500.0, 1,
     "Mass of trolley 1; enters only its drive force.", &trolley_mass<0>},
    {"trolley_masses.1", "Trolley 2 mass", "m2", "kg", 0.0, 1e6, true, 500.0, 1,
     "Mass of trolley 2; enters only its drive force.", &trolley_mass<1>},
    // From the Moon's 1.62 down to 1 m/s^2, up to the sanity bound.
    {"gravity", "Gravity", "g", "m/s^2", 1.0, 100.0, false, 9.8, 3, "Gravitational acceleration.",
     &member<&CraneParams::gravity>},
};

// Ratings up to 2e8 N (about 20 000 t, the largest crane ever built) as a sanity bound like the
// crane's; the derating is a fraction of the rating, 1 meaning none.
const std::vector<ParamInfo> kRatingTable = {
    {"rated_loads.0", "Crane 1 rated load", "R1", "N", 0.0, 2e8, true, 1e5, 0,
     "Rated load of crane 1 (its hook); with tandem_derating the limit of its hook load."},
    {"rated_loads.1", "Crane 2 rated load", "R2", "N", 0.0, 2e8, true, 1e5, 0,
     "Rated load of crane 2 (its hook); with tandem_derating the limit of its hook load."},
    {"tandem_derating", "Tandem derating", "k", "", 0.0, 1.0, true, 0.8, 2,
     "Fraction of its rating each crane may carry in the tandem lift (0.75-0.8 is common)."},
};

// The move: signed distances (a move to the left is negative, zero is no move) and positive
// rates. The upper bounds are sanity limits like the crane's: a crane runway is well inside
// 1 km, a trolley well inside 20 m/s and 20 m/s^2; they catch a typo of a few orders of
// magnitude (1e300) with a message for the field instead of a failure deep in the simulation.
const std::vector<ParamInfo> kMoveTable = {
    {"alpha", "Move distance", "alpha", "m", -1000.0, 1000.0, false, 10.0, 3,
     "End position of the exponential move x(t) = alpha (1 - exp(-beta t^2)); signed, non-zero."},
    {"beta", "Move rate", "beta", "1/s^2", 0.0, 10.0, true, 0.08, 4,
     "Rate of the exponential move; it starts with acceleration 2 alpha beta."},
    {"distance", "Move distance", "d", "m", -1000.0, 1000.0, false, 8.0, 3,
     "Length of the trapezoid or S-curve move; signed, non-zero."},
    {"max_velocity", "Maximum velocity", "v_max", "m/s", 0.0, 20.0, true, 0.8, 3,
     "Cruise speed of the trapezoid or S-curve move."},
    {"max_acceleration", "Maximum acceleration", "a_max", "m/s^2", 0.0, 20.0, true, 0.4, 3,
     "Acceleration limit of the trapezoid or S-curve move."},
    {"max_jerk", "Maximum jerk", "j_max", "m/s^3", 0.0, 1000.0, true, 1.0, 3,
     "Jerk limit of the S-curve move."},
};

double* field_ptr(CraneParams& p, const std::string& key) {
  for (const auto& info : kTable)
    if (info.key == key) return &info.field(p);
  return nullptr;
}

[[noreturn]] void unknown_key(const std::string& key) {
  std::string known;
  for (const auto& info : kTable) known += (known.empty() ? "" : ", ") + info.key;
  throw InputError(key, "unknown crane parameter '" + clipped(key) + "': known are " + known);
}

std::string with_unit(double v, const std::string& unit) {
  return number_text(v, unit);
}

}  // namespace

std::string allowed_text(const ParamInfo& info) {
  return bounds_text(info.min, !info.min_exclusive, info.max, true, info.unit);
}

std::optional<ValidationIssue> range_issue(const ParamInfo& info, double v,
                                           const std::string& prefix) {
  const bool below = info.min_exclusive ? !(v > info.min) : !(v >= info.min);
  if (std::isfinite(v) && !below && !(v > info.max)) return std::nullopt;
  // Named only when out of range: a valid value costs no allocation (simulate() checks its
  // crane per run).
  const std::string field = prefix + info.key;
  const std::string allowed = allowed_text(info);
  return ValidationIssue{field, v, out_of_range_text(field, v, info.unit, allowed), info.unit,
                         allowed};
}

namespace {

void check_range(const ParamInfo& info, double v, const std::string& prefix,
                 std::vector<ValidationIssue>& out) {
  if (auto issue = range_issue(info, v, prefix)) out.push_back(std::move(*issue));
}

// The row of `key` in one of the tables below, or null.
const ParamInfo* find_in(const std::vector<ParamInfo>& table, const std::string& key) {
  for (const auto& info : table) {
    if (info.key == key) return &info;
  }
  return nullptr;
}

}  // namespace

const std::vector<ParamInfo>& crane_param_table() {
  return kTable;
}

const std::vector<ParamInfo>& crane_rating_table() {
  return kRatingTable;
}

const ParamInfo* find_rating_info(const std::string& key) {
  return find_in(kRatingTable, key);
}

namespace {
// Which rated load "rated_loads.<i>" names: 0, 1, or -1 for another key.
int rated_load_index(const std::string& key) {
  return key == "rated_loads.0" ? 0 : key == "rated_loads.1" ? 1 : -1;
}
}  // namespace

std::optional<double> rating_value(const CraneRating& r, const std::string& key) {
  if (key == "tandem_derating") return r.tandem_derating;
  const int i = rated_load_index(key);
  if (i < 0 || !r.rated_loads) return std::nullopt;
  return (*r.rated_loads)[static_cast<std::size_t>(i)];
}

void set_rating_value(CraneRating& r, const std::string& key, double v) {
  if (key == "tandem_derating") {
    r.tandem_derating = v;
    return;
  }
  const int i = rated_load_index(key);
  if (i < 0) throw std::invalid_argument("set_rating_value: no rating key \"" + key + "\"");
  if (!r.rated_loads)
    r.rated_loads = {find_rating_info("rated_loads.0")->default_value,
                     find_rating_info("rated_loads.1")->default_value};
  (*r.rated_loads)[static_cast<std::size_t>(i)] = v;
}

std::optional<double> hook_load_limit(const CraneRating& r, int i) {
  if (!r.rated_loads || (i != 0 && i != 1)) return std::nullopt;
  return (*r.rated_loads)[static_cast<std::size_t>(i)] * r.tandem_derating;
}

const std::vector<ParamInfo>& move_param_table() {
  return kMoveTable;
}

const ParamInfo* find_move_param_info(const std::string& key) {
  return find_in(kMoveTable, key);
}

void require_move_param(const std::string& key, double value) {
  const ParamInfo* info = find_move_param_info(key);
  if (info == nullptr) throw std::logic_error("require_move_param: unknown key " + key);
  const std::string field = "move." + key;
  if (auto issue = range_issue(*info, value, "move."))
    throw InputError(field, issue->message, value, info->unit, issue->allowed);
  // Signed distances: the range includes zero, which is no move at all.
  if (info->min < 0 && value == 0) {
    const std::string allowed = "non-zero and " + allowed_text(*info);
    throw InputError(field, out_of_range_text(field, value, info->unit, allowed), value, info->unit,
                     allowed);
  }
}

const ParamInfo* find_param_info(const std::string& key) {
  return find_in(kTable, key);
}

namespace {

// "rope_lengths.0" -> 0, "rope_lengths.1" -> 1, anything else -> -1.
int rope_index(const std::string& key) {
  if (key == "rope_lengths.0") return 0;
  if (key == "rope_lengths.1") return 1;
  return -1;
}

// The rope_length row as the row of one rope ("rope_lengths.i"): the same unit, range and label
// source, so the table stays the one place they are written.
ParamInfo rope_info(int i) {
  ParamInfo info = *find_in(kTable, "rope_length");
  info.key = "rope_lengths." + std::to_string(i);
  info.label += i == 0 ? " (crane 1)" : " (crane 2)";
  info.symbol += std::to_string(i + 1);
  info.description = i == 0 ? "Crane 1's rope, trolley to attachment point."
                            : "Crane 2's rope, trolley to attachment point; the same as crane 1's "
                              "unless set apart.";
  return info;
}

}  // namespace

ParamInfo rope_param_info(int i) {
  return rope_info(i);
}

void set_rope_lengths(CraneParams& p, double l1, double l2) {
  p.rope_length = l1;
  // NaN != NaN: kept as given, so validate() names the bad one.
  if (l2 == l1)
    p.rope_length_2.reset();
  else
    p.rope_length_2 = l2;
}

std::string rope_lengths_text(const CraneParams& p) {
  const auto l = rope_lengths(p);
  if (equal_ropes(p)) return "l = " + number_text(l[0], "m");
  return "l1 = " + number_text(l[0], "m") + " and l2 = " + number_text(l[1], "m");
}

void require_equal_ropes(const CraneParams& p, const std::string& what, const std::string& prefix) {
  if (equal_ropes(p)) return;
  const auto l = rope_lengths(p);
  throw InputError(prefix + "rope_lengths",
                   prefix + "rope_lengths = [" + number_text(l[0], "m") + ", " +
                       number_text(l[1], "m") + "]: " + what +
                       " models one rope length for both cranes; give equal ropes (" + prefix +
                       "rope_length) for it");
}

double get_param(const CraneParams& p, const std::string& key) {
  if (const int i = rope_index(key); i >= 0) return rope_lengths(p)[static_cast<std::size_t>(i)];
  // field_ptr only hands out addresses; reading through it does not modify p.
  double* v = field_ptr(const_cast<CraneParams&>(p), key);
  if (v == nullptr) unknown_key(key);
  return *v;
}

void set_param(CraneParams& p, const std::string& key, double value) {
  if (const int i = rope_index(key); i >= 0) {
    auto l = rope_lengths(p);
    l[static_cast<std::size_t>(i)] = value;
    set_rope_lengths(p, l[0], l[1]);
    return;
  }
  if (key == "rope_length") require_equal_ropes(p, "setting rope_length");
  double* v = field_ptr(p, key);
  if (v == nullptr) unknown_key(key);
  *v = value;
}

namespace {
thread_local unsigned long long t_crane_validations = 0;
}  // namespace

unsigned long long detail::crane_validations() noexcept {
  return t_crane_validations;
}

std::vector<ValidationIssue> validate(const CraneParams& p, const std::string& prefix) {
  ++t_crane_validations;
  std::vector<ValidationIssue> issues;
  for (const auto& info : kTable) {
    if (info.key == "rope_length" && !equal_ropes(p)) {
      for (int i = 0; i < 2; ++i)
        check_range(rope_info(i), rope_lengths(p)[static_cast<std::size_t>(i)], prefix, issues);
      continue;
    }
    check_range(info, get_param(p, info.key), prefix, issues);
  }
  check_range(*find_rating_info("tandem_derating"), p.rating.tandem_derating, prefix, issues);
  if (p.rating.rated_loads) {
    for (std::size_t i = 0; i < 2; ++i)
      check_range(*find_rating_info("rated_loads." + std::to_string(i)), (*p.rating.rated_loads)[i],
                  prefix, issues);
  }
  if (!issues.empty()) return issues;  // geometry checks below need sane numbers

  const auto [l1, l2] = rope_lengths(p);
  const double l = l1, a = p.attachment_half_span, D = p.trolley_spacing;
  const double reach = l1 + l2;  // 2l for equal ropes
  if (!(std::abs(D - 2 * a) < reach)) {
    const std::string d_field = prefix + "trolley_spacing";
    const double lo = std::max(0.0, 2 * a - reach), hi = 2 * a + reach;
    const std::string ropes =
        equal_ropes(p) ? "two ropes of length l = " + with_unit(l, "m")
                       : "ropes of l1 = " + with_unit(l1, "m") + " and l2 = " + with_unit(l2, "m");
    const std::string rule = equal_ropes(p) ? "|D - 2a| < 2l" : "|D - 2a| < l1 + l2";
    issues.push_back({d_field, D,
                      d_field + " = " + with_unit(D, "m") + " cannot be reached: " + ropes +
                          " can hold attachment points 2a = " + with_unit(2 * a, "m") +
                          " apart only if " + rule + ", so D must be > " + with_unit(lo, "m") +
                          " and < " + with_unit(hi, "m"),
                      "m", bounds_text(lo, false, hi, false, "m") + ": " + rule});
    return issues;
  }

  const detail::SmallSwing s = detail::small_swing(p);
  if (!s.rest_found) {
    // Named only here: a valid crane costs no allocation (simulate() checks its crane per run).
    const std::string d_field = prefix + "trolley_spacing";
    issues.push_back({d_field, D,
                      d_field + " = " + with_unit(D, "m") + ": ropes of l1 = " +
                          with_unit(l1, "m") + " and l2 = " + with_unit(l2, "m") +
                          " with attachment points 2a = " + with_unit(2 * a, "m") +
                          " apart have no rest configuration there"});
    return issues;
  }
  if (!(s.stiffness > 0)) {
    const std::string b_field = prefix + "com_offset";
    std::ostringstream msg;
    msg << b_field << " = " << with_unit(p.com_offset, "m")
        << " makes the level-payload equilibrium unstable: the potential energy's second "
           "derivative along the rope/payload linkage is "
        << figure_text(s.stiffness) << " N m/rad^2 <= 0 (for "
        << (equal_ropes(p) ? "l = " + with_unit(l, "m")
                           : "l1 = " + with_unit(l1, "m") + ", l2 = " + with_unit(l2, "m"))
        << ", a = " << with_unit(a, "m") << ", D = " << with_unit(D, "m") << ")";
    if (s.stiffness_per_offset > 0) {
      msg << "; the centre of mass must sit lower: b must be > "
          << with_unit(-s.stiffness_at_zero_offset / s.stiffness_per_offset, "m");
    }
    issues.push_back({b_field, p.com_offset, msg.str()});
  }
  return issues;
}

ValidationIssue issue_of(const InputError& e) {
  return {e.field(), e.value(), e.what(), e.unit(), e.allowed()};
}

void require_valid(const CraneParams& p, const std::string& prefix) {
  const auto issues = validate(p, prefix);
  if (issues.empty()) return;
  const ValidationIssue& i = issues.front();
  throw InputError(i.field, i.message, i.value, i.unit, i.allowed);
}

Checked<CraneParams> check(const CraneParams& p, const std::string& prefix) {
  require_valid(p, prefix);
  return detail::CheckedDoor::admit(p);
}

}  // namespace dualcrane
