// SPDX-License-Identifier: GPL-3.0-or-later
// The whole studio in both languages (issue 9): in 简体中文 every tab, dock, menu, dialog, plot
// and message the operator can see is Chinese (identifiers, units, numbers and a few proper
// names aside: ui_texts.hpp's allow-list); switching to English and back leaves no text in the
// other language.
#include <QApplication>
#include <QDialog>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolButton>
#include <QtTest>
#include <functional>

#include "dualcrane/widgets/calibration_page.hpp"
#include "dualcrane/widgets/design_panel.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/impulse_table.hpp"
#include "dualcrane/widgets/parameter_panel.hpp"
#include "dualcrane/widgets/soft_modal.hpp"
#include "test_mainwindow_support.hpp"
#include "ui_texts.hpp"

using namespace dualcrane;
using dualcrane::testing::ShownText;
using dualcrane::testing::Studio;

namespace {

constexpr int kTimeoutMs = 30000;

// Opens what `open` opens (it runs a soft-modal dialog to its end), reads every text of the
// dialog it shows and closes it.
QList<ShownText> dialogTexts(const std::function<void()>& open) {
  QList<ShownText> texts;
  bool seen = false;
  QTimer::singleShot(0, [&] {
    const auto dialogs = open_dialogs();
    if (dialogs.isEmpty()) return;
    seen = true;
    texts = dualcrane::testing::shownTexts(dialogs.last());
    dialogs.last()->reject();
  });
  open();
  if (!seen) texts.append({QStringLiteral("no dialog opened"), QStringLiteral("missing dialog")});
  return texts;
}

// Every text of the window, with each tab brought to front once (some texts are made when a
// page is first shown) and the transient ones the operator reads: the status bar's message.
QList<ShownText> windowTexts(const Studio& s) {
  QList<ShownText> texts;
  for (int i = 0; i < s->tabs()->count(); ++i) {
    s->tabs()->setCurrentIndex(i);
    QApplication::processEvents();
  }
  auto* views = s->driveConsole()->viewTabs();
  for (int i = 0; i < views->count(); ++i) {
    views->setCurrentIndex(i);
    QApplication::processEvents();
  }
  texts << dualcrane::testing::shownTexts(s.window.get());
  // The tool bar's own menu, the one a right click on a dock title opens.
  std::unique_ptr<QMenu> popup(s->createPopupMenu());
  texts << dualcrane::testing::shownTexts(popup.get());
  QSet<const QMenu*> seen;
  dualcrane::testing::collectMenu(popup.get(), QStringLiteral("popup"), texts, seen);
  texts.append({QStringLiteral("status bar message"), s->statusBar()->currentMessage()});
  return texts;
}

// What the operator does in a first session: open a preset (status "Opened …"), connect the
// simulated drives and disconnect them again (the event log), open each dialog.
QList<ShownText> walk(Studio& s) {
  QList<ShownText> texts;
  if (!s.waitSettled()) texts.append({QStringLiteral("preview"), QStringLiteral("timed out")});
  DriveConsole* dc = s->driveConsole();
  dc->connectDrives();
  if (!QTest::qWaitFor([&] { return dc->canDisconnect(); }, kTimeoutMs))
    texts.append({QStringLiteral("connect"), QStringLiteral("timed out")});
  dc->disconnectDrives();
  if (!QTest::qWaitFor([&] { return dc->canConnect(); }, kTimeoutMs))
    texts.append({QStringLiteral("disconnect"), QStringLiteral("timed out")});
  if (!s->openConfig(QStringLiteral(":/presets/paper-experiment.json")))
    texts.append({QStringLiteral("open preset"), QStringLiteral("failed")});
  if (!s.waitSettled()) texts.append({QStringLiteral("preview"), QStringLiteral("timed out")});
  texts << windowTexts(s);
  for (QAction* a : s->findChildren<QAction*>()) {
    const QString name = a->text();
    if (name.contains(QStringLiteral("shortcut"), Qt::CaseInsensitive) ||
        name.contains(QStringLiteral("About")) || name.contains(QStringLiteral("快捷键")) ||
        name.contains(QStringLiteral("关于"))) {
      texts << dialogTexts([a] { a->trigger(); });
    }
  }
  auto* block = s->cranePanel()->findChild<QToolButton*>(QStringLiteral("inertiaBlockButton"));
  if (block) texts << dialogTexts([block] { block->click(); });
  return texts;
}

// The whole list goes to the log (a failure message is cut short); the first lines also into
// the failure.
QString listed(const QList<ShownText>& bad) {
  QStringList lines;
  for (const ShownText& t : bad) lines << t.where + QStringLiteral(": ") + t.text;
  lines.removeDuplicates();
  for (const QString& l : lines) qInfo().noquote() << l;
  return lines.mid(0, 8).join(QLatin1Char('\n'));
}

QList<ShownText> english(const QList<ShownText>& texts) {
  QList<ShownText> bad;
  for (const ShownText& t : texts) {
    const QStringList words = dualcrane::testing::englishWords(t.text);
    if (!words.isEmpty()) bad.append({t.where, t.text + QStringLiteral("   ⟵ ") + words.join(' ')});
  }
  return bad;
}

// The event log is a history: its lines stay in the language they were written in.
QList<ShownText> chinese(const QList<ShownText>& texts) {
  QList<ShownText> bad;
  for (const ShownText& t : texts) {
    if (t.where.contains(QLatin1String("#eventLog"))) continue;
    if (dualcrane::testing::hasChinese(t.text)) bad << t;
  }
  return bad;
}

}  // namespace

