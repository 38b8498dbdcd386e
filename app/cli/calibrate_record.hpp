// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

#include "dualcrane/commissioning_record.hpp"

// calibrate's commissioning record (--record-out, --record-pdf): who made it from what, and the
// PDF, which is drawn by the lift plan's library in a build with Qt.
namespace dualcrane::cli {

// Now, this build, the config and drives files (hashed as read), the crane's name.
RecordIdentity record_identity(const std::string& config_path, const std::string& drives_path,
                               const std::string& crane_name);

// Throws InputError("--record-pdf") in a build that writes no PDF (without Qt).
void require_record_pdf();
// Writes the record's A4 PDF in `language` ("en", "zh_CN") atomically, never over `inputs`.
// Throws InputError("--record-pdf") when it cannot (also in a build without Qt).
void write_record_pdf(const CommissioningRecord& r, const std::string& path,
                      const std::string& language, const std::vector<std::string>& inputs);
// Throws InputError("--language") for a language the PDF is not written in.
void require_record_language(const std::string& code);

}  // namespace dualcrane::cli
