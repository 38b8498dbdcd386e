// SPDX-License-Identifier: GPL-3.0-or-later
// The robust-design target: `dualcrane design` on the paper case with rope +-5 % and
// spacing +-0.3 m (refinement on full simulations, 7 x 7 verification, every classical shaper
// on the same grid) in <= 5 s on 2 cores.
#include <benchmark/benchmark.h>

#include <ctime>

#include "dualcrane/robust_design.hpp"

namespace {

using namespace dualcrane;

// The defaults of Config are the paper's simulation case (l = 10 m, a = b = 1 m, D = 6 m,
// x = 10 (1 - exp(-0.08 t^2)), 40 s at 10 ms).
void design_paper_box(benchmark::State& state) {
  const Config c;
  const std::vector<Uncertainty> box = {parse_uncertainty("crane.rope_length=±5%", c.crane),
                                        parse_uncertainty("crane.trolley_spacing=±0.3", c.crane)};
  RobustDesignOptions opt;
  opt.threads = 2;
  RobustDesign d;
  // Process CPU time over both workers: on a shared machine wall time includes waiting for a
  // core; CPU time / 2 is what an idle 2-core machine would take.
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) {
    d = design_robust_shaper(c, box, opt);
    benchmark::ClobberMemory();
  }
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC /
                       static_cast<double>(state.iterations());
  state.counters["cpu_s_per_design"] = cpu_s;
  state.counters["cpu_s_per_design_over_2_cores"] = cpu_s / 2;
  state.counters["simulations"] = static_cast<double>(d.simulations);
  state.counters["duration_s"] = d.result.duration_s;
  state.counters["worst_deg"] = d.result.worst_residual_deg;
}
BENCHMARK(design_paper_box)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
