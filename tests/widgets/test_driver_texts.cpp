// SPDX-License-Identifier: GPL-3.0-or-later
// The drivers' sentences in the studio (issue 9): every pattern of the drivers' one table
// (controller_texts.hpp), every stop reason, controller state and fault name has its 简体中文
// translation with the pattern's own placeholders, the English studio reads as the drivers
// write, and a stop of the simulated drives reads in Chinese in the event log and the banner.
#include <QLabel>
#include <QRegularExpression>
#include <QTranslator>
#include <QtTest>
#include <algorithm>
#include <set>
#include <string_view>

#include "drive_console_support.hpp"
#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/widgets/driver_text.hpp"
#include "test_mainwindow_support.hpp"
#include "ui_texts.hpp"

using namespace dualcrane;
namespace drv = dualcrane::drivers;
using drv::Text;
using dualcrane::testing::Studio;

namespace {

constexpr int kTimeoutMs = 30000;

// Every source text driver_text() translates, taken from the drivers themselves: the patterns,
// the identifiers of the stop reasons and controller states (to_string() until "?"), the names
// of all fault codes, and the name of a drive.
QStringList driverSources() {
  QStringList out;
  for (const char* p : drv::texts::kAll) out << QString::fromUtf8(p);
  for (int i = 0; std::string_view(to_string(static_cast<drv::StopReason>(i))) != "?"; ++i)
    out << QString::fromLatin1(to_string(static_cast<drv::StopReason>(i)));
  for (int i = 0; std::string_view(to_string(static_cast<drv::ControllerState>(i))) != "?"; ++i)
    out << QString::fromLatin1(to_string(static_cast<drv::ControllerState>(i)));
  std::set<std::string> faults;
  for (int code = 0; code <= 0xFFFF; ++code)
    faults.insert(drv::cia402::fault_code_label(static_cast<std::uint16_t>(code)));
  for (const std::string& f : faults) out << QString::fromStdString(f);
  out << QStringLiteral("trolley %1");
  out.removeDuplicates();  // "disconnected" is a state and a command's outcome
  return out;
}

// {0}, {1}, ... and %1, ..., sorted: what a translation must keep of its source.
QStringList placeholders(const QString& s) {
  static const QRegularExpression re(QStringLiteral("\\{\\d+\\}|%\\d+"));
  QStringList out;
  for (auto it = re.globalMatch(s); it.hasNext();) out << it.next().captured();
  out.sort();
  return out;
}

int tabOf(const Studio& s, const QWidget* w) {
  for (int i = 0; i < s->tabs()->count(); ++i) {
    if (s->tabs()->widget(i) == w || s->tabs()->widget(i)->isAncestorOf(w)) return i;
  }
  return -1;
}

// The lines of `text` with English words left, each with its words.
QStringList englishLines(const QString& where, const QString& text) {
  QStringList bad;
  for (const QString& line : text.split(QLatin1Char('\n'))) {
    const QStringList words = dualcrane::testing::englishWords(line);
    if (!words.isEmpty())
      bad << where + QStringLiteral(": ") + line + QStringLiteral("   ⟵ ") + words.join(' ');
  }
  return bad;
}

}  // namespace

class TestDriverTexts : public QObject {
  Q_OBJECT

 private slots:
  void theTableIsOneListOfDistinctSentences() {
    std::set<std::string_view> seen;
    for (const char* p : drv::texts::kAll) {
      QVERIFY2(seen.insert(p).second, p);
      // {0} .. {n-1}, each used: an argument the sentence never shows is a mistake.
      std::vector<int> n = drv::placeholders(p);
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
      for (std::size_t i = 0; i < n.size(); ++i) QVERIFY2(n[i] == static_cast<int>(i), p);
    }
    QVERIFY(seen.size() > 50);
  }

  void everyDriverTextHasItsChineseTranslation() {
    QTranslator t;
    QVERIFY(t.load(QStringLiteral("dualcrane_zh_CN"), QStringLiteral(DUALCRANE_I18N_DIR)));
    QStringList missing, drifted, english;
    for (const QString& src : driverSources()) {
      const QByteArray key = src.toUtf8();
      const QString zh = t.translate(kDriverTextsContext, key.constData());
      if (zh.isEmpty()) {
        missing << src;
        continue;
      }
      if (placeholders(zh) != placeholders(src)) drifted << src + QStringLiteral("  →  ") + zh;
      QString words = zh;
      words.remove(QRegularExpression(QStringLiteral("\\{\\d+\\}|%\\d+")));
      if (!dualcrane::testing::englishWords(words).isEmpty())
        english << src + QStringLiteral("  →  ") + zh;
    }
    QVERIFY2(missing.isEmpty(),
             qPrintable(QStringLiteral("no zh_CN translation:\n") + missing.join('\n')));
    QVERIFY2(drifted.isEmpty(),
             qPrintable(QStringLiteral("placeholders differ:\n") + drifted.join('\n')));
    QVERIFY2(english.isEmpty(), qPrintable(QStringLiteral("English left:\n") + english.join('\n')));
  }

