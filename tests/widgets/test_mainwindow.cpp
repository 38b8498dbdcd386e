// SPDX-License-Identifier: GPL-3.0-or-later
// The main window end to end: edits reach the plots and numbers, refused input stays refused
// and leaves the last valid preview, the E-STOP reaches both drives from the keyboard.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QSignalSpy>
#include <QTabWidget>
#include <QToolButton>
#include <QtTest>
#include <cmath>
#include <numbers>

#include "commissioning_support.hpp"
#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/widgets/comparison_model.hpp"
#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/design_panel.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/metrics_panel.hpp"
#include "dualcrane/widgets/move_panel.hpp"
#include "dualcrane/widgets/period_display.hpp"
#include "dualcrane/widgets/sensitivity_plot.hpp"
#include "dualcrane/widgets/swing_plot.hpp"
#include "dualcrane/widgets/trolley_plot.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using dualcrane::testing::Studio;

namespace {

// The largest |y| of a curve: a cheap fingerprint of what the plot draws.
double peak(QCPGraph* g) {
  double m = 0;
  for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
    m = std::max(m, std::abs(it->value));
  return m;
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void startsWithThePaperCasePreviewed() {
    Studio s;
    QVERIFY(s.waitSettled());
    const auto& r = *s->shownPreview();
    QCOMPARE(r.config.crane.trolley_spacing, 6.0);
    QCOMPARE(r.config.shaper.type, ShaperType::ZVD);
    QVERIFY(r.computed_off_gui_thread);
    // The comparison covers the baseline and every shaper, like the paper's Table 1.
    QCOMPARE(s->comparisonTable()->comparisonModel()->rowCount(),
             static_cast<int>(all_shaper_types().size()) + 1);
    QVERIFY(s->validityText().contains(QStringLiteral("Valid")));
    QVERIFY2(s->periodsText().contains(QStringLiteral("4.0")), qPrintable(s->periodsText()));
    // ZVD designed for the exact period removes almost all residual swing.
    QVERIFY(r.shaped.sim.metrics.theta1_res < 0.1 * r.unshaped.sim.metrics.theta1_res);
  }

  void editingAFieldUpdatesPlotsAndMetrics() {
    Studio s;
    QVERIFY(s.waitSettled());
    const auto before = s->shownPreview();
    const double swing_before = peak(s->swingPlot()->curve(0, 1));
    const QString metric_before = s->metricsPanel()->shapedText(MetricsPanel::kTheta1Max);
    const QString period_card_before =
        s->designPanel()->periodDisplay()->valueText(PeriodModel::Linearized);
    QSignalSpy shown(s.window.get(), &MainWindow::previewShown);

    s.type(QStringLiteral("crane.rope_length"), 6.0);

    QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1 && s.settled(),
                             dualcrane::testing::kPreviewTimeoutMs);
    const auto after = s->shownPreview();
    QVERIFY(after != before);
    QCOMPARE(after->config.crane.rope_length, 6.0);
    // Shorter ropes swing faster: the exact period drops, and every view follows.
    QVERIFY(after->shaped.plant_periods.linearized_s < before->shaped.plant_periods.linearized_s);
    QVERIFY(peak(s->swingPlot()->curve(0, 1)) != swing_before);
    QVERIFY(s->metricsPanel()->shapedText(MetricsPanel::kTheta1Max) != metric_before);
    QVERIFY(s->designPanel()->periodDisplay()->valueText(PeriodModel::Linearized) !=
            period_card_before);
    // The table shows the new case, not the old one.
    auto* m = s->comparisonTable()->comparisonModel();
    const int zvd = m->rowOf(ShaperType::ZVD);
    QCOMPARE(m->data(m->index(zvd, ComparisonModel::kDelay), ComparisonModel::SortRole).toDouble(),
             after->shaped.shaper.duration());
    QVERIFY(s->isWindowModified());
  }

