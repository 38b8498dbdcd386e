// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's side of "crane in the loop" (issue 8): the Calibrate page finds the rope the
// built-in simulated crane really has (10.7 m while the case says 10 m), Apply makes it the case's
// crane (plant and design) with the identified damping and the recommended shaper, the live plot
// overlays the measured swing on the predicted one, the result exports as CSV and a one-page
// report, and a drive without a swing sensor is refused in words.
#include <qcustomplot.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/drivers/verification.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/run_history.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/calibration_verification.hpp"
#include "dualcrane/widgets/design_panel.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using dualcrane::testing::Studio;

namespace {

using testing::connectAndArm;
using testing::kDrivesTab;
constexpr int kTimeoutMs = testing::kDrivesTimeoutMs;
// The test move (a few seconds), six periods of free swing (about 38 s) and the ranking of
// every shaper, on a loaded two-core machine.
constexpr int kCalibrationTimeoutMs = 180000;

ControllerState state(const DriveConsole& dc) {
  return testing::consoleState(dc);
}

}  // namespace

class TestCalibratePage : public QObject {
  Q_OBJECT

  // Start runs the console's next motion; true once its run has ended.
  static bool startAndWait(DriveConsole& dc) {
    auto* start = dc.findChild<QPushButton*>(QStringLiteral("startButton"));
    if (!QTest::qWaitFor([&] { return start->isEnabled(); }, kCalibrationTimeoutMs)) {
      qWarning("not startable: %s", qPrintable(dc.readinessText()));
      return false;
    }
    QSignalSpy ended(dc.adapter(), &DriveAdapter::moveFinished);
    QTest::mouseClick(start, Qt::LeftButton);
    return ended.wait(kCalibrationTimeoutMs) || ended.count() > 0;
  }

  // The verification step after Apply (issue 24): the case's move with the old config, then
  // with the calibrated one, each from a load brought to rest with the console's settle and
  // run with the console's Start; the record's before and after are the runs' own figures.
  static void verifyBeforeAndAfter(Studio& s) {
    DriveConsole& dc = *s->driveConsole();
    CalibrationPage& page = *dc.calibrationPage();
    CalibrationVerification& v = *page.verification();
    QVERIFY(!v.isHidden());
    dc.arm();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Armed, kTimeoutMs);
    auto* planLabel = dc.findChild<QLabel*>(QStringLiteral("planLabel"));
    for (std::size_t k = 0; k < 2; ++k) {
      // The test move left the load swinging: the step says so and offers the settle.
      for (int n = 0; n < 4; ++n) {
        QTRY_VERIFY2_WITH_TIMEOUT(v.canPlan() || !v.settleButton()->isHidden(),
                                  qPrintable(v.statusText() + dc.logText().right(600)), 60000);
        if (v.canPlan()) break;
        QString why;
        QVERIFY(!v.canPlan(&why));
        QVERIFY2(why.contains(QStringLiteral("settle it first")), qPrintable(why));
        // The settle fits the readings since the drives were armed: half a period of them.
        for (int t = 0; t < 20 && dc.nextMotion().purpose != drivers::MotionPurpose::Settle; ++t) {
          v.settleButton()->click();  // in a view not shown
          if (dc.nextMotion().purpose != drivers::MotionPurpose::Settle) QTest::qWait(500);
        }
        QTRY_VERIFY2_WITH_TIMEOUT(dc.nextMotion().purpose == drivers::MotionPurpose::Settle,
                                  qPrintable(dc.logText().right(800)), kTimeoutMs);
        QVERIFY(startAndWait(dc));
        QTRY_VERIFY_WITH_TIMEOUT(!dc.nextMotion().plan, kTimeoutMs);
      }
      QVERIFY2(v.canPlan(), qPrintable(v.statusText()));
      v.planButton()->click();
      QTRY_COMPARE_WITH_TIMEOUT(dc.nextMotion().purpose, drivers::MotionPurpose::Calibration,
                                kTimeoutMs);
      QVERIFY2(planLabel->text().startsWith(QStringLiteral("Next: Verification move")),
               qPrintable(planLabel->text()));
      if (k == 0) {
        // Another motion chosen drops the step's move: nothing runs, it is offered again.
        dc.chooseCaseMove();
        QVERIFY(!v.busy());
        QVERIFY2(v.statusText().contains(QStringLiteral("was not run")),
                 qPrintable(v.statusText()));
        QTRY_VERIFY_WITH_TIMEOUT(v.canPlan(), kCalibrationTimeoutMs);
        v.planButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(v.isPlanned(), kTimeoutMs);
      }
      QVERIFY(startAndWait(dc));
      QTRY_VERIFY2_WITH_TIMEOUT(v.runs()[k].has_value(), qPrintable(v.statusText()), kTimeoutMs);
    }
    const auto verified = v.verification();
    QVERIFY(verified.has_value());
    QVERIFY(v.resultsLabel()->text().contains(QStringLiteral("Calibrated")));

