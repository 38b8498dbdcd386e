// SPDX-License-Identifier: GPL-3.0-or-later
// What the operator's hand does on the Drives tab: a wheel passing over a field, a number typed
// into the target, a status line appearing above the buttons, the event log filling up. Real
// events on an offscreen console the size of a 1280×720 screen.
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QWheelEvent>
#include <QtTest>

#include "commissioning_support.hpp"
#include "drive_console_support.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/target_panel.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using drivers::ControllerState;
using testing::state;

namespace {

constexpr int kTimeoutMs = 20000;

template <typename T>
T* child(QWidget& w, const char* name) {
  auto* c = w.findChild<T*>(QString::fromLatin1(name));
  if (!c) qFatal("no %s", name);
  return c;
}

// `notches` wheel notches (up when positive) over the middle of `w`, delivered as QApplication
// delivers a wheel from the mouse: to the widget under the pointer, then to each parent while it
// is ignored. Qt 6 propagates only spontaneous wheel events, which a test cannot make, so the
// walk is done here. Returns the widget that took the last notch.
QWidget* wheel(QWidget* w, int notches) {
  QWidget* took = nullptr;
  for (int n = 0; n < std::abs(notches); ++n) {
    const QPoint global = w->mapToGlobal(w->rect().center());
    QWidget* target = w->childAt(w->rect().center());
    if (!target) target = w;
    took = nullptr;
    while (target && !took) {
      QWheelEvent e(QPointF(target->mapFromGlobal(global)), QPointF(global), QPoint(),
                    QPoint(0, notches > 0 ? 120 : -120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
      QApplication::sendEvent(target, &e);
      if (e.isAccepted()) took = target;
      target = target->isWindow() ? nullptr : target->parentWidget();
    }
  }
  return took;
}

// A console as the Drives tab shows it on a 1280×720 screen, with a plan to check.
struct Console {
  DriveConsole dc;
  Console() {
    testing::setPlan(dc, testing::shortMove(ShaperType::ZVD));
    dc.resize(1280, 620);
    dc.show();
    dc.activateWindow();
  }
  QScrollArea* scroll() { return child<QScrollArea>(dc, "consoleScroll"); }
};

QString shown(QAbstractSpinBox* sb) {
  return sb->text();
}

// Types `text` into the field as a user does (select all, type), Enter unless told otherwise.
void type(FieldEditor* f, const QString& text, bool enter = true) {
  QAbstractSpinBox* sb = f->spinBox();
  sb->setFocus();
  sb->selectAll();
  QTest::keyClicks(sb, text);
  if (enter) QTest::keyClick(sb, Qt::Key_Return);
}

}  // namespace

class TestOperatorInput : public QObject {
  Q_OBJECT

 private slots:
  // Turning the wheel over the form scrolls it: Trolley 2's travel max, the transport and the
  // target stay as they were (26 m went to 27.5 m, Simulated to Modbus TCP).
  void aWheelOverAnUnfocusedFieldScrollsTheForm() {
    Console c;
    QVERIFY(QTest::qWaitForWindowExposed(&c.dc));
    testing::enterCommissioning(c.dc.commissioning());  // the limits editable
    auto* travel = child<QDoubleSpinBox>(c.dc, "limit1_2");
    auto* transport = child<QComboBox>(c.dc, "transport1");
    FieldEditor* target = c.dc.targetPanel()->targetField();
    const double travel0 = travel->value();
    const double target0 = target->value();
    const int transport0 = transport->currentIndex();
    QScrollBar* bar = c.scroll()->verticalScrollBar();
    QVERIFY2(bar->maximum() > 0, "the form must be taller than the console to scroll");
    for (QWidget* w : std::initializer_list<QWidget*>{travel, transport, target->spinBox()}) {
      c.scroll()->ensureWidgetVisible(w, 0, 0);
      QVERIFY(!w->hasFocus());
      // A notch must not focus the field (Qt::WheelFocus) and so take the next one.
      QVERIFY2((w->focusPolicy() & Qt::WheelFocus) != Qt::WheelFocus, w->objectName().toLatin1());
      const int before = bar->value();
      const bool down = before < bar->maximum();
      QWidget* took = wheel(w, down ? -3 : 3);
      QCOMPARE(took, c.scroll()->viewport());
      QVERIFY2(bar->value() != before, qPrintable(w->objectName()));
    }
    QCOMPARE(travel->value(), travel0);
    QCOMPARE(transport->currentIndex(), transport0);
    QCOMPARE(target->value(), target0);
    QCOMPARE(c.dc.drivesConfig().drives[1].limits.travel_max_m, travel0);
  }

  // The rule holds in the whole studio: no spin box or combo box on any tab or dock changes
  // under a wheel it has not been clicked into, and none is focused by the wheel.
  void noFieldOfTheStudioTakesAPassingWheel() {
    testing::Studio studio;
    QVERIFY(QTest::qWaitForWindowExposed(studio.window.get()));
    QTabWidget* tabs = studio->tabs();
    int checked = 0;
    for (int tab = 0; tab < tabs->count(); ++tab) {
      tabs->setCurrentIndex(tab);
      QApplication::processEvents();
      for (QWidget* w : studio->findChildren<QWidget*>()) {
        auto* sb = qobject_cast<QAbstractSpinBox*>(w);
        auto* cb = qobject_cast<QComboBox*>(w);
        if (!sb && !cb) continue;
        const QByteArray name = w->objectName().toLatin1();
        QVERIFY2((w->focusPolicy() & Qt::WheelFocus) != Qt::WheelFocus, name);
        if (!w->isVisible() || !w->isEnabled() || w->hasFocus()) continue;
        const QString before = sb ? sb->text() : cb->currentText();
        wheel(w, 1);
        wheel(w, -2);
        QCOMPARE(sb ? sb->text() : cb->currentText(), before);
        ++checked;
      }
    }
    QVERIFY(checked > 30);
  }

  // Clicked into (focused), the field takes the wheel as any spin box does.
  void aFocusedFieldTakesTheWheel() {
    Console c;
    QVERIFY(QTest::qWaitForWindowActive(&c.dc));
    testing::enterCommissioning(c.dc.commissioning());
    auto* travel = child<QDoubleSpinBox>(c.dc, "limit1_2");
    c.scroll()->ensureWidgetVisible(travel);
    const double before = travel->value();
    travel->setFocus();
    QVERIFY(travel->hasFocus());
    QCOMPARE(wheel(travel, 1), travel);
    QCOMPARE(travel->value(), before + travel->singleStep());
    QCOMPARE(c.dc.drivesConfig().drives[1].limits.travel_max_m, before + travel->singleStep());
  }

  // Connected, the drive settings are greyed out and the form says why. The limits among them
  // are locked outside commissioning mode too, the transport is not.
  void theDriveSettingsAreLockedWhileConnected() {
    Console c;
    auto* lock = child<QLabel>(c.dc, "settingsLockLabel");
    auto* travel = child<QDoubleSpinBox>(c.dc, "limit1_2");
    QVERIFY(!lock->isVisible());
    QVERIFY(!travel->isEnabled());
    QVERIFY(child<QComboBox>(c.dc, "transport2")->isEnabled());
    testing::enterCommissioning(c.dc.commissioning());
    QVERIFY(travel->isEnabled());
    c.dc.connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(c.dc), ControllerState::Connected, kTimeoutMs);
    QVERIFY(lock->isVisible());
    QVERIFY2(lock->text().contains(QStringLiteral("Disconnect")), qPrintable(lock->text()));
    QVERIFY(!travel->isEnabled());
    QVERIFY(!child<QComboBox>(c.dc, "transport2")->isEnabled());
    c.dc.disconnectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(c.dc), ControllerState::Disconnected, kTimeoutMs);
    QVERIFY(!lock->isVisible());
    QVERIFY(travel->isEnabled());
  }

