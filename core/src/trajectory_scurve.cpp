// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <vector>

#include "dualcrane/params.hpp"
#include "dualcrane/trajectory.hpp"
#include "range_messages.hpp"
#include "trajectory_segments.hpp"

namespace dualcrane {
namespace {

// Jerk-up / constant / jerk-down ramp from rest to speed v (limits a_max, j_max).
struct Ramp {
  double t_jerk, t_const, a_peak;
  double time() const { return 2 * t_jerk + t_const; }
};

Ramp ramp_to(double v, double a_max, double j_max) {
  if (v * j_max >= a_max * a_max) return {a_max / j_max, v / a_max - a_max / j_max, a_max};
  const double tj = std::sqrt(v / j_max);
  return {tj, 0.0, j_max * tj};
}

// Peak speed of a move too short to cruise: solves 2 * (v * ramp_time(v) / 2) = len, i.e. the two
// ramps alone cover the distance; one closed form per ramp shape.
double peak_speed_without_cruise(double len, double a_max, double j_max) {
  const double v_tri = std::cbrt(len * len * j_max / 4);  // v^3/2 = len sqrt(J) / 2
  if (v_tri * j_max < a_max * a_max) return v_tri;
  const double q = a_max * a_max / j_max;  // v^2 + v q - a len = 0
  return (-q + std::sqrt(q * q + 4 * a_max * len)) / 2;
}

}  // namespace

TrajectoryPtr make_scurve(double distance, double max_velocity, double max_acceleration,
                          double max_jerk) {
  namespace rm = range_messages;
  require_move_param("distance", distance);
  require_move_param("max_velocity", max_velocity);
  require_move_param("max_acceleration", max_acceleration);
  require_move_param("max_jerk", max_jerk);

  const double len = std::abs(distance);
  double v_peak = max_velocity;
  Ramp r = ramp_to(v_peak, max_acceleration, max_jerk);
  if (v_peak * r.time() > len) {
    v_peak = peak_speed_without_cruise(len, max_acceleration, max_jerk);
    r = ramp_to(v_peak, max_acceleration, max_jerk);
  }
  const double t_cruise = std::max(0.0, (len - v_peak * r.time()) / v_peak);
  if (!std::isfinite(2 * r.time() + t_cruise))
    rm::fail("move.max_velocity", max_velocity, "large enough for a finite move time");

  const double a = r.a_peak, j = max_jerk;
  std::vector<segments::Piece> all{{r.t_jerk, 0, j}, {r.t_const, a, 0}, {r.t_jerk, a, -j},
                                   {t_cruise, 0, 0}, {r.t_jerk, 0, -j}, {r.t_const, -a, 0},
                                   {r.t_jerk, -a, j}};
  std::vector<segments::Piece> pieces;
  // Thresholds relative to the ramp so rounding residue (1e-17 s) is not kept as a piece.
  const double tiny = 1e-12 * (r.time() + t_cruise);
  for (const auto& p : all)
    if (p.duration > tiny) pieces.push_back(p);

  const std::string text = "scurve distance=" + rm::number_text(distance) +
                           " m v_max=" + rm::number_text(max_velocity) +
                           " m/s a_max=" + rm::number_text(max_acceleration) +
                           " m/s^2 j_max=" + rm::number_text(max_jerk) + " m/s^3";
  return segments::make_piecewise(pieces, distance < 0 ? -1.0 : 1.0, len, text);
}

}  // namespace dualcrane