    // The record: each side is its run's own figures, as the run's record beside its log has
    // them, and the calibrated config leaves less.
    const QString json = s.dir.filePath(QStringLiteral("verified.json"));
    QString error;
    QVERIFY2(page.exportRecord(json, &error), qPrintable(error));
    const CommissioningRecord rec = read_commissioning_record(json.toStdString());
    QVERIFY(rec.verification.has_value());
    const RecordVerification& rv = *rec.verification;
    QCOMPARE(rv.hold_s, drivers::verification_hold_s(page.result()->plant));
    QVERIFY(std::abs(std::abs(rv.distance_m) - std::abs(s->editedConfig().move.alpha)) < 1e-9);
    for (const VerificationRun* run : {&rv.before, &rv.after}) {
      QVERIFY(!run->log.empty());
      const RunHistoryEntry e = read_run_entry(run->log);
      QVERIFY(run->residual_deg && e.measured_residual_deg);
      QCOMPARE(*run->residual_deg, *e.measured_residual_deg);
      QVERIFY(run->peak_swing_deg && e.measured_peak_deg);
      QCOMPARE(*run->peak_swing_deg, *e.measured_peak_deg);
    }
    QVERIFY(rv.before.log != rv.after.log);
    QCOMPARE(read_run_entry(rv.before.log).motion, std::string("Verification move (old config)"));
    // Each run's record names the shaper it ran with: the old config's ZV before the Apply.
    QCOMPARE(read_run_entry(rv.before.log).shaper, std::string("zv"));
    QCOMPARE(read_run_entry(rv.before.log).shaper, rv.before.shaper);
    QCOMPARE(read_run_entry(rv.after.log).shaper, rv.after.shaper);
    QCOMPARE(read_run_entry(rv.after.log).config->shaper.type, s->editedConfig().shaper.type);
    QVERIFY2(*rv.after.residual_deg < *rv.before.residual_deg,
             qPrintable(QStringLiteral("before %1°, after %2°")
                            .arg(*rv.before.residual_deg)
                            .arg(*rv.after.residual_deg)));
    qInfo("verification: before %.4f deg (sigma %.4f), after %.4f deg (sigma %.4f)",
          *rv.before.residual_deg, rv.before.residual_sigma_deg, *rv.after.residual_deg,
          rv.after.residual_sigma_deg);
  }

 private slots:
  void findsTheRealRopeAppliesItAndExports() {
    Studio s;
    QVERIFY(s.waitSettled());
    // The crane was running ZV, which is sensitive to a wrong period (ZVD would hide a 7 %
    // error in the verification's before): the calibration's effect is the test's to see.
    Config zv = s->editedConfig();
    zv.shaper.type = ShaperType::ZV;
    s->setConfig(zv);
    QVERIFY(s.waitSettled());
    s->tabs()->setCurrentIndex(kDrivesTab);
    DriveConsole& dc = *s->driveConsole();
    CalibrationPage& page = *dc.calibrationPage();
    QTRY_VERIFY_WITH_TIMEOUT(dc.currentPlan().has_value(), kTimeoutMs);
    const Config before = s->editedConfig();
    QCOMPARE(before.crane.rope_length, 10.0);
    QVERIFY(!before.design);

    // The crane really has 10.7 m of rope.
    dc.plantDiffersCheck()->setChecked(true);
    dc.plantField(0)->setValue(10.7);
    QCOMPARE(dc.simPlant().crane.rope_length, 10.7);
    QVERIFY(!page.canRun());  // not armed yet
    QVERIFY(connectAndArm(dc));
    QTRY_VERIFY_WITH_TIMEOUT(page.canRun(), kTimeoutMs);
    // The test move passes the start gate too: the swing is watched for a period first.
    QTRY_VERIFY_WITH_TIMEOUT(dc.canStart(), kTimeoutMs);

    QSignalSpy done(&page, &CalibrationPage::finished);
    dc.viewTabs()->setCurrentIndex(1);
    const auto x0 = dc.adapter()->simModel(0)->status(drivers::sim_clock_now()).position_m;
    QTest::mouseClick(page.runButton(), Qt::LeftButton);
    // Planned, not started: the Move panel shows the test move, the live plot its prediction.
    QTRY_COMPARE_WITH_TIMEOUT(dc.nextMotion().purpose, drivers::MotionPurpose::Calibration,
                              kTimeoutMs);
    QCOMPARE(state(dc), ControllerState::Armed);
    auto* planLabel = dc.findChild<QLabel*>(QStringLiteral("planLabel"));
    QVERIFY2(planLabel->text().startsWith(QStringLiteral("Next: Calibration test move — ")),
             qPrintable(planLabel->text()));
    QCPGraph* measured = dc.livePlot()->graph(dc.measuredSwingGraph());
    QCPGraph* predicted = dc.livePlot()->graph(dc.predictedSwingGraph());
    QTRY_VERIFY_WITH_TIMEOUT(predicted->dataCount() > 50, kTimeoutMs);
    QCOMPARE(dc.adapter()->simModel(0)->status(drivers::sim_clock_now()).position_m, x0);
    const drivers::MotionPlan shown = *dc.currentPlan();
    auto* start = dc.findChild<QPushButton*>(QStringLiteral("startButton"));
    QTRY_VERIFY_WITH_TIMEOUT(start->isEnabled(), kTimeoutMs);
    QTest::mouseClick(start, Qt::LeftButton);
    // The live plot's overlay: the measured swing during the move, over the prediction.
    QTRY_VERIFY2_WITH_TIMEOUT(measured->dataCount() > 50, qPrintable(dc.logText()), kTimeoutMs);
    QVERIFY(predicted->dataCount() > 50);
    QVERIFY(page.plot()->graph(1)->dataCount() > 0);
    QVERIFY(done.wait(kCalibrationTimeoutMs) || done.count() > 0);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(page.statusText()));
    // The drives ran the plan shown: trolley 1 stands where it ended.
    const double end = shown.commanded_position(0, shown.duration_s());
    QVERIFY(std::abs(dc.adapter()->simModel(0)->status(drivers::sim_clock_now()).position_m - end) <
            2e-3);
    const CalibrationResult& r = *page.result();
    // A longer rope swings slower: the measured period is well above the case's model (10 m),
    // and the rope that explains it is the plant's.
    const double ratio = r.id.natural_period_s / compute_periods(before.crane).linearized_s;
    QVERIFY2(ratio > 1.02, qPrintable(QString::number(ratio)));
    QVERIFY2(std::abs(r.plant.rope_length - 10.7) < 0.1,
             qPrintable(QString::number(r.plant.rope_length)));
    QVERIFY(r.ranking.recommended.has_value());
    QVERIFY(page.shaperTable()->rowCount() >= 2);
    QVERIFY(page.plot()->graph(2)->dataCount() > 100);  // the fit drawn on the record

    // Export: the numbers as CSV, the one-page report as PDF and PNG.
    const QString csv = s.dir.filePath(QStringLiteral("calibration.csv"));
    const QString pdf = s.dir.filePath(QStringLiteral("calibration.pdf"));
    const QString png = s.dir.filePath(QStringLiteral("calibration.png"));
    QString error;
    QVERIFY2(page.exportCsv(csv, &error), qPrintable(error));
    QVERIFY2(page.exportReport(pdf, &error), qPrintable(error));
    QVERIFY2(page.exportReport(png, &error), qPrintable(error));
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    QVERIFY(text.contains(QStringLiteral("identified,rope_length_m,")));
    QVERIFY(text.contains(QStringLiteral("case,crane.rope_length,10\n")));
    QFile p(pdf);
    QVERIFY(p.open(QIODevice::ReadOnly));
    QVERIFY(p.read(5) == "%PDF-");
    QImage img(png);
    QVERIFY(!img.isNull());
    QCOMPARE(img.width(), 1240);
    // A path the record is read from is never overwritten.
    QVERIFY(!page.exportCsv(r.log_path, &error));

    // Apply: locked with its reason in sight while armed (the case is locked), and a call
    // around the button changes nothing.
    QVERIFY(!page.applyButton()->isEnabled());
    QVERIFY2(page.applyLabel()->text().contains(QStringLiteral("disarm first")),
             qPrintable(page.applyLabel()->text()));
    page.apply();
    QCOMPARE(s->editedConfig().crane.rope_length, 10.0);
    dc.disarm();
    QTRY_VERIFY_WITH_TIMEOUT(!dc.operating(), kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(page.applyButton()->isEnabled(), kTimeoutMs);
    s->setWindowModified(false);
    dc.viewTabs()->setCurrentIndex(1);
    QTest::mouseClick(page.applyButton(), Qt::LeftButton);
    // The identified crane is the case's crane now: the plant every prediction is made for,
    // and (the case has no design of its own) the design; the damping is carried.
    const Config after = s->editedConfig();
    QCOMPARE(after.crane.rope_length, r.plant.rope_length);
    QVERIFY(!after.design);
    QCOMPARE(after.design_or_plant().rope_length, r.plant.rope_length);
    QCOMPARE(after.shaper.damping, std::clamp(r.id.damping, 0.0, kMaxShaperDamping));
    QCOMPARE(after.shaper.type, *r.ranking.recommended);
    // The editor shows it to its decimals; the case keeps the identified value itself.
    QVERIFY(std::abs(s->fieldEditor(QStringLiteral("crane.rope_length"))->value() -
                     r.plant.rope_length) < 1e-6);
    QVERIFY(s->isWindowModified());
    QVERIFY(!s->designPanel()->designCheck()->isChecked());
    // What changed, old -> new, under the button and in the log.
    const QString applied = page.applyLabel()->text();
    QVERIFY2(applied.contains(QStringLiteral("crane.rope_length 10.000 m → ") +
                              shown_number(r.plant.rope_length, QStringLiteral("m"), 5)),
             qPrintable(applied));
    QVERIFY(!page.applyLabel()->isHidden());
    QVERIFY(dc.logText().contains(QStringLiteral("Calibration applied: crane.rope_length")));
    QVERIFY(s.waitSettled());
    QVERIFY(s->editedConfigValid());

    // The commissioning record: the file the CLI's --record-out writes, read back by the core,
    // with what Apply changed, old -> new, and its PDF beside it.
    QVERIFY(page.recordButton()->isEnabled());
    const QString json = s.dir.filePath(QStringLiteral("commissioning.json"));
    QVERIFY2(page.exportRecord(json, &error), qPrintable(error));
    const CommissioningRecord rec = read_commissioning_record(json.toStdString());
    QCOMPARE(rec.fit.rope_length_m, r.plant.rope_length);
    QCOMPARE(rec.fit.config_rope_length_m, 10.0);
    QCOMPARE(rec.test_move.log, r.log_path.toStdString());
    QVERIFY(!rec.identity.date.empty());
    QCOMPARE(rec.identity.config.sha256.size(), std::size_t{64});
    QCOMPARE(rec.ranking.recommended, std::string(to_string(*r.ranking.recommended)));
    const auto rope =
        std::find_if(rec.applied.begin(), rec.applied.end(),
                     [](const AppliedChange& c) { return c.field == "design.rope_length"; });
    QVERIFY(rope != rec.applied.end());
    QCOMPARE(*rope->old_number, 10.0);
    QCOMPARE(*rope->new_number, r.plant.rope_length);
    QFile recPdf(s.dir.filePath(QStringLiteral("commissioning.pdf")));
    QVERIFY(recPdf.open(QIODevice::ReadOnly));
    QVERIFY(recPdf.read(5) == "%PDF-");
    // Never over the run log it was identified from.
    QVERIFY(!page.exportRecord(r.log_path, &error));
    QVERIFY(!rec.verification);  // no verification moves ran yet

    verifyBeforeAndAfter(s);
  }

  void aDriveWithoutASwingSensorIsRefusedInWords() {
    QTemporaryDir dir;
    DriveConsole dc;
    dc.adapter()->setRunLogDirectory(dir.filePath(QStringLiteral("runs")));
    Config c;
    const CaseResult r = run_case(c);
    dc.setPlan(c, r.shaped, r.sim.metrics);
    QVERIFY(dc.setDrivesConfig(drivers::default_sim_config(c.crane.trolley_spacing)));
    QVERIFY(connectAndArm(dc));
    CalibrationPage& page = *dc.calibrationPage();
    QString why;
    QVERIFY(!page.canRun(&why));
    QVERIFY2(why.contains(QStringLiteral("no swing sensor")), qPrintable(why));
    QSignalSpy done(&page, &CalibrationPage::finished);
    page.runTestMove();
    QCOMPARE(done.count(), 1);
    QVERIFY(!done.at(0).at(0).toBool());
    QVERIFY2(page.statusText().contains(QStringLiteral("no swing sensor")),
             qPrintable(page.statusText()));
    QCOMPARE(state(dc), ControllerState::Armed);  // nothing moved
  }
};

QTEST_MAIN(TestCalibratePage)
#include "test_calibrate_page.moc"
