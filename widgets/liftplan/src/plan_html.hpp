// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include "dualcrane/liftplan/lift_plan_document.hpp"
#include "plan_text.hpp"

namespace dualcrane::liftplan {

// The text pages of the plan as QTextDocument's HTML, in t's language.
QString plan_html(const PlanDocument& d, const PlanText& t);

}  // namespace dualcrane::liftplan