class TestUiLanguage : public QObject {
  Q_OBJECT

 private slots:
  void theDetectorsSeeWhatTheyShould() {
    // The checks the two tests rest on: English words are found, names and units are not.
    QCOMPARE(dualcrane::testing::englishWords(QStringLiteral("Opened paper.json")),
             QStringList{QStringLiteral("Opened")});
    QVERIFY(dualcrane::testing::englishWords(
                QStringLiteral("绳长 l [m] 11.54 s, ZVD, crane.rope_length"))
                .isEmpty());
    QVERIFY(!dualcrane::testing::englishWords(QStringLiteral("残余 swing")).isEmpty());
    QVERIFY(dualcrane::testing::hasChinese(QStringLiteral("E-STOP 急停")));
    QVERIFY(!dualcrane::testing::hasChinese(QStringLiteral("Rope length l [m]")));
  }

  void everyTextIsChineseInChinese() {
    Studio s;
    QVERIFY(s->setLanguage(QStringLiteral("zh_CN")));
    const QList<ShownText> bad = english(walk(s));
    QVERIFY2(
        bad.isEmpty(),
        qPrintable(
            QStringLiteral("%1 English texts in 简体中文:\n%2").arg(bad.size()).arg(listed(bad))));
  }

  // The core refuses bad custom impulses naming the element, value and range apart; the table
  // says it in Chinese and numbers the impulse as its rows are numbered.
  void refusedImpulsesAreWordedInChinese() {
    Studio s;
    QVERIFY(s->setLanguage(QStringLiteral("zh_CN")));
    QVERIFY(s.waitSettled());
    s->designPanel()->setShaperType(ShaperType::Custom);
    struct Bad {
      std::vector<double> t, a;
      QString words;
    };
    const QList<Bad> bad = {
        {{0.5, 2}, {0.5, 0.5}, QStringLiteral("第 1 个脉冲的时间（shaper.times[0]）")},
        {{0, 2, 1}, {0.3, 0.3, 0.4}, QStringLiteral("第 3 个脉冲的时间（shaper.times[2]）")},
        {{0, 2}, {0.5, 1.5}, QStringLiteral("第 2 个脉冲的幅值（shaper.amplitudes[1]）")},
        {{0, 2}, {0.5, 0.6}, QStringLiteral("幅值之和（shaper.amplitudes）")},
    };
    for (const Bad& b : bad) {
      s->designPanel()->setCustomImpulses(b.t, b.a);
      const QString text = s->impulseTable()->issueText();
      QVERIFY2(text.contains(b.words), qPrintable(text));
      QVERIFY2(text.contains(QStringLiteral("超出范围")), qPrintable(text));
      const QStringList words = dualcrane::testing::englishWords(text);
      QVERIFY2(words.isEmpty(), qPrintable(text + QStringLiteral("   ⟵ ") + words.join(' ')));
    }
  }

  void switchingBothWaysLeavesNothingOfTheOtherLanguage() {
    Studio s;
    QVERIFY(s->setLanguage(QStringLiteral("zh_CN")));
    const QList<ShownText> first = walk(s);  // every text made once in Chinese
    QVERIFY(!chinese(first).isEmpty());
    QVERIFY(s->setLanguage(QStringLiteral("en")));
    const QList<ShownText> left_chinese = chinese(windowTexts(s));
    QVERIFY2(left_chinese.isEmpty(),
             qPrintable(QStringLiteral("Chinese left after switching to English:\n") +
                        listed(left_chinese)));
    QVERIFY(s->setLanguage(QStringLiteral("zh_CN")));
    const QList<ShownText> left_english = english(windowTexts(s));
    QVERIFY2(left_english.isEmpty(),
             qPrintable(QStringLiteral("English left after switching back to 简体中文:\n") +
                        listed(left_english)));
  }
};

QTEST_MAIN(TestUiLanguage)
#include "test_ui_language.moc"
