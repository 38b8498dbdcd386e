// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Byte checks that nlohmann's JSON parser does not make, shared by every reader of JSON input
// (the config and the drives file): it builds any nesting depth, but dumping or destroying such
// a tree recurses (100 000 nested "[" crashed every command), and it takes a NUL byte for the
// end of the text, so whatever followed one was silently ignored.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace dualcrane {

struct JsonTextProblem {
  std::size_t byte;  // 1-based, like nlohmann's parse_error::byte
  std::string what;  // e.g. "a NUL byte; ..." or "more than 64 nested arrays and objects"
};

// The first NUL byte or the first bracket nested deeper than max_depth, outside strings.
std::optional<JsonTextProblem> scan_json_text(std::string_view text, std::size_t max_depth);

}  // namespace dualcrane
