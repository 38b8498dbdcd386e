// SPDX-License-Identifier: GPL-3.0-or-later
// The robustness-map target: 50 x 50 full simulations (rope length x trolley spacing
// around the paper's case, one ZVD shaper designed for the nominal plant) in <= 0.2 s on 2 cores.
#include <benchmark/benchmark.h>

#include <ctime>
#include <thread>

#include "dualcrane/robustness.hpp"

namespace {

using dualcrane::Config;
using dualcrane::SweepAxis;

// The defaults of Config are the paper's simulation case (l = 10 m, a = b = 1 m, D = 6 m,
// x = 10 (1 - exp(-0.08 t^2)), ZVD on the linearised period, 40 s at 10 ms).
void map(benchmark::State& state, dualcrane::MetricSampling sampling, dualcrane::OdeMethod method) {
  Config base;
  base.simulation.metric_sampling = sampling;
  base.simulation.method = method;
  // The previous core as it was: the 5(4) pair at its own default tolerance.
  // (and integrated to the end of the window: the free swing's repetition came after it).
  if (method == dualcrane::OdeMethod::DormandPrince54) {
    base.simulation.tolerance = 5e-8;
    base.simulation.repeat_free_swing = false;
  }
  const auto threads = static_cast<unsigned>(state.range(0));
  std::size_t failed = 0;
  // Process CPU time over all workers: on a shared machine wall time includes waiting for a
  // core, CPU time / cores is what an idle machine would take.
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) {
    const auto r =
        dualcrane::sweep(base, SweepAxis{"crane.rope_length", 8, 12, 50},
                         SweepAxis{"crane.trolley_spacing", 4, 8, 50}, {}, nullptr, threads);
    failed = 0;
    for (const auto& p : r.points) failed += p.ok ? 0 : 1;
    benchmark::DoNotOptimize(r.points.data());
  }
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC /
                       static_cast<double>(state.iterations());
  state.counters["failed"] = static_cast<double>(failed);
  state.counters["workers"] = threads == 0 ? std::thread::hardware_concurrency() : threads;
  state.counters["cpu_s_per_map"] = cpu_s;
  state.counters["cpu_ms_per_sim"] = cpu_s / 2500 * 1e3;
  state.SetItemsProcessed(state.iterations() * 2500);
}
void map_50x50(benchmark::State& state) {
  map(state, dualcrane::MetricSampling::Extrema, dualcrane::OdeMethod::Verner65);
}
// The previous core (the Dormand-Prince 5(4) pair), for the ratio in the same run.
void map_50x50_previous(benchmark::State& state) {
  map(state, dualcrane::MetricSampling::Extrema, dualcrane::OdeMethod::DormandPrince54);
}
// The core before that (5(4) pair, metrics from every output instant).
void map_50x50_every_instant(benchmark::State& state) {
  map(state, dualcrane::MetricSampling::EveryInstant, dualcrane::OdeMethod::DormandPrince54);
}
// 0 = all cores (the target); 1 = the serial cost, to see how well the pool scales.
BENCHMARK(map_50x50)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(map_50x50_previous)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(map_50x50_every_instant)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
