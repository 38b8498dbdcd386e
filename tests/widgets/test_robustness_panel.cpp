// SPDX-License-Identifier: GPL-3.0-or-later
#include <qcustomplot.h>

#include <QFile>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "dualcrane/config.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/robustness_panel.hpp"

using dualcrane::RobustnessPanel;
using dualcrane::ShaperType;

namespace {

// The paper's simulation case, shorter so a sweep point costs little.
dualcrane::Config paperCase() {
  dualcrane::Config c;
  c.simulation.duration = 30.0;
  return c;
}

// One axis of a sweep: from, to, steps.
struct Range {
  double from, to;
  int steps;
};

// `p` on paperCase() with a 2-D map of the trolley spacing (`spacing`) against the rope length
// (`rope`) for `shaper`; false when it refuses an axis.
bool setMap(RobustnessPanel& p, Range spacing, Range rope, ShaperType shaper) {
  p.setConfig(paperCase());
  const bool axes = p.setAxis1("trolley_spacing", spacing.from, spacing.to, spacing.steps) &&
                    p.setAxis2("rope_length", rope.from, rope.to, rope.steps);
  p.setTwoDimensional(true);
  p.setShaper(shaper);
  return axes;
}

QVector<double> values(const QCPGraph* g) {
  QVector<double> v;
  for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) v << it->value;
  return v;
}

// The x of every vertical marker line on a 1-D plot.
QVector<double> markerLines(QCustomPlot* plot) {
  QVector<double> xs;
  for (int i = 0; i < plot->itemCount(); ++i) {
    if (auto* l = qobject_cast<QCPItemStraightLine*>(plot->item(i))) xs << l->point1->coords().x();
  }
  return xs;
}

}  // namespace

class TestRobustnessPanel : public QObject {
  Q_OBJECT

 private slots:
  void oneDimensionalSweepCompletesAndIsPlotted() {
    RobustnessPanel p;
    p.setConfig(paperCase());
    QVERIFY(p.setAxis1("trolley_spacing", 4.5, 7.5, 7));
    QVERIFY(p.setMetric("theta1_res"));
    p.setShaper(ShaperType::ZVD);
    QSignalSpy progress(&p, &RobustnessPanel::progressChanged);
    QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
    p.run();
    QVERIFY(p.isRunning());  // returns at once: the sweep runs off the GUI thread
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(done.at(0).at(1).toString()));
    QVERIFY(!p.isRunning());
    QVERIFY(progress.count() >= 2);
    QCOMPARE(progress.last().at(0).toInt(), 100);
    QCOMPARE(p.findChild<QProgressBar*>()->value(), 100);

