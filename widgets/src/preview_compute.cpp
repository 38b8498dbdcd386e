// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/preview_compute.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "display_names.hpp"

namespace dualcrane {

namespace {

constexpr int kSensitivityPoints = 401;

// Every curve over ω/ωr with the case's one reference period: the classical shapers of the
// comparison are designed for it, a custom sequence is judged against it.
void add_sensitivity(ComparisonRow& row, double reference_period_s, double zeta, double ratio_to) {
  if (row.type == ShaperType::Unshaped || !(reference_period_s > 0)) return;
  row.sensitivity = sensitivity_curve(row.shaper, 2 * std::numbers::pi / reference_period_s, zeta,
                                      0.0, ratio_to, kSensitivityPoints);
}

}  // namespace

CaseResult run_case_with(const Config& c, ShaperType type) {
  Config v = c;
  v.shaper.type = type;
  v.simulation.record_samples = true;
  return run_case(v);
}

std::vector<HoistPeriodPoint> hoist_period_curve(const Config& c) {
  if (!c.move.hoist) return {};
  return period_along_hoist(c.crane, *c.move.hoist);
}

ComparisonRow row_from_case(const CaseResult& r, ShaperType type, const Config&) {
  ComparisonRow row;
  row.type = type;
  row.ok = true;
  row.shaper = r.shaper;
  row.added_delay_s = r.shaper.duration();
  row.metrics = r.sim.metrics;
  return row;
}

ComparisonRow run_comparison_row(const Config& c, ShaperType type) {
  Config v = c;
  v.shaper.type = type;
  v.simulation.record_samples = false;
  ComparisonRow row;
  row.type = type;
  try {
    const CaseResult r = run_case(v);
    row = row_from_case(r, type, v);
  } catch (const std::exception& e) {
    row.ok = false;
    row.error = e.what();
    // The shaper itself may still be known (the simulation failed, not the design).
    try {
      row.shaper = design_for(v);
      row.added_delay_s = row.shaper.duration();
    } catch (const std::exception&) {
    }
  }
  return row;
}

void assemble_preview(PreviewResult& out, std::vector<ComparisonRow> rows) {
  const Config& c = out.config;
  const double t_ref = out.shaped.reference_period_s;
  const double t_plant = out.shaped.plant_periods.linearized_s;
  out.frequency_ratio = (t_ref > 0 && t_plant > 0) ? t_ref / t_plant : 1.0;
  const double ratio_to = std::max(2.0, 1.25 * out.frequency_ratio);

  out.comparison.clear();
  // A custom sequence is no shaper type to compare in general, but the chosen one is compared
  // with the others (and drawn among them) like any other.
  std::vector<ShaperType> types = comparison_shaper_types();
  if (c.shaper.type == ShaperType::Custom) types.push_back(ShaperType::Custom);
  for (ShaperType t : types) {
    ComparisonRow row;
    if (t == ShaperType::Unshaped) {
      row = row_from_case(out.unshaped, t, c);
    } else if (t == c.shaper.type) {
      row = row_from_case(out.shaped, t, c);
    } else {
      auto it = std::find_if(rows.begin(), rows.end(), [t](const auto& r) { return r.type == t; });
      if (it == rows.end()) continue;
      row = std::move(*it);
    }
    add_sensitivity(row, t_ref, c.shaper.damping, ratio_to);
    out.comparison.push_back(std::move(row));
  }
  const bool judged = c.shaper.type != ShaperType::Unshaped && t_ref > 0;
  const double omega_ref = judged ? 2 * std::numbers::pi / t_ref : 0.0;
  out.vibration_at_reference =
      judged ? residual_vibration(out.shaped.shaper, omega_ref, c.shaper.damping) : 1.0;
  out.insensitivity =
      judged ? insensitivity(out.shaped.shaper, omega_ref, c.shaper.damping, c.shaper.vtol) : 0.0;
  out.vibration_at_operating_point =
      c.shaper.type == ShaperType::Unshaped
          ? 1.0
          : residual_vibration(out.shaped.shaper, 2 * std::numbers::pi / t_plant, c.shaper.damping);
}

PreviewResult compute_preview(const Config& c) {
  PreviewResult out;
  out.config = c;
  out.shaped = run_case_with(c, c.shaper.type);
  out.unshaped =
      c.shaper.type == ShaperType::Unshaped ? out.shaped : run_case_with(c, ShaperType::Unshaped);
  out.hoist_periods = hoist_period_curve(c);
  std::vector<ComparisonRow> rows;
  for (ShaperType t : all_shaper_types()) {
    if (t != c.shaper.type) rows.push_back(run_comparison_row(c, t));
  }
  assemble_preview(out, std::move(rows));
  return out;
}

}  // namespace dualcrane
