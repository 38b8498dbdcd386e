// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrate_record.hpp"

#include <filesystem>

#include "dualcrane/config.hpp"
#include "dualcrane/files.hpp"
#include "dualcrane/sha256.hpp"
#include "dualcrane_commit.hpp"

namespace dualcrane::cli {
namespace {

RecordFile record_file(const std::string& path, const std::string& field) {
  // The bytes calibrate read the file from (the same bound as the config reader).
  const std::string bytes = read_regular_file(path, kMaxConfigBytes, field, "file");
  return {std::filesystem::path(path).filename().string(), sha256_hex(bytes)};
}

}  // namespace

RecordIdentity record_identity(const std::string& config_path, const std::string& drives_path,
                               const std::string& crane_name) {
  RecordIdentity id;
  stamp_now(id);
  id.software_version = DUALCRANE_VERSION;
  id.git_commit = DUALCRANE_GIT_COMMIT;
  id.config = record_file(config_path, "CONFIG");
  id.drives = record_file(drives_path, "--drives");
  id.crane_name = crane_name;
  return id;
}

}  // namespace dualcrane::cli
