// SPDX-License-Identifier: GPL-3.0-or-later
// Files: save -> open round-trips through the CLI's JSON format, writes are atomic, the presets
// are embedded, broken files are refused with the place of the error, exports are real files,
// and the session (layout, case, recent files) comes back.
#include <QAction>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QScreen>
#include <QSettings>
#include <QtTest>

#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/design_panel.hpp"
#include "dualcrane/widgets/move_panel.hpp"
#include "dualcrane/widgets/recent_files.hpp"
#include "dualcrane/widgets/swing_plot.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using dualcrane::testing::Studio;

namespace {

QString read_all(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

void write_all(const QString& path, const QByteArray& data) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(data);
}

}  // namespace

class TestFiles : public QObject {
  Q_OBJECT

 private slots:
  // QKeySequence::SaveAs is empty outside KDE/GNOME: the key docs/studio.md and F1 list must be
  // bound here too, and to nothing else.
  void ctrlShiftSIsSaveAsOnEveryPlatform() {
    Studio a;
    auto* save_as = a->findChild<QAction*>(QStringLiteral("saveAsAction"));
    QVERIFY(save_as);
    const QKeySequence key(Qt::CTRL | Qt::SHIFT | Qt::Key_S);
    QCOMPARE(save_as->shortcut(), key);
    int bound = 0;
    for (auto* act : a->findChildren<QAction*>()) bound += act->shortcuts().contains(key) ? 1 : 0;
    QCOMPARE(bound, 1);
  }

  void saveThenOpenRoundTrips() {
    Studio a;
    QVERIFY(a.waitSettled());
    a.type(QStringLiteral("crane.rope_length"), 8.5);
    a.type(QStringLiteral("crane.payload_inertia"), 250.0);
    a->designPanel()->setShaperType(ShaperType::EI);
    a.type(QStringLiteral("shaper.vtol"), 0.1);
    a->designPanel()->designCheck()->setChecked(true);
    a.type(QStringLiteral("design.trolley_spacing"), 5.5);
    a->movePanel()->profileCombo()->setCurrentIndex(
        a->movePanel()->profileCombo()->findData(static_cast<int>(MoveProfile::SCurve)));
    a.type(QStringLiteral("move.max_jerk"), 0.75);
    QVERIFY(a->editedConfigValid());
    const Config edited = a->editedConfig();

    const QString path = a.dir.filePath(QStringLiteral("case.json"));
    QString error;
    QVERIFY2(a->saveConfig(path, &error), qPrintable(error));
    QVERIFY(!a->isWindowModified());
    QCOMPARE(a->currentFile(), QFileInfo(path).absoluteFilePath());
    // Nothing but the file itself is left in the directory (no temp files).
    const QStringList left =
        QDir(a.dir.path()).entryList({QStringLiteral("*.json*")}, QDir::Files | QDir::Hidden);
    QCOMPARE(left, QStringList{QStringLiteral("case.json")});

    // The CLI's reader accepts it and sees the same case.
    const Config via_core = load_config(QFile::encodeName(path).toStdString());
    QCOMPARE(QString::fromStdString(to_json_text(via_core)),
             QString::fromStdString(to_json_text(edited)));

    Studio b;
    QVERIFY(b.waitSettled());
    QVERIFY2(b->openConfig(path, &error), qPrintable(error));
    QCOMPARE(QString::fromStdString(to_json_text(b->editedConfig())),
             QString::fromStdString(to_json_text(edited)));
    QCOMPARE(b->designPanel()->shaperType(), ShaperType::EI);
    QVERIFY(b->designPanel()->designDiffers());
    QCOMPARE(b->fieldEditor(QStringLiteral("design.trolley_spacing"))->value(), 5.5);
    QCOMPARE(b->movePanel()->profile(), MoveProfile::SCurve);
    QVERIFY(b.waitSettled());
    QCOMPARE(b->shownPreview()->config.crane.rope_length, 8.5);
    QVERIFY(b->windowTitle().contains(QStringLiteral("case.json")));
  }

