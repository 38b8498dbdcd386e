// SPDX-License-Identifier: GPL-3.0-or-later
#include "fault_flags.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"

namespace dualcrane::drivesim {
namespace {

std::map<std::string, std::string> parse_pairs(const std::string& flag, const std::string& value,
                                               const std::string& form) {
  std::map<std::string, std::string> out;
  std::size_t start = 0;
  while (start <= value.size()) {
    const auto comma = value.find(',', start);
    const std::string item =
        value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(
          flag, flag + " " + value + ": \"" + item + "\" is not KEY=VALUE (allowed: " + form + ")");
    }
    out[item.substr(0, eq)] = item.substr(eq + 1);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

double number(const std::string& flag, const std::string& key, const std::string& text, double lo,
              double hi) {
  const double v = number_or_nan(text);
  if (!std::isfinite(v) || v < lo || v > hi) {
    char range[64];
    std::snprintf(range, sizeof range, "%g <= value <= %g", lo, hi);
    throw InputError(flag,
                     flag + " " + key + " = " + text + " is out of range (allowed: " + range + ")");
  }
  return v;
}

// The unit drive=N names, 0-based: 1 and 2 the trolleys, 3 and 4 the hoists with --hoists.
std::size_t drive_index(const std::string& flag, std::map<std::string, std::string>& kv,
                        bool hoists) {
  const std::string allowed = hoists ? "1, 2, 3 or 4" : "1 or 2";
  const auto it = kv.find("drive");
  if (it == kv.end()) throw InputError(flag, flag + ": drive=" + allowed + " is required");
  const std::string& d = it->second;
  const bool hoist = d == "3" || d == "4";
  if (d != "1" && d != "2" && !(hoist && hoists)) {
    throw InputError(flag, flag + " drive = " + d + " is out of range (allowed: " + allowed +
                               (hoist ? "; 3 and 4 are the hoists, served with --hoists" : "") +
                               ")");
  }
  const auto i = static_cast<std::size_t>(d[0] - '1');
  kv.erase(it);
  return i;
}

// The required at=SECONDS: when the fault starts, in the simulator's time.
double take_at(const std::string& flag, std::map<std::string, std::string>& kv) {
  const auto it = kv.find("at");
  if (it == kv.end()) throw InputError(flag, flag + ": at=SECONDS is required");
  const double at = number(flag, "at", it->second, 0, 1e6);
  kv.erase(it);
  return at;
}

void reject_rest(const std::string& flag, const std::map<std::string, std::string>& kv,
                 const std::string& form) {
  if (kv.empty()) return;
  throw InputError(flag,
                   flag + ": unknown key \"" + kv.begin()->first + "\" (allowed: " + form + ")");
}

}  // namespace

void apply_fault_flag(const std::string& value, UnitFaults& faults, bool hoists) {
  const std::string flag = "--fault", form = "drive=1|2|3|4,at=SECONDS[,code=0xNNNN]";
  auto kv = parse_pairs(flag, value, form);
  const auto i = drive_index(flag, kv, hoists);
  faults[i].fault_at_s = take_at(flag, kv);
  if (kv.count("code")) {
    long code = -1;
    try {
      std::size_t used = 0;
      code = std::stol(kv["code"], &used, 0);
      if (used != kv["code"].size()) code = -1;
    } catch (const std::exception&) {
    }
    if (code < 1 || code > 0xFFFF) {
      throw InputError(flag, flag + " code = " + kv["code"] +
                                 " is out of range (allowed: 0x0001 <= value <= 0xFFFF)");
    }
    faults[i].fault_code = static_cast<std::uint16_t>(code);
    kv.erase("code");
  }
  reject_rest(flag, kv, form);
}

void apply_stall_flag(const std::string& value, UnitFaults& faults, bool hoists) {
  const std::string flag = "--stall", form = "drive=1|2|3|4,at=SECONDS";
  auto kv = parse_pairs(flag, value, form);
  const auto i = drive_index(flag, kv, hoists);
  faults[i].stall_at_s = take_at(flag, kv);
  reject_rest(flag, kv, form);
}

std::pair<std::string, std::uint16_t> parse_listen(const std::string& value) {
  const auto colon = value.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == value.size()) {
    throw InputError("--listen", "--listen " + value + " is not HOST:PORT (e.g. 127.0.0.1:1502)");
  }
  std::string host = value.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']')
    host = host.substr(1, host.size() - 2);
  const double port = number("--listen", "port", value.substr(colon + 1), 0, 65535);
  if (port != std::floor(port)) {
    throw InputError("--listen", "--listen port " + value.substr(colon + 1) + " is not an integer");
  }
  return {host, static_cast<std::uint16_t>(port)};
}

}  // namespace dualcrane::drivesim
