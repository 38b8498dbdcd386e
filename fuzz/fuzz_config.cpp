// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness for the config parser (parse_config, core/src/config_*.cpp).
//
// Input: the text of a config file. Properties:
//   - nothing crashes, reads out of bounds or hits undefined behaviour (ASan, UBSan), however
//     deep, long or malformed the text;
//   - bad input throws InputError and nothing else (anything else leaves the CLI with exit 1
//     and an internal message instead of exit 2 naming the field), with a message that stays
//     short whatever the input's size;
//   - a config that parses writes out (to_json_text) as text that parses back to the same
//     config: writing it once more gives the same text.

#include <cstddef>
#include <cstdint>
#include <string>

#include "dualcrane/config.hpp"
#include "dualcrane/params.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parse = [](const std::string& t, const char* source) {
    return dualcrane::parse_config(t, source);
  };
  const auto c = parsed_or_refused(data, size, parse);
  if (!c) return 0;
  check_round_trip(
      dualcrane::to_json_text(*c), parse,
      [](const dualcrane::Config& parsed) { return dualcrane::to_json_text(parsed); },
      "to_json_text wrote a config parse_config refuses", "parse_config(to_json_text(c)) is not c");
  return 0;
}
