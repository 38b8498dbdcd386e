// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QList>
#include <QString>

#include "dualcrane/config.hpp"

namespace dualcrane {

// Config files in the CLI's JSON format. Paths starting with ":/" are the embedded presets.
// Both throw what the core throws (InputError names the field or the line and column).
Config load_config_file(const QString& path);
void save_config_file(const QString& path, const Config& c);  // atomic (core save_config)

struct Preset {
  QString path;   // ":/presets/paper-simulation.json"
  QString title;  // translated, for the menu
};
// The presets compiled into the binary from resources/presets/, in file-name order.
QList<Preset> builtin_presets();
QString preset_title(const QString& base_name);

// The example drives files compiled in from resources/drives/, in file-name order, titled for
// a menu ("Simulated drives (sim.json)").
QList<Preset> builtin_drives_files();
QString drives_file_title(const QString& base_name);
// Where a file dialog for drives files starts: the installed examples
// (<datadir>/dualcrane/drives, e.g. /usr/share/dualcrane/drives), else the source tree's
// resources/drives for a build run in place, else the home folder.
QString drives_files_folder();
// The text of a drives file, from disk or from the embedded ":/drives/…" copies.
QString read_text_file(const QString& path);

}  // namespace dualcrane
