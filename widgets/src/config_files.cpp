// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/config_files.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <stdexcept>

#include "dualcrane/drivers/drive_profile.hpp"

namespace dualcrane {

Config load_config_file(const QString& path) {
  if (!path.startsWith(QLatin1String(":/")))
    return load_config(QFile::encodeName(path).toStdString());
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    throw std::runtime_error("cannot read " + path.toStdString() + ": " +
                             f.errorString().toStdString());
  }
  return parse_config(f.readAll().toStdString(), QFileInfo(path).fileName().toStdString());
}

void save_config_file(const QString& path, const Config& c) {
  save_config(QFile::encodeName(path).toStdString(), c);
}

QString preset_title(const QString& base_name) {
  if (base_name == QLatin1String("paper-simulation")) {
    return QCoreApplication::translate("dualcrane::Presets",
                                       "Paper simulation (§4.1: l = 10 m, D = 6 m)");
  }
  if (base_name == QLatin1String("paper-experiment")) {
    return QCoreApplication::translate("dualcrane::Presets",
                                       "Paper experiment (§4.2: l = 1 m, D = 0.63 m)");
  }
  if (base_name == QLatin1String("tandem-hoisting")) {
    return QCoreApplication::translate("dualcrane::Presets",
                                       "Travel while hoisting (ropes 10 → 6 m, D = 6 m)");
  }
  QString t = base_name;
  t.replace(QLatin1Char('-'), QLatin1Char(' '));
  if (!t.isEmpty()) t[0] = t[0].toUpper();
  return t;
}

QString drives_file_title(const QString& base_name) {
  const QString file = base_name + QStringLiteral(".json");
  if (base_name == QLatin1String("sim")) {
    return QCoreApplication::translate("dualcrane::Presets", "Simulated drives, in-process (%1)")
        .arg(file);
  }
  if (base_name == QLatin1String("drivesim-tcp")) {
    return QCoreApplication::translate("dualcrane::Presets", "Drive simulator over Modbus TCP (%1)")
        .arg(file);
  }
  if (base_name == QLatin1String("drivesim-rtu")) {
    return QCoreApplication::translate("dualcrane::Presets", "Drive simulator over Modbus RTU (%1)")
        .arg(file);
  }
  // drivesim-<profile>: the simulator speaking that profile.
  const QString tail = base_name.section(QLatin1Char('-'), 1);
  if (base_name.startsWith(QLatin1String("drivesim-")) &&
      drivers::find_profile(tail.toStdString())) {
    return QCoreApplication::translate("dualcrane::Presets",
                                       "Drive simulator over Modbus TCP, %1 (%2)")
        .arg(tail, file);
  }
  if (base_name.startsWith(QLatin1String("example-"))) {
    return QCoreApplication::translate("dualcrane::Presets", "Example for real drives (%1)")
        .arg(file);
  }
  return file;
}

namespace {

// The JSON files built into the binary under `folder`, by name, each titled by `title` from its
// base name.
QList<Preset> builtin_files(const QString& folder, QString (*title)(const QString& base_name)) {
  QList<Preset> out;
  const QDir dir(folder);
  for (const QFileInfo& fi :
       dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
    out.append({fi.absoluteFilePath(), title(fi.completeBaseName())});
  }
  return out;
}

}  // namespace

QList<Preset> builtin_drives_files() {
  return builtin_files(QStringLiteral(":/drives"), drives_file_title);
}

QString drives_files_folder() {
  const QString installed =
      QStandardPaths::locate(QStandardPaths::GenericDataLocation,
                             QStringLiteral("dualcrane/drives"), QStandardPaths::LocateDirectory);
  if (!installed.isEmpty()) return installed;
#ifdef DUALCRANE_SOURCE_DRIVES_DIR
  if (QFileInfo(QStringLiteral(DUALCRANE_SOURCE_DRIVES_DIR)).isDir())
    return QStringLiteral(DUALCRANE_SOURCE_DRIVES_DIR);
#endif
  return QDir::homePath();
}

QString read_text_file(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    throw std::runtime_error("cannot read " + path.toStdString() + ": " +
                             f.errorString().toStdString());
  }
  return QString::fromUtf8(f.readAll());
}

QList<Preset> builtin_presets() {
  return builtin_files(QStringLiteral(":/presets"), preset_title);
}

}  // namespace dualcrane
