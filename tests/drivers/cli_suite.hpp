// SPDX-License-Identifier: GPL-3.0-or-later
// What the suites that run the executables as black boxes share: where the executables and the
// shipped files are, a temporary file name per test process, and drives files for drivesim.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "process.hpp"

namespace dualcrane::drivers::test {

inline const std::string kCli = DUALCRANE_CLI;
inline const std::string kSim = DUALCRANE_DRIVESIM;
inline const std::string kPresets = DUALCRANE_PRESETS_DIR;
inline const std::string kDrives = DUALCRANE_DRIVES_DIR;

// $TMPDIR (or /tmp)/dualcrane-<suite>-<pid>-<name>: tests of one process never share a file,
// and concurrent test processes never meet.
inline std::string temp_path(const std::string& suite, const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/dualcrane-" + suite + "-" +
         std::to_string(::getpid()) + "-" + name;
}

// Margins for a machine loaded by other test suites or slowed by a sanitizer (the shipped 15 ms
// deadline, 3 missed cycles and 200 ms drive watchdog are for a quiet control PC), for tests
// about outcomes, not timing.
inline void outcome_margins(nlohmann::json& drives) {
  drives["missed_reply_cycles"] = 8;
  for (auto& x : drives["drives"]) {
    x["reply_timeout_ms"] = drives.value("cycle_period_ms", 20);
    x["comm_loss_timeout_ms"] = 1000;
  }
}

// Both trolleys allowed on min_m..max_m.
inline void both_travel(nlohmann::json& drives, double min_m, double max_m) {
  for (auto& x : drives["drives"]) {
    x["limits"]["travel_min_m"] = min_m;
    x["limits"]["travel_max_m"] = max_m;
  }
}

// A shipped drives file for dualcrane-drivesim over TCP (drivesim-tcp.json unless told) on
// `port`, with `edit` applied last, written to `path`; returns `path`.
inline std::string drivesim_drives_file(const std::string& path, int port,
                                        const std::function<void(nlohmann::json&)>& edit = {},
                                        const std::string& shipped = "drivesim-tcp.json") {
  auto d = nlohmann::json::parse(std::ifstream(kDrives + "/" + shipped));
  for (auto& x : d["drives"]) x["port"] = port;
  if (edit) edit(d);
  std::ofstream(path) << d.dump(2);
  return path;
}

}  // namespace dualcrane::drivers::test
