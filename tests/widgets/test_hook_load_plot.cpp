// SPDX-License-Identifier: GPL-3.0-or-later
// The hook-load plot holds each rated crane's predicted load against its limit: the limit line
// at rating x tandem derating, and a marker at the worst instant above it; and, during and
// after a run on drives that measure it, the hook load the drives report beside the prediction.
#include <QSignalSpy>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "drive_console_support.hpp"
#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/drive_console.hpp"
#include "dualcrane/widgets/preview_compute.hpp"
#include "dualcrane/widgets/tension_plot.hpp"

using namespace dualcrane;

namespace {

struct Peak {
  double t = 0, v = 0;
};
Peak peak(QCPGraph* g) {
  Peak p;
  for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
    if (it->value > p.v) p = {it->key, it->value};
  }
  return p;
}

Config paper() {
  return load_config_file(QStringLiteral(":/presets/paper-simulation.json"));
}

DriveSample sample(double t, double n1, double n2) {
  DriveSample d;
  d.t_s = t;
  d.hook_load_n = {n1, n2};
  return d;
}

// The curve's value at `t`, linear between its points.
double valueAt(QCPGraph* g, double t) {
  auto d = g->data();
  auto hi = d->findBegin(t, false);
  if (hi == d->constEnd()) return (d->constEnd() - 1)->value;
  if (hi == d->constBegin() || hi->key == t) return hi->value;
  auto lo = hi - 1;
  return lo->value + (t - lo->key) / (hi->key - lo->key) * (hi->value - lo->value);
}

}  // namespace

class TestHookLoadPlot : public QObject {
  Q_OBJECT

 private slots:
  void unratedCranesShowNoLimit() {
    TensionPlot p;
    p.showPreview(compute_preview(paper()));
    for (int row = 0; row < 2; ++row) {
      QCOMPARE(p.curve(row, 3)->data()->size(), 0);
      QCOMPARE(p.curve(row, 4)->data()->size(), 0);
    }
  }

  void limitLineAndTheWorstExcessAreShown() {
    Config c = paper();
    // Static hook load m g / (2 cos asin 0.2) = 5001 N a crane; rated 6000 N each, derated
    // to 0.8: 4800 N, below even the static load, so the whole move is over the limit.
    c.crane.rating.rated_loads = std::array<double, 2>{6000.0, 6000.0};
    c.crane.rating.tandem_derating = 0.8;
    TensionPlot p;
    p.showPreview(compute_preview(c));
    for (int row = 0; row < 2; ++row) {
      QCPGraph* limit = p.curve(row, 3);
      QCOMPARE(limit->data()->size(), 2);
      QVERIFY(std::abs(limit->data()->begin()->value - 4.8) < 1e-12);
      // The marker sits on the shaped move's peak load: the worst instant.
      QCPGraph* over = p.curve(row, 4);
      QCOMPARE(over->data()->size(), 1);
      const Peak top = peak(p.curve(row, 1));
      QVERIFY(std::abs(over->data()->begin()->key - top.t) < 1e-9);
      QVERIFY(std::abs(over->data()->begin()->value - top.v) < 1e-9);
    }
    QVERIFY2(p.title().contains(QStringLiteral("above rating")), qPrintable(p.title()));
  }

  void aRatingAboveThePeakMarksNothing() {
    Config c = paper();
    const PreviewResult base = compute_preview(c);
    // A limit 1 % above the shaped move's peak load.
    const double rated = base.shaped.sim.metrics.tension_max * 1.01 / 0.8;
    c.crane.rating.rated_loads = std::array<double, 2>{rated, rated};
    TensionPlot p;
    p.showPreview(compute_preview(c));
    for (int row = 0; row < 2; ++row) {
      QCOMPARE(p.curve(row, 3)->data()->size(), 2);
      QCOMPARE(p.curve(row, 4)->data()->size(), 0);
      QVERIFY(peak(p.curve(row, 1)).v < p.curve(row, 3)->data()->begin()->value);
    }
  }

