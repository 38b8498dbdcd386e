// SPDX-License-Identifier: GPL-3.0-or-later
// Config files on disk: read with the limits of a config text, written atomically.
#include "dualcrane/config.hpp"
#include "dualcrane/files.hpp"

namespace dualcrane {

void save_config(const std::string& path, const Config& c, const OutputFile& o) {
  write_file_atomically(path, to_json_text(c), o);
}

Config load_config(const std::string& path, const Overrides& overrides) {
  return parse_config(read_regular_file(path, kMaxConfigBytes, "config", "config file"), path,
                      overrides);
}

}  // namespace dualcrane
