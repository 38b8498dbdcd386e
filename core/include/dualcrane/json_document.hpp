// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The one reader of JSON documents (the config and the drives file). nlohmann's own parser
// lets through what these inputs must refuse, or refuses it without saying where: it takes the
// last of two equal keys, reports a number beyond double range (1e309) with neither its place
// nor its field, builds any nesting depth and ends the text at a NUL byte. Reading both inputs
// here gives every such problem one message naming the source, the place and the field.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace dualcrane {

// How a document names an array element in a field path: the config says
// "crane.trolley_masses.1" (the parameter table's keys), the drives file "drives[1].unit_id".
enum class IndexStyle { Dotted, Bracketed };

struct JsonDocumentKind {
  const char* field;  // the field an error of the whole text names: "config", "drives"
  const char* noun;   // for the size message: "a config", "a drives file"
  IndexStyle index_style;
};

// Parses `text`. Throws InputError, its message starting "<source>: ", for text longer than
// kMaxConfigBytes, a NUL byte, nesting deeper than kMaxConfigDepth, malformed JSON (line and
// column), a duplicate key (its field) or a number beyond double range (its field, line and
// column). Messages are bounded whatever the text.
nlohmann::json parse_json_document(const std::string& text, const std::string& source,
                                   const JsonDocumentKind& kind);

// A single JSON value given on a command line (`--set key=VALUE`): the value, or nullopt when
// the text is not JSON (then it is taken as a string). Throws InputError naming `field` for a
// number beyond double range.
std::optional<nlohmann::json> parse_json_value(const std::string& text, const std::string& field);

// "line 3, column 7" for a 1-based byte offset, as editors count.
std::string line_column_text(const std::string& text, std::size_t byte);

}  // namespace dualcrane
