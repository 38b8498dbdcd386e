// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace dualcrane {

// A uniform rectangular block of width w and height h (the dimensions in the plane of swing)
// about its centre of mass: J = m (w^2 + h^2) / 12. Ropes fastened at the block's top corners
// make w = 2a and h = 2b, which is what the helper proposes first.
constexpr double block_inertia(double mass, double width, double height) {
  return mass * (width * width + height * height) / 12.0;
}

}  // namespace dualcrane
