// SPDX-License-Identifier: GPL-3.0-or-later
// `dualcrane-studio --screenshot FILE [CONFIG]`: the real program writes a real PNG of the
// window with its preview, refuses bad input with exit code 2, and the in-process function
// does the same.
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>

#include "dualcrane/widgets/screenshot.hpp"

using namespace dualcrane;

namespace {

struct Run {
  int code = -1;
  QString err;
};

Run studio(const QStringList& args) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(DUALCRANE_STUDIO_EXE), args);
  if (!p.waitForFinished(120000)) {
    p.kill();
    return {};
  }
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
          QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace

class TestScreenshot : public QObject {
  Q_OBJECT

 private slots:
  void theProgramWritesAPngOfTheWindow() {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    const Run r = studio({QStringLiteral("--screenshot"), png, QStringLiteral("--size"),
                          QStringLiteral("1280x800"),
                          QStringLiteral(DUALCRANE_PRESETS_DIR "/paper-simulation.json")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(QFileInfo(png).size() > 10000);
    const QImage img(png);
    QCOMPARE(img.size(), QSize(1280, 800));
    // A computed preview has the shaped (blue) and unshaped (red) curves on screen; an empty
    // window has neither.
    int blue = 0, red = 0;
    for (int y = 0; y < img.height(); y += 2) {
      for (int x = 0; x < img.width(); x += 2) {
        const QColor c = img.pixelColor(x, y);
        if (c.blue() > 200 && c.red() < 60 && c.green() > 90 && c.green() < 140) ++blue;
        if (c.red() > 190 && c.green() < 70 && c.blue() < 60) ++red;
      }
    }
    QVERIFY2(blue > 200, qPrintable(QString::number(blue)));
    QVERIFY2(red > 200, qPrintable(QString::number(red)));
  }

  void aBadConfigIsRefusedWithExitCode2() {
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    QFile preset(QStringLiteral(DUALCRANE_PRESETS_DIR "/paper-simulation.json"));
    QVERIFY(preset.open(QIODevice::ReadOnly));
    QByteArray text = preset.readAll();
    QVERIFY(text.contains("\"rope_length\": 10,"));
    text.replace("\"rope_length\": 10,", "\"rope_length\": -3,");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
    f.close();
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    Run r = studio({QStringLiteral("--screenshot"), png, bad});
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(QStringLiteral("rope_length")), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(png));

    r = studio({QStringLiteral("--screenshot"), png, dir.filePath(QStringLiteral("missing.json"))});
    QCOMPARE(r.code, 2);
    r = studio(
        {QStringLiteral("--screenshot"), png, QStringLiteral("--size"), QStringLiteral("huge")});
    QCOMPARE(r.code, 2);
    r = studio({QStringLiteral("--no-such-flag")});
    QCOMPARE(r.code, 2);
  }

  void theSameFunctionInProcess() {
    QTemporaryDir dir;
    ScreenshotOptions o;
    o.output = dir.filePath(QStringLiteral("in.png"));
    o.size = QSize(1024, 700);
    o.tab = 3;  // sensitivity
    QString messages;
    QTextStream err(&messages);
    QCOMPARE(render_screenshot(o, err), 0);
    QCOMPARE(QImage(o.output).size(), QSize(1024, 700));

    o.config = dir.filePath(QStringLiteral("nope.json"));
    QCOMPARE(render_screenshot(o, err), 2);
    err.flush();
    QVERIFY(messages.contains(QStringLiteral("nope.json")));
  }
};

QTEST_MAIN(TestScreenshot)
#include "test_screenshot.moc"
