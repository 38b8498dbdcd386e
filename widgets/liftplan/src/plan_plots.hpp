// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPainter>

#include "dualcrane/lift_plan.hpp"
#include "plan_text.hpp"

namespace dualcrane::liftplan {

// The plan's four plots stacked on one page (`page` in the painter's coordinates).
void paint_plots(QPainter& p, const QRectF& page, const LiftPlan& plan, const PlanText& t);
// The robustness map on a page of its own (nothing when the plan has none).
void paint_robustness(QPainter& p, const QRectF& page, const LiftPlan& plan, const PlanText& t);

}  // namespace dualcrane::liftplan
