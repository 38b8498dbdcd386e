// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"

namespace dualcrane {

// Operator-facing names, translated at call time so a language switch takes effect on the next
// retranslate; the core's to_string() names stay the file format.
QString shaper_display_name(ShaperType t);
QString shaper_tooltip(ShaperType t);
QString period_model_display_name(PeriodModel m);
QString period_model_short_name(PeriodModel m);  // "exact", "eq. 16", "pendulum"
QString move_profile_display_name(MoveProfile p);

// The comparison table's row order: unshaped first (the baseline), then every shaper.
std::vector<ShaperType> comparison_shaper_types();

}  // namespace dualcrane