  void anInvalidValueIsRefusedAtTheFieldAndLeavesTheLastPreview() {
    Studio s;
    QVERIFY(s.waitSettled());
    const auto last = s->shownPreview();
    const auto generation = s->previewController()->requestedGeneration();
    const QString metric = s->metricsPanel()->shapedText(MetricsPanel::kTheta1Res);

    s.type(QStringLiteral("crane.payload_mass"), -5.0);

    FieldEditor* mass = s->fieldEditor(QStringLiteral("crane.payload_mass"));
    QVERIFY(mass->hasIssue());
    // The core's issue in the UI's words: the field's label, the value and the range.
    QVERIFY2(mass->issue().startsWith(QStringLiteral("Payload mass = -5 kg is out of range")),
             qPrintable(mass->issue()));
    QVERIFY2(mass->issue().contains(QStringLiteral("0.1 ≤ m ≤ 1e+06 kg")),
             qPrintable(mass->issue()));
    QVERIFY(!s->editedConfigValid());
    QVERIFY(s->validityText().contains(QStringLiteral("refused")));
    // Nothing was recomputed from the bad value, now or after the coalescing window.
    QTest::qWait(3 * s->previewController()->coalesceInterval());
    QCOMPARE(s->previewController()->requestedGeneration(), generation);
    QCOMPARE(s->shownPreview(), last);
    QCOMPARE(s->shownPreview()->config.crane.payload_mass, 1000.0);
    QCOMPARE(s->metricsPanel()->shapedText(MetricsPanel::kTheta1Res), metric);
    QCOMPARE(s->lastValidConfig()->crane.payload_mass, 1000.0);

    // Saving a refused case is refused too: the file would not load again.
    QString error;
    QVERIFY(!s->saveConfig(s.dir.filePath(QStringLiteral("bad.json")), &error));
    QVERIFY2(error.contains(QStringLiteral("Payload mass = -5 kg")), qPrintable(error));

    // Fixing the value clears the mark and previews again.
    s.type(QStringLiteral("crane.payload_mass"), 1200.0);
    QVERIFY(!mass->hasIssue());
    QVERIFY(s.waitSettled());
    QCOMPARE(s->shownPreview()->config.crane.payload_mass, 1200.0);
  }

  void unreachableGeometryIsMarkedOnTheSpacingWithTheReason() {
    Studio s;
    QVERIFY(s.waitSettled());
    // Two 10 m ropes cannot hold A1, A2 (2 m apart) with the trolleys 30 m apart.
    FieldEditor* d = s.type(QStringLiteral("crane.trolley_spacing"), 30.0);
    QVERIFY(d->hasIssue());
    // The reachable range and the rule behind it (two 10 m ropes, 2a = 2 m).
    QVERIFY2(d->issue().contains(QStringLiteral("0 < D < 22 m: |D - 2a| < 2l")),
             qPrintable(d->issue()));
    QVERIFY(!s->fieldEditor(QStringLiteral("crane.rope_length"))->hasIssue());
    QCOMPARE(s->shownPreview()->config.crane.trolley_spacing, 6.0);
    // The banner says the plots are the last valid case.
    QVERIFY(s->bannerText().contains(QStringLiteral("last valid")));
    // Lengthening the ropes makes the same spacing reachable: the mark goes, the case runs.
    s.type(QStringLiteral("crane.rope_length"), 20.0);
    QVERIFY(!d->hasIssue());
    QVERIFY(s.waitSettled());
    QCOMPARE(s->shownPreview()->config.crane.trolley_spacing, 30.0);
  }

  void shaperOptionsAreEnabledOnlyWhereTheFamilyUsesThem() {
    Studio s;
    DesignPanel* d = s->designPanel();
    for (ShaperType t : all_shaper_types()) {
      d->setShaperType(t);
      QCOMPARE(d->shaperType(), t);
      QCOMPARE(d->dampingEditor()->isEnabled(), shaper_uses_damping(t));
      QCOMPARE(d->vtolEditor()->isEnabled(), shaper_uses_vtol(t));
    }
    d->setShaperType(ShaperType::EI);
    QVERIFY(s.waitSettled());
    QCOMPARE(s->shownPreview()->config.shaper.type, ShaperType::EI);
    // Vtol is shown in percent but stored as the fraction the config uses.
    s.type(QStringLiteral("shaper.vtol"), 0.10);
    QVERIFY(s.waitSettled());
    QCOMPARE(s->shownPreview()->config.shaper.vtol, 0.10);
  }

  void aTableRowMakesThatShaperCurrent() {
    Studio s;
    QVERIFY(s.waitSettled());
    ComparisonTable* t = s->comparisonTable();
    const int row = t->comparisonModel()->rowOf(ShaperType::MZV);
    const QModelIndex proxy_index = t->model()->index(row, 0);  // sorted by the row order
    QCOMPARE(proxy_index.data(ComparisonModel::ShaperRole).toInt(),
             static_cast<int>(ShaperType::MZV));
    t->setCurrentIndex(proxy_index);
    t->setFocus();
    QTest::keyClick(t, Qt::Key_Return);
    QCOMPARE(s->designPanel()->shaperType(), ShaperType::MZV);
    QVERIFY(s.waitSettled());
    QCOMPARE(s->shownPreview()->config.shaper.type, ShaperType::MZV);
  }

