// SPDX-License-Identifier: GPL-3.0-or-later
// One next motion for the console: the Targets panel's buttons choose a motion, nothing moves;
// the Move panel shows its plan (purpose, from → to, duration), the live plot its predicted θ1,
// and the one Start button runs exactly that plan. A refused plan keeps Start locked with its
// reasons in sight; a refused jog says why next to the jog buttons until a jog is allowed.
#include <qcustomplot.h>

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QtTest>
#include <cmath>

#include "drive_console_support.hpp"
#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/jog_panel.hpp"
#include "dualcrane/widgets/target_panel.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using drivers::MotionPurpose;
using testing::state;

namespace {

constexpr int kTimeoutMs = 30000;

drivers::DriveModel::Status model(DriveConsole& dc, int i) {
  return dc.adapter()->simModel(i)->status(drivers::sim_clock_now());
}

bool connectAndArm(DriveConsole& dc) {
  dc.connectDrives();
  if (!QTest::qWaitFor([&] { return state(dc) == ControllerState::Connected && dc.canArm(); },
                       kTimeoutMs))
    return false;
  dc.arm();
  return QTest::qWaitFor([&] { return state(dc) == ControllerState::Armed; }, kTimeoutMs);
}

template <class T>
T* child(DriveConsole& dc, const char* name) {
  return dc.findChild<T*>(QString::fromLatin1(name));
}

QString planText(DriveConsole& dc) {
  return child<QLabel>(dc, "planLabel")->text();
}

int predictedPoints(DriveConsole& dc) {
  return dc.livePlot()->graph(dc.predictedSwingGraph())->dataCount();
}

bool atRestAt(DriveConsole& dc, double x1) {
  const auto m = model(dc, 0);
  return state(dc) == ControllerState::Armed && std::abs(m.velocity_m_s) < 1e-4 &&
         std::abs(m.position_m - x1) < 2e-3;
}

}  // namespace

class TestNextMotion : public QObject {
  Q_OBJECT