  // 25 typed is 25 (not 2), −7 is −7 (not the old value): refused at the field with the range,
  // and Go to target plans nothing.
  void aTargetOutOfRangeIsRefusedNotCut() {
    Console c;
    QVERIFY(QTest::qWaitForWindowActive(&c.dc));
    TargetPanel* t = c.dc.targetPanel();
    FieldEditor* f = t->targetField();
    const drivers::TargetRange r = t->range();
    QVERIFY(r.max_m < 25.0);
    type(f, QStringLiteral("25"));
    QCOMPARE(f->value(), 25.0);
    QVERIFY(shown(f->spinBox()).startsWith(QStringLiteral("25")));
    QVERIFY2(f->issue().contains(QStringLiteral("out of range")), qPrintable(f->issue()));
    QVERIFY2(f->issue().contains(QString::fromStdString(number_text(r.max_m))),
             qPrintable(f->issue()));
    QVERIFY(!t->goButton()->isEnabled());
    t->goToTarget();
    QVERIFY2(c.dc.logText().contains(QStringLiteral("Go to target refused: Target x1 = 25 m")),
             qPrintable(c.dc.logText()));
    QCOMPARE(state(c.dc), ControllerState::Disconnected);

    type(f, QStringLiteral("-7"));
    QCOMPARE(f->value(), -7.0);
    QVERIFY(f->hasIssue());

    type(f, QStringLiteral("10"));
    QCOMPARE(f->value(), 10.0);
    QVERIFY2(!f->hasIssue(), qPrintable(f->issue()));
  }

  // Typed but not applied (no Enter), the target is not what Go would plan: refused, said so.
  void aTargetNotYetAppliedIsNotPlanned() {
    Console c;
    QVERIFY(QTest::qWaitForWindowActive(&c.dc));
    TargetPanel* t = c.dc.targetPanel();
    type(t->targetField(), QStringLiteral("10"));
    type(t->targetField(), QStringLiteral("12"), false);
    QVERIFY(t->targetField()->hasPendingEdit());
    QCOMPARE(t->target(), 10.0);
    QVERIFY(!t->goButton()->isEnabled());
    t->goToTarget();
    QVERIFY2(c.dc.logText().contains(QStringLiteral("not applied yet")),
             qPrintable(c.dc.logText()));
  }

