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
#include <vector>

#include "process.hpp"

namespace dualcrane::drivers::test {

inline const std::string kCli = DUALCRANE_CLI;
inline const std::string kSim = DUALCRANE_DRIVESIM;
inline const std::string kPresets = DUALCRANE_PRESETS_DIR;
inline const std::string kDrives = DUALCRANE_DRIVES_DIR;

// dualcrane-drivesim on a free port, trolley 2 at the experiment preset's spacing (0.63 m), with
// `extra` flags; ready once it serves both unit ids.
inline Background start_drivesim(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> v = {kSim, "--listen", "127.0.0.1:0", "--x2", "0.63", "--quiet"};
  v.insert(v.end(), extra.begin(), extra.end());
  return Background(v, "unit ids 1 and 2", 5000);
}

// The same simulating the experiment preset's crane (the paper's laboratory crane: 1 m ropes,
// trolleys 0.63 m apart), so that the swing it serves is the one the preset's model predicts.
inline Background start_lab_drivesim(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> v = {
      "--set", "crane.rope_length=1",    "--set", "crane.attachment_half_span=0.13",
      "--set", "crane.com_offset=0.105", "--set", "crane.trolley_spacing=0.63"};
  v.insert(v.end(), extra.begin(), extra.end());
  return start_drivesim(v);
}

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

// The shipped preset `preset` (e.g. "paper-experiment.json") with a trapezoid move of `distance`
// m at `velocity` m/s and `acceleration` m/s², then `edit`, written to `path`; returns `path`.
inline std::string trapezoid_config(const std::string& path, const std::string& preset,
                                    double distance, double velocity, double acceleration,
                                    const std::function<void(nlohmann::json&)>& edit = {}) {
  auto c = nlohmann::json::parse(std::ifstream(kPresets + "/" + preset));
  c["move"] = {{"profile", "trapezoid"},
               {"distance", distance},
               {"max_velocity", velocity},
               {"max_acceleration", acceleration}};
  if (edit) edit(c);
  std::ofstream(path) << c.dump(2);
  return path;
}

}  // namespace dualcrane::drivers::test
