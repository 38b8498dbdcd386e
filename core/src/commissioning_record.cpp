// SPDX-License-Identifier: GPL-3.0-or-later
// The commissioning record's contents from what calibrate found (the JSON is in
// commissioning_record_json.cpp).
#include "dualcrane/commissioning_record.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "dualcrane/messages.hpp"

namespace dualcrane {
namespace {

// The rope length's standard error from the natural period's: half the spread of the lengths
// at +-1 sigma (the period is monotonic in the length near the identified one). 0 when either
// end cannot be explained by a rope length in range.
double rope_sigma_for_period(const CraneParams& p, double period_s, double sigma_s) {
  if (!(sigma_s > 0)) return 0;
  try {
    const double hi = rope_length_for_period(p, period_s + sigma_s);
    const double lo = rope_length_for_period(p, period_s - sigma_s);
    return std::abs(hi - lo) / 2;
  } catch (const InputError&) {
    return 0;
  }
}

// The rows of `rec` inside the fit's window with a reading, thinned evenly to at most
// kMaxRecordPlotSamples, with the fitted swing at each.
void record_plot_samples(const SwingIdentification& id, const RunRecord& rec, RecordFit& f) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < rec.rows() && i < rec.theta1_deg.size(); ++i) {
    const double t = rec.t_s[i];
    if (t >= id.window_start_s && t <= id.window_end_s && std::isfinite(rec.theta1_deg[i]))
      rows.push_back(i);
  }
  const std::size_t step = rows.size() / kMaxRecordPlotSamples + 1;
  for (std::size_t k = 0; k < rows.size(); k += step) {
    const std::size_t i = rows[k];
    f.t_s.push_back(rec.t_s[i]);
    f.measured_deg.push_back(rec.theta1_deg[i]);
    f.fitted_deg.push_back(id.fitted(rec.t_s[i]));
  }
}

AppliedChange number_change(const std::string& field, const std::string& unit, double o, double n) {
  AppliedChange c;
  c.field = field;
  c.unit = unit;
  c.old_number = o;
  c.new_number = n;
  return c;
}

}  // namespace

RecordFit record_fit(const SwingIdentification& id, const RunRecord& rec,
                     const CraneParams& config_crane) {
  RecordFit f;
  f.period_s = id.period_s;
  f.period_sigma_s = id.period_uncertainty_s;
  f.natural_period_s = id.natural_period_s;
  f.damping = id.damping;
  f.damping_sigma = id.damping_uncertainty;
  f.rope_length_m = rope_length_for_period(config_crane, id.natural_period_s);
  // The natural period's error in proportion to the damped one's (they differ by sqrt(1 - z^2)).
  const double natural_sigma =
      id.period_s > 0 ? id.period_uncertainty_s * id.natural_period_s / id.period_s : 0;
  f.rope_length_sigma_m = rope_sigma_for_period(config_crane, id.natural_period_s, natural_sigma);
  f.config_rope_length_m = config_crane.rope_length;
  f.amplitude_deg = id.amplitude_deg;
  f.fit_rms_deg = id.fit_rms_deg;
  f.window_start_s = id.window_start_s;
  f.window_end_s = id.window_end_s;
  f.samples = id.samples;
  record_plot_samples(id, rec, f);
  return f;
}

RecordRanking record_ranking(const ShaperRanking& r) {
  RecordRanking out;
  out.period_s = r.period_s;
  out.period_lo_s = r.period_lo_s;
  out.period_hi_s = r.period_hi_s;
  out.threshold_deg = r.threshold_deg;
  for (const RankedShaper& s : r.shapers) {
    out.shapers.push_back(
        {to_string(s.type), s.ok, s.error, s.residual_deg, s.worst_residual_deg, s.delay_s});
  }
  out.recommended = r.recommended ? to_string(*r.recommended) : "";
  out.within_threshold = r.within_threshold;
  out.recommendation = r.recommendation;
  return out;
}

std::vector<AppliedChange> applied_changes(const Config& old, const Config& calibrated) {
  std::vector<AppliedChange> out;
  CraneParams before = old.design_or_plant();
  CraneParams after = calibrated.design_or_plant();
  for (const ParamInfo& p : crane_param_table()) {
    if (!p.field) continue;
    const double o = p.field(before), n = p.field(after);
    if (o != n) out.push_back(number_change("design." + p.key, p.unit, o, n));
  }
  if (old.shaper.type != calibrated.shaper.type) {
    AppliedChange c;
    c.field = "shaper.type";
    c.old_text = to_string(old.shaper.type);
    c.new_text = to_string(calibrated.shaper.type);
    out.push_back(c);
  }
  if (old.shaper.damping != calibrated.shaper.damping) {
    out.push_back(
        number_change("shaper.damping", "", old.shaper.damping, calibrated.shaper.damping));
  }
  return out;
}

void stamp_now(RecordIdentity& id) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[16], time[16];
  std::strftime(date, sizeof date, "%Y-%m-%d", &utc);
  std::strftime(time, sizeof time, "%H:%M:%S", &utc);
  id.date = date;
  id.time = std::string(time) + " UTC";
}

}  // namespace dualcrane
