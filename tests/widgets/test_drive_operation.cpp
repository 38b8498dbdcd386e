// SPDX-License-Identifier: GPL-3.0-or-later
// Operating the drives from the console as an operator expects (issue 7): a latched E-STOP and
// the simulated trolleys survive Disconnect -> Connect, a normal Disarm, "—" for tracking before
// arming, a predicted slack rope refuses the start, truthful E-STOP words, a warning when the
// controller runs late, a run log for every move and an event log that can be saved.
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cmath>

#include "drive_console_support.hpp"
#include "dualcrane/config.hpp"
#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/jog_panel.hpp"
#include "dualcrane/widgets/soft_modal.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using drivers::cia402::State;

namespace {

// Generous: a loaded two-core machine builds and tests at once.
constexpr int kTimeoutMs = 20000;

using testing::button;
using testing::label;
using testing::setPlan;
using testing::shortMove;
using testing::state;

double position(DriveConsole& dc, int i) {
  return dc.adapter()->simModel(i)->status(drivers::sim_clock_now()).position_m;
}

// A console whose run logs go to a throwaway directory.
struct Console {
  QTemporaryDir dir;
  DriveConsole dc;
  Console() { dc.adapter()->setRunLogDirectory(dir.filePath(QStringLiteral("runs"))); }
};

[[nodiscard]] bool connectDrives(DriveConsole& dc) {
  dc.connectDrives();
  return QTest::qWaitFor(
      [&] {
        return state(dc) == ControllerState::Connected || state(dc) == ControllerState::Stopped;
      },
      kTimeoutMs);
}

[[nodiscard]] bool arm(DriveConsole& dc) {
  // The Arm button waits for fresh replies of both drives; so does the test.
  if (!QTest::qWaitFor([&] { return dc.canArm(); }, kTimeoutMs)) {
    qWarning("cannot arm: %s\n%s", qPrintable(dc.readinessText()), qPrintable(dc.logText()));
    return false;
  }
  dc.arm();
  return QTest::qWaitFor([&] { return state(dc) == ControllerState::Armed; }, kTimeoutMs);
}

// The short move handed over, both drives connected and armed.
[[nodiscard]] bool armedWithShortMove(DriveConsole& dc) {
  setPlan(dc, shortMove());
  return connectDrives(dc) && arm(dc);
}

// Starts the plan once the console allows it (the swing watched for a period).
[[nodiscard]] bool startWhenAllowed(DriveConsole& dc) {
  if (!QTest::qWaitFor([&] { return dc.canStart(); }, kTimeoutMs)) return false;
  dc.startMove();
  return true;
}

// Starts the plan once allowed and waits for that move to finish: moveFinished once more.
[[nodiscard]] bool moveFinishes(DriveConsole& dc, const QSignalSpy& finished) {
  const auto n = finished.count();
  return startWhenAllowed(dc) && QTest::qWaitFor([&] { return finished.count() == n + 1; }, 60000);
}

}  // namespace

class TestDriveOperation : public QObject {
  Q_OBJECT

