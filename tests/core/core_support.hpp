// SPDX-License-Identifier: GPL-3.0-or-later
// What the core suites share: the paper's simulation case (as the shipped preset and as a
// config text of its own, so a test that edits the text does not depend on the file) and the
// field an InputError names.
#pragma once

#include <functional>
#include <string>

#include "dualcrane/config.hpp"
#include "dualcrane/messages.hpp"

namespace dualcrane::testing {

// The paper's simulation section 4.1, written out.
inline const std::string kPaperConfigText = R"({
  "crane": { "rope_length": 10, "attachment_half_span": 1, "com_offset": 1, "trolley_spacing": 6,
             "payload_mass": 1000, "payload_inertia": 0, "trolley_masses": [500, 500],
             "gravity": 9.8 },
  "move": { "profile": "exponential", "alpha": 10, "beta": 0.08 },
  "shaper": { "type": "zvd", "period_model": "linearized", "damping": 0, "vtol": 0.05 },
  "simulation": { "duration": 40, "output_step": 0.01 }
})";

// The shipped preset of the same case.
inline Config paper() {
  return load_config(std::string(DUALCRANE_PRESETS_DIR) + "/paper-simulation.json");
}

// The field of the InputError f throws; "(no error)" when it throws none.
inline std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

}  // namespace dualcrane::testing