  // The drives' readings go on the measured curve in kN; a reading missing on one crane leaves
  // a gap there only, and a run that starts over (its time back at 0) replaces the last run.
  void measuredSamplesMakeTheMeasuredCurve() {
    TensionPlot p;
    p.showPreview(compute_preview(paper()));
    QVERIFY(!p.curve(0, TensionPlot::kMeasuredCurve)->name().isEmpty());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    p.addMeasured({sample(0.0, 5001, 5002), sample(0.02, 5100, nan), sample(0.04, 5200, 5150)});
    QCOMPARE(p.curve(0, TensionPlot::kMeasuredCurve)->data()->size(), 3);
    QCOMPARE(p.curve(1, TensionPlot::kMeasuredCurve)->data()->size(), 2);
    QVERIFY(std::abs(p.curve(0, TensionPlot::kMeasuredCurve)->data()->at(2)->value - 5.2) < 1e-12);
    // Without a hook_load register the drives report none: nothing is added.
    p.addMeasured({sample(0.06, nan, nan)});
    QCOMPARE(p.curve(0, TensionPlot::kMeasuredCurve)->data()->size(), 3);
    p.addMeasured({sample(0.0, 4000, 4000)});
    QCOMPARE(p.curve(0, TensionPlot::kMeasuredCurve)->data()->size(), 1);
    QCOMPARE(p.curve(1, TensionPlot::kMeasuredCurve)->data()->size(), 1);
  }

  // End to end on the console's simulated drives (which carry hook_load registers): the plot
  // the main window wires to the adapter shows the measured hook loads of the whole move beside
  // its prediction, starting from the static share of the weight. How closely they follow the
  // prediction is tests/drivers/test_simulated_crane.cpp's, in simulated time: here the cycles
  // run on the wall clock, and a late one on a loaded machine jerks the trolleys and the load.
  void aRunOnTheSimulatedDrivesShowsTheMeasuredTrace() {
    const Config c = testing::shortMove(ShaperType::ZV);
    DriveConsole dc;
    testing::setPlan(dc, c);
    TensionPlot p;
    p.showPreview(compute_preview(c));
    QObject::connect(dc.adapter(), &DriveAdapter::samples, &p, &TensionPlot::addMeasured);
    QSignalSpy snapshots(dc.adapter(), &DriveAdapter::stateChanged);
    dc.connectDrives();
    while (!dc.canArm()) QVERIFY(snapshots.wait(30000));
    dc.arm();
    while (testing::state(dc) != drivers::ControllerState::Armed) QVERIFY(snapshots.wait(30000));
    QSignalSpy finished(dc.adapter(), &DriveAdapter::moveFinished);
    // Start unlocks once the plan's verdict is in and the swing has been watched for a period.
    QTRY_VERIFY_WITH_TIMEOUT(dc.canStart(), 30000);
    dc.startMove();
    QVERIFY(finished.wait(60000));
    const auto summary = finished.front().front().value<drivers::RunSummary>();
    QVERIFY2(summary.completed, summary.stop_message.c_str());
    const double duration = dc.currentPlan()->duration_s();
    for (int row = 0; row < 2; ++row) {
      QCPGraph* measured = p.curve(row, TensionPlot::kMeasuredCurve);
      QCPGraph* predicted = p.curve(row, 1);
      QVERIFY(measured->data()->size() > 50);
      // The first reading is the load hanging still, as the prediction's first sample, give or
      // take the first cycle's acceleration (m a sin(theta) / 2: 0.5 % for 0.25 m/s^2).
      const auto first = measured->data()->constBegin();
      QVERIFY2(
          std::abs(first->value - valueAt(predicted, first->key)) < 1e-2 * first->value,
          qPrintable(
              QStringLiteral("%1 vs %2 kN").arg(first->value).arg(valueAt(predicted, first->key))));
      // Over the whole move, to within a cycle or two at either end.
      const double cycle = dc.adapter()->drivesConfig().cycle_period_s();
      QVERIFY(first->key <= 2 * cycle);
      QVERIFY((measured->data()->constEnd() - 1)->key >= duration - 2 * cycle);
    }
    QVERIFY(!p.curve(0, TensionPlot::kMeasuredCurve)->name().isEmpty());
  }
};

QTEST_MAIN(TestHookLoadPlot)
#include "test_hook_load_plot.moc"