 private slots:
  void anEStopLatchAndTheTrolleysSurviveDisconnectAndConnect() {
    Console c;
    DriveConsole& dc = c.dc;
    QVERIFY(armedWithShortMove(dc));
    QVERIFY(startWhenAllowed(dc));
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->snapshot().drives[0].actual_position_m > 0.3,
                             kTimeoutMs);
    const auto model0 = dc.adapter()->simModel(0);
    const auto model1 = dc.adapter()->simModel(1);
    dc.emergencyStop();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Stopped, kTimeoutMs);
    const double x1 = position(dc, 0), x2 = position(dc, 1);
    QVERIFY2(x1 > 0.3 && x1 < 1.9, qPrintable(QString::number(x1)));

    dc.disconnectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Disconnected, kTimeoutMs);
    // Still latched while nothing is connected: the console says so and offers no Arm.
    QVERIFY(dc.adapter()->stopLatched());
    QVERIFY(!button(dc, "armButton")->isEnabled());

    QVERIFY(connectDrives(dc));
    // The same trolleys, where the stop left them: not back at 0 m and 6 m.
    QCOMPARE(dc.adapter()->simModel(0), model0);
    QCOMPARE(dc.adapter()->simModel(1), model1);
    QVERIFY(std::abs(position(dc, 0) - x1) < 1e-3);
    QVERIFY(std::abs(position(dc, 1) - x2) < 1e-3);
    QCOMPARE(state(dc), ControllerState::Stopped);
    QVERIFY(dc.adapter()->snapshot().estop_latched);
    // Nothing arms: not the button, not the console, not the adapter behind it.
    QTest::qWait(300);
    QVERIFY(!dc.canArm());
    QVERIFY(!button(dc, "armButton")->isEnabled());
    QVERIFY2(dc.readinessText().startsWith(QStringLiteral("Not ready to arm")),
             qPrintable(dc.readinessText()));
    dc.adapter()->arm();
    QTest::qWait(300);
    for (int i = 0; i < 2; ++i) {
      QVERIFY(dc.adapter()->simModel(i)->status(drivers::sim_clock_now()).state !=
              State::OperationEnabled);
    }
    // The plan now starts where trolley 1 stands.
    QVERIFY(std::abs(dc.currentPlan()->commanded_position(0, 0.0) - x1) < 1e-3);

    // Only an explicit fault reset clears it, and the button asks first (no modal dialog: the
    // E-STOP stays live). Cancel keeps the latch.
    QVERIFY(button(dc, "faultResetButton")->isEnabled());
    const auto answer = [](QMessageBox::StandardButton b) {
      QTimer::singleShot(0, [b] {
        QMessageBox* box = nullptr;
        if (!QTest::qWaitFor(
                [&] {
                  for (QDialog* d : open_dialogs())
                    if ((box = qobject_cast<QMessageBox*>(d))) return true;
                  return false;
                },
                kTimeoutMs))
          return;
        box->button(b)->click();
      });
    };
    answer(QMessageBox::Cancel);
    button(dc, "faultResetButton")->click();
    QTest::qWait(300);
    QVERIFY(dc.adapter()->stopLatched());
    QCOMPARE(state(dc), ControllerState::Stopped);
    answer(QMessageBox::Yes);
    button(dc, "faultResetButton")->click();
    QTRY_VERIFY_WITH_TIMEOUT(
        state(dc) == ControllerState::Connected && !dc.adapter()->stopLatched(), kTimeoutMs);
    QVERIFY(arm(dc));
  }

  void changedSettingsKeepALatchedStop() {
    Console c;
    DriveConsole& dc = c.dc;
    QVERIFY(armedWithShortMove(dc));
    dc.emergencyStop();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Stopped, kTimeoutMs);
    dc.disconnectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Disconnected, kTimeoutMs);
    // Other drive settings make another controller; the latch goes with them.
    auto cfg = dc.drivesConfig();
    cfg.spacing_error_limit_m = 0.08;
    QVERIFY(dc.setDrivesConfig(cfg));
    QVERIFY(connectDrives(dc));
    QCOMPARE(state(dc), ControllerState::Stopped);
    QVERIFY(dc.adapter()->stopLatched());
    QVERIFY(!dc.canArm());
    QVERIFY(dc.logText().contains(QStringLiteral("carried over")));
  }

  void aNewSpacingMakesANewSimulatedRigNotHalfOfOne() {
    Console c;
    DriveConsole& dc = c.dc;
    QVERIFY(armedWithShortMove(dc));
    QSignalSpy finished(dc.adapter(), &DriveAdapter::moveFinished);
    QVERIFY(moveFinishes(dc, finished));
    QVERIFY(std::abs(position(dc, 0) - 2.0) < 0.01);
    dc.disarm();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Connected, kTimeoutMs);
    dc.disconnectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Disconnected, kTimeoutMs);
    // Same settings: the trolleys stay where the move left them, connected or not.
    QVERIFY(std::abs(dc.currentPlan()->commanded_position(0, 0.0) - 2.0) < 0.01);
    // The built-in rig follows the crane's spacing: both trolleys anew, 0 m and 5 m.
    Config narrower = shortMove();
    narrower.crane.trolley_spacing = 5.0;
    setPlan(dc, narrower);
    QVERIFY(connectDrives(dc));
    QTRY_VERIFY_WITH_TIMEOUT(dc.canArm(), kTimeoutMs);
    QVERIFY(std::abs(position(dc, 0)) < 1e-6);
    QVERIFY(std::abs(position(dc, 1) - 5.0) < 1e-6);
    // Once the swing has been watched for a period nothing refuses the plan on the new rig.
    QTRY_VERIFY2_WITH_TIMEOUT(
        !dc.verdictPending() && dc.violations().empty(),
        dc.violations().empty() ? "" : dc.violations().front().message.c_str(), kTimeoutMs);
  }

  void disarmDisablesBothWithoutAQuickStop() {
    Console c;
    DriveConsole& dc = c.dc;
    setPlan(dc, shortMove());
    QVERIFY(connectDrives(dc));
    QVERIFY(!button(dc, "disarmButton")->isEnabled());
    QVERIFY(arm(dc));
    QTRY_VERIFY_WITH_TIMEOUT(button(dc, "disarmButton")->isEnabled(), kTimeoutMs);
    button(dc, "disarmButton")->click();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Connected, kTimeoutMs);
    for (int i = 0; i < 2; ++i) {
      const auto m = dc.adapter()->simModel(i);
      QVERIFY(m->status(drivers::sim_clock_now()).state != State::OperationEnabled);
      QVERIFY2(!m->counters().last_quick_stop_t.has_value(), "disarm is not a quick stop");
    }
    QVERIFY(!dc.adapter()->stopLatched());
    QVERIFY(arm(dc));  // nothing to reset
  }

  void trackingAndSpacingErrorsAreADashBeforeArming() {
    Console c;
    DriveConsole& dc = c.dc;
    setPlan(dc, shortMove());
    QVERIFY(connectDrives(dc));
    // Trolley 2 stands at 6 m with no setpoint of ours: there is no error to speak of yet.
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->snapshot().drives[1].link_up, kTimeoutMs);
    QTest::qWait(200);
    for (const char* d : {"detail1", "detail2"}) {
      const QString text = label(dc, d);
      QVERIFY2(text.contains(QStringLiteral("tracking error —")), qPrintable(text));
      QVERIFY2(!text.contains(QStringLiteral("6000")), qPrintable(text));
    }
    QVERIFY2(label(dc, "controllerLabel").contains(QStringLiteral("spacing error —")),
             qPrintable(label(dc, "controllerLabel")));
    // Armed, the errors are against our own setpoints and shown in millimetres.
    QVERIFY(arm(dc));
    QTRY_VERIFY_WITH_TIMEOUT(label(dc, "detail2").contains(QStringLiteral(" mm")), kTimeoutMs);
    QVERIFY2(!label(dc, "detail2").contains(QStringLiteral("6000")),
             qPrintable(label(dc, "detail2")));
    QTRY_VERIFY_WITH_TIMEOUT(!label(dc, "controllerLabel").contains(QStringLiteral("—")),
                             kTimeoutMs);
  }

  void aPredictedSlackRopeRefusesTheStart() {
    Console c;
    DriveConsole& dc = c.dc;
    // The paper's move unshaped on 15 m ropes: the hook loads swing through zero.
    Config slack;
    slack.crane.rope_length = 15.0;
    slack.shaper.type = ShaperType::Unshaped;
    const CaseResult r = run_case(slack);
    QVERIFY2(r.sim.metrics.slack_rope, "the case should predict a slack rope");
    dc.setPlan(slack, r.shaped, r.sim.metrics);
    QTRY_VERIFY_WITH_TIMEOUT(!dc.verdictPending(), kTimeoutMs);
    // The limits alone would pass this move; the plan's own check refuses the slack rope.
    QVERIFY(!dc.violations().empty());
    for (const auto& v : dc.violations())
      QVERIFY2(v.kind == drivers::ViolationKind::SlackRope, v.message.c_str());
    QVERIFY(!dc.loadRefusals().isEmpty());
    QVERIFY2(dc.predictionText().contains(QStringLiteral("slack rope")),
             qPrintable(dc.predictionText()));
    QVERIFY(connectDrives(dc));
    QVERIFY(arm(dc));
    QString why;
    QVERIFY(!dc.canStart(&why));
    QVERIFY2(why.contains(QStringLiteral("slack rope")), qPrintable(why));
    QVERIFY(!button(dc, "startButton")->isEnabled());
    QVERIFY2(dc.readinessText().contains(QStringLiteral("slack rope")),
             qPrintable(dc.readinessText()));
    dc.startMove();
    QVERIFY(dc.logText().contains(QStringLiteral("Start refused")));
    QTest::qWait(300);
    QCOMPARE(state(dc), ControllerState::Armed);
    // Both still hold where they stood: no setpoint of the move reached them.
    for (int i = 0; i < 2; ++i) {
      const auto st = dc.adapter()->simModel(i)->status(drivers::sim_clock_now());
      QVERIFY(std::abs(st.target_position_m - (i == 0 ? 0.0 : 6.0)) < 1e-6);
    }

    // A shaper that keeps the ropes taut passes, and the numbers are shown beside the check.
    Config ok = slack;
    ok.shaper.type = ShaperType::ZVD;
    const CaseResult z = run_case(ok);
    QVERIFY(!z.sim.metrics.slack_rope);
    dc.setPlan(ok, z.shaped, z.sim.metrics);
    QVERIFY(dc.loadRefusals().isEmpty());
    const QString p = dc.predictionText();
    for (const char* part : {"ZVD", "θ1max", "residual", "hook load", "kN"})
      QVERIFY2(p.contains(QString::fromUtf8(part)), qPrintable(p));
    QTRY_VERIFY_WITH_TIMEOUT(dc.canStart(), kTimeoutMs);
  }

  void theEStopSaysWhatItDid() {
    Console c;
    DriveConsole& dc = c.dc;
    dc.emergencyStop();
    const QString log = dc.logText();
    QVERIFY2(log.contains(QStringLiteral("nothing is connected")), qPrintable(log));
    QVERIFY2(!log.contains(QStringLiteral("quick stop sent to both drives")), qPrintable(log));
  }

  void lateControllerCyclesAreAWarning() {
    Console c;
    DriveConsole& dc = c.dc;
    auto* late = dc.findChild<QLabel*>(QStringLiteral("lateCycleLabel"));
    QVERIFY(late);
    QVERIFY(late->text().isEmpty());
    // What the controller pushes when its cycles wake late during a move.
    drivers::Snapshot s;
    s.state = ControllerState::Running;
    s.tracking_valid = true;
    s.cycles = 400;
    s.late_cycles = 12;
    s.cycle_lateness_ms = 35;
    emit dc.adapter()->stateChanged(s);
    QVERIFY2(late->text().contains(QStringLiteral("12 of 400 cycles")), qPrintable(late->text()));
    QVERIFY2(late->text().contains(QStringLiteral("200 ms")), qPrintable(late->text()));
    QVERIFY2(dc.logText().contains(QStringLiteral("12 controller cycles late")),
             qPrintable(dc.logText()));
    // On schedule again (a new move counts from zero): the warning goes.
    s.late_cycles = 0;
    s.cycle_lateness_ms = 0.2;
    emit dc.adapter()->stateChanged(s);
    QVERIFY(late->text().isEmpty());
    // A late cycle now and then is no warning.
    s.late_cycles = 2;
    emit dc.adapter()->stateChanged(s);
    QVERIFY(late->text().isEmpty());
    // The controller's own warning (a drive's watchdog half-way) is shown as well as logged.
    const drivers::Event e = drivers::make_event(
        0, drivers::EventKind::Warning, 1,
        drivers::Text(drivers::texts::kNoSetpointAck,
                      {drivers::Text::drive(1, "trolley2"), "120 ms", "200 ms"}));
    QVERIFY(e.message ==
            "trolley2: no setpoint acknowledged for 120 ms, its watchdog trips at 200 ms");
    emit dc.adapter()->driveEvent(e);
    emit dc.adapter()->stateChanged(s);
    QVERIFY2(late->text().contains(QStringLiteral("no setpoint acknowledged for 120 ms")),
             qPrintable(late->text()));
  }

  void everyMoveWritesARunLogNamedInTheEventLog() {
    Console c;
    DriveConsole& dc = c.dc;
    QVERIFY(armedWithShortMove(dc));
    QSignalSpy finished(dc.adapter(), &DriveAdapter::moveFinished);
    QVERIFY(moveFinishes(dc, finished));
    const auto summary = finished.at(0).at(0).value<drivers::RunSummary>();
    QVERIFY2(summary.completed, summary.stop_message.c_str());
    const QString path = dc.adapter()->lastRunLog();
    QVERIFY2(!path.isEmpty(), qPrintable(dc.logText()));
    QVERIFY(path.startsWith(c.dir.filePath(QStringLiteral("runs"))));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().split('\n');
    QVERIFY2(lines.size() > 20, "one row per cycle");
    QVERIFY(lines.at(0).contains("t_s"));
    QVERIFY2(dc.logText().contains(QDir::toNativeSeparators(path)), qPrintable(dc.logText()));
    // The next move gets a file of its own; the first one stays.
    QCOMPARE(state(dc), ControllerState::Armed);  // a completed move stays armed
    setPlan(dc, shortMove());
    QVERIFY(moveFinishes(dc, finished));
    QVERIFY(dc.adapter()->lastRunLog() != path);
    QVERIFY(QFile::exists(path));
    QVERIFY(QFile::exists(dc.adapter()->lastRunLog()));
  }

  void theEventLogCanBeSaved() {
    Console c;
    DriveConsole& dc = c.dc;
    dc.emergencyStop();
    const QString path = c.dir.filePath(QStringLiteral("events.txt"));
    QString error;
    QVERIFY2(dc.saveLog(path, &error), qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    QVERIFY(text.contains(QStringLiteral("E-STOP pressed")));
    QCOMPARE(text.trimmed(), dc.logText().trimmed());
    QVERIFY(dc.findChild<QPushButton*>(QStringLiteral("saveLogButton")));
    QVERIFY(!dc.saveLog(c.dir.filePath(QStringLiteral("no/such/dir/events.txt")), &error));
  }

  // The jog limit of a new crane (a few simulations of the payload) is computed off the GUI
  // thread; until it is in, a jog is refused, never run with another crane's limit.
  void aNewCranesJogLimitIsComputedOffTheGuiThread() {
    Console c;
    DriveConsole& dc = c.dc;
    QVERIFY(armedWithShortMove(dc));
    QTRY_VERIFY_WITH_TIMEOUT(!dc.adapter()->shaperPending(), kTimeoutMs);
    CraneParams rated = shortMove().crane;
    rated.rating.rated_loads = std::array<double, 2>{20e3, 20e3};
    const Shaper shaper = design_shaper(ShaperType::ZV, compute_periods(rated).linearized_s);
    QSignalSpy said(dc.adapter(), &DriveAdapter::message);
    dc.adapter()->setShaper(shaper, rated);  // returns before the limit is computed
    QVERIFY(dc.adapter()->shaperPending());
    dc.adapter()->jog(0.3);
    QCOMPARE(state(dc), ControllerState::Armed);
    bool refused = false;
    for (const auto& args : said)
      refused |= args.at(0).toString().contains(QStringLiteral("still being computed"));
    QVERIFY(refused);
    QTRY_VERIFY_WITH_TIMEOUT(!dc.adapter()->shaperPending(), kTimeoutMs);
    // A jog waits, as every motion does, until the swing has been watched for a period.
    const double period = compute_periods(rated).linearized_s;
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
          const auto live = drivers::live_state(dc.adapter()->snapshot());
          return live.swing[0] && live.swing[0]->span_s >= period;
        }(),
        kTimeoutMs);
    dc.adapter()->jog(0.3);
    QVERIFY2(QTest::qWaitFor([&] { return state(dc) == ControllerState::Jogging; }, kTimeoutMs),
             qPrintable(dc.logText()));
    dc.adapter()->jog(0.0);
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Armed, kTimeoutMs);
    // A payload that overloads a crane even at rest: no jog at all, and the jog buttons say so
    // (locked, with the crane and its loads) instead of refusing every press.
    CraneParams weak = rated;
    weak.rating.rated_loads = std::array<double, 2>{1e3, 1e3};
    dc.adapter()->setShaper(shaper, weak);
    QTRY_VERIFY_WITH_TIMEOUT(!dc.adapter()->shaperPending(), kTimeoutMs);
    const auto p = dc.adapter()->jogPermission();
    QVERIFY(!p.ok);
    QVERIFY2(p.why.contains(QStringLiteral("crane")), qPrintable(p.why));
    QTRY_VERIFY_WITH_TIMEOUT(!dc.jogPanel()->forwardButton()->isEnabled(), kTimeoutMs);
    QVERIFY2(dc.jogPanel()->statusText().startsWith(QStringLiteral("Jog locked: ")),
             qPrintable(dc.jogPanel()->statusText()));
  }
};

QTEST_MAIN(TestDriveOperation)
#include "test_drive_operation.moc"
