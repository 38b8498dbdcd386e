// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "dualcrane/params.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/simulation.hpp"

// A run's recorded trolley motion played back through the model: what the payload should have
// done given what the trolleys actually did, and how far the swing sensors' readings are from
// it. This is how a run log is checked against the model (issue 8).
namespace dualcrane {

struct ReplayDeviation {
  std::size_t compared = 0;         // rows with a reading (sensor cells may be empty)
  double max_deg = 0, rms_deg = 0;  // |measured - model|; NaN when no row has a reading
};

struct ReplayResult {
  // The simulation in the record's frame: sample times are record times (t_s), positions are
  // the record's (x1 from its first row), payload_x alike; metrics.move_end is a record time.
  SimResult sim;
  std::string source;
  std::size_t rows = 0;
  double t0_s = 0;           // the record's first t_s, the model's time 0
  double span_s = 0;         // last t_s - first t_s
  double spacing_m = 0;      // the record's first x2 - x1, the spacing simulated
  std::string spacing_note;  // set when spacing_m differs from p.trolley_spacing by > 1 mm
  // Rows per trolley that repeat the previous row's reading of a moving trolley (a reply that
  // came late): left out of its trajectory and, for its rope's angle, of the comparison.
  std::array<std::size_t, 2> repeated_readings{};
  // The model's rope angles at each record time [deg] (filled when the record has
  // theta1_meas_deg, resp. theta2_meas_deg; NaN at a repeated row).
  std::vector<double> theta1_model_deg, theta2_model_deg;
  bool has_theta1 = false, has_theta2 = false;
  ReplayDeviation theta1, theta2;
};

// More than a millimetre between the record's spacing and the configured one is reported.
inline constexpr double kReplaySpacingNote = 1e-3;  // [m]

// Simulates the payload under the record's actual trolley motion (two sampled trajectories,
// make_sampled, from its first row) starting at rest in the equilibrium for the record's first
// spacing, for the record's span plus `tail_s` (opt.duration is replaced; opt.output_step and
// the tolerance are used as given). Measured angles are assumed to be the model's (rope i from
// the vertical, positive like theta_i). Throws InputError("--replay" or `field`) for a record
// without the motion columns, with fewer than 2 rows or with a non-finite motion value, naming
// the column, and when the linkage cannot follow the recorded motion (a spacing out of the
// ropes' reach: the record does not fit this crane); InputError for invalid parameters or
// options.
ReplayResult replay(const CraneParams& p, const RunRecord& r, SimOptions opt, double tail_s = 0,
                    const std::string& field = "--replay");

}  // namespace dualcrane
