// SPDX-License-Identifier: GPL-3.0-or-later
// The Calibrate page's commissioning record: the same record `dualcrane calibrate --record-out`
// writes (core commissioning_record.hpp), from the page's last calibration and its Apply, and
// its PDF from the lift plan's library.
#include <QFileInfo>

#include "dualcrane/files.hpp"
#include "dualcrane/liftplan/commissioning_document.hpp"
#include "dualcrane/run_record.hpp"
#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/calibration_verification.hpp"
#include "dualcrane/widgets/soft_modal.hpp"

namespace dualcrane {

void CalibrationPage::noteApplied(const Config& before, const Config& after) {
  applied_changes_ = applied_changes(before, after);
  if (result_) verify_->offer(before, after, result_->plant);
}

CommissioningRecord CalibrationPage::record(const RecordIdentity& identity) const {
  const CalibrationResult& r = *result_;
  CommissioningRecord rec;
  rec.identity = identity;
  const std::string log = r.log_path.toStdString();
  rec.test_move = {r.move.distance, r.move.max_velocity, r.move.max_acceleration, r.record_s, log};
  rec.fit = record_fit(r.id, read_run_record(log, "log"), r.config.crane);
  rec.ranking = record_ranking(r.ranking);
  rec.applied = applied_changes_;
  rec.verification = verify_->verification();
  return rec;
}

bool CalibrationPage::exportRecord(const QString& json, QString* error) const {
  try {
    if (!result_) throw std::runtime_error(tr("no calibration to record").toStdString());
    if (!record_source_) throw std::runtime_error("no record source");
    CalibrationRecordSource src = record_source_();
    src.inputs.push_back(result_->log_path.toStdString());
    CommissioningRecord rec = record(src.identity);
    rec.settings_changed = src.settings_changed;
    const QFileInfo f(json);
    const QString pdf = f.dir().filePath(f.completeBaseName() + QStringLiteral(".pdf"));
    std::vector<std::string> not_over = src.inputs;
    not_over.push_back(json.toStdString());
    // The PDF first: a record that cannot be printed leaves no JSON claiming it was made.
    liftplan::write_commissioning_record_pdf(rec, src.language, pdf.toStdString(), not_over,
                                             "record PDF");
    std::vector<std::string> json_not_over = src.inputs;
    json_not_over.push_back(pdf.toStdString());
    save_commissioning_record(json.toStdString(), rec, OutputFile{"record", json_not_over});
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

void CalibrationPage::exportRecordDialog() {
  const QString path =
      save_file_name(this, tr("Save commissioning record"), QString(),
                     tr("Commissioning record (*.json)"), nullptr, QStringLiteral("json"));
  if (path.isEmpty()) return;
  QString error;
  if (exportRecord(path, &error)) {
    emit logLine(tr("Commissioning record written: %1 (and its PDF)").arg(path), false);
  } else {
    emit logLine(tr("Commissioning record not written: %1").arg(error), true);
  }
}

}  // namespace dualcrane
