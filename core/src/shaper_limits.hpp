// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The one range of shaper.damping and shaper.vtol, for design, analysis and config checks.

#include "dualcrane/shaper.hpp"
#include "range_messages.hpp"

namespace dualcrane::shaper_limits {

inline void require_damping(double zeta) {
  range_messages::require_in("shaper.damping", zeta, 0, true, kMaxShaperDamping, true);
}

inline void require_vtol(double vtol) {
  range_messages::require_in("shaper.vtol", vtol, 0, false, 1, false);
}

}  // namespace dualcrane::shaper_limits
