// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QPainter>
#include <QString>

#include "dualcrane/commissioning_record.hpp"
#include "plan_text.hpp"

namespace dualcrane::liftplan {

// The record's sections as QTextDocument HTML (no <html> around them): identity, test move,
// the identified swing, the shaper table, the recommendation, what was applied, the
// verification. `heading_tag` "h3" on its own document, "h4" inside the lift plan.
QString record_sections_html(const CommissioningRecord& r, const PlanText& t,
                             const QString& heading_tag);
// The record's sign-off block: commissioned by, checked by, accepted by.
QString record_signoff_html(const PlanText& t);
// The fit plot in `area`: measured and fitted swing over the fit's window, then their
// difference (the residuals), stacked.
void paint_record_fit(QPainter& p, const QRectF& area, const RecordFit& f, const PlanText& t);

}  // namespace dualcrane::liftplan
