// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// For the tests that need a screen of a given size: Qt's offscreen platform takes its screens
// from a JSON file named in QT_QPA_PLATFORM, read when the application is made, so the screen
// has to exist before the application does.
#include <QApplication>
#include <QFile>
#include <QSize>
#include <QTemporaryDir>
#include <QTest>

namespace dualcrane::testing {

// main() of a Qt Test `T` on one offscreen screen of `size` (96 dpi, no scaling), in the
// studio's Fusion style.
template <class T>
int runOnPanelScreen(QSize size, int argc, char** argv) {
  QTemporaryDir dir;
  const QString config = dir.filePath(QStringLiteral("screen.json"));
  QFile f(config);
  if (!f.open(QIODevice::WriteOnly)) return 1;
  f.write(
      QStringLiteral("{ \"screens\": [ { \"name\": \"panel\", \"x\": 0, \"y\": 0, \"width\": %1, "
                     "\"height\": %2, \"logicalDpi\": 96, \"logicalBaseDpi\": 96, "
                     "\"dpr\": 1 } ] }")
          .arg(size.width())
          .arg(size.height())
          .toUtf8());
  f.close();
  qputenv("QT_QPA_PLATFORM", QByteArray("offscreen:configfile=") + config.toLocal8Bit());
  QApplication app(argc, argv);
  QApplication::setStyle(QStringLiteral("Fusion"));  // as the studio does
  T t;
  return QTest::qExec(&t, argc, argv);
}

// The rows of a test that runs once in each of the studio's languages (column "language"): what
// fits the screen in English has to fit it in Chinese too.
inline void addLanguageRows() {
  QTest::addColumn<QString>("language");
  QTest::newRow("en") << QStringLiteral("en");
  QTest::newRow("zh_CN") << QStringLiteral("zh_CN");
}

}  // namespace dualcrane::testing
