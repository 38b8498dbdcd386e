// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace dualcrane {

void Trajectory::set_breakpoints(std::vector<double> times) {
  for (double t : times) {
    if (!std::isfinite(t))
      throw std::invalid_argument("Trajectory::set_breakpoints: a breakpoint is not finite");
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  times.shrink_to_fit();
  breakpoints_ = std::move(times);
}

}  // namespace dualcrane
