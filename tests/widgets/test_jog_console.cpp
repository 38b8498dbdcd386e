// SPDX-License-Identifier: GPL-3.0-or-later
// The console's jog (keys and hold-to-run buttons) and its absolute targets on the in-process
// simulated drives: both trolleys jog together, stop after release where the console said, and
// nothing moves while disarmed.
#include <qcustomplot.h>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>
#include <functional>
#include <optional>

#include "drive_console_support.hpp"
#include "dualcrane/config.hpp"
#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/jog_panel.hpp"
#include "dualcrane/widgets/target_panel.hpp"

using namespace dualcrane;
using drivers::ControllerState;

namespace {

constexpr int kTimeoutMs = 30000;

Config shortMove() {
  return testing::shortMove(ShaperType::ZV);
}
using testing::setPlan;
using testing::state;

drivers::DriveModel::Status model(DriveConsole& dc, int i) {
  return dc.adapter()->simModel(i)->status(drivers::sim_clock_now());
}

bool connectOnly(DriveConsole& dc) {
  dc.connectDrives();
  return QTest::qWaitFor([&] { return state(dc) == ControllerState::Connected && dc.canArm(); },
                         kTimeoutMs);
}

bool connectAndArm(DriveConsole& dc) {
  if (!connectOnly(dc)) {
    qWarning("not connected:\n%s", qPrintable(dc.logText()));
    return false;
  }
  dc.arm();
  if (!QTest::qWaitFor([&] { return state(dc) == ControllerState::Armed; }, kTimeoutMs)) {
    qWarning("not armed:\n%s", qPrintable(dc.logText()));
    return false;
  }
  return true;
}

// The short move handed over, the console shown (at `size` where given), both drives armed.
[[nodiscard]] bool shownAndArmed(DriveConsole& dc, std::optional<QSize> size = std::nullopt) {
  setPlan(dc, shortMove());
  if (size) dc.resize(*size);
  dc.show();
  return connectAndArm(dc);
}

// Where the two simulated trolleys stand.
std::array<double, 2> positions(DriveConsole& dc) {
  return {model(dc, 0).position_m, model(dc, 1).position_m};
}

// Both trolleys at rest: the models' speeds are zero and their setpoints reached.
bool bothAtRest(DriveConsole& dc) {
  for (int i = 0; i < 2; ++i) {
    const auto m = model(dc, i);
    if (std::abs(m.velocity_m_s) > 1e-4 || std::abs(m.position_m - m.target_position_m) > 1e-3)
      return false;
  }
  return true;
}

struct Seen {
  std::optional<double> rest1, rest2;  // the last "will stop at" the snapshots carried
  bool statusSaidIt = false;           // the panel showed "Will stop at x1 = …"
};

// Runs the event loop until the jog run has ended (Armed again), noting what the console said.
bool waitForJogEnd(DriveConsole& dc, Seen& seen) {
  return QTest::qWaitFor(
      [&] {
        const auto& s = dc.adapter()->snapshot();
        if (s.state == ControllerState::Jogging || s.state == ControllerState::Decelerating) {
          if (s.drives[0].predicted_rest_m) seen.rest1 = s.drives[0].predicted_rest_m;
          if (s.drives[1].predicted_rest_m) seen.rest2 = s.drives[1].predicted_rest_m;
          if (dc.jogPanel()->statusLabel()->text().startsWith(QStringLiteral("Will stop at x1 = ")))
            seen.statusSaidIt = true;
        }
        return s.state == ControllerState::Armed && bothAtRest(dc);
      },
      kTimeoutMs);
}

// After a jog of `dir`, both trolleys moved that way by the same distance (the spacing kept)
// and stand where the console said they would.
void checkJogged(DriveConsole& dc, const std::array<double, 2>& before, int dir, const Seen& seen) {
  const std::array<double, 2> after = positions(dc);
  const double d1 = after[0] - before[0], d2 = after[1] - before[1];
  QVERIFY2(dir * d1 > 0.02, qPrintable(QStringLiteral("trolley 1 moved %1 m").arg(d1)));
  QVERIFY2(std::abs(d1 - d2) < 5e-3,
           qPrintable(QStringLiteral("moved %1 vs %2 m").arg(d1).arg(d2)));
  QVERIFY(seen.statusSaidIt);
  QVERIFY(seen.rest1 && seen.rest2);
  // The prediction is the setpoint's exact rest; the simulated drives follow it to within
  // their tracking.
  QVERIFY2(std::abs(*seen.rest1 - after[0]) < 2e-3,
           qPrintable(QStringLiteral("said %1, stands at %2").arg(*seen.rest1).arg(after[0])));
  QVERIFY2(std::abs(*seen.rest2 - after[1]) < 2e-3,
           qPrintable(QStringLiteral("said %1, stands at %2").arg(*seen.rest2).arg(after[1])));
  const auto& s = dc.adapter()->snapshot();
  QVERIFY2(!s.stop_latched, s.stop_message.c_str());
}

}  // namespace

