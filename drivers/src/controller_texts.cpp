// SPDX-License-Identifier: GPL-3.0-or-later
// The English rendering of the controller's structured sentences (controller_texts.hpp).
#include "dualcrane/drivers/controller_texts.hpp"

#include <cctype>

#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/controller.hpp"

namespace dualcrane::drivers {

Text Text::drive(int index, std::string name) {
  Text t(std::move(name));
  t.kind = Kind::Drive;
  t.value = index;
  return t;
}

Text Text::status(std::uint16_t status_word) {
  Text t;
  t.kind = Kind::Status;
  t.value = status_word;
  return t;
}

Text Text::fault(std::uint16_t code) {
  Text t;
  t.kind = Kind::FaultCode;
  t.value = code;
  return t;
}

Text Text::reason(StopReason r) {
  Text t;
  t.kind = Kind::Reason;
  t.value = static_cast<int>(r);
  return t;
}

Text Text::state(ControllerState s) {
  Text t;
  t.kind = Kind::State;
  t.value = static_cast<int>(s);
  return t;
}

Text Text::permission(std::string why) {
  Text t(std::move(why));
  t.kind = Kind::Permission;
  return t;
}

Event make_event(double time_s, EventKind kind, int drive, Text text) {
  Event e;
  e.time_s = time_s;
  e.kind = kind;
  e.drive = drive;
  e.message = text.str();
  e.text = std::move(text);
  return e;
}

namespace {

// "{12}" at `at` in `p`: its number, and `end` just past the closing brace; -1 when not one.
int placeholder_at(const std::string& p, std::size_t at, std::size_t* end) {
  if (p[at] != '{') return -1;
  std::size_t k = at + 1;
  int n = 0;
  while (k < p.size() && std::isdigit(static_cast<unsigned char>(p[k]))) {
    n = n * 10 + (p[k] - '0');
    ++k;
  }
  if (k == at + 1 || k >= p.size() || p[k] != '}') return -1;
  *end = k + 1;
  return n;
}

}  // namespace

std::vector<int> placeholders(const std::string& pattern) {
  std::vector<int> out;
  for (std::size_t i = 0; i < pattern.size();) {
    std::size_t end = 0;
    const int n = placeholder_at(pattern, i, &end);
    if (n < 0) {
      ++i;
      continue;
    }
    out.push_back(n);
    i = end;
  }
  return out;
}

std::string Text::str() const {
  switch (kind) {
    case Kind::Plain:
    case Kind::Drive:
    case Kind::Permission:
      return plain;
    case Kind::Status:
      return cia402::describe_status(static_cast<std::uint16_t>(value));
    case Kind::FaultCode:
      return cia402::fault_code_name(static_cast<std::uint16_t>(value));
    case Kind::Reason:
      return to_string(static_cast<StopReason>(value));
    case Kind::State:
      return to_string(static_cast<ControllerState>(value));
    case Kind::Pattern:
      break;
  }
  const std::string p = pattern ? pattern : "";
  std::string out;
  for (std::size_t i = 0; i < p.size();) {
    std::size_t end = 0;
    const int n = placeholder_at(p, i, &end);
    if (n < 0) {
      out += p[i++];
      continue;
    }
    // A placeholder without its argument stays visible rather than vanish from the sentence.
    out += static_cast<std::size_t>(n) < args.size() ? args[static_cast<std::size_t>(n)].str()
                                                     : p.substr(i, end - i);
    i = end;
  }
  return out;
}

}  // namespace dualcrane::drivers