    QCustomPlot* plot = p.sweepPlot();
    QCOMPARE(plot->graphCount(), 1);
    const QVector<double> y = values(plot->graph(0));
    QCOMPARE(y.size(), 7);
    for (double v : y) QVERIFY(std::isfinite(v) && v >= 0.0);
    // ZVD designed for D = 6 m: residual swing is smallest at the nominal spacing (index 3)
    // and grows with the spacing error both ways.
    QVERIFY2(y[3] < y[0] && y[3] < y[6], "residual is not smallest at the design point");
    QVERIFY(y[3] < 0.2);  // degrees
  }

  void allShapersGiveOneCurveEach() {
    RobustnessPanel p;
    p.setConfig(paperCase());
    QVERIFY(p.setAxis1("rope_length", 9.0, 11.0, 3));
    p.setShaper(std::nullopt);
    QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
    p.run();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    QVERIFY(done.at(0).at(0).toBool());
    const auto types = dualcrane::all_shaper_types();
    QCOMPARE(p.sweepPlot()->graphCount(), static_cast<int>(types.size()));
    for (int i = 0; i < p.sweepPlot()->graphCount(); ++i) {
      QCOMPARE(p.sweepPlot()->graph(i)->dataCount(), 3);
    }
  }

  // The sequence `dualcrane design` found for rope +-5 % and spacing +-0.3 m (README): swept
  // with the others, it stays within the design's 0.1 deg residual limit across the rope range.
  void allShapersIncludeTheCasesCustomSequence() {
    dualcrane::Config c = paperCase();
    c.shaper.type = ShaperType::Custom;
    c.shaper.times = {0, 1.99101, 3.98667};
    c.shaper.amplitudes = {0.247581, 0.49328, 0.259139};
    RobustnessPanel p;
    p.setConfig(c);
    QVERIFY(p.setAxis1("rope_length", 9.5, 10.5, 3));
    QVERIFY(p.setMetric("theta1_res"));
    p.setShaper(std::nullopt);
    QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
    p.run();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(done.at(0).at(1).toString()));
    const int n = static_cast<int>(dualcrane::all_shaper_types().size());
    QCOMPARE(p.sweepPlot()->graphCount(), n + 1);
    const QCPGraph* custom = p.sweepPlot()->graph(n);
    QCOMPARE(custom->name(), QStringLiteral("Custom"));
    const QVector<double> y = values(custom);
    QCOMPARE(y.size(), 3);
    for (double v : y) QVERIFY2(v >= 0 && v <= 0.1, qPrintable(QString::number(v)));
  }

  void twoDimensionalMapMarksTheNominalPoint() {
    RobustnessPanel p;
    QVERIFY(setMap(p, {5.0, 7.0, 4}, {9.0, 11.0, 3}, ShaperType::EI));
    QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
    p.run();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(done.at(0).at(1).toString()));
    QCPColorMap* map = nullptr;
    QCPGraph* mark = nullptr;
    for (int i = 0; i < p.mapPlot()->plottableCount(); ++i) {
      if (auto* m = qobject_cast<QCPColorMap*>(p.mapPlot()->plottable(i))) map = m;
      if (auto* g = qobject_cast<QCPGraph*>(p.mapPlot()->plottable(i))) mark = g;
    }
    QVERIFY(map && mark);
    QCOMPARE(map->data()->keySize(), 4);
    QCOMPARE(map->data()->valueSize(), 3);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 3; ++j) QVERIFY(std::isfinite(map->data()->cell(i, j)));
    }
    QVERIFY(map->colorScale());
    QCOMPARE(mark->dataCount(), 1);
    QCOMPARE(mark->data()->constBegin()->key, 6.0);
    QCOMPARE(mark->data()->constBegin()->value, 10.0);
  }

  void cancelStopsTheSweep() {
    RobustnessPanel p;
    // Far too long to finish by accident.
    QVERIFY(setMap(p, {4.0, 8.0, 120}, {8.0, 12.0, 120}, ShaperType::ZVD));
    QSignalSpy progress(&p, &RobustnessPanel::progressChanged);
    QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
    QElapsedTimer clock;
    clock.start();
    p.run();
    QTRY_VERIFY_WITH_TIMEOUT(progress.count() >= 2, 30000);  // it is really computing
    p.cancel();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 20000);
    QCOMPARE(done.at(0).at(0).toBool(), false);
    QVERIFY(p.statusText().contains("Cancelled"));
    QVERIFY(!p.isRunning());
    QVERIFY(progress.last().at(0).toInt() < 100);
    QCOMPARE(p.mapPlot()->plottableCount(), 0);  // nothing half-done is plotted
  }

  void aNewRunDropsTheOldRunsResults() {
    RobustnessPanel p;
    QVERIFY(setMap(p, {4.0, 8.0, 60}, {8.0, 12.0, 60}, ShaperType::ZVD));
    QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
    p.run();
    p.setTwoDimensional(false);
    QVERIFY(p.setAxis1("trolley_spacing", 5.0, 7.0, 5));
    p.run();
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
    QVERIFY(done.at(0).at(0).toBool());
    QTest::qWait(300);
    QCOMPARE(done.count(), 1);  // the first run never reports
    QCOMPARE(p.mapPlot()->plottableCount(), 0);
    QCOMPARE(p.sweepPlot()->graphCount(), 1);
    QCOMPARE(p.sweepPlot()->graph(0)->dataCount(), 5);
  }

  void liveEditsGiveACoarseThenTheFullGrid();
  void exportsCarryTheCase();

  void badRangeIsRefusedWithAReason() {
    RobustnessPanel p;
    p.setConfig(paperCase());
    QVERIFY(p.setAxis1("trolley_spacing", 7.0, 5.0, 5));
    QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
    p.run();
    QCOMPARE(done.count(), 1);
    QCOMPARE(done.at(0).at(0).toBool(), false);
    QVERIFY(done.at(0).at(1).toString().contains("range"));
    QVERIFY(!p.isRunning());
    QVERIFY(!p.setAxis1("no_such_parameter", 0, 1, 2));
  }

  // 300 steps typed is 300, refused at the field with the range (it gave 30: the spin box
  // dropped the keystroke that took it past 201); the sweep is not run over it.
  void stepsOutOfRangeAreRefusedNotCut() {
    RobustnessPanel p;
    p.setLive(false);
    p.setConfig(paperCase());
    p.show();
    QVERIFY(QTest::qWaitForWindowExposed(&p));
    dualcrane::FieldEditor* steps = nullptr;
    for (auto* e : p.findChildren<dualcrane::FieldEditor*>()) {
      if (e->key() == QLatin1String("sweep.axis1.steps")) steps = e;
    }
    QVERIFY(steps);
    steps->spinBox()->setFocus();
    steps->spinBox()->selectAll();
    QTest::keyClicks(steps->spinBox(), QStringLiteral("300"));
    QTest::keyClick(steps->spinBox(), Qt::Key_Return);
    QCOMPARE(steps->value(), 300.0);
    QVERIFY2(steps->issue().contains(QStringLiteral("201")), qPrintable(steps->issue()));
    QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
    p.run();
    QCOMPARE(done.count(), 1);
    QCOMPARE(done.at(0).at(0).toBool(), false);
    QVERIFY2(done.at(0).at(1).toString().contains(QStringLiteral("300")),
             qPrintable(done.at(0).at(1).toString()));
    steps->spinBox()->selectAll();
    QTest::keyClicks(steps->spinBox(), QStringLiteral("2.5"));
    QTest::keyClick(steps->spinBox(), Qt::Key_Return);
    QVERIFY2(steps->issue().contains(QStringLiteral("whole")), qPrintable(steps->issue()));
    steps->spinBox()->selectAll();
    QTest::keyClicks(steps->spinBox(), QStringLiteral("5"));
    QTest::keyClick(steps->spinBox(), Qt::Key_Return);
    QVERIFY(!steps->hasIssue());
  }
};

