// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace dualcrane {

// One crane's rope as the animation reads it out while hoisting: "rope 1: 6.00 m (−4.00 m)",
// the length `l` and its change from `l0`, to the centimetre, the change always signed.
QString rope_readout_text(int crane, double l, double l0);

}  // namespace dualcrane
