// SPDX-License-Identifier: GPL-3.0-or-later
// The hoist drives on the Drives tab's settings form (issue 23): whether the cranes have them,
// each hoist's transport, limits and rope mapping on the form's "Hoists" page, round-tripping
// through load and applied; the limits and the mapping locked outside commissioning mode;
// validate()'s issues at the hoist's field; and hoists turned on on the form served by the
// built-in simulator.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QSpinBox>
#include <QTabWidget>
#include <QtTest>
#include <cmath>

#include "commissioning_support.hpp"
#include "drive_console_support.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/drives_fields.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using drivers::DrivesConfig;
using drivers::Transport;

namespace {

constexpr int kTimeoutMs = 20000;

template <class W>
W* child(const QWidget& w, const QString& name) {
  auto* c = w.findChild<W*>(name);
  if (!c) qFatal("no %s", qPrintable(name));
  return c;
}

// The box of the form's limit row `row` (fields::kLimits' rows the tab shows) of drive(i).
QDoubleSpinBox* limit(const DriveConsole& dc, int row, int i) {
  return child<QDoubleSpinBox>(dc, QStringLiteral("limit%1_%2").arg(row).arg(i + 1));
}

// The row of `key` among the limits the tab shows (the boxes' "limit<row>_<drive>").
int limitRow(const char* key) {
  int row = 0;
  for (const auto& f : drivers::fields::kLimits) {
    if (f.tab != drivers::DriveTabPlace::PerTrolley) continue;
    if (std::string_view(f.key) == key) return row;
    ++row;
  }
  qFatal("%s is not on the form", key);
}

DrivesConfig simHoists() {
  QFile f(QStringLiteral(":/drives/sim-hoists.json"));
  if (!f.open(QIODevice::ReadOnly)) qFatal("no sim-hoists.json");
  return drivers::parse_drives_config(f.readAll().toStdString(), "sim-hoists.json");
}

// sim-hoists.json with everything the form shows of the hoists set apart from the defaults and
// from each other: a Modbus TCP hoist 2, other limits, a jog speed, a reversed rope with an
// offset, the hoists first in the file.
DrivesConfig distinctHoists() {
  DrivesConfig c = simHoists();
  drivers::DriveConfig& h2 = c.drive(3);
  h2.transport = Transport::Tcp;
  h2.tcp.host = "10.0.0.7";
  h2.tcp.port = 1502;
  h2.unit_id = 9;
  h2.limits.travel_min_m = 1.5;
  h2.limits.travel_max_m = 25;
  h2.limits.max_speed_m_s = 0.35;
  h2.limits.jog_speed_m_s = 0.2;
  c.drive(2).limits.max_acceleration_m_s2 = 0.25;
  (*c.hoists)[1].rope = {0.4, -1};
  (*c.hoists)[0].rope.offset_m = 1.25;
  c.file_index = {2, 3, 0, 1};
  return c;
}

QString json(const DrivesConfig& c) {
  return QString::fromStdString(drivers::to_json_text(c));
}

QCheckBox* hoistsBox(const DriveConsole& dc) {
  return child<QCheckBox>(dc, QStringLiteral("hoistDrives"));
}

// Every box of the hoists' page that commissioning guards: the limits and the rope mapping.
QList<QWidget*> guardedHoistBoxes(const DriveConsole& dc) {
  QList<QWidget*> out;
  int row = 0;
  for (const auto& f : drivers::fields::kLimits) {
    if (f.tab != drivers::DriveTabPlace::PerTrolley) continue;
    if (f.commissioning) out << limit(dc, row, 2) << limit(dc, row, 3);
    ++row;
  }
  for (const char* name : {"rope0_3", "rope0_4", "ropeDirection3", "ropeDirection4"})
    out << child<QWidget>(dc, QString::fromLatin1(name));
  return out;
}

}  // namespace

class TestHoistSettings : public QObject {
  Q_OBJECT