class TestJogConsole : public QObject {
  Q_OBJECT

 private slots:
  void arrowKeysJogWhileHeldAndStopBothOnRelease() {
    DriveConsole dc;
    QVERIFY(shownAndArmed(dc, QSize(1280, 720)));
    const std::array<double, 2> before = positions(dc);
    QWidget* target = dc.jogPanel();
    QTest::keyPress(target, Qt::Key_Right);
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Jogging, kTimeoutMs);
    QCOMPARE(dc.jogPanel()->held(), 1);
    // An auto-repeated press (the key held down) changes nothing.
    QKeyEvent repeat(QEvent::KeyPress, Qt::Key_Right, Qt::NoModifier, QString(), true);
    QCoreApplication::sendEvent(target, &repeat);
    QCOMPARE(dc.jogPanel()->held(), 1);
    // Held for longer than the controller's jog heartbeat: the panel keeps re-sending.
    QTest::qWait(1200);
    QCOMPARE(state(dc), ControllerState::Jogging);
    QVERIFY(dc.adapter()->snapshot().jog_command > 0);
    QTest::keyRelease(target, Qt::Key_Right);
    QCOMPARE(dc.jogPanel()->held(), 0);
    Seen seen;
    QVERIFY2(waitForJogEnd(dc, seen), qPrintable(dc.logText()));
    checkJogged(dc, before, 1, seen);
    QVERIFY(dc.adapter()->snapshot().stop_reason != drivers::StopReason::JogTimeout);
  }

  void holdToRunButtonsJogAndStopBothOnRelease() {
    DriveConsole dc;
    QVERIFY(shownAndArmed(dc, QSize(1280, 720)));
    const std::array<double, 2> before = positions(dc);
    dc.jogPanel()->setFraction(0.3);
    QPushButton* back = dc.jogPanel()->backButton();
    QTRY_VERIFY_WITH_TIMEOUT(back->isEnabled(), kTimeoutMs);
    QTest::mousePress(back, Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Jogging, kTimeoutMs);
    QTest::qWait(1000);
    QVERIFY(std::abs(dc.adapter()->snapshot().jog_command + 0.3) < 1e-9);
    QTest::mouseRelease(back, Qt::LeftButton);
    Seen seen;
    QVERIFY2(waitForJogEnd(dc, seen), qPrintable(dc.logText()));
    checkJogged(dc, before, -1, seen);
  }

  void windowDeactivationLetsGo() {
    DriveConsole dc;
    QVERIFY(shownAndArmed(dc));
    QTest::keyPress(dc.jogPanel(), Qt::Key_Left);
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Jogging, kTimeoutMs);
    QEvent deactivate(QEvent::WindowDeactivate);
    QCoreApplication::sendEvent(dc.window(), &deactivate);
    QCOMPARE(dc.jogPanel()->held(), 0);
    Seen seen;
    QVERIFY2(waitForJogEnd(dc, seen), qPrintable(dc.logText()));
    // Released by the panel (a shaped stop commanded), not by the missing heartbeat.
    QVERIFY(dc.adapter()->snapshot().stop_reason != drivers::StopReason::JogTimeout);
  }

  void joystickJogsProportionallyAndItsLossStopsBoth() {
    DriveConsole dc;
    QVERIFY(shownAndArmed(dc));
    const std::array<double, 2> before = positions(dc);
    JogPanel* j = dc.jogPanel();
    j->setFraction(0.5);
    // What the evdev reader reports: half deflection with the dead-man held.
    j->joystickCommand(0.5);
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Jogging, kTimeoutMs);
    QTest::qWait(900);  // longer than the heartbeat: the panel re-sends the stick's command
    QCOMPARE(state(dc), ControllerState::Jogging);
    QVERIFY(std::abs(dc.adapter()->snapshot().jog_command - 0.25) < 1e-9);
    j->joystickLost();
    QVERIFY(dc.logText().contains(QStringLiteral("Joystick lost")));
    Seen seen;
    QVERIFY2(waitForJogEnd(dc, seen), qPrintable(dc.logText()));
    checkJogged(dc, before, 1, seen);
  }

  void jogIsRefusedWhileDisarmed() {
    DriveConsole dc;
    setPlan(dc, shortMove());
    dc.show();
    QVERIFY(connectOnly(dc));
    const std::array<double, 2> before{model(dc, 0).target_position_m,
                                       model(dc, 1).target_position_m};
    QVERIFY(!dc.jogPanel()->forwardButton()->isEnabled());
    QVERIFY2(dc.jogPanel()->statusText().startsWith(QStringLiteral("Jog locked: not armed")),
             qPrintable(dc.jogPanel()->statusText()));
    QTest::keyPress(dc.jogPanel(), Qt::Key_Right);
    QTest::qWait(300);
    QTest::keyRelease(dc.jogPanel(), Qt::Key_Right);
    QVERIFY2(dc.logText().contains(QStringLiteral("Jog refused: not armed")),
             qPrintable(dc.logText()));
    QCOMPARE(state(dc), ControllerState::Connected);
    for (int i = 0; i < 2; ++i)
      QCOMPARE(model(dc, i).target_position_m, before[static_cast<std::size_t>(i)]);
  }

  void goToTargetMovesBothFromWhereTheyStand() {
    DriveConsole dc;
    setPlan(dc, shortMove());
    QVERIFY(connectAndArm(dc));
    TargetPanel* t = dc.targetPanel();
    const auto r = t->range();
    QVERIFY(r.min_m < r.max_m);
    QVERIFY(t->rangeLabel()->text().contains(QString::number(r.max_m, 'f', 3)));
    const double x1 = model(dc, 0).position_m + 1.0;
    const double spacing = model(dc, 1).position_m - model(dc, 0).position_m;
    t->targetField()->setValue(x1);
    QVERIFY(t->goButton()->isEnabled());
    // A go-to passes the start gate as a move does: the swing is watched for a period first.
    QTRY_VERIFY_WITH_TIMEOUT(dc.canStart(), kTimeoutMs);
    t->goToTarget();  // chooses it: the console's Start runs it, once its verdict is in
    QCOMPARE(dc.nextMotion().purpose, drivers::MotionPurpose::GoTo);
    QTRY_VERIFY_WITH_TIMEOUT(dc.canStart(), kTimeoutMs);
    dc.startMove();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Running, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(state(dc) == ControllerState::Armed && bothAtRest(dc), kTimeoutMs);
    QVERIFY(std::abs(model(dc, 0).position_m - x1) < 2e-3);
    QVERIFY(std::abs(model(dc, 1).position_m - (x1 + spacing)) < 2e-3);
    // A target outside the range is refused with the range named, nothing sent.
    QString why;
    QVERIFY(!t->targetPlan(r.max_m + 1.0, &why));
    QVERIFY2(why.contains(QStringLiteral("target x1")), qPrintable(why));
    // Back to where that run began.
    QVERIFY(t->returnX1());
    QVERIFY(std::abs(*t->returnX1() - (x1 - 1.0)) < 2e-3);
    QVERIFY(t->returnButton()->isEnabled());
    t->returnToStart();
    QCOMPARE(dc.nextMotion().purpose, drivers::MotionPurpose::Return);
    QTRY_VERIFY_WITH_TIMEOUT(dc.canStart(), kTimeoutMs);
    dc.startMove();
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Running, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(state(dc) == ControllerState::Armed && bothAtRest(dc), kTimeoutMs);
    QVERIFY(std::abs(model(dc, 0).position_m - (x1 - 1.0)) < 2e-3);
  }

  // A quick stop while cruising leaves the load swinging (the paper's crane, 10 m ropes); once
  // reset and armed, the Settle button plans from trolley 1's readings while standing and its
  // move cancels the swing: what the sensor then measures over a full period is at least five
  // times smaller, as `dualcrane run --settle` achieves on dualcrane-drivesim. Waits on the
  // adapter's signals only.
  void settleButtonCancelsTheSwingAStopLeft() {
    DriveConsole dc;
    setPlan(dc, shortMove());
    DriveAdapter* a = dc.adapter();
    QSignalSpy snap(a, &DriveAdapter::stateChanged);
    const auto until = [&](const std::function<bool()>& done) {
      while (!done()) {
        if (!snap.wait(kTimeoutMs)) return false;
      }
      return true;
    };
    QVERIFY(connectAndArm(dc));
    QTRY_VERIFY_WITH_TIMEOUT(dc.canStart(), kTimeoutMs);  // the swing watched for a period
    dc.startMove();
    // Cruising at 0.5 m/s: the quick stop (3 m/s^2) throws the load into a swing of about
    // v omega / g = 2.8 deg.
    QVERIFY(until([&] { return std::abs(a->snapshot().drives[0].actual_velocity_m_s) > 0.45; }));
    dc.emergencyStop();
    QVERIFY(until([&] { return state(dc) == ControllerState::Stopped; }));
    dc.faultReset();
    QVERIFY(until([&] { return state(dc) == ControllerState::Connected && dc.canArm(); }));
    dc.arm();
    QVERIFY(until([&] { return state(dc) == ControllerState::Armed; }));
    TargetPanel* t = dc.targetPanel();
    // Readings over the 1.5 swing periods the fit takes, standing (stopped, reset, armed).
    const double period = compute_periods(dc.currentPlan()->crane.value()).linearized_s;
    const double cycle = a->drivesConfig().cycle_period_s();
    QVERIFY(until([&] {
      return static_cast<double>(t->readings()) * cycle >= 1.5 * period &&
             t->settlePlan().has_value();
    }));
    QVERIFY(t->settleButton()->isEnabled());
    const double before = t->settlePlan()->swing.amplitude_deg;
    QVERIFY2(before > 1.0, qPrintable(QStringLiteral("swing %1 deg").arg(before)));
    QSignalSpy finished(a, &DriveAdapter::moveFinished);
    // Plan settle chooses it: nothing moves; the Move panel shows the settle and the live plot
    // its predicted swing (from the measured one, decaying) before Start.
    QTest::mouseClick(t->settleButton(), Qt::LeftButton);
    QCOMPARE(dc.nextMotion().purpose, drivers::MotionPurpose::Settle);
    QCOMPARE(state(dc), ControllerState::Armed);
    auto* planLabel = dc.findChild<QLabel*>(QStringLiteral("planLabel"));
    QVERIFY2(planLabel->text().startsWith(QStringLiteral("Next: Settle — ")),
             qPrintable(planLabel->text()));
    QVERIFY(
        until([&] { return dc.livePlot()->graph(dc.predictedSwingGraph())->dataCount() > 50; }));
    auto* start = dc.findChild<QPushButton*>(QStringLiteral("startButton"));
    QVERIFY(until([&] { return start->isEnabled(); }));
    QCOMPARE(state(dc), ControllerState::Armed);
    QTest::mouseClick(start, Qt::LeftButton);
    QVERIFY2(finished.wait(kTimeoutMs), qPrintable(dc.logText()));
    const auto summary = finished.front().front().value<drivers::RunSummary>();
    QVERIFY2(summary.completed, summary.stop_message.c_str());
    QVERIFY(dc.logText().contains(QStringLiteral("Settle: measured swing")));
    // The live plot draws the measured swing about its centre before the move (the rope's rest
    // angle as the sensor sees it), not from the move's first reading: settled, it ends near
    // zero wherever the swing stood when the settle began.
    QCPGraph* measured = dc.livePlot()->graph(dc.measuredSwingGraph());
    QVERIFY(measured->dataCount() > 10);
    const double last = (measured->data()->constEnd() - 1)->value;
    QVERIFY2(std::abs(last) < 0.35 * before,
             qPrintable(QStringLiteral("ends at %1 deg, swing was %2 deg").arg(last).arg(before)));
    // Standing again: trolley 1's readings over one full swing period.
    const auto from = a->snapshot().total_cycles;
    double lo = 1e300, hi = -1e300;
    QVERIFY(until([&] {
      const auto& s = a->snapshot();
      if (s.drives[0].theta_meas_deg) {
        lo = std::min(lo, *s.drives[0].theta_meas_deg);
        hi = std::max(hi, *s.drives[0].theta_meas_deg);
      }
      return static_cast<double>(s.total_cycles - from) * cycle > period;
    }));
    const double after = (hi - lo) / 2;
    qInfo("settle in the studio: measured %.3f deg, residual %.3f deg over one period, ratio %.1f",
          before, after, before / after);
    QVERIFY2(before >= 5 * after,
             qPrintable(QStringLiteral("%1 deg before, %2 deg after").arg(before).arg(after)));
  }

  // Hoist drives: the hoist row is shown and Page Up taken; Shift+Page Up jogs crane 1's hook
  // alone (its hoist moves, crane 2's stays), kept up past the heartbeat, and letting go brings
  // it to rest with the jog back in Armed. Without hoist drives neither.
  void pageUpJogsTheHooksOfTheChosenCranes() {
    DriveConsole dc;
    JogPanel* j = dc.jogPanel();
    setPlan(dc, shortMove());
    dc.show();
    QVERIFY(!j->hoistsShown());
    QVERIFY(j->raiseButton()->isHidden());
    QVERIFY(j->takesKey(j, Qt::Key_Right));
    QVERIFY(!j->takesKey(j, Qt::Key_PageUp));
    drivers::DrivesConfig cfg = dc.drivesConfig();
    drivers::add_sim_hoists(cfg);
    QString error;
    QVERIFY2(dc.setDrivesConfig(cfg, &error), qPrintable(error));
    QVERIFY(j->hoistsShown());
    QVERIFY(!j->raiseButton()->isHidden());
    QVERIFY(j->takesKey(j, Qt::Key_PageUp));
    QVERIFY(connectAndArm(dc));
    // The ropes as the controller measures them: each hoist's position through its mapping.
    const auto rope = [&](std::size_t k) {
      const auto& h = dc.adapter()->snapshot().hoists;
      return h.size() == 2 && h[k].rope_length_m ? *h[k].rope_length_m : NAN;
    };
    QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(rope(0)) && std::isfinite(rope(1)), kTimeoutMs);
    const double l1 = rope(0), l2 = rope(1);
    j->setFraction(0.5);
    QTest::keyPress(j, Qt::Key_PageUp, Qt::ShiftModifier);
    QTRY_COMPARE_WITH_TIMEOUT(state(dc), ControllerState::Jogging, kTimeoutMs);
    QCOMPARE(j->hoistHeld(), 1);
    QTest::qWait(1200);  // longer than the heartbeat: the panel keeps re-sending
    QCOMPARE(state(dc), ControllerState::Jogging);
    const auto c = dc.adapter()->snapshot().hoist_jog_command;
    QVERIFY2(std::abs(c[0] - 0.5) < 1e-9 && c[1] == 0.0,
             qPrintable(QStringLiteral("%1, %2").arg(c[0]).arg(c[1])));
    QVERIFY2(j->statusLabel()->text().contains(QStringLiteral("Raising crane 1's hook")),
             qPrintable(j->statusLabel()->text()));
    QTest::keyRelease(j, Qt::Key_PageUp, Qt::ShiftModifier);
    QCOMPARE(j->hoistHeld(), 0);
    QVERIFY2(QTest::qWaitFor(
                 [&] {
                   const auto& h = dc.adapter()->snapshot().hoists;
                   return state(dc) == ControllerState::Armed && h.size() == 2 &&
                          std::abs(h[0].actual_velocity_m_s) < 1e-4;
                 },
                 kTimeoutMs),
             qPrintable(dc.logText()));
    QVERIFY2(rope(0) < l1 - 0.02, qPrintable(QStringLiteral("%1 -> %2 m").arg(l1).arg(rope(0))));
    QVERIFY2(std::abs(rope(1) - l2) < 1e-4,
             qPrintable(QStringLiteral("%1 -> %2 m").arg(l2).arg(rope(1))));
    const auto& s = dc.adapter()->snapshot();
    QVERIFY2(!s.stop_latched, s.stop_message.c_str());
    QVERIFY(s.stop_reason != drivers::StopReason::JogTimeout);
    dc.disconnectDrives();
  }

  void plansCarryTheCrane() {
    DriveConsole dc;
    Config c = shortMove();
    setPlan(dc, c);
    const auto plan = dc.currentPlan();
    QVERIFY(plan);
    QVERIFY(plan->crane.has_value());
    QCOMPARE(plan->crane->trolley_spacing, c.crane.trolley_spacing);
    const auto to = dc.targetPanel()->targetPlan(plan->start_m[0] + 0.5);
    QVERIFY(to && to->crane.has_value());
  }
};

QTEST_MAIN(TestJogConsole)
#include "test_jog_console.moc"
