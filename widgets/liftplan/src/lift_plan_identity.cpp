// SPDX-License-Identifier: GPL-3.0-or-later
// Who made the plan from what: the date, this build, and each input file's SHA-256.
#include <QCryptographicHash>
#include <QDateTime>
#include <filesystem>

#include "dualcrane/config.hpp"
#include "dualcrane/files.hpp"
#include "dualcrane/liftplan/lift_plan_document.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane_commit.hpp"

namespace dualcrane::liftplan {

namespace {

std::string sha256_hex(const std::string& bytes) {
  const QByteArray hash = QCryptographicHash::hash(
      QByteArray::fromRawData(bytes.data(), static_cast<qsizetype>(bytes.size())),
      QCryptographicHash::Sha256);
  return hash.toHex().toStdString();
}

}  // namespace

FileIdentity identify_file(const std::string& path, const std::string& field) {
  // The same bound as the config reader: the hash is of exactly the bytes the plan was read from.
  const std::string bytes = read_regular_file(path, kMaxConfigBytes, field, "file");
  return {std::filesystem::path(path).filename().string(), path, sha256_hex(bytes)};
}

FileIdentity identify_text(const std::string& name, const std::string& bytes) {
  return {name, {}, sha256_hex(bytes)};
}

PlanIdentity make_identity(FileIdentity config, std::optional<FileIdentity> drives) {
  PlanIdentity id;
  const QDateTime now = QDateTime::currentDateTimeUtc();
  id.date = now.toString(QStringLiteral("yyyy-MM-dd")).toStdString();
  id.time = now.toString(QStringLiteral("HH:mm:ss")).toStdString() + " UTC";
  id.software_version = DUALCRANE_VERSION;
  id.git_commit = DUALCRANE_GIT_COMMIT;
  id.config = std::move(config);
  id.drives = std::move(drives);
  return id;
}

PlanIdentity make_identity(const std::string& config_path, const std::string& drives_path) {
  std::optional<FileIdentity> drives;
  if (!drives_path.empty()) drives = identify_file(drives_path, "--drives");
  return make_identity(identify_file(config_path, "CONFIG"), std::move(drives));
}

std::vector<DriveSummary> drive_summaries(const drivers::DrivesConfig& d) {
  std::vector<DriveSummary> out;
  for (const drivers::DriveConfig& c : d.drives) {
    DriveSummary s;
    s.name = c.name;
    s.transport = drivers::to_string(c.transport);
    if (c.transport == drivers::Transport::Tcp)
      s.endpoint = c.tcp.host + ":" + std::to_string(c.tcp.port);
    else if (c.transport == drivers::Transport::Rtu)
      s.endpoint = c.serial.device;
    s.endpoint += (s.endpoint.empty() ? "unit " : ", unit ") + std::to_string(c.unit_id);
    s.profile = c.drive_profile().key;
    s.travel_min_m = c.limits.travel_min_m;
    s.travel_max_m = c.limits.travel_max_m;
    s.max_speed_m_s = c.limits.max_speed_m_s;
    s.max_acceleration_m_s2 = c.limits.max_acceleration_m_s2;
    s.tracking_error_limit_m = c.limits.tracking_error_limit_m;
    s.watchdog_ms = c.comm_loss_timeout_ms;
    out.push_back(std::move(s));
  }
  return out;
}

QStringList plan_languages() {
  return {QStringLiteral("en"), QStringLiteral("zh_CN")};
}

void require_plan_language(const std::string& code, const std::string& field) {
  if (plan_languages().contains(QString::fromStdString(code))) return;
  throw InputError(field, not_allowed_text(field, code, "is not a language of the lift plan",
                                           "\"en\" or \"zh_CN\""));
}

QString kn_text(double newton) {
  return QString::number(newton * 1e-3, 'f', 2) + QStringLiteral(" kN");
}

QString utilisation_text(double u) {
  return QString::number(u, 'f', 3);
}

}  // namespace dualcrane::liftplan
