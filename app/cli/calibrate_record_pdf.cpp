// SPDX-License-Identifier: GPL-3.0-or-later
// The record's PDF through the lift plan's library (QtGui), in its own translation unit: Qt's
// keyword macros stay out of the other commands' unity batches.
#include "calibrate_record.hpp"
#include "dualcrane/messages.hpp"

#ifdef DUALCRANE_LIFT_PLAN
#include <QGuiApplication>

#include "dualcrane/liftplan/commissioning_document.hpp"
#include "dualcrane/liftplan/lift_plan_document.hpp"
#endif

namespace dualcrane::cli {

#ifdef DUALCRANE_LIFT_PLAN

namespace {

QtMessageHandler record_qt_default_handler = nullptr;

// As for the lift plan: Qt's note that XDG_RUNTIME_DIR is unset says nothing about the record.
void record_qt_messages(QtMsgType type, const QMessageLogContext& context, const QString& m) {
  if (m.startsWith(QLatin1String("QStandardPaths: "))) return;
  if (record_qt_default_handler) record_qt_default_handler(type, context, m);
}

}  // namespace

void require_record_pdf() {}

void require_record_language(const std::string& code) {
  liftplan::require_plan_language(code, "--language");
}

void write_record_pdf(const CommissioningRecord& r, const std::string& path,
                      const std::string& language, const std::vector<std::string>& inputs) {
  // The PDF needs fonts, so a QGuiApplication; with no display the offscreen platform serves.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  record_qt_default_handler = qInstallMessageHandler(record_qt_messages);
  int argc = 1;
  char name[] = "dualcrane";
  char* argv[] = {name, nullptr};
  QGuiApplication app(argc, argv);
  liftplan::write_commissioning_record_pdf(r, QString::fromStdString(language), path, inputs);
}

#else

void require_record_pdf() {
  throw InputError("--record-pdf",
                   "--record-pdf: this build writes no PDF (built without Qt); --record-out "
                   "writes the record's JSON");
}

void require_record_language(const std::string& code) {
  if (code == "en" || code == "zh_CN") return;
  throw InputError("--language",
                   not_allowed_text("--language", code, "is not a language of the record",
                                    "\"en\" or \"zh_CN\""));
}

void write_record_pdf(const CommissioningRecord&, const std::string&, const std::string&,
                      const std::vector<std::string>&) {
  require_record_pdf();
}

#endif

}  // namespace dualcrane::cli
