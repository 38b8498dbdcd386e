// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <string>
#include <vector>

#include "dualcrane/commissioning_record.hpp"

// The commissioning record as an A4 PDF in English or Simplified Chinese (the lift plan's
// catalogue, fonts, tables and plots): `dualcrane calibrate --record-pdf` and the studio's
// Calibrate page write it; the lift plan prints the same section (lift-plan --record).
namespace dualcrane::liftplan {

// The PDF's bytes: the text pages, then the fit plot (measured and fitted swing, and their
// difference) as vector graphics. Needs a QGuiApplication (fonts). `language` "en" or "zh_CN".
QByteArray render_commissioning_record_pdf(const CommissioningRecord& r, const QString& language);
// Renders, then writes `path` atomically, never over `inputs`. InputError("--record-pdf").
void write_commissioning_record_pdf(const CommissioningRecord& r, const QString& language,
                                    const std::string& path, const std::vector<std::string>& inputs,
                                    const std::string& field = "--record-pdf");

}  // namespace dualcrane::liftplan
