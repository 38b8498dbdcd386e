// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's responsiveness budget: a parameter edit -> every preview plot, the comparison
// table and the metrics updated, on an offscreen QApplication.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>
#include <chrono>
#include <memory>

#include "dualcrane/widgets/comparison_table.hpp"
#include "dualcrane/widgets/config_files.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/main_window.hpp"
#include "dualcrane/widgets/metrics_panel.hpp"
#include "dualcrane/widgets/preview_compute.hpp"
#include "dualcrane/widgets/preview_controller.hpp"
#include "dualcrane/widgets/sensitivity_plot.hpp"
#include "dualcrane/widgets/swing_plot.hpp"
#include "dualcrane/widgets/tension_plot.hpp"
#include "dualcrane/widgets/trolley_plot.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using dualcrane::Config;

Config paper_case() {
  return dualcrane::load_config_file(QStringLiteral(":/presets/paper-simulation.json"));
}

// Spins the event loop until `done` or a generous timeout; false on timeout.
template <class Pred>
bool spin_until(Pred done, int timeout_ms = 20000) {
  const auto end = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!done()) {
    if (Clock::now() > end) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
  }
  return true;
}

struct Studio {
  QTemporaryDir dir;
  std::unique_ptr<dualcrane::MainWindow> window;
  Studio() {
    dualcrane::MainWindowOptions o;
    o.settings_path = dir.filePath(QStringLiteral("bench.ini"));
    o.restore_session = false;
    o.persist = false;
    window = std::make_unique<dualcrane::MainWindow>(o);
    window->resize(1680, 1050);
    window->show();
    spin_until(
        [&] { return window->shownPreview() != nullptr && window->previewController()->isIdle(); });
  }
};

// What an operator feels: type a new rope length, see every plot, the table and the metrics
// change. Each edit starts from an idle preview (a lone edit, not a burst: bursts are merged by
// design and deliver one result per 40 ms window).
void BM_EditToAllPreviewsShown(benchmark::State& state) {
  Studio s;
  auto* w = s.window.get();
  QDoubleSpinBox* rope = w->fieldEditor(QStringLiteral("crane.rope_length"))->spinBox();
  double compute_ms = 0;
  bool flip = false;
  for (auto _ : state) {
    spin_until([&] { return w->previewController()->isIdle(); });
    Clock::time_point shown{};
    QEventLoop loop;
    const auto conn = QObject::connect(w, &dualcrane::MainWindow::previewShown, &loop, [&] {
      shown = Clock::now();
      loop.quit();
    });
    QTimer::singleShot(20000, &loop, &QEventLoop::quit);
    flip = !flip;
    const auto start = Clock::now();
    rope->setValue(flip ? 10.2 : 10.0);  // what typing does: valueChanged -> edited
    loop.exec();
    QObject::disconnect(conn);
    if (shown == Clock::time_point{}) {
      state.SkipWithError("no preview within 20 s");
      break;
    }
    state.SetIterationTime(std::chrono::duration<double>(shown - start).count());
    compute_ms += w->shownPreview()->compute_ms;
  }
  state.counters["compute_ms"] = benchmark::Counter(compute_ms, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_EditToAllPreviewsShown)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The background part alone, as the controller runs it (pool tasks, all cores).
void BM_PreviewComputeParallel(benchmark::State& state) {
  dualcrane::PreviewController c;
  Config cfg = paper_case();
  bool flip = false;
  for (auto _ : state) {
    spin_until([&] { return c.isIdle(); });
    flip = !flip;
    cfg.crane.rope_length = flip ? 10.2 : 10.0;
    const auto before = c.resultsDelivered();
    const auto start = Clock::now();
    c.request(cfg);
    spin_until([&] { return c.resultsDelivered() > before; });
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
  }
}
BENCHMARK(BM_PreviewComputeParallel)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same work on one thread: what the pool is dividing.
void BM_PreviewComputeSerial(benchmark::State& state) {
  const Config cfg = paper_case();
  for (auto _ : state) benchmark::DoNotOptimize(dualcrane::compute_preview(cfg));
}
BENCHMARK(BM_PreviewComputeSerial)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The GUI-thread part alone: new data into four plots (rendered), the table and the metrics.
void BM_ShowPreviewInWidgets(benchmark::State& state) {
  const auto r =
      std::make_shared<const dualcrane::PreviewResult>(dualcrane::compute_preview(paper_case()));
  dualcrane::TrolleyPlot trolley;
  dualcrane::SwingPlot swing;
  dualcrane::TensionPlot tension;
  dualcrane::SensitivityPlot sensitivity;
  dualcrane::ComparisonTable table;
  dualcrane::MetricsPanel metrics;
  for (QWidget* wdg : std::initializer_list<QWidget*>{&trolley, &swing, &tension, &sensitivity}) {
    wdg->resize(900, 760);
  }
  for (auto _ : state) {
    trolley.showPreview(*r);
    swing.showPreview(*r);
    tension.showPreview(*r);
    sensitivity.showPreview(*r);
    for (QCustomPlot* p :
         std::initializer_list<QCustomPlot*>{&trolley, &swing, &tension, &sensitivity}) {
      p->replot();
    }
    table.setPreview(r);
    metrics.showPreview(*r);
  }
}
BENCHMARK(BM_ShowPreviewInWidgets)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

namespace {
template <class Plot>
void BM_OnePlot(benchmark::State& state) {
  const auto r =
      std::make_shared<const dualcrane::PreviewResult>(dualcrane::compute_preview(paper_case()));
  Plot p;
  p.resize(900, 760);
  const bool render = state.range(0) != 0;
  for (auto _ : state) {
    p.showPreview(*r);
    if (render) p.replot();
  }
}
BENCHMARK_TEMPLATE(BM_OnePlot, dualcrane::TrolleyPlot)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_OnePlot, dualcrane::SwingPlot)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_OnePlot, dualcrane::TensionPlot)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_OnePlot, dualcrane::SensitivityPlot)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
}  // namespace