 private slots:
  // Plan go to target: nothing moves; the Move panel names the go-to and where it ends, the
  // live plot draws its predicted swing; Start runs it; then the case's move is next again.
  // Plan return to start likewise takes the trolleys back.
  void goToAndReturnAreShownThenRunByStart() {
    DriveConsole dc;
    testing::setPlan(dc, testing::shortMove(ShaperType::ZV));
    dc.resize(1280, 720);
    dc.show();
    QVERIFY(connectAndArm(dc));
    TargetPanel* t = dc.targetPanel();
    const double x0 = model(dc, 0).position_m;
    const double x1 = x0 + 1.0;
    t->targetField()->setValue(x1);
    auto* start = child<QPushButton>(dc, "startButton");
    QTRY_VERIFY_WITH_TIMEOUT(start->isEnabled(), kTimeoutMs);  // the case's move, checked
    QTest::mouseClick(child<QPushButton>(dc, "goToTargetButton"), Qt::LeftButton);
    QCOMPARE(dc.nextMotion().purpose, MotionPurpose::GoTo);
    QTest::qWait(300);
    QCOMPARE(state(dc), ControllerState::Armed);  // chosen, not started
    QVERIFY(std::abs(model(dc, 0).target_position_m - x0) < 1e-9);
    const QString to = QString::number(x1, 'f', 3);
    QVERIFY2(planText(dc).contains(QStringLiteral("Next: Go to x1 = ") + to),
             qPrintable(planText(dc)));
    QVERIFY2(planText(dc).contains(QStringLiteral("→ ") + to + QStringLiteral(" m")),
             qPrintable(planText(dc)));
    QTRY_VERIFY_WITH_TIMEOUT(predictedPoints(dc) > 50, kTimeoutMs);
    QVERIFY(dc.shownPrediction() && dc.shownPrediction()->ok());
    QVERIFY2(dc.predictionText().contains(QStringLiteral("crane 2")),
             qPrintable(dc.predictionText()));
    QTRY_VERIFY_WITH_TIMEOUT(start->isEnabled(), kTimeoutMs);
    QCOMPARE(dc.currentPlan()->purpose, MotionPurpose::GoTo);
    QTest::mouseClick(start, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Running, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(atRestAt(dc, x1), kTimeoutMs);
    QTRY_VERIFY(dc.nextMotion().isCase());  // the chosen motion has run

    QTest::mouseClick(child<QPushButton>(dc, "returnToStartButton"), Qt::LeftButton);
    QCOMPARE(dc.nextMotion().purpose, MotionPurpose::Return);
    QCOMPARE(state(dc), ControllerState::Armed);
    QVERIFY2(planText(dc).contains(QStringLiteral("Return to start x1 = ") +
                                   QString::number(x0, 'f', 3)),
             qPrintable(planText(dc)));
    QTRY_VERIFY_WITH_TIMEOUT(predictedPoints(dc) > 50, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(start->isEnabled(), kTimeoutMs);
    QTest::mouseClick(start, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Running, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(atRestAt(dc, x0), kTimeoutMs);
  }

  // The case's move is one click away again, and a go-to chosen while disconnected is shown
  // from where the trolleys stand (no drives needed to plan).
  void theCaseMoveIsChosenBack() {
    DriveConsole dc;
    testing::setPlan(dc, testing::shortMove(ShaperType::ZV));
    dc.show();
    auto* back = child<QPushButton>(dc, "caseMoveButton");
    QVERIFY(!back->isEnabled());
    dc.targetPanel()->targetField()->setValue(3.0);
    QTest::mouseClick(child<QPushButton>(dc, "goToTargetButton"), Qt::LeftButton);
    QVERIFY2(planText(dc).contains(QStringLiteral("Go to x1 = 3.000")), qPrintable(planText(dc)));
    QVERIFY(back->isEnabled());
    QTest::mouseClick(back, Qt::LeftButton);
    QVERIFY(dc.nextMotion().isCase());
    QVERIFY2(planText(dc).startsWith(QStringLiteral("Next: Case move")), qPrintable(planText(dc)));
    QVERIFY(!back->isEnabled());
  }

  // A crane rated far below the load: the go-to shown is refused, Start stays locked, and the
  // refusal's sentence stays in the Move panel.
  void aRefusedPlanKeepsStartLockedWithItsReason() {
    DriveConsole dc;
    Config c = testing::shortMove(ShaperType::ZV);
    c.crane.rating.rated_loads = std::array<double, 2>{1000.0, 1000.0};
    testing::setPlan(dc, c);
    dc.show();
    QVERIFY(connectAndArm(dc));
    dc.targetPanel()->targetField()->setValue(model(dc, 0).position_m + 1.0);
    QTest::mouseClick(child<QPushButton>(dc, "goToTargetButton"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!dc.verdictPending(), kTimeoutMs);
    QTest::qWait(600);  // a few live rechecks
    auto* list = child<QListWidget>(dc, "violationList");
    QVERIFY(!list->isHidden());
    QVERIFY(list->count() > 0);
    QVERIFY2(list->item(0)->text().contains(QStringLiteral("predicted hook load")),
             qPrintable(list->item(0)->text()));
    QVERIFY(!child<QPushButton>(dc, "startButton")->isEnabled());
    QVERIFY(child<QLabel>(dc, "verdictLabel")->text().contains(QStringLiteral("REFUSED")));
    QCOMPARE(dc.nextMotion().purpose, MotionPurpose::GoTo);
    dc.startMove();
    QTest::qWait(200);
    QCOMPARE(state(dc), ControllerState::Armed);
  }

  // With the drives connected the measured swing (from the rope's rest angle) and both hook
  // loads are in sight; a quick stop while cruising leaves the load swinging over the start
  // limit: the line says so and offers Plan settle, which makes the settle the next motion.
  void theMeasuredSwingOffersASettle() {
    DriveConsole dc;
    testing::setPlan(dc, testing::shortMove(ShaperType::ZV));
    dc.show();
    QVERIFY(connectAndArm(dc));
    auto* line = child<QLabel>(dc, "measuredSwingLabel");
    auto* settle = child<QPushButton>(dc, "swingSettleButton");
    QTRY_VERIFY_WITH_TIMEOUT(line->text().startsWith(QStringLiteral("Measured swing ")) &&
                                 line->text().contains(QStringLiteral(" kN, ")),
                             kTimeoutMs);
    QVERIFY(!settle->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(dc.canStart(), kTimeoutMs);
    dc.startMove();
    QTRY_VERIFY_WITH_TIMEOUT(
        std::abs(dc.adapter()->snapshot().drives[0].actual_velocity_m_s) > 0.45, kTimeoutMs);
    dc.emergencyStop();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Stopped, kTimeoutMs);
    dc.faultReset();
    QTRY_VERIFY_WITH_TIMEOUT(state(dc) == ControllerState::Connected && dc.canArm(), kTimeoutMs);
    dc.arm();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Armed, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(line->text().contains(QStringLiteral("Over the start limit")),
                             kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(settle->isEnabled() && dc.targetPanel()->settlePlan().has_value(),
                             kTimeoutMs);
    QTest::mouseClick(settle, Qt::LeftButton);
    QCOMPARE(dc.nextMotion().purpose, MotionPurpose::Settle);
    QCOMPARE(state(dc), ControllerState::Armed);
  }

  // A jog refused (not armed) says why next to the jog buttons, and keeps saying it until a
  // jog is allowed.
  void aJogRefusalStaysUntilAJogIsAllowed() {
    DriveConsole dc;
    testing::setPlan(dc, testing::shortMove(ShaperType::ZV));
    dc.show();
    QVERIFY(QTest::qWaitForWindowActive(&dc));
    dc.connectDrives();
    QTRY_VERIFY_WITH_TIMEOUT(state(dc) == ControllerState::Connected && dc.canArm(), kTimeoutMs);
    QLabel* line = dc.jogPanel()->refusalLabel();
    QVERIFY(line->text().isEmpty());
    QTest::keyPress(dc.jogPanel(), Qt::Key_Right);
    QTest::keyRelease(dc.jogPanel(), Qt::Key_Right);
    QVERIFY2(line->text().contains(QStringLiteral("Jog refused: not armed")),
             qPrintable(line->text()));
    QTest::qWait(300);
    QVERIFY(!line->text().isEmpty());  // persistent, not a flash
    dc.arm();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Armed, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(dc.jogPanel()->forwardButton()->isEnabled(), kTimeoutMs);
    QTest::keyPress(dc.jogPanel(), Qt::Key_Right);
    QVERIFY(line->text().isEmpty());
    QTest::keyRelease(dc.jogPanel(), Qt::Key_Right);
    QTRY_VERIFY_WITH_TIMEOUT(state(dc) == ControllerState::Armed, kTimeoutMs);
  }
};

QTEST_MAIN(TestNextMotion)
#include "test_next_motion.moc"
