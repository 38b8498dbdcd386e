// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/json_document.hpp"

#include <limits>
#include <optional>
#include <set>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/json_text.hpp"
#include "dualcrane/messages.hpp"

namespace dualcrane {
namespace {

using json = nlohmann::json;

// Builds the tree from nlohmann's SAX events, knowing at every moment the path being read, so
// a duplicate key or a number beyond double range is reported for its field.
class TreeBuilder {
 public:
  struct Error {
    std::size_t position = 0;  // bytes read when the error was found
    std::string token;         // the offending token, as nlohmann read it
    int id = 0;                // nlohmann's exception id: 101.. parse errors, 406 overflow
    std::string what;
    std::string path;
  };

  explicit TreeBuilder(IndexStyle style) : style_(style) {}

  bool null() { return add(nullptr); }
  bool boolean(bool v) { return add(v); }
  bool number_integer(json::number_integer_t v) { return add(v); }
  bool number_unsigned(json::number_unsigned_t v) { return add(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return add(v); }
  bool string(json::string_t& v) { return add(std::move(v)); }
  bool binary(json::binary_t& v) { return add(json::binary(std::move(v))); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second && duplicate_.empty()) duplicate_ = path();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token, const json::exception& e) {
    error_ = Error{position, token, e.id, e.what(), path()};
    return false;
  }

  json& root() { return root_; }
  const std::optional<Error>& error() const { return error_; }
  const std::string& duplicate() const { return duplicate_; }

 private:
  struct Frame {
    json* node;
    std::string key;  // the member being read, in an object
    std::set<std::string> keys;
  };

  json* slot() {
    if (frames_.empty()) return &root_;
    Frame& f = frames_.back();
    if (f.node->is_array()) {
      f.node->push_back(nullptr);
      return &f.node->back();
    }
    return &(*f.node)[f.key];
  }
  bool add(json v) {
    *slot() = std::move(v);
    return true;
  }
  bool open(json v) {
    json* s = slot();
    *s = std::move(v);
    frames_.push_back({s, {}, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  // Keys of the open objects, indexes of the open arrays (an open array's last element is the
  // open child, except in the innermost one, where the element being read is the next).
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.node->is_array()) {
        const std::size_t n = f.node->size();
        const std::string index = std::to_string(i + 1 == frames_.size() ? n : (n > 0 ? n - 1 : 0));
        // Appended piece by piece: GCC 12 at -O3 warns (-Wrestrict, a false positive) on
        // "." + std::string temporaries.
        if (style_ == IndexStyle::Bracketed) {
          p.append("[").append(index).append("]");
        } else {
          if (!p.empty()) p.append(".");
          p.append(index);
        }
      } else {
        if (!p.empty()) p.append(".");
        p.append(clipped(f.key));
      }
    }
    // 64 levels of clipped keys would still make a 2.5 kB field name: messages stay bounded.
    return clipped(p, 160);
  }

  IndexStyle style_;
  json root_;
  std::vector<Frame> frames_;
  std::optional<Error> error_;
  std::string duplicate_;
};

std::string finite_range_text() {
  return "(allowed: a finite number, |value| <= " +
         number_text(std::numeric_limits<double>::max()) + ")";
}

}  // namespace

std::string line_column_text(const std::string& text, std::size_t byte) {
  const std::size_t pos = std::min(byte == 0 ? 0 : byte - 1, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(pos - line_start + 1);
}

json parse_json_document(const std::string& text, const std::string& source,
                         const JsonDocumentKind& kind) {
  const auto fail = [&](const std::string& field, const std::string& message) {
    throw InputError(field, source + ": " + message);
  };
  const auto malformed = [&](std::size_t byte, const std::string& what) {
    fail(kind.field, "malformed JSON at " + line_column_text(text, byte) + ": " + what);
  };
  if (text.size() > kMaxConfigBytes)
    fail(kind.field, "is " + std::to_string(text.size()) + " bytes, more than the " +
                         std::to_string(kMaxConfigBytes) + " bytes (4 MiB) " + kind.noun +
                         " may have");
  if (const auto problem = scan_json_text(text, kMaxConfigDepth))
    malformed(problem->byte, problem->what);
  TreeBuilder b(kind.index_style);
  if (!json::sax_parse(text, &b)) {
    const auto& e = b.error();
    if (!e) malformed(text.size(), "the parser stopped");  // not reached
    const std::size_t start = e->position >= e->token.size() ? e->position - e->token.size() : 0;
    if (e->id == 406) {
      // A number beyond double range: nlohmann reports it without its place.
      const std::string field = e->path.empty() ? kind.field : e->path;
      fail(field, field + " = " + clipped(e->token) + " (" + line_column_text(text, start + 1) +
                      ") is out of range " + finite_range_text());
    }
    std::string what = e->what;
    // Keep nlohmann's description, drop its own "[json.exception...] parse error at ...:",
    // and shorten the token it quotes (a malformed 4-MB string would be quoted whole).
    const auto colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    if (e->token.size() > 40) {
      const auto at = what.find(e->token);
      if (at != std::string::npos) what.replace(at, e->token.size(), clipped(e->token));
    }
    malformed(e->position, clipped(what, 300));
  }
  if (!b.duplicate().empty()) fail(b.duplicate(), "duplicate key \"" + b.duplicate() + "\"");
  return std::move(b.root());
}

std::optional<json> parse_json_value(const std::string& text, const std::string& field) {
  if (scan_json_text(text, kMaxConfigDepth)) return std::nullopt;
  TreeBuilder b(IndexStyle::Dotted);
  if (json::sax_parse(text, &b)) return std::move(b.root());
  if (b.error() && b.error()->id == 406)
    throw InputError(field, "--set " + clipped(field) + "=" + clipped(text) + " is out of range " +
                                finite_range_text());
  return std::nullopt;
}

}  // namespace dualcrane
