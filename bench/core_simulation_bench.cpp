// SPDX-License-Identifier: GPL-3.0-or-later
// One metrics-only simulation of the paper's 40 s move (alpha = 10 m, beta = 0.08, l = 10 m,
// a = b = 1 m, D = 6 m), full nonlinear, at the default tolerance (1e-6 rad in theta1): the
// unit of work a robustness sweep repeats. Each case runs with the default core (Verner's 6(5)
// pair, metrics from the extrema), with the previous core (the Dormand-Prince 5(4) pair) and with
// the metrics from every output instant (the core before that), so the ratios are measured in one
// run on one machine. (The default core ends the run one period after the trolleys stop and takes
// the rest of the window from that period: SimOptions::repeat_free_swing.)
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

// The previous core as it was: the 5(4) pair at its own default tolerance.
constexpr double kPreviousTolerance = 5e-8;

SimOptions metrics_only(MetricSampling sampling, OdeMethod method) {
  SimOptions opt;
  opt.record_samples = false;
  opt.metric_sampling = sampling;
  opt.method = method;
  // The previous core as it was: its tolerance, and integrated to the end of the window (the
  // free swing's repetition came after it).
  if (method == OdeMethod::DormandPrince54) {
    opt.tolerance = kPreviousTolerance;
    opt.repeat_free_swing = false;
  }
  return opt;
}

void run(benchmark::State& state, bool shaped, MetricSampling sampling, OdeMethod method) {
  const TrajectoryPtr move = paper_move(shaped);
  const CraneParams p;
  const SimOptions opt = metrics_only(sampling, method);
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

constexpr auto kNew = OdeMethod::Verner65;
constexpr auto kPrevious = OdeMethod::DormandPrince54;

// The same with every sample recorded (CSV export, plots).
void BM_PaperMoveZVDRecorded(benchmark::State& state) {
  const TrajectoryPtr move = paper_move(true);
  const CraneParams p;
  for (auto _ : state) benchmark::DoNotOptimize(simulate(p, *move, *move));
}

// The accuracy beside the speed: theta1max and theta1res of the metrics-only run at the default
// tolerance against a 1e-13 rad reference from every output instant (the limit is
// 1e-6 rad), per pair. The reference is the 5(4) pair's, so the new pair is checked against an
// integration that shares none of its coefficients.
void accuracy(benchmark::State& state, bool shaped, OdeMethod method) {
  const TrajectoryPtr move = paper_move(shaped);
  const CraneParams p;
  SimOptions ref = metrics_only(MetricSampling::EveryInstant, OdeMethod::DormandPrince54);
  ref.tolerance = 1e-13;
  const SimMetrics exact = simulate(p, *move, *move, ref).metrics;
  const SimOptions opt = metrics_only(MetricSampling::Extrema, method);
  SimMetrics m;
  for (auto _ : state) {
    m = simulate(p, *move, *move, opt).metrics;
    benchmark::DoNotOptimize(m);
  }
  state.counters["theta1max_err_rad"] = std::abs(m.theta1_max - exact.theta1_max);
  state.counters["theta1res_err_rad"] = std::abs(m.theta1_res - exact.theta1_res);
  state.counters["theta1res_rad"] = m.theta1_res;
}
// The cases by the names docs/performance.md uses, in the order they run.
struct RunCase {
  const char* name;
  bool shaped;
  MetricSampling sampling;
  OdeMethod method;
};
constexpr RunCase kRuns[] = {
    {"BM_PaperMoveUnshaped", false, MetricSampling::Extrema, kNew},
    {"BM_PaperMoveUnshapedPrevious", false, MetricSampling::Extrema, kPrevious},
    {"BM_PaperMoveUnshapedEveryInstant", false, MetricSampling::EveryInstant, kPrevious},
    {"BM_PaperMoveZVD", true, MetricSampling::Extrema, kNew},
    {"BM_PaperMoveZVDPrevious", true, MetricSampling::Extrema, kPrevious},
    {"BM_PaperMoveZVDEveryInstant", true, MetricSampling::EveryInstant, kPrevious},
};
struct AccuracyCase {
  const char* name;
  bool shaped;
  OdeMethod method;
};
constexpr AccuracyCase kAccuracies[] = {
    {"BM_PaperMoveAccuracyUnshaped", false, kNew},
    {"BM_PaperMoveAccuracyUnshapedPrevious", false, kPrevious},
    {"BM_PaperMoveAccuracyZVD", true, kNew},
    {"BM_PaperMoveAccuracyZVDPrevious", true, kPrevious},
};

[[maybe_unused]] const bool kRegistered = [] {
  for (const RunCase& c : kRuns) {
    benchmark::RegisterBenchmark(c.name, [c](benchmark::State& state) {
      run(state, c.shaped, c.sampling, c.method);
    })->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("BM_PaperMoveZVDRecorded", BM_PaperMoveZVDRecorded)
      ->Unit(benchmark::kMicrosecond);
  for (const AccuracyCase& c : kAccuracies) {
    benchmark::RegisterBenchmark(c.name, [c](benchmark::State& state) {
      accuracy(state, c.shaped, c.method);
    })->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace
