// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <nlohmann/json.hpp>

#include "dualcrane/identify.hpp"

// How an identification is reported, the same by `identify` and by `calibrate`.
namespace dualcrane::cli {

// The keys of `identify --json`: period_s, period_uncertainty_s, damping, damping_uncertainty,
// amplitude_deg, fit_rms_deg, samples, window_s, natural_period_s, crossing_period_s, warnings.
nlohmann::json identification_json(const SwingIdentification& id);
// The human lines on stdout.
void print_identification(const SwingIdentification& id);

}  // namespace dualcrane::cli
