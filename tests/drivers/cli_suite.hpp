// SPDX-License-Identifier: GPL-3.0-or-later
// What the suites that run the executables as black boxes share: where the executables and the
// shipped files are, and a temporary file name per test process.
#pragma once

#include <unistd.h>

#include <cstdlib>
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

}  // namespace dualcrane::drivers::test
