// SPDX-License-Identifier: GPL-3.0-or-later
// The identification target: period and damping of a 60 s record at 100 Hz (6001 readings,
// noisy damped swing) in <= 20 ms, so the studio can refit while the user drags the window.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "dualcrane/identify.hpp"

namespace {

void identify_60s_at_100hz(benchmark::State& state) {
  // 6.3 s period, zeta 0.01, 1 deg on 11 deg, 0.05 deg noise: the core test's case.
  std::mt19937 gen(1);
  std::normal_distribution<double> noise(0.0, 0.05);
  const double wd = 2 * std::numbers::pi / 6.3, w = wd / std::sqrt(1 - 1e-4);
  std::vector<double> t, y;
  for (int k = 0; k <= 6000; ++k) {
    const double tk = k / 100.0;
    t.push_back(tk);
    y.push_back(11 + std::exp(-0.01 * w * tk) * std::cos(wd * tk + 0.7) + noise(gen));
  }
  double period = 0;
  for (auto _ : state) {
    const dualcrane::SwingIdentification id = dualcrane::identify_swing(t, y);
    // The const overload: DoNotOptimize(double&) of the packaged Google Benchmark, built with
    // GCC, hands back a different double (its "+m,r" constraint), which reported a wrong period.
    benchmark::DoNotOptimize(id);
    period = id.period_s;
  }
  state.counters["period_s"] = period;
  state.SetItemsProcessed(state.iterations() * static_cast<long>(t.size()));
}
BENCHMARK(identify_60s_at_100hz)->Unit(benchmark::kMillisecond);

}  // namespace