 private slots:
  // A drives file's hoists shown and given back as they were; an edit lands in its hoist.
  void theHoistsRoundTripThroughTheForm() {
    DriveConsole dc;
    const DrivesConfig given = distinctHoists();
    QVERIFY(drivers::validate(given).empty());
    QVERIFY(dc.setDrivesConfig(given));
    QVERIFY(hoistsBox(dc)->isChecked());
    QCOMPARE(child<QComboBox>(dc, "transport4")->currentData().toInt(),
             static_cast<int>(Transport::Tcp));
    QCOMPARE(limit(dc, limitRow("max_speed_m_s"), 3)->value(), 0.35);
    QCOMPARE(child<QDoubleSpinBox>(dc, "rope0_3")->value(), 1.25);
    QCOMPARE(json(dc.drivesConfig()), json(given));

    testing::enterCommissioning(dc.commissioning());
    limit(dc, limitRow("max_speed_m_s"), 2)->setValue(0.45);
    child<QDoubleSpinBox>(dc, "rope0_4")->setValue(-0.5);
    child<QComboBox>(dc, "ropeDirection3")->setCurrentIndex(1);  // reversed
    child<QComboBox>(dc, "transport3")->setCurrentIndex(2);      // Modbus RTU
    const DrivesConfig out = dc.drivesConfig();
    QCOMPARE(out.drive(2).limits.max_speed_m_s, 0.45);
    QCOMPARE(out.drive(3).limits.max_speed_m_s, 0.35);
    QCOMPARE(out.drives[0].limits.max_speed_m_s, given.drives[0].limits.max_speed_m_s);
    QCOMPARE((*out.hoists)[1].rope.offset_m, -0.5);
    QCOMPARE((*out.hoists)[1].rope.direction, -1);
    QCOMPARE((*out.hoists)[0].rope.direction, -1);
    QCOMPARE((*out.hoists)[0].rope.offset_m, 1.25);
    QCOMPARE(out.drive(2).transport, Transport::Rtu);
    QCOMPARE(out.drive(3).transport, Transport::Tcp);
    // Each change is the commissioning record's, under the hoist's path in the file.
    QStringList logged;
    for (const SettingChange& c : dc.commissioning()->changes())
      logged << QString::fromStdString(c.field);
    QVERIFY2(logged.contains("drives[0].limits.max_speed_m_s"), qPrintable(logged.join(' ')));
    QVERIFY2(logged.contains("drives[1].rope_length.offset_m"), qPrintable(logged.join(' ')));
    QVERIFY2(logged.contains("drives[0].rope_length.direction"), qPrintable(logged.join(' ')));
  }

  // Turned on, two simulated hoists at the case's ropes; turned off, the trolleys as they were.
  void turningTheHoistsOnAddsTheSimulatorsAndOffRemovesThem() {
    DriveConsole dc;
    Config c = testing::shortMove();
    c.crane.rope_length = 8;
    testing::setPlan(dc, c);
    const DrivesConfig before = dc.drivesConfig();
    QVERIFY(!before.hoists);
    QVERIFY(!hoistsBox(dc)->isChecked());
    QVERIFY(!limit(dc, 0, 2)->isEnabledTo(&dc));  // greyed: what turning them on adds
    QVERIFY(!hoistsBox(dc)->isEnabledTo(&dc));    // the engineer's step
    testing::enterCommissioning(dc.commissioning());
    QVERIFY(hoistsBox(dc)->isEnabledTo(&dc));
    hoistsBox(dc)->setChecked(true);
    DrivesConfig on = dc.drivesConfig();
    QCOMPARE(on.drive_count(), 4);
    DrivesConfig expected = before;
    drivers::add_sim_hoists(expected, {8.0, 8.0});
    QCOMPARE(json(on), json(expected));
    QVERIFY(drivers::validate(on).empty());
    hoistsBox(dc)->setChecked(false);
    QCOMPARE(json(dc.drivesConfig()), json(before));
  }

  // Outside commissioning mode the hoists' limits and rope mappings cannot be edited, nor hoist
  // drives added or removed; their transports can, as the trolleys' can.
  void hoistLimitsAndRopeMappingAreLockedOutsideCommissioning() {
    DriveConsole dc;
    QVERIFY(dc.setDrivesConfig(simHoists()));
    const QList<QWidget*> guarded = guardedHoistBoxes(dc);
    QCOMPARE(guarded.size(), 2 * 6 + 4);  // every limit row is commissioning's
    for (QWidget* w : guarded) QVERIFY2(!w->isEnabledTo(&dc), qPrintable(w->objectName()));
    QVERIFY(child<QComboBox>(dc, "transport3")->isEnabledTo(&dc));
    QVERIFY(!hoistsBox(dc)->isEnabledTo(&dc));  // adding or removing hoist drives too
    testing::enterCommissioning(dc.commissioning());
    QVERIFY(hoistsBox(dc)->isEnabledTo(&dc));
    QVERIFY(dc.commissioning()->active());
    for (QWidget* w : guarded) QVERIFY2(w->isEnabledTo(&dc), qPrintable(w->objectName()));
  }