// Live: an edit gets a coarse grid at once and the full grid after the pause; a burst of edits
// ends with the last one's plant on the plot. Stepped on signals, never on sleeps.
void TestRobustnessPanel::liveEditsGiveACoarseThenTheFullGrid() {
  RobustnessPanel p;
  p.setRefineDelay(50);
  p.show();
  QSignalSpy shown(&p, &RobustnessPanel::liveResultShown);
  // What was on the plot at each signal: a later result may replace it before a check runs.
  QVector<int> points;
  connect(&p, &RobustnessPanel::liveResultShown, &p,
          [&] { points << p.sweepPlot()->graph(0)->dataCount(); });
  QVERIFY(p.setAxis1("trolley_spacing", 4.5, 7.5, 21));
  p.setShaper(ShaperType::ZVD);
  dualcrane::Config c = paperCase();
  c.design = c.crane;             // designed for D = 6 m ...
  c.crane.trolley_spacing = 6.5;  // ... the crane really has 6.5 m
  p.setConfig(c);
  QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1, 60000);
  QCOMPARE(shown.first().at(0).toBool(), false);  // the coarse pass comes first
  QCOMPARE(points.first(), RobustnessPanel::kCoarseSteps);
  QTRY_VERIFY_WITH_TIMEOUT(p.shownSweepRefined(), 60000);
  QCOMPARE(shown.last().at(0).toBool(), true);
  QCOMPARE(points.last(), 21);
  QCOMPARE(p.sweepPlot()->graph(0)->dataCount(), 21);
  const QVector<double> lines = markerLines(p.sweepPlot());
  QVERIFY2(lines.contains(6.0) && lines.contains(6.5), "design and plant are both marked");

  // A burst: three edits while the first one's run is in flight.
  shown.clear();
  for (double d : {5.2, 5.6, 7.1}) {
    c.crane.trolley_spacing = d;
    p.setConfig(c);
  }
  QTRY_VERIFY_WITH_TIMEOUT(!shown.isEmpty() && shown.last().at(0).toBool() && !p.isRunning(),
                           60000);
  QVERIFY(markerLines(p.sweepPlot()).contains(7.1));
  QVERIFY(!markerLines(p.sweepPlot()).contains(5.2));
  QVERIFY(shown.count() <= 4);  // coalesced: not a run per edit and grid
}

void TestRobustnessPanel::exportsCarryTheCase() {
  RobustnessPanel p;
  p.setLive(false);
  p.setConfig(paperCase());
  QVERIFY(p.setAxis1("rope_length", 9.0, 11.0, 3));
  QVERIFY(p.setAxis2("trolley_spacing", 5.0, 7.0, 2));
  p.setTwoDimensional(true);
  p.setShaper(ShaperType::ZV);
  QString error;
  QTemporaryDir dir;
  QVERIFY(!p.exportCsv(dir.filePath("none.csv"), &error));  // nothing swept yet
  QVERIFY(error.contains("no sweep"));
  QSignalSpy done(&p, &RobustnessPanel::sweepFinished);
  p.run();
  QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
  QVERIFY(done.at(0).at(0).toBool());
  QVERIFY2(p.exportCsv(dir.filePath("map.csv"), &error), qPrintable(error));
  QFile f(dir.filePath("map.csv"));
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
  QCOMPARE(lines.size(), 2 + 1 + 6);  // two comment lines, the header, 3 x 2 points
  QVERIFY(lines[1].startsWith("# case: Plant: l = 10 m"));
  QVERIFY(lines[1].contains("shaper: ZV"));
  QVERIFY(lines[2].startsWith("crane.rope_length,crane.trolley_spacing,shaper,ok,theta1_res_deg"));
  QVERIFY(lines[3].startsWith("9,5,zv,1,"));
  for (const char* name : {"map.png", "map.pdf"}) {
    QVERIFY2(p.exportImage(dir.filePath(name), &error), qPrintable(error));
    QVERIFY(QFileInfo(dir.filePath(name)).size() > 1000);
  }
}

QTEST_MAIN(TestRobustnessPanel)
#include "test_robustness_panel.moc"
