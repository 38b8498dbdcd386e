// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>

#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/hoist.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/plant.hpp"

// The crane behind two simulated drives: the core's payload model driven by the trolleys'
// *actual* motion as the drive models integrate it (so a stall, a lag or a quick stop swings
// the load as it would), and the swing sensors and hook loads each drive serves from it
// (registers 12-17, see swing_sensor_registers). The plant may differ from the operator's
// config, as a real crane does.
namespace dualcrane::drivers {

// What the simulated crane really is, and what its sensors add.
struct SimPlant {
  // The truth. Its trolley_spacing is replaced by the drives' x2 - x1 when the crane starts:
  // the plant hangs from where the trolleys really are.
  CraneParams crane;
  PlantOptions options;
  double sensor_noise_deg = 0;  // Gaussian sigma per read
  double sensor_bias_deg = 0;   // added to every read
  std::uint64_t seed = 1;       // of the noise (std::mt19937_64): the same seed, the same noise
  // Hoists someone else runs: both ropes follow this profile from the crane's lengths, `start`
  // seconds after the plant starts (its first drive time). None: the ropes keep their lengths.
  // The hoist encoders (register 22) read them.
  std::optional<HoistSpec> hoist;
};
// Allowed ranges (InputError naming the field, value and range otherwise):
inline constexpr double kMaxSensorNoiseDeg = 10;  // 0 <= sigma <= 10 deg
inline constexpr double kMaxSensorBiasDeg = 45;   // |bias| <= 45 deg
// Throws InputError("sensor_noise_deg" / "sensor_bias_deg" / "swing_damping" / "crane.<key>").
void require_valid(const SimPlant& p);

// Each crane's hoist as a drive of its own (issue 23): the rope follows its drive's actual motion,
// rope i = rope[i].rope(hoist i's position), its rate direction x the hoist's speed.
struct SimHoistDrives {
  std::array<std::shared_ptr<DriveModel>, 2> models;  // crane 1's, crane 2's
  std::array<RopeMapping, 2> rope;
};

// Thread-safe. Lock order: a drive's lock, then the crane's; the crane never calls a drive
// while it holds its own lock.
class SimulatedCrane {
 public:
  // Binds both models to one new crane: each drive's motion feeds the plant, each serves its
  // own rope's angle (trolley 1: theta1, trolley 2: theta2) and the tilt. The models own the
  // crane (through the hooks they hold) and the crane refers to them weakly, so keeping the
  // models keeps the crane. A model bound earlier is taken from its old crane. Throws what
  // require_valid throws.
  static std::shared_ptr<SimulatedCrane> bind(const SimPlant& plant,
                                              const std::shared_ptr<DriveModel>& trolley1,
                                              const std::shared_ptr<DriveModel>& trolley2);
  // The same with each rope on its hoist drive: the plant starts on the ropes the hoists'
  // positions give (the crane's rope lengths replaced) once all four drives have a time, and
  // the ropes move as the hoists do. plant.hoist (hoists someone else runs) must be unset.
  static std::shared_ptr<SimulatedCrane> bind(const SimPlant& plant,
                                              const std::shared_ptr<DriveModel>& trolley1,
                                              const std::shared_ptr<DriveModel>& trolley2,
                                              const SimHoistDrives& hoists);

  // The plant at `t`, both drives advanced to `t` first. Throws std::runtime_error when the
  // plant has failed (error()), or has not started (a drive never had a time).
  PlantState state(double t);
  // What trolley `drive`'s sensors (0 or 1) read at `t`: its rope angle and the tilt, bias and
  // noise added (one noise draw each), and its crane's hook load as the plant has it.
  DriveModel::SwingReading read_sensors(int drive, double t);

  const SimPlant& plant() const { return plant_; }
  // Why the plant stopped following the trolleys (spacing out of reach), "" while it follows.
  std::string error() const;

 private:
  struct Sample {
    double t, x, v;
  };
  SimulatedCrane(const SimPlant& plant, const std::shared_ptr<DriveModel>& a,
                 const std::shared_ptr<DriveModel>& b, const SimHoistDrives* hoists);
  static std::shared_ptr<SimulatedCrane> bind_all(const SimPlant& plant,
                                                  const std::shared_ptr<DriveModel>& trolley1,
                                                  const std::shared_ptr<DriveModel>& trolley2,
                                                  const SimHoistDrives* hoists);
  void advance_drives(double t);
  void on_motion(int drive, double t, double x, double v);
  void start_locked();
  void follow_locked();

  const SimPlant plant_;
  // The trolleys, then (with hoist drives) the hoists: n_ = 2 or 4.
  std::array<std::weak_ptr<DriveModel>, 4> drives_;
  std::size_t n_ = 2;
  std::array<RopeMapping, 2> rope_map_;
  mutable std::mutex mu_;
  // Each drive's substeps the plant has not taken yet, and its state at the plant's time.
  std::array<std::deque<Sample>, 4> pending_;
  std::array<Sample, 4> at_plant_{};
  std::optional<PayloadPlant> payload_;
  std::optional<RopeSchedule> ropes_;  // plant_.hoist's, from the plant's start
  double t0_ = 0;                      // the plant's start
  std::string error_;
  std::mt19937_64 rng_;
};

}  // namespace dualcrane::drivers
