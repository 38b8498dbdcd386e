// SPDX-License-Identifier: GPL-3.0-or-later
// The Simplified Chinese catalogue is complete: every text of the studio has a translation
// (lupdate marks new ones "unfinished"; none may stay so), and the compiled catalogue carries
// the operator's drive texts.
#include <QFile>
#include <QTranslator>
#include <QXmlStreamReader>
#include <QtTest>

#include "dualcrane/drivers/controller.hpp"

class TestCatalogue : public QObject {
  Q_OBJECT

 private slots:
  void everySourceTextHasAChineseTranslation() {
    int messages = 0;
    const QStringList untranslated = untranslated_in(
        QStringLiteral(QT_TESTCASE_SOURCEDIR "/../../app/studio/resources/i18n/dualcrane_zh_CN.ts"),
        &messages);
    QVERIFY(messages > 400);
    QVERIFY2(untranslated.isEmpty(), qPrintable(untranslated.join(QLatin1Char('\n'))));
  }

  // The lift plan's own catalogue (widgets/liftplan), which the CLI prints with as well.
  void everyLiftPlanTextHasAChineseTranslation() {
    int messages = 0;
    const QStringList untranslated =
        untranslated_in(QStringLiteral(QT_TESTCASE_SOURCEDIR
                                       "/../../widgets/liftplan/i18n/dualcrane_liftplan_zh_CN.ts"),
                        &messages);
    QVERIFY(messages > 90);
    QVERIFY2(untranslated.isEmpty(), qPrintable(untranslated.join(QLatin1Char('\n'))));
  }

  void theCompiledCatalogueHasTheDriveTexts() {
    QTranslator t;
    QVERIFY(t.load(QStringLiteral("dualcrane_zh_CN"), QStringLiteral(DUALCRANE_I18N_DIR)));
    QCOMPARE(t.translate("dualcrane::DriveConsole", "Not ready to arm: %1"),
             QStringLiteral("无法使能：%1"));
    QCOMPARE(t.translate("dualcrane::DriveNames", "Quick stop active"),
             QStringLiteral("快速停止激活"));
    QCOMPARE(t.translate("dualcrane::DriveConsole", "Disarm"), QStringLiteral("解除使能"));
  }

  // The names of the drivers' stop reason table, which lupdate cannot read, each translated
  // where stop_reason_name() looks for it.
  void everyStopReasonNameIsTranslated() {
    QTranslator t;
    QVERIFY(t.load(QStringLiteral("dualcrane_zh_CN"), QStringLiteral(DUALCRANE_I18N_DIR)));
    QStringList missing;
    for (const auto& row : dualcrane::drivers::stop_reasons()) {
      if (row.name && t.translate("dualcrane::DriveNames", row.name).isEmpty())
        missing << QString::fromLatin1(row.name);
    }
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join(QLatin1Char('\n'))));
    QCOMPARE(t.translate("dualcrane::DriveNames", "drive left operation"),
             QStringLiteral("驱动器退出运行"));
  }

 private:
  // "context: source" of each message without a translation in the .ts file at `path`
  // (lupdate marks new ones "unfinished"); *messages counts them all. Fails the test when the
  // file cannot be read or parsed.
  static QStringList untranslated_in(const QString& path, int* messages) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
      QTest::qFail(qPrintable(path), __FILE__, __LINE__);
      return {};
    }
    QXmlStreamReader xml(&f);
    QString context, source;
    QStringList untranslated;
    while (!xml.atEnd()) {
      xml.readNext();
      if (!xml.isStartElement()) continue;
      if (xml.name() == QLatin1String("name")) {
        context = xml.readElementText();
      } else if (xml.name() == QLatin1String("source")) {
        source = xml.readElementText();
        ++*messages;
      } else if (xml.name() == QLatin1String("translation")) {
        const bool unfinished =
            xml.attributes().value(QLatin1String("type")) == QLatin1String("unfinished");
        const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
        if (unfinished || text.trimmed().isEmpty()) untranslated << context + ": " + source;
      }
    }
    if (xml.hasError()) QTest::qFail(qPrintable(xml.errorString()), __FILE__, __LINE__);
    return untranslated;
  }
};

QTEST_MAIN(TestCatalogue)
#include "test_catalogue.moc"
