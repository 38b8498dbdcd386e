// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dualcrane/config.hpp"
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
  std::vector<SensitivityPoint> sensitivity;  // V over omega/omega_design; empty for unshaped
};

// Everything the preview shows for one config; pure data, shared read-only with the widgets.
struct PreviewResult {
  std::uint64_t generation = 0;
  Config config;
  CaseResult shaped;    // the chosen shaper (the unshaped run again when the choice is unshaped)
  CaseResult unshaped;  // the baseline
  std::vector<ComparisonRow> comparison;  // comparison_shaper_types() order
  // omega_plant / omega_design = T_design / T_plant(linearised): 1 when the shaper is designed
  // for the true small-swing period of the plant.
  double frequency_ratio = 1;
  double vibration_at_operating_point = 0;  // V(frequency_ratio) of the chosen shaper, 0..1
  // Width of the band of ω/ωd where V <= Vtol (I(Vtol)); 0 for the unshaped move.
  double insensitivity = 0;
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
