// SPDX-License-Identifier: GPL-3.0-or-later
// The studio while the drives can move (issue 7, items 2, 6 and 7): the E-STOP button takes a
// click with a dialog open; armed or moving, no dialog opens and the case and the files are
// locked, so the preview is what moves; Arm and Start wait for committed, valid fields and the
// preview of exactly that case, and a line says why not; a predicted slack rope refuses Start.
#include <QAction>
#include <QComboBox>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolButton>
#include <QtTest>

#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/design_panel.hpp"
#include "dualcrane/widgets/move_panel.hpp"
#include "dualcrane/widgets/soft_modal.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using dualcrane::testing::Studio;

namespace {

using testing::kDrivesTab;
constexpr int kTimeoutMs = testing::kDrivesTimeoutMs;

ControllerState state(const Studio& s) {
  return testing::consoleState(*s->driveConsole());
}

[[nodiscard]] bool connectDrives(const Studio& s) {
  s->driveConsole()->connectDrives();
  return QTest::qWaitFor([&] { return state(s) == ControllerState::Connected; }, kTimeoutMs);
}

[[nodiscard]] bool connectAndArm(const Studio& s) {
  return testing::connectAndArm(*s->driveConsole());
}

// A short move the default simulated rig accepts, on the Drives tab.
[[nodiscard]] bool shortMove(const Studio& s) {
  MovePanel* m = s->movePanel();
  m->profileCombo()->setCurrentIndex(
      m->profileCombo()->findData(static_cast<int>(MoveProfile::Trapezoid)));
  s.type(QStringLiteral("move.distance"), 2.0);
  s.type(QStringLiteral("move.max_velocity"), 0.5);
  s.type(QStringLiteral("move.max_acceleration"), 0.5);
  if (!s.waitSettled()) return false;
  s->tabs()->setCurrentIndex(kDrivesTab);
  // The plan check's verdict comes from off the GUI thread.
  if (!QTest::qWaitFor([&] { return !s->driveConsole()->verdictPending(); }, 20000)) return false;
  return s->driveConsole()->currentPlan().has_value() && s->driveConsole()->violations().empty();
}

QMessageBox* openMessageBox() {
  for (QDialog* d : open_dialogs()) {
    if (auto* box = qobject_cast<QMessageBox*>(d); box && box->isVisible()) return box;
  }
  return nullptr;
}

// Clicks like a user does, through the window system: what Qt's modality would block.
void clickOnScreen(QWidget* w) {
  QWidget* top = w->window();
  QTest::mouseClick(top->windowHandle(), Qt::LeftButton, {}, w->mapTo(top, w->rect().center()));
}

}  // namespace

class TestOperating : public QObject {
  Q_OBJECT

 private slots:
  void theEStopButtonTakesAClickWhileADialogIsOpen() {
    Studio s;
    QVERIFY(s.waitSettled());
    QVERIFY(connectDrives(s));
    s.type(QStringLiteral("crane.payload_mass"), 1100.0);  // unsaved changes
    QVERIFY(s.waitSettled());
    s->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(s.window.get()));
    auto* estop = s->findChild<QToolButton*>(QStringLiteral("estopButton"));
    QVERIFY(estop);
    const int tab = s->tabs()->currentIndex();