  // Narrower travel does not move the target (10 went to 2, then 0): it is refused where it is.
  void theTargetStaysWhenTheDriveSettingsChange() {
    Console c;
    QVERIFY(QTest::qWaitForWindowActive(&c.dc));
    TargetPanel* t = c.dc.targetPanel();
    type(t->targetField(), QStringLiteral("10"));
    QVERIFY(!t->targetField()->hasIssue());
    auto* travel = child<QDoubleSpinBox>(c.dc, "limit1_1");
    travel->setValue(2.0);
    QCOMPARE(c.dc.drivesConfig().drives[0].limits.travel_max_m, 2.0);
    QCOMPARE(t->target(), 10.0);
    QVERIFY(t->targetField()->hasIssue());
    travel->setValue(20.0);
    QCOMPARE(t->target(), 10.0);
    QVERIFY(!t->targetField()->hasIssue());
  }

  // Connect, Arm, Start and Stop stay where they are when the status lines above them fill
  // (a Connect click landed on Arm when they moved 26-40 px).
  void theButtonsKeepTheirPlaceWhenStatusLinesAppear() {
    Console c;
    QVERIFY(QTest::qWaitForWindowExposed(&c.dc));
    const char* const names[] = {"connectButton", "armButton", "startButton", "stopButton"};
    auto places = [&] {
      QList<QRect> r;
      for (const char* n : names) {
        auto* b = child<QPushButton>(c.dc, n);
        r << QRect(b->mapTo(&c.dc, QPoint(0, 0)), b->size());
      }
      return r;
    };
    const QList<QRect> before = places();
    c.dc.connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(state(c.dc), ControllerState::Connected, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(c.dc.canArm(), kTimeoutMs);
    QCOMPARE(places(), before);
    c.dc.emergencyStop();
    QTRY_VERIFY_WITH_TIMEOUT(!child<QLabel>(c.dc, "stopReasonLabel")->text().isEmpty(), kTimeoutMs);
    QTest::qWait(100);
    QCOMPARE(places(), before);
    c.dc.injectFault(1);
    QTest::qWait(300);
    QCOMPARE(places(), before);
  }

  // The log follows new lines, also ones that came while it was out of sight, and stays where
  // the operator scrolled it up to.
  void theEventLogFollowsNewLines() {
    QTabWidget tabs;
    auto* dc = new DriveConsole;
    tabs.addTab(new QWidget, QStringLiteral("other"));
    tabs.addTab(dc, QStringLiteral("Drives"));
    tabs.resize(1280, 620);
    tabs.show();
    QVERIFY(QTest::qWaitForWindowExposed(&tabs));
    auto* log = child<QPlainTextEdit>(*dc, "eventLog");
    QScrollBar* bar = log->verticalScrollBar();
    const QString longer =
        QStringLiteral(" and a reason long enough to wrap in the log").repeated(4);
    for (int i = 0; i < 60; ++i) dc->note(QStringLiteral("line %1").arg(i) + longer);
    QTest::qWait(50);
    QCOMPARE(bar->value(), bar->maximum());
    tabs.setCurrentIndex(0);  // lines that come while the tab is hidden
    for (int i = 0; i < 60; ++i) dc->note(QStringLiteral("hidden %1").arg(i) + longer);
    tabs.setCurrentIndex(1);
    QTest::qWait(50);
    QVERIFY(bar->maximum() > 0);
    QCOMPARE(bar->value(), bar->maximum());
    // Scrolled up by the operator: new lines do not pull the log back down (the line at the
    // top stays; the bar's value is counted in laid-out lines and may shift under it).
    auto top = [&] { return log->cursorForPosition(QPoint(2, 2)).blockNumber(); };
    bar->triggerAction(QAbstractSlider::SliderPageStepSub);
    bar->triggerAction(QAbstractSlider::SliderPageStepSub);
    QVERIFY(bar->value() < bar->maximum());
    const int up = top();
    dc->note(QStringLiteral("while reading"));
    QTest::qWait(50);
    QCOMPARE(top(), up);
    QVERIFY(bar->value() < bar->maximum());
    bar->triggerAction(QAbstractSlider::SliderToMaximum);
    dc->note(QStringLiteral("following again"));
    QTest::qWait(50);
    QCOMPARE(bar->value(), bar->maximum());
  }

  // The latest refusal stands outside the log, whatever the log shows.
  void theLastRefusalIsShownOutsideTheLog() {
    Console c;
    auto* last = child<QLabel>(c.dc, "lastProblemLabel");
    QVERIFY(last->text().isEmpty());
    const int height = last->height();
    c.dc.arm();
    QVERIFY2(last->text().contains(QStringLiteral("Arm refused")), qPrintable(last->text()));
    c.dc.note(QStringLiteral("fine"));
    QVERIFY(last->text().contains(QStringLiteral("Arm refused")));
    QCOMPARE(last->height(), height);
  }
};

QTEST_MAIN(TestOperatorInput)
#include "test_operator_input.moc"
