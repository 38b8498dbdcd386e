// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness for the drives-file parser (parse_drives_config,
// drivers/src/drives_config.cpp).
//
// Input: the text of a drives file. Properties:
//   - nothing crashes, reads out of bounds or hits undefined behaviour (ASan, UBSan);
//   - bad input throws InputError and nothing else, with a message that stays short whatever
//     the input's size;
//   - a drives file that parses writes out (to_json_text) as text that parses back to the same
//     configuration: writing it once more gives the same text; the cross-drive checks run on it
//     without throwing.

#include <cstddef>
#include <cstdint>
#include <string>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/params.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace dd = dualcrane::drivers;
  const auto parse = [](const std::string& t, const char* source) {
    return dd::parse_drives_config(t, source);
  };
  const auto c = parsed_or_refused(data, size, parse);
  if (!c) return 0;
  for (const auto& issue : dd::cross_check(*c)) {
    FUZZ_CHECK(!issue.field.empty() && !issue.message.empty(), "cross_check issue without text");
  }
  check_round_trip(
      dd::to_json_text(*c), parse,
      [](const dd::DrivesConfig& parsed) { return dd::to_json_text(parsed); },
      "to_json_text wrote a drives file parse_drives_config refuses",
      "parse_drives_config(to_json_text(c)) is not c");
  return 0;
}
