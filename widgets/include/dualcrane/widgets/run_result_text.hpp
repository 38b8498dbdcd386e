// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <optional>

#include "dualcrane/run_result.hpp"

// The result of the motion that last ran, predicted beside measured, for the drive console's
// Move box: peak and residual swing and both hook loads against their limits, as a small table
// (rich text), translated.
namespace dualcrane {

// `title`: what ran ("Case move", "Jog"); `predicted` none for a jog or a settle whose plan was
// made at its start; `measured` none without readings. Empty when both are none.
QString run_result_html(const QString& title, const std::optional<RunResult>& predicted,
                        const std::optional<RunResult>& measured);

}  // namespace dualcrane
