// SPDX-License-Identifier: GPL-3.0-or-later
// The background preview: off the GUI thread, every shaper, bursts merged, stale results
// dropped, a lone edit started at once, failures reported without losing the last result.
#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/preview_compute.hpp"
#include "dualcrane/widgets/preview_controller.hpp"

using namespace dualcrane;

namespace {
constexpr int kTimeoutMs = 30000;
Config paper() {
  return load_config_file(QStringLiteral(":/presets/paper-simulation.json"));
}
}  // namespace

class TestPreviewController : public QObject {
  Q_OBJECT

 private slots:
  void computesEveryShaperOffTheGuiThread() {
    PreviewController c;
    QSignalSpy ready(&c, &PreviewController::resultReady);
    c.request(paper());
    QTRY_COMPARE_WITH_TIMEOUT(ready.count(), 1, kTimeoutMs);
    const PreviewPtr r = c.latest();
    QVERIFY(r);
    QVERIFY(r->computed_off_gui_thread);
    QCOMPARE(r->comparison.size(), all_shaper_types().size() + 1);
    QCOMPARE(r->comparison.front().type, ShaperType::Unshaped);
    for (const auto& row : r->comparison) QVERIFY2(row.ok, row.error.c_str());
    // The chosen shaper's row is the recorded run, not a second, different computation.
    const ComparisonRow* zvd = r->row(ShaperType::ZVD);
    QVERIFY(zvd);
    QCOMPARE(zvd->metrics.theta1_max, r->shaped.sim.metrics.theta1_max);
    QCOMPARE(zvd->added_delay_s, r->shaped.shaper.duration());
    // ZVD spans one period of the design.
    QVERIFY(std::abs(zvd->added_delay_s - r->shaped.design_period_s) < 1e-9);
    // Metrics-only rows agree with a full run of the same shaper.
    const CaseResult ei = run_case_with(r->config, ShaperType::EI);
    QVERIFY(std::abs(r->row(ShaperType::EI)->metrics.theta1_res - ei.sim.metrics.theta1_res) <
            1e-9);
    QVERIFY(!r->shaped.sim.samples.empty());
    QCOMPARE(r->shaped.sim.samples.size(), r->unshaped.sim.samples.size());
  }

  void aLoneRequestStartsAtOnce() {
    PreviewController c;
    QVERIFY(c.isIdle());
    c.request(paper());
    // Started inside request(): no coalescing delay is added to a single edit.
    QCOMPARE(c.batchesStarted(), 1u);
    QTRY_VERIFY_WITH_TIMEOUT(c.isIdle(), kTimeoutMs);
    QCOMPARE(c.resultsDelivered(), 1u);
  }

  void aBurstCoalescesAndOnlyTheNewestIsShown() {
    PreviewController c;
    QSignalSpy ready(&c, &PreviewController::resultReady);
    Config cfg = paper();
    for (int i = 0; i < 20; ++i) {
      cfg.crane.rope_length = 10.0 + 0.01 * i;
      c.request(cfg);
    }
    QCOMPARE(c.requestedGeneration(), 20u);
    QTRY_VERIFY_WITH_TIMEOUT(c.isIdle(), kTimeoutMs);
    // The first request started at once, the other nineteen merged into one more batch; the
    // first batch's result was stale by the time it finished and was dropped.
    QCOMPARE(c.batchesStarted(), 2u);
    QCOMPARE(ready.count(), 1);
    QCOMPARE(c.resultsDelivered(), 1u);
    const PreviewPtr r = ready.at(0).at(0).value<PreviewPtr>();
    QCOMPARE(r->generation, 20u);
    QCOMPARE(r->config.crane.rope_length, 10.19);
  }

  void requestsDuringTheWindowWaitForIt() {
    PreviewController c;
    c.setCoalesceInterval(300);
    c.request(paper());
    QTRY_VERIFY_WITH_TIMEOUT(c.resultsDelivered() == 1u, kTimeoutMs);
    // Still inside the 300 ms window: the next request waits for it to close.
    Config cfg = paper();
    cfg.crane.trolley_spacing = 5.5;
    c.request(cfg);
    QCOMPARE(c.batchesStarted(), 1u);
    QTRY_VERIFY_WITH_TIMEOUT(c.resultsDelivered() == 2u, kTimeoutMs);
    QCOMPARE(c.batchesStarted(), 2u);
    QCOMPARE(c.latest()->config.crane.trolley_spacing, 5.5);
  }

  void aRefusedRunIsReportedAndTheLastResultKept() {
    PreviewController c;
    c.request(paper());
    QTRY_VERIFY_WITH_TIMEOUT(c.isIdle() && c.latest(), kTimeoutMs);
    const PreviewPtr good = c.latest();
    QSignalSpy failed(&c, &PreviewController::failed);
    Config bad = paper();
    bad.crane.payload_mass = -1;  // run_case validates: the controller must survive the throw
    c.request(bad);
    QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, kTimeoutMs);
    QCOMPARE(failed.at(0).at(0).toString(), QStringLiteral("crane.payload_mass"));
    QVERIFY(failed.at(0).at(1).toString().contains(QStringLiteral("payload_mass")));
    QCOMPARE(c.latest(), good);
  }

  void destroyingWhileBusyIsSafe() {
    auto c = std::make_unique<PreviewController>();
    Config cfg = paper();
    for (int i = 0; i < 5; ++i) {
      cfg.crane.rope_length = 9 + i;
      c->request(cfg);
    }
    c.reset();  // joins its workers; nothing may call back into a dead object
    QTest::qWait(50);
  }
};

QTEST_MAIN(TestPreviewController)
#include "test_preview_controller.moc"
