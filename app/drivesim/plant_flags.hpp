// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The simulator's crane: "--plant CONFIG", "--set crane.KEY=VALUE", "--swing-damping ZETA",
// "--sensor-noise-deg SIGMA", "--sensor-bias-deg B", "--seed N", "--hoist-to L1 L2" (with
// "--hoist-speed V", "--hoist-start S"). The plant is the truth the
// swing sensors measure, and may differ from the operator's config as a real crane does.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "dualcrane/drivers/simulated_crane.hpp"

namespace dualcrane::drivesim {

struct PlantFlags {
  std::string config;             // --plant: a dualcrane config whose "crane" is the truth
  std::vector<std::string> sets;  // --set crane.KEY=VALUE, applied in order after --plant
  double swing_damping = 0;
  double noise_deg = 0;
  double bias_deg = 0;
  std::uint64_t seed = 1;
  // --hoist-to L1 L2, --hoist-speed V, --hoist-start S: hoists someone else runs (the hoist
  // encoders at register 22 read the ropes as they go).
  std::vector<double> hoist_to;
  double hoist_speed = 0.2;
  double hoist_start = 30;
};

void add_plant_flags(CLI::App& app, PlantFlags& f);

// The plant for trolleys starting at x1 and x2: the crane of --plant (default: the paper's
// crane, CraneParams{}), then each --set, the spacing taken from x2 - x1. Throws InputError
// naming the flag (or the config field), the value and the allowed range, also when the crane
// cannot hang from trolleys that far apart.
struct ChosenPlant {
  drivers::SimPlant plant;
  double configured_spacing_m = 0;  // trolley_spacing of --plant / --set, before x2 - x1
};
ChosenPlant make_sim_plant(const PlantFlags& f, double x1, double x2);

// Start-up lines: rope length, spacing and linearised period of the plant, the sensors'
// noise and bias, and a note when x2 - x1 overrides the configured trolley_spacing.
std::string describe_plant(const PlantFlags& f, const ChosenPlant& c);

}  // namespace dualcrane::drivesim
