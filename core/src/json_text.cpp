// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/json_text.hpp"

namespace dualcrane {

std::optional<JsonTextProblem> scan_json_text(std::string_view text, std::size_t max_depth) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '\0')
      return JsonTextProblem{i + 1,
                             "a NUL byte; the text is JSON and ends after its closing brace"};
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (ch == '\\')
        escaped = true;
      else if (ch == '"')
        in_string = false;
    } else if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > max_depth)
        return JsonTextProblem{
            i + 1, "more than " + std::to_string(max_depth) + " nested arrays and objects"};
    } else if ((ch == ']' || ch == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace dualcrane
