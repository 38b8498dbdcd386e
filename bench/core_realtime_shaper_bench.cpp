// SPDX-License-Identifier: GPL-3.0-or-later
// One control cycle of the real-time shaped jog: the ramp limiter, the causal shaper and the
// "will stop at" prediction, as ControllerCore runs them per trolley every cycle (target
// <= 5 us). EI3 at the paper crane's period is the longest classical shaper (4 impulses over
// two periods); the Custom case is the longest allowed sequence (32 impulses over 60 s).
#include <benchmark/benchmark.h>

#include <vector>

#include "dualcrane/periods.hpp"
#include "dualcrane/realtime_shaper.hpp"

namespace {

using namespace dualcrane;

void run(benchmark::State& state, const Shaper& s) {
  constexpr double dt = 0.02;
  RampLimiter ramp(0.5, 0.5);
  RealtimeShaper rt(s, dt);
  rt.reset(0, 0);
  double t = 0, c = 1.0, sink = 0;
  long k = 0;
  for (auto _ : state) {
    // A command that keeps changing, so the history never goes flat.
    if (++k % 200 == 0) c = -c;
    t += dt;
    sink += rt.step(t, ramp.step(c, dt));
    sink += rt.rest_position(ramp, dt);
    benchmark::DoNotOptimize(sink);
  }
  state.counters["impulses"] = static_cast<double>(s.impulses.size());
  state.counters["history"] = static_cast<double>(rt.capacity());
}

double paper_period() {
  return compute_periods(CraneParams{}).linearized_s;
}

void BM_JogCycleZVD(benchmark::State& state) {
  run(state, design_shaper(ShaperType::ZVD, paper_period()));
}
void BM_JogCycleEI3(benchmark::State& state) {
  run(state, design_shaper(ShaperType::EI3, paper_period()));
}
void BM_JogCycleCustom32(benchmark::State& state) {
  std::vector<double> times, amps;
  for (int i = 0; i < 32; ++i) {
    times.push_back(i * 60.0 / 31);
    amps.push_back(1.0 / 32);
  }
  run(state, custom_shaper(times, amps));
}

BENCHMARK(BM_JogCycleZVD);
BENCHMARK(BM_JogCycleEI3);
BENCHMARK(BM_JogCycleCustom32);

}  // namespace
