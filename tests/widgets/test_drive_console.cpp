// SPDX-License-Identifier: GPL-3.0-or-later
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "drive_console_support.hpp"
#include "dualcrane/config.hpp"
#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using drivers::cia402::State;

namespace {

constexpr int kTimeoutMs = 20000;

using testing::button;
using testing::setPlan;
using testing::shortMove;
using testing::state;

bool connectAndArm(DriveConsole& dc) {
  if (state(dc) != ControllerState::Connected) dc.connectDrives();
  if (!QTest::qWaitFor([&] { return state(dc) == ControllerState::Connected; }, kTimeoutMs)) {
    qWarning("not connected:\n%s", qPrintable(dc.logText()));
    return false;
  }
  // Arm is offered once both drives have answered since connecting.
  if (!QTest::qWaitFor([&] { return dc.canArm(); }, kTimeoutMs)) {
    qWarning("cannot arm: %s\n%s", qPrintable(dc.readinessText()), qPrintable(dc.logText()));
    return false;
  }
  dc.arm();
  if (!QTest::qWaitFor([&] { return state(dc) == ControllerState::Armed && dc.canStart(); },
                       kTimeoutMs)) {
    QString why;
    dc.canStart(&why);
    qWarning("not armed (%s):\n%s", qPrintable(why), qPrintable(dc.logText()));
    for (const auto& v : dc.violations()) qWarning("violation: %s", v.message.c_str());
    return false;
  }
  return true;
}

double targetOf(DriveConsole& dc, int i) {
  return dc.adapter()->simModel(i)->status(drivers::sim_clock_now()).target_position_m;
}

}  // namespace

class TestDriveConsole : public QObject {
  Q_OBJECT

 private slots:
  void defaultsToTheSimulatedDrives() {
    DriveConsole dc;
    for (const auto& d : dc.drivesConfig().drives) QCOMPARE(d.transport, drivers::Transport::Sim);
    QVERIFY(button(dc, "connectButton")->isEnabled());
    for (const char* b : {"armButton", "disarmButton", "startButton", "faultResetButton"}) {
      QVERIFY2(!button(dc, b)->isEnabled(), b);
    }
    // The controller's table accepts a stop in every state; the button follows it.
    QVERIFY(button(dc, "stopButton")->isEnabled());
    QVERIFY2(dc.readinessText().startsWith(QStringLiteral("Not ready to arm: not connected")),
             qPrintable(dc.readinessText()));
  }

  void startIsRefusedBeforeArming() {
    DriveConsole dc;
    setPlan(dc, shortMove());
    QVERIFY2(dc.violations().empty(), "the short move should pass the default limits");
    dc.connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Connected, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(button(dc, "armButton")->isEnabled(), kTimeoutMs);
    QVERIFY(!button(dc, "startButton")->isEnabled());
    QString why;
    QVERIFY(!dc.canStart(&why));
    QVERIFY(why.contains("armed"));

    const double before = targetOf(dc, 0);
    dc.startMove();
    QVERIFY(dc.logText().contains("Start refused"));
    QTest::qWait(300);
    QCOMPARE(state(dc), ControllerState::Connected);
    for (int i = 0; i < 2; ++i) {
      QVERIFY(dc.adapter()->simModel(i)->status(drivers::sim_clock_now()).state !=
              State::OperationEnabled);
    }
    QCOMPARE(targetOf(dc, 0), before);
  }

