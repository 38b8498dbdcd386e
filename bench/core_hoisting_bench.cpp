// SPDX-License-Identifier: GPL-3.0-or-later
// Moves with hoisting (issue 23): what planning and simulating one costs, and the residual swing
// each way of shaping leaves, as counters (deg, and the move's end in s) on the lifts:
// the paper-simulation crane, trolleys 10 m at 1 m/s, 0.5 m/s^2, ropes at 0.4 m/s, 0.4 m/s^2
// from 1 s into the travel.
#include <benchmark/benchmark.h>

#include <string>

#include "dualcrane/angles.hpp"
#include "dualcrane/rope_shaping.hpp"

namespace {

using namespace dualcrane;

struct HoistLift {
  const char* name;
  double l1, l2, to1, to2;
};
constexpr HoistLift kLifts[] = {{"10to6", 10, 10, 6, 6},
                                {"6to10", 6, 6, 10, 10},
                                {"10to7_10to8", 10, 10, 7, 8},
                                {"8to10_10to8", 8, 10, 10, 8}};

void BM_HoistingMove(benchmark::State& state) {
  const HoistLift& lift = kLifts[state.range(0)];
  const auto mode = static_cast<RopeScheduleMode>(state.range(1));
  CraneParams p;
  p.trolley_spacing = 6;
  set_rope_lengths(p, lift.l1, lift.l2);
  HoistSpec h;
  h.rope_lengths_to = {lift.to1, lift.to2};
  h.speed = 0.4;
  h.acceleration = 0.4;
  h.start = 1;
  SimOptions o;
  o.duration = 40;
  o.output_step = 0.01;
  const auto travel = make_trapezoid(10, 1, 0.5);
  const double T0 = compute_periods(p).linearized_s;
  const Shaper zvd = design_shaper(ShaperType::ZVD, T0);
  SimResult r;
  int trims = 0;
  for (auto _ : state) {
    const HoistingMove mv =
        plan_hoisting_move(p, p, travel, zvd, T0, h, mode, PeriodModel::Linearized, o);
    r = simulate_hoisting(p, *mv.trolleys, *mv.trolleys, mv.ropes, o);
    trims = mv.trim_simulations;
    benchmark::DoNotOptimize(r.samples.data());
  }
  const SimResult unshaped = simulate_hoisting(p, *travel, *travel, RopeSchedule::make(p, h), o);
  state.SetLabel(std::string(lift.name) + " zvd " + to_string(mode));
  state.counters["theta1_res_deg"] = r.metrics.theta1_res * kDegPerRad;
  state.counters["unshaped_deg"] = unshaped.metrics.theta1_res * kDegPerRad;
  state.counters["move_end_s"] = r.metrics.move_end;
  state.counters["trim_runs"] = trims;
}
BENCHMARK(BM_HoistingMove)->ArgsProduct({{0, 1, 2, 3}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

}  // namespace
