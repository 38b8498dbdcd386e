// SPDX-License-Identifier: GPL-3.0-or-later
// One metrics-only simulation of the paper's 40 s move (alpha = 10 m, beta = 0.08, l = 10 m,
// a = b = 1 m, D = 6 m), full nonlinear, at the default tolerance (1e-6 rad in theta1): the
// unit of work a robustness sweep repeats. Each case runs twice, with the metrics from the
// extrema (the default) and from every output instant (the previous core), so the ratio is
// measured in one run on one machine.
#include <benchmark/benchmark.h>

#include <cmath>

#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/simulation.hpp"
#include "dualcrane/trajectory.hpp"

namespace {

using namespace dualcrane;

TrajectoryPtr paper_move(bool shaped) {
  const TrajectoryPtr base = make_exponential(10, 0.08);
  if (!shaped) return base;
  return make_shaped(base,
                     design_shaper(ShaperType::ZVD, compute_periods(CraneParams{}).linearized_s));
}

void run(benchmark::State& state, bool shaped, MetricSampling sampling) {
  const TrajectoryPtr move = paper_move(shaped);
  const CraneParams p;
  SimOptions opt;
  opt.record_samples = false;
  opt.metric_sampling = sampling;
  std::size_t evals = 0, instants = 0;
  for (auto _ : state) {
    const SimResult r = simulate(p, *move, *move, opt);
    benchmark::DoNotOptimize(r.metrics);
    evals = r.rhs_evaluations;
    instants = r.instants_evaluated;
  }
  state.counters["rhs_evals"] = static_cast<double>(evals);
  state.counters["instants"] = static_cast<double>(instants);
}

void BM_PaperMoveUnshaped(benchmark::State& state) {
  run(state, false, MetricSampling::Extrema);
}
void BM_PaperMoveUnshapedEveryInstant(benchmark::State& state) {
  run(state, false, MetricSampling::EveryInstant);
}
void BM_PaperMoveZVD(benchmark::State& state) {
  run(state, true, MetricSampling::Extrema);
}
void BM_PaperMoveZVDEveryInstant(benchmark::State& state) {
  run(state, true, MetricSampling::EveryInstant);
}

// The same with every sample recorded (CSV export, plots).
void BM_PaperMoveZVDRecorded(benchmark::State& state) {
  const TrajectoryPtr move = paper_move(true);
  const CraneParams p;
  for (auto _ : state) benchmark::DoNotOptimize(simulate(p, *move, *move));
}

// The accuracy beside the speed: theta1max and theta1res of the metrics-only run at the default
// tolerance against a 1e-13 rad reference (the limit is 1e-6 rad), per sampling.
void accuracy(benchmark::State& state, bool shaped) {
  const TrajectoryPtr move = paper_move(shaped);
  const CraneParams p;
  SimOptions ref;
  ref.record_samples = false;
  ref.tolerance = 1e-13;
  ref.metric_sampling = MetricSampling::EveryInstant;
  const SimMetrics exact = simulate(p, *move, *move, ref).metrics;
  SimOptions opt;
  opt.record_samples = false;
  SimMetrics m;
  for (auto _ : state) {
    m = simulate(p, *move, *move, opt).metrics;
    benchmark::DoNotOptimize(m);
  }
  state.counters["theta1max_err_rad"] = std::abs(m.theta1_max - exact.theta1_max);
  state.counters["theta1res_err_rad"] = std::abs(m.theta1_res - exact.theta1_res);
  state.counters["theta1res_rad"] = m.theta1_res;
}
void BM_PaperMoveAccuracyUnshaped(benchmark::State& state) {
  accuracy(state, false);
}
void BM_PaperMoveAccuracyZVD(benchmark::State& state) {
  accuracy(state, true);
}

BENCHMARK(BM_PaperMoveUnshaped)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperMoveUnshapedEveryInstant)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperMoveZVD)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperMoveZVDEveryInstant)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperMoveZVDRecorded)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperMoveAccuracyUnshaped)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperMoveAccuracyZVD)->Unit(benchmark::kMicrosecond);

}  // namespace
