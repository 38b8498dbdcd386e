// SPDX-License-Identifier: GPL-3.0-or-later
#include "identify_json.hpp"

#include <cstdio>

namespace dualcrane::cli {

nlohmann::json identification_json(const SwingIdentification& id) {
  return nlohmann::json{{"period_s", id.period_s},
                        {"period_uncertainty_s", id.period_uncertainty_s},
                        {"damping", id.damping},
                        {"damping_uncertainty", id.damping_uncertainty},
                        {"amplitude_deg", id.amplitude_deg},
                        {"fit_rms_deg", id.fit_rms_deg},
                        {"samples", id.samples},
                        {"window_s", {id.window_start_s, id.window_end_s}},
                        {"natural_period_s", id.natural_period_s},
                        {"crossing_period_s", id.crossing_period_s},
                        {"warnings", id.warnings}};
}

void print_identification(const SwingIdentification& id) {
  std::printf("period        %9.4f +- %.4f s (damped; undamped %.4f s)\n", id.period_s,
              id.period_uncertainty_s, id.natural_period_s);
  std::printf("damping       %9.5f +- %.5f\n", id.damping, id.damping_uncertainty);
  std::printf("amplitude     %9.3f deg at the window's start, offset %.3f deg\n", id.amplitude_deg,
              id.offset_deg);
  std::printf("fit rms       %9.4f deg\n", id.fit_rms_deg);
  std::printf("samples       %9zu (%zu rows without a reading skipped)\n", id.samples,
              id.skipped_rows);
  std::printf("window        %9.3f .. %.3f s\n", id.window_start_s, id.window_end_s);
  std::printf("cross-check   %9.4f s from %zu zero crossings\n", id.crossing_period_s,
              id.crossings);
}

}  // namespace dualcrane::cli
