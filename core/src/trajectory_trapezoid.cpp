// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <vector>

#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"
#include "range_messages.hpp"
#include "trajectory_segments.hpp"

namespace dualcrane {

TrajectoryPtr make_trapezoid(double distance, double max_velocity, double max_acceleration) {
  namespace rm = range_messages;
  require_move_param("distance", distance);
  require_move_param("max_velocity", max_velocity);
  require_move_param("max_acceleration", max_acceleration);

  const double len = std::abs(distance);
  // Triangular when the ramp up and down alone would overshoot the distance.
  const double v_peak = std::min(max_velocity, std::sqrt(len * max_acceleration));
  const double t_ramp = v_peak / max_acceleration;
  const double t_cruise = (len - v_peak * t_ramp) / v_peak;
  if (!std::isfinite(2 * t_ramp + t_cruise))
    rm::fail("move.max_velocity", max_velocity, "large enough for a finite move time");

  std::vector<segments::Piece> pieces{{t_ramp, max_acceleration, 0}};
  // Relative threshold: a triangular move leaves rounding residue (1e-17 s) as "cruise".
  if (t_cruise > 1e-12 * t_ramp) pieces.push_back({t_cruise, 0, 0});
  pieces.push_back({t_ramp, -max_acceleration, 0});

  const std::string text = "trapezoid distance=" + rm::number_text(distance) +
                           " m v_max=" + rm::number_text(max_velocity) +
                           " m/s a_max=" + rm::number_text(max_acceleration) + " m/s^2";
  return segments::make_piecewise(pieces, distance < 0 ? -1.0 : 1.0, len, text);
}

}  // namespace dualcrane