  // validate()'s issue of a hoist's field at that field's box (by the hoist's place in the
  // file), not at the trolley's of the same row.
  void aHoistsIssueIsShownAtItsField() {
    DriveConsole dc;
    QVERIFY(dc.setDrivesConfig(distinctHoists()));  // hoist 1 is the file's drives[0]
    testing::enterCommissioning(dc.commissioning());
    const int max = limitRow("travel_max_m");
    QDoubleSpinBox* hoist1 = limit(dc, max, 2);
    QVERIFY(hoist1->toolTip().isEmpty() && hoist1->styleSheet().isEmpty());
    hoist1->setValue(1.0);  // below its travel min, 2 m
    const auto issues = drivers::validate(dc.drivesConfig());
    QVERIFY(!issues.empty());
    QCOMPARE(issues.front().field, std::string("drives[0].limits.travel_max_m"));
    QVERIFY2(hoist1->toolTip().contains(QStringLiteral("Travel max")),
             qPrintable(hoist1->toolTip()));
    QVERIFY(!hoist1->styleSheet().isEmpty());
    QVERIFY(limit(dc, max, 0)->styleSheet().isEmpty());  // trolley 1, drives[2] of this file
    QVERIFY(limit(dc, max, 3)->styleSheet().isEmpty());
    hoist1->setValue(30.0);
    QVERIFY(drivers::validate(dc.drivesConfig()).empty());
    QVERIFY(hoist1->styleSheet().isEmpty());
  }

  // Hoists turned on on the form: the console's drives are four, the Drives tab's hoist panels
  // show, and the built-in simulator serves both hoists at the case's ropes; turned off again
  // (only while disconnected), two.
  void enablingTheHoistsGivesTheConsoleFourDrivesOnTheSimulator() {
    DriveConsole dc;
    Config c = testing::shortMove();
    c.crane.rope_length = 8;
    testing::setPlan(dc, c);
    auto* box3 = child<QGroupBox>(dc, "driveBox3");
    QVERIFY(box3->isHidden());
    testing::enterCommissioning(dc.commissioning());
    hoistsBox(dc)->setChecked(true);
    QCOMPARE(dc.drivesConfig().drive_count(), 4);
    QVERIFY(dc.commissioning()->changes().size() >= 1u);
    QCOMPARE(dc.commissioning()->changes().back().field, std::string("hoists"));
    QVERIFY(!box3->isHidden() && !child<QGroupBox>(dc, "driveBox4")->isHidden());

    dc.connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(testing::state(dc), ControllerState::Connected, kTimeoutMs);
    QVERIFY(!hoistsBox(dc)->isEnabled());  // the form is locked while connected
    QTRY_COMPARE_WITH_TIMEOUT(dc.adapter()->snapshot().hoists.size(), std::size_t{2}, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(dc.adapter()->snapshot().hoists[1].rope_length_m.has_value(),
                             kTimeoutMs);
    for (const drivers::DriveSnapshot& h : dc.adapter()->snapshot().hoists)
      QVERIFY2(std::abs(*h.rope_length_m - 8.0) < 1e-6,
               qPrintable(QString::number(*h.rope_length_m)));
    dc.disconnectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(testing::state(dc), ControllerState::Disconnected, kTimeoutMs);

    QVERIFY(hoistsBox(dc)->isEnabled());
    hoistsBox(dc)->setChecked(false);
    QCOMPARE(dc.drivesConfig().drive_count(), 2);
    QVERIFY(box3->isHidden());
    dc.connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(testing::state(dc), ControllerState::Connected, kTimeoutMs);
    QCOMPARE(dc.adapter()->snapshot().hoists.size(), std::size_t{0});
    dc.disconnectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(testing::state(dc), ControllerState::Disconnected, kTimeoutMs);
  }
};

QTEST_MAIN(TestHoistSettings)
#include "test_hoist_settings.moc"
