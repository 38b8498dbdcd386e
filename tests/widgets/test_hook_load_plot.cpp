// SPDX-License-Identifier: GPL-3.0-or-later
// The hook-load plot holds each rated crane's predicted load against its limit: the limit line
// at rating x tandem derating, and a marker at the worst instant above it.
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "widgets/config_files.hpp"
#include "widgets/preview_compute.hpp"
#include "widgets/tension_plot.hpp"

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
};

QTEST_MAIN(TestHookLoadPlot)
#include "test_hook_load_plot.moc"
