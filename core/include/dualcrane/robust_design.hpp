// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The shortest impulse sequence that holds over an uncertainty box of the real dual crane.
// Singhose's specified-insensitivity shapers and Klipper's shaper table assume one linear mode
// with a known frequency band; here the band is what the box gives for the exact linearised
// period, and the sequence is refined and checked against the full nonlinear model with the
// config's move, so what limits the design is the swing the crane is left with, not a model
// of it.

#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/config.hpp"

namespace dualcrane {

// One uncertain plant parameter: crane.<key> anywhere in [lo, hi] around the config's value.
struct Uncertainty {
  std::string key;  // crane parameter table key, e.g. "rope_length"
  double nominal = 0, lo = 0, hi = 0;
};

// At most this many uncertain parameters: the check grid grows as a power of their number.
inline constexpr std::size_t kMaxUncertainties = 4;

// "crane.rope_length=±5%" (or "+-5%": a percentage of the nominal value) or
// "crane.trolley_spacing=±0.3" (absolute, in the parameter's unit). InputError(field) naming
// `field` and the spec for a malformed spec, an unknown key, a width that is not a finite
// number > 0, or a box end outside the parameter table's range.
Uncertainty parse_uncertainty(const std::string& spec, const CraneParams& nominal,
                              const std::string& field = "uncertainty");

struct RobustDesignOptions {
  double max_residual_deg = 0.1;  // limit on theta1's residual swing anywhere in the box
  unsigned threads = 2;           // simulation workers (0 = all cores)
  // Nonlinear evaluations the refinement of each start may spend (a coarser refinement is
  // fewer); the checks on the verification grid come on top.
  int refine_evaluations = 160;
  // What the caller calls these inputs, named in errors: the CLI says "--uncertainty" and
  // "--max-residual"; core does not know a front end's flags.
  std::string box_field = "uncertainty";
  std::string max_residual_field = "max_residual_deg";
  // Called on the calling thread after each batch of simulations with the share done so far
  // (0..1, an estimate that only grows; 1 at the end). Neither it nor `cancel` changes the
  // result: a design with them is the design without them.
  std::function<void(double fraction)> progress;
  // Raised (by another thread): the design stops after the batch of simulations in flight and
  // returns with `cancelled` set and no result.
  const std::atomic<bool>* cancel = nullptr;
};
// Allowed: 0 < max_residual_deg <= 10, 20 <= refine_evaluations <= 5000.

struct ShaperOnBox {
  std::string name;  // "zv", ..., or how a custom sequence was found
  Shaper shaper;
  double duration_s = 0;
  double worst_residual_deg = 0;           // largest theta1 residual on the verification grid
  std::map<std::string, double> worst_at;  // crane key -> value where it occurs
  bool meets_limit = false;
  bool ok = false;  // false: could not be simulated everywhere (error says why)
  std::string error;
};

struct RobustDesign {
  std::vector<Uncertainty> box;
  double period_min_s = 0, period_max_s = 0;  // exact linearised period over the box
  std::vector<int> grid_steps;                // verification grid points per key
  ShaperOnBox result;                         // the chosen sequence (type Custom)
  std::vector<ShaperOnBox> classical;         // all_shaper_types(), designed at the nominal values
  // Whether the result is shorter than every classical shaper that meets the limit on the
  // grid, and one sentence with the figures either way.
  bool shorter_than_classical = false;
  std::string note;
  std::size_t simulations = 0;  // full nonlinear runs spent
  bool cancelled = false;       // opt.cancel was raised: nothing else here is meaningful
};

// Designs on `c`'s plant (crane.*, the box's centre) and move. The classical shapers use c's
// period model, damping and vtol at the nominal plant. Throws InputError for an invalid config,
// box (field opt.box_field, naming the spec whose corner is invalid) or option.
RobustDesign design_robust_shaper(const Config& c, const std::vector<Uncertainty>& box,
                                  const RobustDesignOptions& opt = {});

// The verification grid of the box, row-major over the keys in box order: 7 points per key for
// two keys (7 x 7), 13 for one, 4 for three, 3 for four.
std::vector<int> verification_steps(std::size_t keys);
std::vector<CraneParams> box_grid(const CraneParams& nominal, const std::vector<Uncertainty>& box,
                                  const std::vector<int>& steps);

}  // namespace dualcrane
