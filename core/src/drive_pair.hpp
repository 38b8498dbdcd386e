// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <algorithm>
#include <cmath>

#include "dualcrane/trajectory.hpp"
#include "dynamics.hpp"

namespace dualcrane::detail {

struct DriveSample {
  double x1 = 0, x2 = 0, v1 = 0, v2 = 0, a1 = 0, a2 = 0;
};

// The two prescribed trolley motions, x1 = traj1(t), x2 = D + traj2(t). When both trolleys follow
// the same Trajectory object (the paper's case), the spacing is constant and the relative
// velocity zero, so one acceleration per instant is all the dynamics needs.
class DrivePair {
 public:
  DrivePair(const Trajectory& t1, const Trajectory& t2, double spacing)
      : t1_(t1), t2_(t2), spacing_(spacing), same_(&t1 == &t2) {}

  LoopDrive loop(double t) const {
    if (same_) {
      const double acc = t1_.acceleration(t);
      return {spacing_, 0.0, acc, acc};
    }
    const Kinematics k1 = t1_.state(t), k2 = t2_.state(t);
    return {spacing_ + k2.x - k1.x, k1.v - k2.v, k1.a, k2.a};
  }

  DriveSample sample(double t) const {
    const Kinematics k1 = t1_.state(t);
    if (same_) return {k1.x, spacing_ + k1.x, k1.v, k1.v, k1.a, k1.a};
    const Kinematics k2 = t2_.state(t);
    return {k1.x, spacing_ + k2.x, k1.v, k2.v, k1.a, k2.a};
  }

  double max_speed(double t) const {
    const double v1 = std::abs(t1_.velocity(t));
    return same_ ? v1 : std::max(v1, std::abs(t2_.velocity(t)));
  }

  // When both motions are complete (the Trajectory contract: no motion after duration()).
  double motion_end() const { return std::max(t1_.duration(), t2_.duration()); }

  // A time after which both trolleys are slower than speed (Trajectory::stopped_after).
  double stopped_after(double speed) const {
    return std::max(t1_.stopped_after(speed), t2_.stopped_after(speed));
  }

  bool same() const { return same_; }
  const Trajectory& first() const { return t1_; }
  const Trajectory& second() const { return t2_; }

 private:
  const Trajectory& t1_;
  const Trajectory& t2_;
  double spacing_;
  bool same_;
};

}  // namespace dualcrane::detail
