// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/simulated_crane.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"

namespace dualcrane::drivers {
namespace {

// Substeps of the two drives closer than this are taken as one instant of the merged grid: the
// drives advance at unrelated times, and a sliver of a step between them carries nothing but
// rounding into the plant's constant-acceleration interval (1 us at 4 m/s is 4 um).
constexpr double kSameInstant_s = 1e-6;

}  // namespace

void require_valid(const SimPlant& p) {
  require_valid(p.crane, "crane.");
  if (!(p.options.swing_damping >= 0 && p.options.swing_damping <= kMaxSwingDamping)) {
    throw InputError("swing_damping",
                     out_of_range_text("swing_damping", p.options.swing_damping, "",
                                       bounds_text(0, true, kMaxSwingDamping, true, "")));
  }
  if (!(p.sensor_noise_deg >= 0 && p.sensor_noise_deg <= kMaxSensorNoiseDeg)) {
    throw InputError("sensor_noise_deg",
                     out_of_range_text("sensor_noise_deg", p.sensor_noise_deg, "deg",
                                       bounds_text(0, true, kMaxSensorNoiseDeg, true, "deg")));
  }
  if (!(std::fabs(p.sensor_bias_deg) <= kMaxSensorBiasDeg)) {
    throw InputError(
        "sensor_bias_deg",
        out_of_range_text("sensor_bias_deg", p.sensor_bias_deg, "deg",
                          bounds_text(-kMaxSensorBiasDeg, true, kMaxSensorBiasDeg, true, "deg")));
  }
  if (p.hoist) {
    const auto issues = validate(*p.hoist, "");
    if (!issues.empty()) throw InputError(issues.front().field, issues.front().message);
  }
}

SimulatedCrane::SimulatedCrane(const SimPlant& plant, const std::shared_ptr<DriveModel>& a,
                               const std::shared_ptr<DriveModel>& b, const SimHoistDrives* hoists)
    : plant_(plant), drives_{a, b}, rng_(plant.seed) {
  if (!hoists) return;
  n_ = 4;
  drives_[2] = hoists->models[0];
  drives_[3] = hoists->models[1];
  rope_map_ = hoists->rope;
}

std::shared_ptr<SimulatedCrane> SimulatedCrane::bind(const SimPlant& plant,
                                                     const std::shared_ptr<DriveModel>& trolley1,
                                                     const std::shared_ptr<DriveModel>& trolley2) {
  return bind_all(plant, trolley1, trolley2, nullptr);
}

std::shared_ptr<SimulatedCrane> SimulatedCrane::bind(const SimPlant& plant,
                                                     const std::shared_ptr<DriveModel>& trolley1,
                                                     const std::shared_ptr<DriveModel>& trolley2,
                                                     const SimHoistDrives& hoists) {
  return bind_all(plant, trolley1, trolley2, &hoists);
}

std::shared_ptr<SimulatedCrane> SimulatedCrane::bind_all(
    const SimPlant& plant, const std::shared_ptr<DriveModel>& trolley1,
    const std::shared_ptr<DriveModel>& trolley2, const SimHoistDrives* hoists) {
  require_valid(plant);
  std::vector<std::shared_ptr<DriveModel>> models{trolley1, trolley2};
  if (hoists) {
    if (plant.hoist)
      throw std::invalid_argument(
          "SimulatedCrane::bind: hoist drives and hoists someone else runs (plant.hoist) are two "
          "answers to one rope");
    models.insert(models.end(), hoists->models.begin(), hoists->models.end());
  }
  for (std::size_t i = 0; i < models.size(); ++i) {
    bool distinct = models[i] != nullptr;
    for (std::size_t k = 0; k < i; ++k) distinct = distinct && models[i] != models[k];
    if (!distinct) throw std::invalid_argument("SimulatedCrane::bind needs distinct drive models");
  }
  std::shared_ptr<SimulatedCrane> crane(new SimulatedCrane(plant, trolley1, trolley2, hoists));
  for (int i = 0; i < static_cast<int>(models.size()); ++i) {
    auto& m = *models[static_cast<std::size_t>(i)];
    // A hoist drive serves no crane sensors of its own: they are its trolley's.
    if (i < 2) m.set_swing_source([crane, i](double t) { return crane->read_sensors(i, t); });
    m.set_motion_tap([crane, i](double t, double x, double v) { crane->on_motion(i, t, x, v); });
  }
  return crane;
}

std::string SimulatedCrane::error() const {
  std::lock_guard lk(mu_);
  return error_;
}

void SimulatedCrane::advance_drives(double t) {
  // Without our lock: each advance reports its substeps through on_motion, which takes it.
  for (const auto& w : drives_) {
    if (auto d = w.lock()) d->advance(t);
  }
}

void SimulatedCrane::on_motion(int drive, double t, double x, double v) {
  std::lock_guard lk(mu_);
  if (!error_.empty()) return;
  auto& q = pending_[static_cast<std::size_t>(drive)];
  const double last = !q.empty() ? q.back().t
                      : payload_ ? at_plant_[static_cast<std::size_t>(drive)].t
                                 : -1e300;
  if (!(t > last)) return;  // a drive's clock only moves on; the same instant again adds nothing
  q.push_back({t, x, v});
  if (!payload_) start_locked();
  follow_locked();
}

// The plant starts at rest in its equilibrium once every drive has a time, at the latest of
// their first instants, hanging from where the trolleys are then (on the ropes the hoist
// drives give, where there are any).
void SimulatedCrane::start_locked() {
  double t0 = -1e300;
  for (std::size_t k = 0; k < n_; ++k) {
    if (pending_[k].empty()) return;
    t0 = std::max(t0, pending_[k].front().t);
  }
  for (std::size_t k = 0; k < n_; ++k) {
    auto& q = pending_[k];
    Sample at = q.front();
    while (!q.empty() && q.front().t <= t0) {
      at = q.front();
      q.pop_front();
    }
    at_plant_[k] = {t0, at.x, at.v};
  }
  CraneParams p = plant_.crane;
  p.trolley_spacing = at_plant_[1].x - at_plant_[0].x;
  if (n_ == 4)
    set_rope_lengths(p, rope_map_[0].rope(at_plant_[2].x), rope_map_[1].rope(at_plant_[3].x));
  try {
    payload_.emplace(p, t0, at_plant_[0].x, at_plant_[1].x, plant_.options);
    if (plant_.hoist) ropes_ = RopeSchedule::make(p, *plant_.hoist);
    t0_ = t0;
  } catch (const std::exception& e) {
    error_ = std::string("the simulated crane cannot hang from trolleys at x1 = ") +
             number_text(at_plant_[0].x, "m") + ", x2 = " + number_text(at_plant_[1].x, "m") +
             ": " + e.what();
  }
}

// Takes the plant over the merged grid of both drives' substeps, as far as both have gone; at a
// substep of one drive the other's state is interpolated linearly within its own substep.
void SimulatedCrane::follow_locked() {
  if (!payload_ || !error_.empty()) return;
  const auto all_pending = [&] {
    for (std::size_t k = 0; k < n_; ++k)
      if (pending_[k].empty()) return false;
    return true;
  };
  while (all_pending()) {
    double tg = pending_[0].front().t;
    for (std::size_t k = 1; k < n_; ++k) tg = std::min(tg, pending_[k].front().t);
    std::array<Sample, 4> s{};
    for (std::size_t k = 0; k < n_; ++k) {
      auto& q = pending_[k];
      const Sample& next = q.front();
      if (next.t <= tg + kSameInstant_s) {
        s[k] = {tg, next.x, next.v};
        q.pop_front();
      } else {
        const Sample& prev = at_plant_[k];
        const double f = (tg - prev.t) / (next.t - prev.t);
        s[k] = {tg, prev.x + f * (next.x - prev.x), prev.v + f * (next.v - prev.v)};
      }
    }
    try {
      if (n_ == 4) {
        const RopeMapping &m1 = rope_map_[0], &m2 = rope_map_[1];
        payload_->advance(tg, s[0].x, s[0].v, s[1].x, s[1].v,
                          RopeMotion{m1.rope(s[2].x), m1.direction * s[2].v, m2.rope(s[3].x),
                                     m2.direction * s[3].v});
      } else if (ropes_) {
        const RopeKinematics r1 = ropes_->rope(0, tg - t0_), r2 = ropes_->rope(1, tg - t0_);
        payload_->advance(tg, s[0].x, s[0].v, s[1].x, s[1].v,
                          RopeMotion{r1.l, r1.l_dot, r2.l, r2.l_dot});
      } else {
        payload_->advance(tg, s[0].x, s[0].v, s[1].x, s[1].v);
      }
    } catch (const std::exception& e) {
      error_ = std::string("the simulated crane cannot follow the trolleys at x1 = ") +
               number_text(s[0].x, "m") + ", x2 = " + number_text(s[1].x, "m") + ": " + e.what();
      for (auto& q : pending_) q.clear();
      return;
    }
    at_plant_ = s;
  }
}

PlantState SimulatedCrane::state(double t) {
  advance_drives(t);
  std::lock_guard lk(mu_);
  if (!error_.empty()) throw std::runtime_error(error_);
  if (!payload_) throw std::runtime_error("the simulated crane has not started: no drive time");
  return payload_->state();
}

DriveModel::SwingReading SimulatedCrane::read_sensors(int drive, double t) {
  advance_drives(t);
  std::lock_guard lk(mu_);
  DriveModel::SwingReading r;
  if (!error_.empty()) {
    r.error = error_;
    return r;
  }
  if (!payload_) {
    r.error = "the simulated crane has not started: no drive time";
    return r;
  }
  const PlantState& s = payload_->state();
  const double sigma = plant_.sensor_noise_deg * kRadPerDeg;
  const double bias = plant_.sensor_bias_deg * kRadPerDeg;
  const auto measured = [&](double truth) {
    if (sigma <= 0) return truth + bias;
    std::normal_distribution<double> noise(0.0, sigma);
    return truth + bias + noise(rng_);
  };
  r.ok = true;
  r.rope_rad = measured(drive == 0 ? s.theta1 : s.theta2);
  r.tilt_rad = measured(s.theta3);
  // The rope's tension as the plant closes the loop: the same quantity predict_hook_loads
  // gives (simulate()'s tension1/2). A load cell has neither the inclinometer's noise nor bias.
  r.hook_load_n = drive == 0 ? s.tension1 : s.tension2;
  // A hoist encoder reads its rope exactly.
  r.rope_length_m = drive == 0 ? s.l1 : s.l2;
  return r;
}

}  // namespace dualcrane::drivers
