// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>

#include "dualcrane/params.hpp"

// The payload behind real (or simulated) trolley drives: the same nonlinear model as
// simulate(), but stepped by the caller with the trolleys' *actual* positions and velocities as
// they happen, instead of prescribed trajectories. The simulated drives use it to stand in for
// the crane (a stall, a lag or a quick stop swings the load as it would), so the swing sensors
// have something true to measure.
namespace dualcrane {

struct PlantOptions {
  // Viscous damping of the swing mode as a damping ratio zeta (0 = the paper's undamped model).
  // Acts on theta1's rate relative to the trolleys: theta1'' gains -2 zeta omega_n theta1',
  // omega_n being the exact linearised swing frequency of the plant at its starting spacing
  // (2 pi / compute_periods().linearized_s). It stands for the losses the model leaves out (air
  // drag, rope friction), so a long simulator session settles after a stall. The tensions are
  // the undamped model's at the current state. See docs/model.md.
  double swing_damping = 0;
  // Longest integration step [s]; advance() splits longer intervals (classical RK4).
  double max_step = 0.0005;
};
// Allowed ranges, checked by the constructor (InputError naming the field):
inline constexpr double kMaxSwingDamping = 0.5;  // 0 <= zeta <= 0.5
// 0 < max_step <= 0.01 s: a longer RK4 step would no longer resolve a stall (thousands of m/s^2
// for one drive cycle) to the accuracy the swing sensors are compared at.
inline constexpr double kMaxPlantStep = 0.01;

struct PlantState {
  double t = 0;                               // [s], the caller's clock
  double x1 = 0, x2 = 0, v1 = 0, v2 = 0;      // trolleys as last given
  double theta1 = 0, theta2 = 0, theta3 = 0;  // rope 1, rope 2 from the vertical; tilt [rad]
  double theta1_dot = 0;                      // [rad/s]
  double theta1_eq = 0;                       // static equilibrium of theta1 at this spacing
  double tension1 = 0, tension2 = 0;          // hook loads [N]
  double l1 = 0, l2 = 0;                      // the ropes' lengths [m], as the hoists hold them
  double l1_dot = 0, l2_dot = 0;              // and their rates [m/s]
};

// Where the hoists hold the ropes at the end of an advance() (a hoist drive's substep, as the
// trolleys'): each rope moves with the constant acceleration that takes it from its previous
// rate to `l_dot`, ending at `l`.
struct RopeMotion {
  double l1 = 0, l1_dot = 0, l2 = 0, l2_dot = 0;
};

class PayloadPlant {
 public:
  // At rest in the static equilibrium for spacing x2 - x1, at time t0. Throws InputError for
  // invalid parameters or options, std::runtime_error when the linkage cannot assemble there.
  PayloadPlant(const CraneParams& p, double t0, double x1, double x2, PlantOptions opt = {});

  // Advances to `t`: over (state().t, t] each trolley moves with the constant acceleration
  // that takes it from its previous velocity to `v` (a drive's integration substep), ending at
  // `x`. t <= state().t changes nothing. The spacing and relative velocity at the integrator's
  // stage times follow those kinematics; at `t` the given x, v are stored as they are (the
  // caller's integrator is the truth for the trolleys), and theta2, theta3, the tensions and
  // theta1_eq are those of the loop closed there. Throws std::invalid_argument for a non-finite
  // argument and std::runtime_error in words when the linkage cannot follow (spacing out of
  // reach); the plant then keeps its state from before the call.
  void advance(double t, double x1, double v1, double x2, double v2);
  // The same with the ropes moving too (hoists under the trolleys): the rheonomic terms of the
  // reduced dynamics (docs/model.md, "Hoisting"), the ropes' lengths at each integrator stage
  // from their substep's kinematics. The damping's omega_n follows the ropes. Throws
  // std::invalid_argument for a non-finite rope or one outside the rope_length range.
  void advance(double t, double x1, double v1, double x2, double v2, const RopeMotion& ropes);

  const PlantState& state() const { return s_; }
  const CraneParams& params() const { return p_; }
  const PlantOptions& options() const { return opt_; }
  double natural_frequency() const { return omega_n_; }  // [rad/s]

 private:
  CraneParams p_;
  PlantOptions opt_;
  PlantState s_;
  double omega_n_ = 0;
  std::array<double, 2> omega_l_{};  // the ropes omega_n_ was computed for
};

}  // namespace dualcrane
