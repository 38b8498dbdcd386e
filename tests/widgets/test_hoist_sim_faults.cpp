// SPDX-License-Identifier: GPL-3.0-or-later
// The Drives tab's simulator faults reach the hoist drives (issue 23): a "Hoist 1", "Hoist 2"
// button per action with hoist drives only, and a hoist's injected fault stops all four drives,
// latched, naming the hoist.
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

#include "drive_console_support.hpp"
#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using drivers::DrivesConfig;
using drivers::cia402::State;

namespace {

constexpr int kTimeoutMs = 20000;

DrivesConfig simHoists() {
  QFile f(QStringLiteral(":/drives/sim-hoists.json"));
  if (!f.open(QIODevice::ReadOnly)) qFatal("no sim-hoists.json");
  return drivers::parse_drives_config(f.readAll().toStdString(), "sim-hoists.json");
}

// The simulator faults' buttons of drive(drive), one per action (inject, drop link, stall).
QList<QPushButton*> simButtons(DriveConsole& dc, int drive) {
  QList<QPushButton*> out;
  for (int a = 0; a < 3; ++a) {
    const QByteArray name = QStringLiteral("sim%1_%2").arg(a).arg(drive + 1).toLatin1();
    out << testing::button(dc, name.constData());
  }
  return out;
}

bool connectAndArm(DriveConsole& dc) {
  dc.connectDrives();
  if (!QTest::qWaitFor([&] { return dc.canArm(); }, kTimeoutMs)) {
    qWarning("cannot arm: %s\n%s", qPrintable(dc.readinessText()), qPrintable(dc.logText()));
    return false;
  }
  dc.arm();
  return QTest::qWaitFor([&] { return testing::state(dc) == ControllerState::Armed; }, kTimeoutMs);
}

}  // namespace

class TestHoistSimFaults : public QObject {
  Q_OBJECT

 private slots:
  // The hoists' buttons come and go with the hoist drives, as their panels do; the trolleys'
  // stay.
  void theHoistButtonsShowWithHoistDrivesOnly() {
    DriveConsole dc;
    for (int d = 0; d < 4; ++d) {
      for (QPushButton* b : simButtons(dc, d)) QCOMPARE(b->isHidden(), d >= 2);
    }
    QVERIFY(dc.setDrivesConfig(simHoists()));
    for (int d = 0; d < 4; ++d) {
      for (QPushButton* b : simButtons(dc, d)) QVERIFY(!b->isHidden());
    }
    QCOMPARE(simButtons(dc, 3).front()->text(), QStringLiteral("Hoist 2"));
    QVERIFY(dc.setDrivesConfig(DrivesConfig{}));
    for (int d = 0; d < 4; ++d) {
      for (QPushButton* b : simButtons(dc, d)) QCOMPARE(b->isHidden(), d >= 2);
    }
  }

  // Hoist 2's fault, injected from its button while armed, is a drive fault of the controller:
  // every drive, trolleys and hoists, leaves operation and the stop latches, naming hoist 2.
  void aHoistsInjectedFaultStopsAllFourDrivesLatched() {
    DriveConsole dc;
    QVERIFY(dc.setDrivesConfig(simHoists()));
    QVERIFY(connectAndArm(dc));
    QTRY_COMPARE_WITH_TIMEOUT(dc.adapter()->snapshot().hoists.size(), std::size_t{2}, kTimeoutMs);
    QSignalSpy stopped(dc.adapter(), &DriveAdapter::stopped);
    simButtons(dc, 3).front()->click();
    QTRY_COMPARE_WITH_TIMEOUT(stopped.count(), 1, kTimeoutMs);
    QTRY_COMPARE_WITH_TIMEOUT(testing::state(dc), ControllerState::Stopped, kTimeoutMs);
    const drivers::Snapshot s = dc.adapter()->snapshot();
    QVERIFY(s.stop_latched);
    QCOMPARE(s.stop_reason, drivers::StopReason::DriveFault);
    QVERIFY2(QString::fromStdString(s.stop_message).contains("hoist2"), s.stop_message.c_str());
    QVERIFY(!s.stop_text.args.empty());
    QCOMPARE(s.stop_text.args.front().kind, drivers::Text::Kind::Drive);
    QCOMPARE(s.stop_text.args.front().value, 3);
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->snapshot().hoists[1].state == State::Fault, kTimeoutMs);
    for (int i = 0; i < 4; ++i) {
      QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->simModel(i)->status(drivers::sim_clock_now()).state !=
                                   State::OperationEnabled,
                               kTimeoutMs);
    }
    QVERIFY(dc.logText().contains("0x2310 injected on hoist 2"));
  }
};

QTEST_MAIN(TestHoistSimFaults)
#include "test_hoist_sim_faults.moc"
