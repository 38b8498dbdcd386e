// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/trajectory.hpp"

namespace dualcrane {
namespace {

class Stationary final : public Trajectory {
 public:
  double position(double) const override { return 0; }
  double velocity(double) const override { return 0; }
  double acceleration(double) const override { return 0; }
  Kinematics state(double) const override { return {}; }
  double duration() const override { return 0; }
  double final_position() const override { return 0; }
  std::string describe() const override { return "stationary"; }
};

}  // namespace

TrajectoryPtr make_stationary() {
  return std::make_shared<Stationary>();
}

}  // namespace dualcrane