  void eStopDuringAMoveStopsBothTrolleys() {
    DriveConsole dc;
    setPlan(dc, shortMove());
    QVERIFY(connectAndArm(dc));
    QVERIFY(button(dc, "startButton")->isEnabled());
    QSignalSpy stopped(dc.adapter(), &DriveAdapter::stopped);
    QSignalSpy finished(dc.adapter(), &DriveAdapter::moveFinished);

    dc.startMove();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Running, kTimeoutMs);
    // Wait until both trolleys are really travelling.
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->snapshot().drives[0].actual_velocity_m_s > 0.1 &&
                                 dc.adapter()->snapshot().drives[1].actual_velocity_m_s > 0.1,
                             kTimeoutMs);

    dc.emergencyStop();
    // Both drives leave operation enabled for quick stop at once (the models see it directly).
    QTRY_VERIFY_WITH_TIMEOUT(
        dc.adapter()->simModel(0)->counters().last_quick_stop_t.has_value() &&
            dc.adapter()->simModel(1)->counters().last_quick_stop_t.has_value(),
        1000);
    for (int i = 0; i < 2; ++i) {
      QVERIFY(dc.adapter()->simModel(i)->status(drivers::sim_clock_now()).state !=
              State::OperationEnabled);
    }
    QTRY_VERIFY_WITH_TIMEOUT(stopped.count() == 1, kTimeoutMs);
    QCOMPARE(stopped.at(0).at(0).value<drivers::StopReason>(), drivers::StopReason::EStop);
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kTimeoutMs);
    QVERIFY(!finished.at(0).at(0).value<drivers::RunSummary>().completed);
    // Both trolleys come to rest, short of the 2 m target.
    QTRY_VERIFY_WITH_TIMEOUT(state(dc) == ControllerState::Stopped, kTimeoutMs);
    for (const auto& d : dc.adapter()->snapshot().drives) {
      QVERIFY(std::abs(d.actual_velocity_m_s) < 0.01);
      QVERIFY(d.state != State::OperationEnabled);
    }
    QVERIFY(dc.adapter()->snapshot().drives[0].actual_position_m < 1.9);
    // The log says E-STOP and why; arming stays locked until a fault reset.
    const QString log = dc.logText();
    QVERIFY2(log.contains("E-STOP pressed by the operator"), qPrintable(log));
    QVERIFY2(log.contains("estop"), qPrintable(log));
    QVERIFY(dc.adapter()->snapshot().estop_latched);
    QVERIFY(!dc.canArm());
    QVERIFY(!button(dc, "startButton")->isEnabled());
    QVERIFY(button(dc, "faultResetButton")->isEnabled());
  }

  void eStopWorksFromAnyState() {
    DriveConsole dc;
    dc.emergencyStop();  // nothing connected: says so, and the latch holds for the connect
    QVERIFY(dc.logText().contains("E-STOP"));
    setPlan(dc, shortMove());
    dc.connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Stopped, kTimeoutMs);
    QVERIFY(!dc.canArm());
    dc.faultReset();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Connected, kTimeoutMs);
    QVERIFY(connectAndArm(dc));
    dc.emergencyStop();  // armed, standing: still quick-stops both and latches
    QTRY_VERIFY_WITH_TIMEOUT(
        dc.adapter()->simModel(0)->counters().last_quick_stop_t.has_value() &&
            dc.adapter()->simModel(1)->counters().last_quick_stop_t.has_value(),
        1000);
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->snapshot().estop_latched, kTimeoutMs);
    QVERIFY(!dc.canStart());
  }

  void theVerdictArrivesAndUnlocksStartAndAStaleOneIsNotShown() {
    DriveConsole dc;
    setPlan(dc, shortMove());
    QVERIFY(connectAndArm(dc));
    QVERIFY(button(dc, "startButton")->isEnabled());
    // A crane rated far below its share of the payload: its plan's check refuses the hook loads.
    Config rated = shortMove();
    rated.crane.rating.rated_loads = std::array<double, 2>{1000.0, 1000.0};
    const CaseResult refused = run_case(rated);
    const CaseResult passes = run_case(shortMove());
    const int shown = dc.verdictsShown();
    const int dropped = dc.verdictsDropped();

    // The refused plan, then at once one that passes: the first verdict is stale on arrival.
    dc.setPlan(rated, refused.shaped, refused.sim.metrics);
    QVERIFY(dc.verdictPending());
    QVERIFY(!button(dc, "startButton")->isEnabled());  // locked until its verdict is in
    dc.setPlan(shortMove(), passes.shaped, passes.sim.metrics);
    QVERIFY(dc.verdictPending());
    QVERIFY(!button(dc, "startButton")->isEnabled());
    QVERIFY2(dc.readinessText().contains(QStringLiteral("still running")),
             qPrintable(dc.readinessText()));
    QVERIFY(!dc.canStart());
    QTRY_VERIFY_WITH_TIMEOUT(button(dc, "startButton")->isEnabled(), kTimeoutMs);
    QVERIFY(!dc.verdictPending());
    // The stale verdict (the rated crane's refusal) was dropped, never shown.
    QCOMPARE(dc.verdictsDropped(), dropped + 1);
    QCOMPARE(dc.verdictsShown(), shown + 1);
    QVERIFY(dc.violations().empty());
    QVERIFY(dc.canStart());

    // On its own the rated crane's verdict arrives and keeps Start locked.
    dc.setPlan(rated, refused.shaped, refused.sim.metrics);
    QVERIFY(dc.verdictPending());
    QTRY_VERIFY_WITH_TIMEOUT(!dc.verdictPending(), kTimeoutMs);
    bool rating = false;
    for (const auto& v : dc.violations())
      rating = rating || v.field.find("rated_loads") != std::string::npos;
    QVERIFY2(rating, qPrintable(dc.readinessText()));
    QVERIFY(!button(dc, "startButton")->isEnabled());
    QCOMPARE(dc.verdictsShown(), shown + 2);
    // Start as the operator presses it: refused in words, nothing moves.
    QTest::mouseClick(button(dc, "startButton"), Qt::LeftButton);
    dc.startMove();
    QVERIFY(dc.logText().contains(QStringLiteral("Start refused")));
    QCOMPARE(state(dc), ControllerState::Armed);
  }

  void aPlanThatBreaksALimitIsRefusedBeforeAnyWrite() {
    DriveConsole dc;
    auto cfg = drivers::default_sim_config(6.0);
    cfg.drives[1].limits.max_speed_m_s = 0.3;  // the short move reaches 0.5 m/s
    QVERIFY(dc.setDrivesConfig(cfg));
    setPlan(dc, shortMove());  // waits for the verdict
    QVERIFY(!dc.violations().empty());
    bool named = false;
    for (const auto& v : dc.violations())
      named = named || v.field.find("max_speed") != std::string::npos;
    QVERIFY(named);

    dc.connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Connected, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(dc.canArm(), kTimeoutMs);
    dc.arm();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Armed, kTimeoutMs);
    QVERIFY(!button(dc, "startButton")->isEnabled());
    dc.startMove();
    QVERIFY(dc.logText().contains("Start refused"));

    // Past the console's own gate, the controller refuses it too: nothing is sent.
    const std::array<double, 2> before{targetOf(dc, 0), targetOf(dc, 1)};
    QSignalSpy finished(dc.adapter(), &DriveAdapter::moveFinished);
    dc.adapter()->start(*dc.currentPlan());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kTimeoutMs);
    const auto summary = finished.at(0).at(0).value<drivers::RunSummary>();
    QVERIFY(!summary.completed);
    QVERIFY(!summary.violations.empty());
    QTest::qWait(300);
    QCOMPARE(state(dc), ControllerState::Armed);
    QCOMPARE(targetOf(dc, 0), before[0]);
    QCOMPARE(targetOf(dc, 1), before[1]);
  }

  void anInjectedFaultStopsBothTrolleys() {
    DriveConsole dc;
    setPlan(dc, shortMove());
    QVERIFY(connectAndArm(dc));
    QSignalSpy stopped(dc.adapter(), &DriveAdapter::stopped);
    dc.startMove();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Running, kTimeoutMs);
    dc.injectFault(1);
    QTRY_COMPARE_WITH_TIMEOUT(stopped.count(), 1, kTimeoutMs);
    QCOMPARE(stopped.at(0).at(0).value<drivers::StopReason>(), drivers::StopReason::DriveFault);
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->simModel(0)->counters().last_quick_stop_t.has_value(),
                             1000);
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->snapshot().drives[1].state == State::Fault, kTimeoutMs);
    // Trolley 1 had no fault of its own, yet it is stopped too (its model saw the quick stop).
    QVERIFY(dc.adapter()->simModel(0)->status(drivers::sim_clock_now()).state !=
            State::OperationEnabled);
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->snapshot().drives[0].state != State::OperationEnabled,
                             kTimeoutMs);
    QVERIFY(dc.logText().contains("2310"));
  }
};

QTEST_MAIN(TestDriveConsole)
#include "test_drive_console.moc"
