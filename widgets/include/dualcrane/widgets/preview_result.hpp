// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/hoist_periods.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/shaper.hpp"

namespace dualcrane {

// One row of the comparison table (the paper's Table 1, for every shaper).
struct ComparisonRow {
  ShaperType type = ShaperType::Unshaped;
  bool ok = false;
  std::string error;  // why the case could not be simulated, when !ok
  Shaper shaper;
  double added_delay_s = 0;  // the shaper's duration: what shaping adds to the move
  SimMetrics metrics;
  // V over omega/omega_ref (CaseResult::reference_period_s); empty for unshaped or no period.
  std::vector<SensitivityPoint> sensitivity;
};

// Everything the preview shows for one config; pure data, shared read-only with the widgets.
struct PreviewResult {
  std::uint64_t generation = 0;
  Config config;
  CaseResult shaped;    // the chosen shaper (the unshaped run again when the choice is unshaped)
  CaseResult unshaped;  // the baseline
  // comparison_shaper_types() order, then the custom sequence when it is the chosen shaper.
  std::vector<ComparisonRow> comparison;
  // omega_plant / omega_ref = T_ref / T_plant(linearised), T_ref = shaped.reference_period_s
  // (the design period; for a custom sequence the period it is judged against): 1 when that is
  // the true small-swing period of the plant.
  double frequency_ratio = 1;
  double vibration_at_operating_point = 0;  // V(frequency_ratio) of the chosen shaper, 0..1
  double vibration_at_reference = 1;        // V(1) of the chosen shaper, 0..1; 1 if not judged
  // Width of the band of ω/ωr where V <= Vtol (I(Vtol)); 0 for the unshaped move, with no
  // reference period, or when V(1) > Vtol already (no band around ω/ωr = 1).
  double insensitivity = 0;
  // The plant's exact linearised period and rest along the hoist (period_along_hoist(), as
  // `period --json` gives it); empty without move.hoist.
  std::vector<HoistPeriodPoint> hoist_periods;
  double compute_ms = 0;
  bool computed_off_gui_thread = false;

  const ComparisonRow* row(ShaperType t) const {
    for (const auto& r : comparison) {
      if (r.type == t) return &r;
    }
    return nullptr;
  }
};
using PreviewPtr = std::shared_ptr<const PreviewResult>;

}  // namespace dualcrane
