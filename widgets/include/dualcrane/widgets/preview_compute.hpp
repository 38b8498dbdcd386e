// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dualcrane/widgets/preview_result.hpp"

namespace dualcrane {

// The independent pieces of a preview, so the controller can run them on different threads.
// Each throws what run_case throws.
CaseResult run_case_with(const Config& c, ShaperType type);
// Metrics only (no samples recorded): the table does not need the time series.
ComparisonRow run_comparison_row(const Config& c, ShaperType type);
ComparisonRow row_from_case(const CaseResult& r, ShaperType type, const Config& c);

// The plant's period along the case's hoist (empty without one); throws as run_case does.
std::vector<HoistPeriodPoint> hoist_period_curve(const Config& c);

// Fills the comparison rows the full runs already answer, the sensitivity curves and the
// operating point. `rows` holds the metrics-only rows computed elsewhere.
void assemble_preview(PreviewResult& out, std::vector<ComparisonRow> rows);

// The whole preview on the calling thread: for tests and benchmarks.
PreviewResult compute_preview(const Config& c);

}  // namespace dualcrane