  // A custom sequence is designed for no period: the status bar names the case's own period it
  // is judged against (here the plant's exact one, no design section), not "T = 0", and the
  // sensitivity tab draws it against that period among the other shapers.
  void aCustomShaperIsJudgedAgainstTheCasesPeriod() {
    Studio s;
    QVERIFY(s.waitSettled());
    s->designPanel()->setShaperType(ShaperType::Custom);  // from the shown ZVD's three impulses
    QVERIFY(s.waitSettled());
    const PreviewResult& r = *s->shownPreview();
    QCOMPARE(r.config.shaper.type, ShaperType::Custom);
    const double t_plant = r.shaped.plant_periods.linearized_s;
    QCOMPARE(r.shaped.reference_period_s, t_plant);
    const auto* label = s->findChild<QLabel*>(QStringLiteral("designLabel"));
    QVERIFY(label != nullptr);
    const QString expected = QStringLiteral("Custom: 3 impulses, judged against T = %1 s (exact)")
                                 .arg(t_plant, 0, 'f', 3);
    QVERIFY2(label->text().startsWith(expected), qPrintable(label->text()));
    QVERIFY2(!label->text().contains(QStringLiteral("designed for")), qPrintable(label->text()));
    // The ZVD's impulses, now custom, are still exact at the plant's period.
    QVERIFY(std::abs(s->sensitivityPlot()->operatingRatio() - 1.0) < 1e-12);
    QVERIFY(s->sensitivityPlot()->chosenCurve()->data()->size() > 100);
    QCOMPARE(s->sensitivityPlot()->otherLabels().size(),
             static_cast<int>(all_shaper_types().size()));
  }

  void nominalDesignValuesMoveTheOperatingPoint() {
    Studio s;
    QVERIFY(s.waitSettled());
    QVERIFY(std::abs(s->sensitivityPlot()->operatingRatio() - 1.0) < 1e-9);
    // The paper's Table 2: designed for D = 6 m, the plant has 4.5 m.
    s->designPanel()->designCheck()->setChecked(true);
    QVERIFY(s->fieldEditor(QStringLiteral("design.trolley_spacing")) != nullptr);
    QCOMPARE(s->fieldEditor(QStringLiteral("design.trolley_spacing"))->value(), 6.0);
    s.type(QStringLiteral("crane.trolley_spacing"), 4.5);
    QVERIFY(s.waitSettled());
    const auto& r = *s->shownPreview();
    QVERIFY(r.config.design.has_value());
    QCOMPARE(r.config.design->trolley_spacing, 6.0);
    QVERIFY(std::abs(r.frequency_ratio - 1.0) > 0.01);
    QCOMPARE(s->sensitivityPlot()->operatingRatio(), r.frequency_ratio);
    QVERIFY(r.vibration_at_operating_point > 0.001);
    // The mismatch shows as residual swing the matched design did not have.
    QVERIFY(r.shaped.sim.metrics.theta1_res > 0.005 * std::numbers::pi / 180);
  }