    bool sawDialog = false, otherClickIgnored = false, latched = false;
    QTimer::singleShot(0, [&] {
      QMessageBox* box = nullptr;
      sawDialog = QTest::qWaitFor([&] { return (box = openMessageBox()) != nullptr; }, kTimeoutMs);
      if (!sawDialog) return;
      // The rest of the window takes no input while the dialog is open...
      QTabBar* bar = s->tabs()->tabBar();
      const int other = tab == kDrivesTab ? 0 : kDrivesTab;
      QTest::mouseClick(s->windowHandle(), Qt::LeftButton, {},
                        bar->mapTo(s.window.get(), bar->tabRect(other).center()));
      QTest::qWait(100);
      otherClickIgnored = s->tabs()->currentIndex() == tab;
      // ...but the E-STOP does.
      clickOnScreen(estop);
      latched = QTest::qWaitFor(
          [&] { return s->driveConsole()->adapter()->snapshot().estop_latched; }, kTimeoutMs);
      box->button(QMessageBox::Cancel)->click();
    });
    // Ctrl+O with unsaved changes: "Save them first?"
    QTest::keyClick(s.window.get(), Qt::Key_O, Qt::ControlModifier);
    QVERIFY2(sawDialog, "Ctrl+O with unsaved changes asks first");
    QVERIFY(otherClickIgnored);
    QVERIFY2(latched, "the E-STOP button was clicked with the dialog open");
    QTRY_COMPARE_WITH_TIMEOUT(state(s), ControllerState::Stopped, kTimeoutMs);
    QVERIFY(open_dialogs().isEmpty());
  }

  void armedOrMovingNoDialogOpensAndTheCaseIsLocked() {
    Studio s;
    QVERIFY(s.waitSettled());
    QVERIFY(shortMove(s));
    QVERIFY(!s->caseLocked());
    QVERIFY(connectAndArm(s));
    QTRY_VERIFY_WITH_TIMEOUT(s->caseLocked(), kTimeoutMs);
    s->setWindowModified(true);  // opening a file would ask first, if it could open
    s->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(s.window.get()));

    const auto noDialogFrom = [&](const std::function<void()>& act) {
      bool opened = false;
      // A safety net: had a dialog opened, close it so the test can report it.
      QTimer guard;
      QObject::connect(&guard, &QTimer::timeout, [&] {
        for (QDialog* d : open_dialogs()) {
          opened = true;
          d->reject();
        }
        if (QWidget* m = QApplication::activeModalWidget()) {
          opened = true;
          m->close();
        }
      });
      guard.start(50);
      act();
      QTest::qWait(200);
      return !opened;
    };
    const auto locked = [&] {
      QVERIFY(!s->findChild<QAction*>(QStringLiteral("openAction"))->isEnabled());
      QVERIFY(!s->findChild<QMenu*>(QStringLiteral("presetsMenu"))->isEnabled());
      QVERIFY(!s->findChild<QMenu*>(QStringLiteral("recentMenu"))->isEnabled());
      QVERIFY(!s->fieldEditor(QStringLiteral("crane.trolley_spacing"))->spinBox()->isEnabled());
      QVERIFY(!s->designPanel()->shaperCombo()->isEnabled());
      QVERIFY(
          noDialogFrom([&] { QTest::keyClick(s.window.get(), Qt::Key_O, Qt::ControlModifier); }));
      QString error;
      QVERIFY(!s->openConfig(QStringLiteral(":/presets/paper-experiment.json"), &error));
      QVERIFY2(error.contains(QStringLiteral("armed")), qPrintable(error));
      emit s->comparisonTable()->shaperActivated(ShaperType::MZV);
      QCOMPARE(s->designPanel()->shaperType(), ShaperType::ZVD);
      // Closing would stop the trolleys behind the operator's back.
      QVERIFY(!s->close());
      QVERIFY(s->isVisible());
      auto* estop = s->findChild<QToolButton*>(QStringLiteral("estopButton"));
      QVERIFY(estop->isEnabled() && estop->isVisible());
    };
    const auto gen = s->previewController()->requestedGeneration();
    locked();
    QVERIFY(s->driveConsole()->logText().contains(QStringLiteral("Not closed")));

    DriveConsole* dc = s->driveConsole();
    QTRY_VERIFY_WITH_TIMEOUT(dc->canStart(), kTimeoutMs);
    dc->startMove();
    QTRY_COMPARE_WITH_TIMEOUT(state(s), ControllerState::Running, kTimeoutMs);
    locked();
    // Nothing was recomputed: the plan moving is the one previewed.
    QCOMPARE(s->previewController()->requestedGeneration(), gen);

    s->emergencyStop();
    QTRY_COMPARE_WITH_TIMEOUT(state(s), ControllerState::Stopped, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(!s->caseLocked(), kTimeoutMs);
    QVERIFY(s->fieldEditor(QStringLiteral("crane.trolley_spacing"))->spinBox()->isEnabled());
    QVERIFY(s->findChild<QAction*>(QStringLiteral("openAction"))->isEnabled());
    s->setWindowModified(false);
    dc->disconnectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(s), ControllerState::Disconnected, kTimeoutMs);
  }

  void typingThirtyIntoTheSpacingNeverArmsThree() {
    Studio s;
    QVERIFY(s.waitSettled());
    s->tabs()->setCurrentIndex(kDrivesTab);
    QVERIFY(connectDrives(s));
    DriveConsole* dc = s->driveConsole();
    QTRY_VERIFY_WITH_TIMEOUT(dc->canArm(), kTimeoutMs);
    s->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(s.window.get()));
    QSignalSpy results(s->previewController(), &PreviewController::resultReady);
    const auto gen = s->previewController()->requestedGeneration();
    FieldEditor* spacing = s->fieldEditor(QStringLiteral("crane.trolley_spacing"));
    QDoubleSpinBox* spin = spacing->spinBox();
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("30"));
    QTest::qWait(3 * s->previewController()->coalesceInterval());
    // Neither 3 nor 30 has reached the preview; Arm waits for the value to be applied.
    QCOMPARE(s->previewController()->requestedGeneration(), gen);
    QCOMPARE(s->shownPreview()->config.crane.trolley_spacing, 6.0);
    QString why;
    QVERIFY(!dc->canArm(&why));
    QVERIFY2(why.contains(QStringLiteral("Trolley spacing")), qPrintable(why));
    QVERIFY(!dc->findChild<QPushButton*>(QStringLiteral("armButton"))->isEnabled());
    QVERIFY2(dc->readinessText().startsWith(QStringLiteral("Not ready to arm: Trolley spacing")),
             qPrintable(dc->readinessText()));

    QTest::keyClick(spin, Qt::Key_Return);
    QVERIFY(spacing->hasIssue());  // 30 m cannot be reached with 10 m ropes
    QVERIFY(!dc->canArm(&why));
    QVERIFY2(why.contains(QStringLiteral("Trolley spacing refused")), qPrintable(why));
    QVERIFY2(dc->readinessText().contains(QStringLiteral("Trolley spacing refused")),
             qPrintable(dc->readinessText()));
    QTest::qWait(3 * s->previewController()->coalesceInterval());
    for (const QList<QVariant>& r : results) {
      QVERIFY(r.at(0).value<PreviewPtr>()->config.crane.trolley_spacing != 3.0);
    }
    QCOMPARE(s->shownPreview()->config.crane.trolley_spacing, 6.0);

    // A valid edit: Arm waits for its preview, then comes back.
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("6"));
    QTest::keyClick(spin, Qt::Key_Return);
    s->fieldEditor(QStringLiteral("crane.rope_length"))->spinBox()->setValue(12.0);
    QVERIFY(!dc->canArm(&why));
    QVERIFY2(why.contains(QStringLiteral("still being computed")), qPrintable(why));
    QVERIFY(s.waitSettled());
    QTRY_VERIFY_WITH_TIMEOUT(dc->canArm(), kTimeoutMs);
    QCOMPARE(s->shownPreview()->config.crane.rope_length, 12.0);
    QCOMPARE(s->shownPreview()->config.crane.trolley_spacing, 6.0);
  }

  void aPredictedSlackRopeIsRefusedOnTheDrivesTab() {
    Studio s;
    QVERIFY(s.waitSettled());
    s->designPanel()->setShaperType(ShaperType::Unshaped);
    s.type(QStringLiteral("crane.rope_length"), 15.0);
    QVERIFY(s.waitSettled());
    QVERIFY(s->shownPreview()->shaped.sim.metrics.slack_rope);
    s->tabs()->setCurrentIndex(kDrivesTab);
    DriveConsole* dc = s->driveConsole();
    QVERIFY(!dc->loadRefusals().isEmpty());
    QVERIFY2(dc->predictionText().contains(QStringLiteral("slack rope")),
             qPrintable(dc->predictionText()));
    QVERIFY(connectAndArm(s));
    QString why;
    QVERIFY(!dc->canStart(&why));
    QVERIFY2(why.contains(QStringLiteral("slack rope")), qPrintable(why));
    dc->disarm();
    QTRY_COMPARE_WITH_TIMEOUT(state(s), ControllerState::Connected, kTimeoutMs);
    // The chosen shaper's numbers are on the tab, next to the limit check.
    s->designPanel()->setShaperType(ShaperType::ZVD);
    QVERIFY(s.waitSettled());
    QVERIFY(dc->loadRefusals().isEmpty());
    const QString p = dc->predictionText();
    for (const char* part : {"ZVD", "θ1max", "residual", "hook load"})
      QVERIFY2(p.contains(QString::fromUtf8(part)), qPrintable(p));
  }
};

QTEST_MAIN(TestOperating)
#include "test_operating.moc"