  void thePresetsAreEmbeddedAndMatchTheFiles() {
    const QList<Preset> presets = builtin_presets();
    QStringList names;
    for (const Preset& p : presets) names << QFileInfo(p.path).fileName();
    QVERIFY(names.contains(QStringLiteral("paper-simulation.json")));
    QVERIFY(names.contains(QStringLiteral("paper-experiment.json")));
    for (const Preset& p : presets) {
      QVERIFY(!p.title.isEmpty());
      const QString disk = QStringLiteral(DUALCRANE_PRESETS_DIR "/") + QFileInfo(p.path).fileName();
      QCOMPARE(
          QString::fromStdString(to_json_text(load_config_file(p.path))),
          QString::fromStdString(to_json_text(load_config(QFile::encodeName(disk).toStdString()))));
    }
    Studio s;
    QString error;
    QVERIFY2(s->openConfig(QStringLiteral(":/presets/paper-experiment.json"), &error),
             qPrintable(error));
    QCOMPARE(s->editedConfig().crane.com_offset, 0.105);  // not rounded by the editor
    QVERIFY(s->currentFile().isEmpty());                  // a preset is not a file to save over
    QVERIFY(s.waitSettled());
    QCOMPARE(s->shownPreview()->config.crane.trolley_spacing, 0.63);
  }

  void aBrokenFileIsRefusedWithWhereAndTheCaseKept() {
    Studio s;
    QVERIFY(s.waitSettled());
    const Config before = s->editedConfig();
    const QString broken = s.dir.filePath(QStringLiteral("broken.json"));
    write_all(broken, "{\n  \"crane\": {\n    \"rope_length\": 10,\n  }\n}\n");
    QString error;
    QVERIFY(!s->openConfig(broken, &error));
    QVERIFY2(error.contains(QStringLiteral("line")), qPrintable(error));
    QCOMPARE(QString::fromStdString(to_json_text(s->editedConfig())),
             QString::fromStdString(to_json_text(before)));

    const QString unknown = s.dir.filePath(QStringLiteral("unknown.json"));
    write_all(unknown, R"({"crane": {"rope_lenght": 10}})");
    QVERIFY(!s->openConfig(unknown, &error));
    QVERIFY2(error.contains(QStringLiteral("rope_lenght")), qPrintable(error));
    QVERIFY(!s->openConfig(s.dir.filePath(QStringLiteral("missing.json")), &error));
  }

  void recentFilesAreNewestFirstBoundedAndRemembered() {
    QTemporaryDir dir;
    const QString ini = dir.filePath(QStringLiteral("r.ini"));
    {
      QSettings settings(ini, QSettings::IniFormat);
      QMenu menu;
      RecentFiles r(&settings, &menu);
      for (int i = 0; i < RecentFiles::kMax + 3; ++i)
        r.add(dir.filePath(QStringLiteral("f%1.json").arg(i)));
      r.add(dir.filePath(QStringLiteral("f5.json")));  // again: moves to the front, no duplicate
      QCOMPARE(r.files().size(), RecentFiles::kMax);
      QVERIFY(r.files().front().endsWith(QStringLiteral("f5.json")));
      QCOMPARE(r.files().count(r.files().front()), 1);
      r.add(QStringLiteral(":/presets/paper-simulation.json"));  // presets are not "recent files"
      QVERIFY(r.files().front().endsWith(QStringLiteral("f5.json")));
      QVERIFY(menu.actions().size() >= RecentFiles::kMax);
    }
    QSettings settings(ini, QSettings::IniFormat);
    QMenu menu;
    RecentFiles again(&settings, &menu);
    QCOMPARE(again.files().size(), RecentFiles::kMax);
    QVERIFY(again.files().front().endsWith(QStringLiteral("f5.json")));
  }