  void inEnglishTheStudioReadsAsTheDriversWrite() {
    // Without a catalogue driver_text() is the drivers' str(), argument kinds included (the
    // drives aside: the studio names them by number).
    const Text estop(drv::texts::kQuickStop,
                     {Text::reason(drv::StopReason::EStop), Text(drv::texts::kEStopByOperator)});
    const Text cleared(drv::texts::kLatchCleared, {Text::status(0x0637), Text::status(0x0231)});
    const Text fault(drv::texts::kStillReportsFault,
                     {"drive A", Text::status(0x0008), Text::fault(0x2310)});
    const Text refused(drv::texts::kCannotStart, {Text::permission("not armed; arm first")});
    const Text state(drv::texts::kControllerState, {Text::state(drv::ControllerState::Armed)});
    for (const Text& t : {estop, cleared, fault, refused, state})
      QCOMPARE(driver_text(t), QString::fromStdString(t.str()));
    QCOMPARE(driver_text(estop),
             QStringLiteral("quick stop of both trolleys (estop): E-STOP pressed by the operator"));
    QCOMPARE(driver_text(fault),
             QStringLiteral("drive A still reports 0x0008 Fault (0x2310 Continuous over-current)"));
    QCOMPARE(driver_text(Text(drv::texts::kLinkUp, {Text::drive(1, "trolley2")})),
             QStringLiteral("trolley 2: link up"));
  }

  void inChineseEachPartIsTranslated() {
    QTranslator t;
    QVERIFY(t.load(QStringLiteral("dualcrane_zh_CN"), QStringLiteral(DUALCRANE_I18N_DIR)));
    QVERIFY(QCoreApplication::installTranslator(&t));
    const Text estop(drv::texts::kQuickStop,
                     {Text::reason(drv::StopReason::EStop), Text(drv::texts::kEStopByOperator)});
    QCOMPARE(driver_text(estop), QStringLiteral("两台小车快速停止（急停）：操作员按下急停"));
    // A drive by number, its fault and status word in the operator's words, numbers as given.
    const Text fault(drv::texts::kFaultStop,
                     {Text::drive(1, "trolley2"), Text::fault(0x2310), Text::status(0x0008)});
    QCOMPARE(driver_text(fault),
             QStringLiteral("小车 2 报告故障 0x2310 持续过电流（状态 0x0008 故障）"));
    const Text late(drv::texts::kCycleLate, {"35 ms", "10 ms"});
    QCOMPARE(driver_text(late), QStringLiteral("控制周期延迟 35 ms（周期 10 ms）"));
    QCoreApplication::removeTranslator(&t);
  }

  // The brief's operator case: in 简体中文, a fault on a simulated drive stops both trolleys,
  // then E-STOP; the event log, the stop banner and the arm refusal carry no English sentence.
  void aStopOnTheSimulatedDrivesReadsInChinese() {
    Studio s;
    QVERIFY(s->setLanguage(QStringLiteral("zh_CN")));
    QVERIFY(s.waitSettled());
    DriveConsole* dc = s->driveConsole();
    s->tabs()->setCurrentIndex(tabOf(s, dc));
    dualcrane::testing::setPlan(*dc, dualcrane::testing::shortMove(ShaperType::ZV));
    dc->connectDrives();
    QTRY_COMPARE_WITH_TIMEOUT(dualcrane::testing::state(*dc), drv::ControllerState::Connected,
                              kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(dc->canArm(), kTimeoutMs);
    dc->arm();
    QTRY_COMPARE_WITH_TIMEOUT(dualcrane::testing::state(*dc), drv::ControllerState::Armed,
                              kTimeoutMs);
    dc->injectFault(1);
    QTRY_COMPARE_WITH_TIMEOUT(dualcrane::testing::state(*dc), drv::ControllerState::Stopped,
                              kTimeoutMs);
    dc->emergencyStop();
    QTRY_VERIFY_WITH_TIMEOUT(dc->adapter()->snapshot().estop_latched, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(dc->logText().contains(QStringLiteral("操作员按下急停")), kTimeoutMs);

    const drv::Snapshot snap = dc->adapter()->snapshot();
    QCOMPARE(snap.stop_reason, drv::StopReason::DriveFault);
    auto* banner = dc->findChild<QLabel*>(QStringLiteral("stopReasonLabel"));
    QVERIFY(banner);
    QVERIFY(!banner->text().isEmpty());
    QString why;
    QVERIFY(!dc->canArm(&why));
    QStringList bad;
    bad << englishLines(QStringLiteral("event log"), dc->logText());
    bad << englishLines(QStringLiteral("banner"), banner->text());
    bad << englishLines(QStringLiteral("arm refusal"), why);
    bad << englishLines(QStringLiteral("not ready to arm"), driver_text(snap.not_ready_text));
    // Each drive's status word and fault under its name.
    for (const char* name : {"detail1", "detail2"}) {
      auto* detail = dc->findChild<QLabel*>(QLatin1String(name));
      QVERIFY(detail);
      bad << englishLines(QLatin1String(name), detail->text());
    }
    QVERIFY2(bad.isEmpty(), qPrintable(bad.join('\n')));
    // The fault, its code and the drive are in the banner, in Chinese.
    QVERIFY2(banner->text().contains(QStringLiteral("小车 2 报告故障 0x")),
             qPrintable(banner->text()));

    // A look at it: DUALCRANE_DRIVES_SCREENSHOT=<png> keeps the Drives tab as it is now.
    if (const QString png = qEnvironmentVariable("DUALCRANE_DRIVES_SCREENSHOT"); !png.isEmpty()) {
      QApplication::processEvents();
      QVERIFY(s.window->grab().save(png));
    }
  }
};

QTEST_MAIN(TestDriverTexts)
#include "test_driver_texts.moc"
