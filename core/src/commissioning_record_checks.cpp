// SPDX-License-Identifier: GPL-3.0-or-later
// The one check of a commissioning record: what the reader accepts and the writer writes.
#include <cmath>
#include <limits>

#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/run_result.hpp"

namespace dualcrane {
namespace {

constexpr double kRecordInf = std::numeric_limits<double>::infinity();

class RecordIssues {
 public:
  // lo (<= or <) value (<= or <) hi, in `unit`.
  void range(const std::string& field, double v, double lo, bool lo_in, double hi, bool hi_in,
             const std::string& unit = "") {
    const bool ok = std::isfinite(v) && (lo_in ? v >= lo : v > lo) && (hi_in ? v <= hi : v < hi);
    if (ok) return;
    const std::string allowed = bounds_text(lo, lo_in, hi, hi_in, unit);
    out.push_back({field, v, out_of_range_text(field, v, unit, allowed), unit, allowed});
  }
  void finite(const std::string& field, double v, const std::string& unit = "") {
    range(field, v, -kRecordInf, false, kRecordInf, false, unit);
  }
  void rule(const std::string& field, const std::string& message) {
    out.push_back({field, std::nan(""), field + " " + message});
  }
  std::vector<ValidationIssue> out;
};

// 2026-12-24T16:40:03Z: digits where digits go, the separators where they go.
bool is_change_time(const std::string& s) {
  static constexpr char kShape[] = "dddd-dd-ddTdd:dd:ddZ";
  if (s.size() != sizeof kShape - 1) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool ok = kShape[i] == 'd' ? (s[i] >= '0' && s[i] <= '9') : s[i] == kShape[i];
    if (!ok) return false;
  }
  return true;
}

bool is_sha256(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

bool is_shaper_key(const std::string& s) {
  try {
    shaper_type_from_string(s);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

void check_identity(const RecordIdentity& id, RecordIssues& is) {
  if (id.date.size() != 10 || id.date[4] != '-' || id.date[7] != '-')
    is.rule("identity.date", "= \"" + clipped(id.date) + "\" is not a date (YYYY-MM-DD)");
  if (!is_sha256(id.config.sha256))
    is.rule("identity.config.sha256", "is not a SHA-256 (64 lower-case hex digits)");
  if (!is_sha256(id.drives.sha256))
    is.rule("identity.drives.sha256", "is not a SHA-256 (64 lower-case hex digits)");
}

void check_fit(const RecordFit& f, RecordIssues& is) {
  is.range("fit.period_s", f.period_s, 0, false, 600, true, "s");
  is.range("fit.natural_period_s", f.natural_period_s, 0, false, 600, true, "s");
  is.range("fit.period_sigma_s", f.period_sigma_s, 0, true, 600, true, "s");
  // As fitted: on an undamped swing the fit's damping scatters about 0, below it too.
  is.range("fit.damping", f.damping, -1, false, 1, false);
  is.range("fit.damping_sigma", f.damping_sigma, 0, true, 1, true);
  const ParamInfo* rope = find_param_info("rope_length");
  is.range("fit.rope_length_m", f.rope_length_m, rope->min, !rope->min_exclusive, rope->max, true,
           "m");
  is.range("fit.config_rope_length_m", f.config_rope_length_m, rope->min, !rope->min_exclusive,
           rope->max, true, "m");
  is.range("fit.rope_length_sigma_m", f.rope_length_sigma_m, 0, true, rope->max, true, "m");
  is.range("fit.amplitude_deg", f.amplitude_deg, 0, true, 90, true, "deg");
  is.range("fit.fit_rms_deg", f.fit_rms_deg, 0, true, 90, true, "deg");
  is.finite("fit.window_s.0", f.window_start_s, "s");
  is.range("fit.window_s.1", f.window_end_s, f.window_start_s, false, kRecordInf, false, "s");
  if (f.measured_deg.size() != f.t_s.size() || f.fitted_deg.size() != f.t_s.size())
    is.rule("fit.plot", "must hold t_s, measured_deg and fitted_deg of one length");
  if (f.t_s.size() > kMaxRecordPlotSamples)
    is.rule("fit.plot.t_s",
            "holds more than " + std::to_string(kMaxRecordPlotSamples) + " samples");
  for (std::size_t i = 0; i < f.t_s.size() && i < f.measured_deg.size() && i < f.fitted_deg.size();
       ++i) {
    if (!std::isfinite(f.t_s[i]) || !std::isfinite(f.measured_deg[i]) ||
        !std::isfinite(f.fitted_deg[i])) {
      is.rule("fit.plot", "sample " + std::to_string(i) + " is not a finite number");
      break;
    }
  }
}

void check_ranking(const RecordRanking& r, RecordIssues& is) {
  is.range("ranking.period_s", r.period_s, 0, false, 600, true, "s");
  is.range("ranking.threshold_deg", r.threshold_deg, 0, false, 10, true, "deg");
  bool recommended_listed = r.recommended.empty();
  for (std::size_t i = 0; i < r.shapers.size(); ++i) {
    const RecordShaperRow& s = r.shapers[i];
    const std::string f = "ranking.shapers." + std::to_string(i);
    if (!is_shaper_key(s.type))
      is.rule(f + ".type", "= \"" + clipped(s.type) + "\" is not a shaper type");
    is.range(f + ".residual_deg", s.residual_deg, 0, true, 180, true, "deg");
    is.range(f + ".worst_residual_deg", s.worst_residual_deg, 0, true, 180, true, "deg");
    is.range(f + ".delay_s", s.delay_s, 0, true, 600, true, "s");
    recommended_listed = recommended_listed || s.type == r.recommended;
  }
  if (!recommended_listed)
    is.rule("ranking.recommended", "= \"" + clipped(r.recommended) + "\" is not in the table");
}

void check_verification_run(const VerificationRun& v, const std::string& f, RecordIssues& is) {
  if (!is_shaper_key(v.shaper))
    is.rule(f + ".shaper", "= \"" + clipped(v.shaper) + "\" is not a shaper type");
  if (v.residual_deg) is.range(f + ".residual_deg", *v.residual_deg, 0, true, 180, true, "deg");
  is.range(f + ".residual_sigma_deg", v.residual_sigma_deg, 0, true, 180, true, "deg");
  if (v.peak_swing_deg)
    is.range(f + ".peak_swing_deg", *v.peak_swing_deg, 0, true, 180, true, "deg");
}

}  // namespace

std::vector<ValidationIssue> validate(const CommissioningRecord& r) {
  RecordIssues is;
  check_identity(r.identity, is);
  is.finite("test_move.distance_m", r.test_move.distance_m, "m");
  is.range("test_move.max_velocity_m_s", r.test_move.max_velocity_m_s, 0, false, 100, true, "m/s");
  is.range("test_move.max_acceleration_m_s2", r.test_move.max_acceleration_m_s2, 0, false, 100,
           true, "m/s^2");
  is.range("test_move.record_s", r.test_move.record_s, 0, false, 600, true, "s");
  check_fit(r.fit, is);
  check_ranking(r.ranking, is);
  for (std::size_t i = 0; i < r.applied.size(); ++i) {
    const AppliedChange& c = r.applied[i];
    const std::string f = "applied." + std::to_string(i);
    if (c.field.empty()) is.rule(f + ".field", "is empty");
    if (c.old_number) is.finite(f + ".old", *c.old_number, c.unit);
    if (c.new_number) is.finite(f + ".new", *c.new_number, c.unit);
  }
  for (std::size_t i = 0; i < r.settings_changed.size(); ++i) {
    const SettingChange& c = r.settings_changed[i];
    const std::string f = "settings_changed." + std::to_string(i);
    if (c.field.empty()) is.rule(f + ".field", "is empty");
    if (!is_change_time(c.time)) is.rule(f + ".time", "must be a UTC time YYYY-MM-DDTHH:MM:SSZ");
    if (c.old_value) is.finite(f + ".old", *c.old_value, c.unit);
    if (c.new_value) is.finite(f + ".new", *c.new_value, c.unit);
    if (c.old_value == c.new_value) is.rule(f, "changes nothing (old equals new)");
  }
  if (r.verification) {
    is.finite("verification.distance_m", r.verification->distance_m, "m");
    is.range("verification.hold_s", r.verification->hold_s, 0, true, kMaxResultHold_s, true, "s");
    check_verification_run(r.verification->before, "verification.before", is);
    check_verification_run(r.verification->after, "verification.after", is);
  }
  return is.out;
}

}  // namespace dualcrane
