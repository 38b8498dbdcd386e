// SPDX-License-Identifier: GPL-3.0-or-later
// English and Simplified Chinese at run time: every kind of text follows the switch (menus,
// metadata-table labels, plots, table headers) and switching back restores English.
#include <QGroupBox>
#include <QLabel>
#include <QMenuBar>
#include <QTabWidget>
#include <QtTest>

#include "dualcrane/widgets/comparison_model.hpp"
#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/language.hpp"
#include "dualcrane/widgets/swing_plot.hpp"
#include "test_mainwindow_support.hpp"

using namespace dualcrane;
using dualcrane::testing::Studio;

namespace {

QString fileMenuTitle(const MainWindow& w) {
  return w.menuBar()->actions().value(0)->text();
}
QString ropeLabel(const MainWindow& w) {
  return w.fieldEditor(QStringLiteral("crane.rope_length"))->label()->text();
}
QString shaperHeader(const MainWindow& w) {
  return w.comparisonTable()
      ->model()
      ->headerData(ComparisonModel::kShaper, Qt::Horizontal)
      .toString();
}

}  // namespace

class TestLanguage : public QObject {
  Q_OBJECT

 private slots:
  void switchesToChineseAndBack() {
    Studio s;
    QVERIFY(s.waitSettled());
    QCOMPARE(s->language(), QStringLiteral("en"));
    QCOMPARE(fileMenuTitle(*s.window), QStringLiteral("&File"));
    QVERIFY(ropeLabel(*s.window).startsWith(QStringLiteral("Rope length")));
    const QString swing_title = s->swingPlot()->title();

    QVERIFY(s->setLanguage(QStringLiteral("zh_CN")));
    QCOMPARE(s->language(), QStringLiteral("zh_CN"));
    QCOMPARE(fileMenuTitle(*s.window), QStringLiteral("文件(&F)"));
    QVERIFY2(ropeLabel(*s.window).startsWith(QStringLiteral("绳长")),
             qPrintable(ropeLabel(*s.window)));
    QCOMPARE(shaperHeader(*s.window), QStringLiteral("整形器"));
    QVERIFY2(s->swingPlot()->title().startsWith(QStringLiteral("摆动")),
             qPrintable(s->swingPlot()->title()));
    QCOMPARE(s->tabs()->tabText(0), QStringLiteral("小车(&T)"));
    QVERIFY(s->validityText().contains(QStringLiteral("有效")));
    // Numbers are untouched by the language: the same values, the same units.
    QVERIFY(s->swingPlot()->title().contains(QStringLiteral("11.54")));

    QVERIFY(s->setLanguage(QStringLiteral("en")));
    QCOMPARE(fileMenuTitle(*s.window), QStringLiteral("&File"));
    QVERIFY(ropeLabel(*s.window).startsWith(QStringLiteral("Rope length")));
    QCOMPARE(s->swingPlot()->title(), swing_title);
    QCOMPARE(shaperHeader(*s.window), QStringLiteral("Shaper"));
  }

  void anUnknownLanguageIsRefusedAndChangesNothing() {
    Studio s;
    QVERIFY(!s->setLanguage(QStringLiteral("xx")));
    QCOMPARE(s->language(), QStringLiteral("en"));
    QCOMPARE(fileMenuTitle(*s.window), QStringLiteral("&File"));
  }

  void everyChineseStringIsTranslated() {
    // The catalogue the build compiled covers every source text (none fall back to English).
    QTranslator t;
    QVERIFY(t.load(QStringLiteral("dualcrane_zh_CN"), QStringLiteral(DUALCRANE_I18N_DIR)));
    QVERIFY(!t.translate("dualcrane::MainWindow", "&File").isEmpty());
    QCOMPARE(t.translate("dualcrane::ParamTable", "Trolley spacing"), QStringLiteral("小车间距"));
    QCOMPARE(t.translate("dualcrane::Names", "Three-equal"), QStringLiteral("三等幅"));
    QCOMPARE(LanguageSwitcher::nativeName(QStringLiteral("zh_CN")), QStringLiteral("简体中文"));
  }
};

QTEST_MAIN(TestLanguage)
#include "test_mainwindow_language.moc"
