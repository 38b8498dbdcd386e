// SPDX-License-Identifier: GPL-3.0-or-later
// Commissioning mode (issue 24): the drive limits, the swing limits and the rated loads are
// locked until the Drives tab enters it (asked first), and locked again while connected; each
// change made in it is logged with old value, new value and time, and reaches the commissioning
// record the Calibrate page writes.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QtTest>

#include "commissioning_support.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/parameter_panel.hpp"
#include "dualcrane/widgets/rating_group.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using dualcrane::testing::Studio;

namespace {

QDoubleSpinBox* box(QWidget* w, const QString& name) {
  auto* b = w->findChild<QDoubleSpinBox*>(name);
  if (!b) qFatal("no %s", qPrintable(name));
  return b;
}

// Everything the mode guards, locked or not: the limits on the Drives tab, the rated loads.
bool allLocked(const Studio& s, bool locked) {
  QWidget* dc = s->driveConsole();
  RatingGroup* r = s->cranePanel()->ratingGroup();
  const bool limits = !box(dc, "limit1_2")->isEnabled() && !box(dc, "limit2_1")->isEnabled() &&
                      !box(dc, "pair_swing_limit_deg")->isEnabled() &&
                      !box(dc, "pair_start_swing_limit_deg")->isEnabled() &&
                      !box(dc, "pair_spacing_error_limit_m")->isEnabled();
  const bool ratings = !r->ratedBox()->isEnabled() && r->locked();
  const bool open = box(dc, "limit1_2")->isEnabled() &&
                    box(dc, "pair_swing_limit_deg")->isEnabled() && r->ratedBox()->isEnabled() &&
                    !r->locked();
  return locked ? limits && ratings : open;
}

}  // namespace

class TestCommissioningMode : public QObject {
  Q_OBJECT

 private slots:
  void limitsAreLockedUntilEnteredAndEachChangeIsLogged() {
    Studio s;
    CommissioningBox* cm = s->driveConsole()->commissioning();
    QVERIFY(!cm->active());
    QVERIFY(allLocked(s, true));
    // The timing beside them is no limit: editable while disconnected, as before.
    auto* cycle = s->driveConsole()->findChild<QSpinBox*>("pair_cycle_period_ms");
    QVERIFY(cycle && cycle->isEnabled());

    // Asked first: No leaves everything locked.
    testing::answerNextQuestion(QMessageBox::Cancel);
    cm->button()->click();
    QVERIFY(!cm->active());
    QVERIFY(allLocked(s, true));

    testing::enterCommissioning(cm);
    QVERIFY(cm->active());
    QVERIFY(allLocked(s, false));

    // A limit stepped three times is one change, old -> new.
    QDoubleSpinBox* travel = box(s->driveConsole(), "limit1_2");
    const double before = travel->value();
    for (int k = 1; k <= 3; ++k) travel->setValue(before - k * 0.5);
    QCOMPARE(cm->changes().size(), std::size_t{1});
    QCOMPARE(cm->changes()[0].field, std::string("drives[1].limits.travel_max_m"));
    QCOMPARE(cm->changes()[0].unit, std::string("m"));
    QCOMPARE(*cm->changes()[0].old_value, before);
    QCOMPARE(*cm->changes()[0].new_value, before - 1.5);
    QCOMPARE(s->driveConsole()->drivesConfig().drives[1].limits.travel_max_m, before - 1.5);
    QCOMPARE(cm->changes()[0].time.size(), std::size_t{20});

    // The swing trip switched on (it is off by default), and a rated load set.
    box(s->driveConsole(), "pair_swing_limit_deg")->setValue(5.0);
    QCOMPARE(s->driveConsole()->drivesConfig().swing_limit_deg, std::optional<double>(5.0));
    RatingGroup* r = s->cranePanel()->ratingGroup();
    r->ratedBox()->setChecked(true);
    s.type(QStringLiteral("crane.rated_loads.0"), 6876);
    const auto& log = cm->changes();
    QCOMPARE(log.size(), std::size_t{5});  // travel, swing trip, both loads rated, load 1
    QCOMPARE(log[1].field, std::string("swing_limit_deg"));
    QVERIFY(!log[1].old_value);
    QCOMPARE(*log[1].new_value, 5.0);
    QCOMPARE(log[2].field, std::string("crane.rated_loads.0"));
    QVERIFY(!log[2].old_value);  // unrated before
    QCOMPARE(log[4].field, std::string("crane.rated_loads.0"));
    QCOMPARE(*log[4].new_value, 6876.0);
    // Shown where it was made, and in the event log.
    auto* list = s->driveConsole()->findChild<QLabel*>("commissioningChanges");
    QVERIFY(!list->isHidden());
    QVERIFY2(list->text().contains("drives[1].limits.travel_max_m"), qPrintable(list->text()));

    // Connected: the controller holds the limits it was connected with, all locked again.
    s->driveConsole()->connectDrives();
    QVERIFY(QTest::qWaitFor(
        [&] {
          return testing::consoleState(*s->driveConsole()) == drivers::ControllerState::Connected;
        },
        testing::kDrivesTimeoutMs));
    QTRY_VERIFY_WITH_TIMEOUT(allLocked(s, true), testing::kDrivesTimeoutMs);
    QVERIFY(cm->active());
    s->driveConsole()->disconnectDrives();
    QTRY_VERIFY_WITH_TIMEOUT(allLocked(s, false), testing::kDrivesTimeoutMs);

    // Left: locked, and the log is kept for the record.
    cm->button()->click();
    QVERIFY(!cm->active());
    QVERIFY(allLocked(s, true));
    QCOMPARE(cm->changes().size(), std::size_t{5});
    const CalibrationRecordSource src = s->calibrationRecordSource();
    QCOMPARE(src.settings_changed, cm->changes());
  }

  // Not entered while the drives are armed: the button is locked and says why.
  void notEnteredWhileArmed() {
    Studio s;
    DriveConsole* dc = s->driveConsole();
    QVERIFY(s.waitSettled());
    QVERIFY(testing::connectAndArm(*dc));
    CommissioningBox* cm = dc->commissioning();
    QTRY_VERIFY_WITH_TIMEOUT(!cm->button()->isEnabled(), testing::kDrivesTimeoutMs);
    QVERIFY(!cm->button()->toolTip().isEmpty());
    cm->toggle();  // even called directly, nothing is asked and nothing opens
    QVERIFY(!cm->active());
    dc->disarm();
    QTRY_VERIFY_WITH_TIMEOUT(cm->button()->isEnabled(), testing::kDrivesTimeoutMs);
    dc->disconnectDrives();
  }
};

QTEST_MAIN(TestCommissioningMode)
#include "test_commissioning_mode.moc"
