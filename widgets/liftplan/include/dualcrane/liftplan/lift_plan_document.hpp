// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <optional>
#include <string>
#include <vector>

#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/lift_plan.hpp"

// The lift plan as a document: who made it from what (identity), the drives it runs on, and
// the A4 PDF of a LiftPlan in English or Simplified Chinese. The CLI (`dualcrane lift-plan`)
// and the studio (File > Export lift plan) both call write_lift_plan_pdf.
namespace dualcrane::liftplan {

// One input file as the plan names it: its name and the SHA-256 of its bytes (64 hex digits).
struct FileIdentity {
  std::string name;    // the file name, without its directory
  std::string path;    // as given
  std::string sha256;  // lower-case hex
};
// Reads `path` (InputError(field) when it cannot be read).
FileIdentity identify_file(const std::string& path, const std::string& field);
// What was planned from no file of its own (the studio's edited case): `bytes` hashed, e.g.
// the config's to_json_text, under `name`.
FileIdentity identify_text(const std::string& name, const std::string& bytes);

struct PlanIdentity {
  std::string date;              // YYYY-MM-DD, UTC
  std::string time;              // HH:MM:SS UTC
  std::string software_version;  // the project version
  std::string git_commit;        // the commit built from, "+dirty" with uncommitted changes
  FileIdentity config;
  std::optional<FileIdentity> drives;
};
// Now, this build, and the files given (drives_path empty: none).
PlanIdentity make_identity(const std::string& config_path, const std::string& drives_path = {});
PlanIdentity make_identity(FileIdentity config, std::optional<FileIdentity> drives);

// One drive as the plan lists it (language-neutral figures and units).
struct DriveSummary {
  std::string name, transport, endpoint, profile;
  double travel_min_m = 0, travel_max_m = 0, max_speed_m_s = 0, max_acceleration_m_s2 = 0;
  double tracking_error_limit_m = 0;
  double watchdog_ms = 0;  // comm_loss_timeout_ms, the drive's own stop on a lost fieldbus
};
std::vector<DriveSummary> drive_summaries(const drivers::DrivesConfig& d);

// The languages the plan is written in: "en", "zh_CN".
QStringList plan_languages();
// Throws InputError(field) naming the allowed codes when `code` is not one of them.
void require_plan_language(const std::string& code, const std::string& field = "--language");

struct PlanDocument {
  const LiftPlan* plan = nullptr;
  PlanIdentity identity;
  std::vector<DriveSummary> drives;  // empty without a drives file
  QString language = QStringLiteral("en");
  // The crane's commissioning record (lift-plan --record): its section before the sign-off
  // and its fit plot on a page of its own; none: not printed.
  const CommissioningRecord* record = nullptr;
};

// The PDF's bytes: A4 pages of text (QTextDocument), then the plots drawn with QPainter as
// vector graphics. Needs a QGuiApplication (fonts).
QByteArray render_lift_plan_pdf(const PlanDocument& doc);
// Renders, then writes `path` atomically (write_file_atomically: a failure leaves no part of a
// PDF behind), never over `inputs`. Throws InputError("--out") when it cannot.
void write_lift_plan_pdf(const PlanDocument& doc, const std::string& path,
                         const std::vector<std::string>& inputs);

// Texts shared by the PDF and the CLI's summary, as the PDF prints them: "5.00 kN", "0.953".
QString kn_text(double newton);
QString utilisation_text(double u);

}  // namespace dualcrane::liftplan
