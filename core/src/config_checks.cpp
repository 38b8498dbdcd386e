// SPDX-License-Identifier: GPL-3.0-or-later
#include "config_checks.hpp"

#include "range_messages.hpp"
#include "shaper_limits.hpp"

namespace dualcrane::config_checks {

namespace rm = range_messages;

void validate_shaper(const ShaperSpec& s) {
  shaper_limits::require_damping(s.damping);
  shaper_limits::require_vtol(s.vtol);
  // Impulses kept beside another type are checked too: they come back with the type.
  if (s.type == ShaperType::Custom || !s.times.empty() || !s.amplitudes.empty())
    (void)custom_shaper(s.times, s.amplitudes);
}

void validate_simulation(const SimOptions& s) {
  rm::require_in("simulation.duration", s.duration, 0, false, 3600, true);
  rm::require_in("simulation.output_step", s.output_step, 0, false, s.duration, true);
  // Sample storage is what runs out first; 1e7 samples of SimSample is about 1.5 GB.
  constexpr double kMaxSamples = 1e7;
  if (s.duration / s.output_step > kMaxSamples)
    rm::fail("simulation.output_step", s.output_step,
             ">= duration / 1e7 = " + rm::number_text(s.duration / kMaxSamples) +
                 " (at most 1e7 samples)");
  rm::require_in("simulation.tolerance", s.tolerance, 1e-14, true, 1e-3, true);
}

void require_covers_move(const SimOptions& s, const Trajectory& shaped) {
  const double end = shaped.duration();
  if (s.duration >= end) return;
  rm::fail("simulation.duration", s.duration,
           ">= " + rm::number_text(end) +
               " s, the end of the shaped move, so that the residual swing after it can be "
               "measured");
}

}  // namespace dualcrane::config_checks