  void exportsWritePlotsAndData() {
    Studio s;
    QVERIFY(s.waitSettled());
    QString error;
    const QString png = s.dir.filePath(QStringLiteral("swing.png"));
    QVERIFY2(s->exportPlot(s->swingPlot(), png, &error), qPrintable(error));
    QImage img(png);
    QVERIFY(!img.isNull());
    QVERIFY(img.width() > 100 && img.height() > 100);

    const QString pdf = s.dir.filePath(QStringLiteral("swing.pdf"));
    QVERIFY2(s->exportPlot(s->swingPlot(), pdf, &error), qPrintable(error));
    QVERIFY(read_all(pdf).startsWith(QStringLiteral("%PDF")));
    QVERIFY(!s->exportPlot(s->swingPlot(), s.dir.filePath(QStringLiteral("swing.bmpx")), &error));

    const QString csv = s.dir.filePath(QStringLiteral("data.csv"));
    QVERIFY2(s->exportData(csv, &error), qPrintable(error));
    const QStringList lines = read_all(csv).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    const auto samples = s->shownPreview()->shaped.sim.samples.size();
    QCOMPARE(static_cast<std::size_t>(lines.size()), samples + 2);  // comment, header, samples
    QVERIFY(lines.at(1).startsWith(QStringLiteral("t_s,unshaped_x1_m")));
    const int columns = static_cast<int>(lines.at(1).count(QLatin1Char(',')));
    QCOMPARE(static_cast<int>(lines.last().count(QLatin1Char(','))), columns);
    // The first sample is the start: t = 0, trolley 1 at 0.
    QVERIFY(lines.at(2).startsWith(QStringLiteral("0,0,")));

    const QString table = s.dir.filePath(QStringLiteral("table.csv"));
    QVERIFY2(s->exportComparison(table, &error), qPrintable(error));
    QVERIFY(read_all(table).contains(QStringLiteral("\nzvd,1,")));
    const QStringList left =
        QDir(s.dir.path()).entryList({QStringLiteral("*.part")}, QDir::Files | QDir::Hidden);
    QVERIFY2(left.isEmpty(), qPrintable(left.join(QLatin1Char(' '))));
  }

  // File > Export > lift plan: refused without ratings (naming the field), then a PDF in the
  // studio's language, written whole (no temporary left behind).
  void exportsTheLiftPlan() {
    Studio s;
    QVERIFY(s.waitSettled());
    QString error;
    const QString pdf = s.dir.filePath(QStringLiteral("plan.pdf"));
    QVERIFY(!s->exportLiftPlan(pdf, &error));
    QVERIFY2(error.contains(QStringLiteral("crane.rated_loads")), qPrintable(error));
    QVERIFY(!QFile::exists(pdf));

    Config c = *s->lastValidConfig();
    c.crane.rating.rated_loads = std::array<double, 2>{6876.0, 6876.0};
    s->setConfig(c);
    QVERIFY(s.waitSettled());
    for (const QString& language : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
      QVERIFY(s->setLanguage(language));
      QVERIFY2(s->exportLiftPlan(pdf, &error), qPrintable(error));
      const QString text = read_all(pdf);
      QVERIFY(text.startsWith(QStringLiteral("%PDF")));
      QVERIFY(text.size() > 20000);
    }
    const QStringList left =
        QDir(s.dir.path()).entryList({QStringLiteral("*.part")}, QDir::Files | QDir::Hidden);
    QVERIFY2(left.isEmpty(), qPrintable(left.join(QLatin1Char(' '))));
  }

  void theSessionComesBack() {
    QTemporaryDir dir;
    MainWindowOptions o;
    o.settings_path = dir.filePath(QStringLiteral("session.ini"));
    QSize size;
    {
      MainWindow w(o);
      // A size the test screen can hold (a larger one comes back clamped: test_small_screen).
      size = QSize(1234, 876)
                 .boundedTo(w.screen()->availableGeometry().size() - QSize(40, 60))
                 .expandedTo(w.minimumSizeHint());
      w.resize(size);
      w.show();
      QVERIFY(QTest::qWaitFor([&] { return w.shownPreview() != nullptr; }, 30000));
      w.fieldEditor(QStringLiteral("crane.rope_length"))->spinBox()->setValue(12.5);
      w.tabs()->setCurrentIndex(3);
      w.setWindowModified(false);  // no "save changes?" question in a test
      w.close();
    }
    MainWindow w(o);
    QCOMPARE(w.editedConfig().crane.rope_length, 12.5);
    QCOMPARE(w.tabs()->currentIndex(), 3);
    // The saved size, unless the window's minimum is wider than the test screen (800 px
    // offscreen, below the 1280 px the comparison table's columns are sized for): then it
    // comes back clamped to the screen, less the frame a window not yet shown is given
    // (MainWindow::clampToScreen; small screens are test_small_screen's).
    const QSize room = w.screen()->availableGeometry().size() - QSize(8, 34);
    QCOMPARE(w.size(), size.boundedTo(room).expandedTo(w.minimumSizeHint().boundedTo(room)));
  }
};

QTEST_MAIN(TestFiles)
#include "test_files.moc"
