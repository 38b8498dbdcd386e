// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <string>

#include "dualcrane/widgets/preview_result.hpp"

class QCustomPlot;

namespace dualcrane {

// Both runs of a preview as CSV, one row per output sample, SI units named in the header
// (angles as deviations from equilibrium, in degrees, as plotted).
std::string preview_csv(const PreviewResult& r);

// Writes through a temporary file in the same directory and a rename, so a crash or a full
// disk never leaves half a file under the user's name. Throws std::runtime_error.
void write_text_atomically(const QString& path, const std::string& text);

// A plot as PNG or PDF (by the file's suffix), written atomically like the CSV. Size 0 = as
// shown on screen (1200 x 800 for a plot not on screen). Returns false with a message.
bool export_plot(QCustomPlot* plot, const QString& path, QString* error, int width = 0,
                 int height = 0);

}  // namespace dualcrane