  void escapeAndF12ReachTheEStopFromAnywhere() {
    Studio s;
    QVERIFY(s.waitSettled());
    QSignalSpy estop(s.window.get(), &MainWindow::emergencyStopTriggered);
    // Focus in an editor: Esc still stops.
    s->fieldEditor(QStringLiteral("crane.rope_length"))->spinBox()->setFocus();
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Escape);
    QCOMPARE(estop.count(), 1);
    // F12 from another top-level window (a dialog, say), where window shortcuts do not reach.
    QWidget other;
    other.show();
    QVERIFY(QTest::qWaitForWindowExposed(&other));
    QTest::keyClick(&other, Qt::Key_F12);
    QCOMPARE(estop.count(), 2);
    // The big button itself.
    s->emergencyStopAction()->trigger();
    QCOMPARE(estop.count(), 3);
    QVERIFY(s->driveConsole()->logText().contains(QStringLiteral("E-STOP")));
  }

  void eStopKeyDuringAMoveStopsBothSimulatedDrives() {
    Studio s;
    QVERIFY(s.waitSettled());
    // A short move the default simulated rig accepts.
    s->movePanel()->profileCombo()->setCurrentIndex(
        s->movePanel()->profileCombo()->findData(static_cast<int>(MoveProfile::Trapezoid)));
    s.type(QStringLiteral("move.distance"), 2.0);
    s.type(QStringLiteral("move.max_velocity"), 0.5);
    s.type(QStringLiteral("move.max_acceleration"), 0.5);
    QVERIFY(s.waitSettled());
    s->tabs()->setCurrentIndex(6);  // the drive console gets the newest plan when shown
    DriveConsole* dc = s->driveConsole();
    QVERIFY(dc->currentPlan().has_value());
    QTRY_VERIFY_WITH_TIMEOUT(!dc->verdictPending(), 20000);
    QVERIFY2(dc->violations().empty(), "the short move should pass the default limits");

    DriveAdapter* a = dc->adapter();
    using drivers::ControllerState;
    dc->connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(a->snapshot().state, ControllerState::Connected, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(dc->canArm(), 20000);  // both drives answered since connecting
    dc->arm();
    QTRY_VERIFY_WITH_TIMEOUT(a->snapshot().state == ControllerState::Armed && dc->canStart(),
                             10000);
    dc->startMove();
    QTRY_VERIFY_WITH_TIMEOUT(a->snapshot().drives[0].actual_velocity_m_s > 0.1 &&
                                 a->snapshot().drives[1].actual_velocity_m_s > 0.1,
                             10000);

    // The chip beside the E-STOP tells every tab that the trolleys are moving.
    auto* chip = s->findChild<QToolButton*>(QStringLiteral("driveStateChip"));
    QVERIFY(chip);
    QTRY_VERIFY_WITH_TIMEOUT(chip->text().contains(QStringLiteral("MOVING")), 5000);

    s->activateWindow();
    QTest::keyClick(s.window.get(), Qt::Key_Escape);

    QTRY_VERIFY_WITH_TIMEOUT(a->simModel(0)->counters().last_quick_stop_t.has_value() &&
                                 a->simModel(1)->counters().last_quick_stop_t.has_value(),
                             1000);
    QTRY_COMPARE_WITH_TIMEOUT(a->snapshot().state, ControllerState::Stopped, 10000);
    for (const auto& d : a->snapshot().drives) {
      QVERIFY(std::abs(d.actual_velocity_m_s) < 0.01);
      QVERIFY(d.state != drivers::cia402::State::OperationEnabled);
    }
    QVERIFY2(dc->logText().contains(QStringLiteral("E-STOP pressed by the operator")),
             qPrintable(dc->logText()));
    QTRY_VERIFY_WITH_TIMEOUT(chip->text().contains(QStringLiteral("E-STOP")), 5000);
    dc->disconnectDrives();
  }

  void theDriveConsoleGetsTheWidthAndTheResultsComeBack() {
    Studio s;
    QVERIFY(s.waitSettled());
    auto* results = s->findChild<QDockWidget*>(QStringLiteral("resultsDock"));
    QVERIFY(results && results->isVisible());
    s->tabs()->setCurrentIndex(6);
    QVERIFY(!results->isVisible());
    s->tabs()->setCurrentIndex(1);
    QVERIFY(results->isVisible());
    // Closed by the user: it stays closed.
    results->hide();
    s->tabs()->setCurrentIndex(6);
    s->tabs()->setCurrentIndex(0);
    QVERIFY(!results->isVisible());
  }

  void tabWalksTheCaseInTheOrderShown() {
    Studio s;
    s->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(s.window.get()));
    testing::enterCommissioning(s->driveConsole()->commissioning());  // the ratings editable
    // The last crane field (the ratings' derating, below the crane's numbers) leads to the
    // shaper design, which is shown next, not to the move.
    QWidget* last = s->fieldEditor(QStringLiteral("crane.tandem_derating"))->spinBox();
    last->setFocus(Qt::TabFocusReason);
    QTRY_VERIFY(last->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(s->designPanel()->shaperCombo()));
  }

  void theEStopStaysVisible() {
    Studio s;
    auto* button = s->findChild<QWidget*>(QStringLiteral("estopButton"));
    QVERIFY(button);
    QVERIFY(button->isVisible());
    // Neither the toolbar menu nor "Reset layout" offers to hide it.
    std::unique_ptr<QMenu> menu(s->createPopupMenu());
    for (QAction* a : menu->actions())
      QVERIFY(!a->text().contains(QStringLiteral("tool"), Qt::CaseInsensitive));
    for (int i = 0; i < s->tabs()->count(); ++i) {
      s->tabs()->setCurrentIndex(i);
      QVERIFY(button->isVisible());
    }
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
