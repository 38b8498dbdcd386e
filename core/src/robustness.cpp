// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/robustness.hpp"

#include <exception>
#include <mutex>
#include <thread>

#include "config_checks.hpp"
#include "dualcrane/scenario.hpp"
#include "range_messages.hpp"

namespace dualcrane {
namespace {

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

void check_axis(const Config& base, const SweepAxis& a, const std::string& name) {
  namespace rm = range_messages;
  try {
    get_numeric(base, a.param);
  } catch (const InputError& e) {
    throw InputError("sweep." + name, "sweep." + name + ": " + e.what());
  }
  rm::require_finite("sweep.from", a.from, "a finite number");
  rm::require_finite("sweep.to", a.to, "a finite number");
  if (a.steps < 1 || a.steps > 100000) rm::fail("sweep.steps", a.steps, "1 <= value <= 100000");
}

// What stays fixed across the sweep: computed once unless a swept parameter changes it.
struct Fixed {
  bool per_point_design = false;
  bool per_point_move = false;
  double period_s = 0;
  Shaper shaper;
  TrajectoryPtr shaped;
};

// A move with hoisting: planned per point as run_case plans it, against the nominal design
// (the frozen config's design values, unless the sweep varies the design or the shaper), so
// the shaping follows the ropes of the hoist and its trim runs on the design, not the point.
SweepPoint evaluate_hoisting(Config c, const Config& frozen, bool per_point_design, SweepPoint pt) {
  if (!per_point_design) c.design = frozen.design_or_plant();
  c.simulation.record_samples = false;
  const CaseResult r = run_case(c);
  pt.metrics = r.sim.metrics;
  pt.design_period_s = r.design_period_s;
  pt.ok = true;
  return pt;
}

SweepPoint evaluate(const Config& frozen, const Fixed& fixed, const SweepAxis& a1,
                    const std::optional<SweepAxis>& a2, std::size_t index) {
  const int steps2 = a2 ? a2->steps : 1;
  const int i1 = static_cast<int>(index / static_cast<std::size_t>(steps2));
  const int i2 = static_cast<int>(index % static_cast<std::size_t>(steps2));
  SweepPoint pt;
  pt.value1 = a1.value(i1);
  pt.value2 = a2 ? a2->value(i2) : 0.0;
  try {
    Config c = frozen;
    set_numeric(c, a1.param, pt.value1);
    if (a2) set_numeric(c, a2->param, pt.value2);
    if (c.move.hoist) return evaluate_hoisting(std::move(c), frozen, fixed.per_point_design, pt);
    require_valid(c.crane, "crane.");
    double period = fixed.period_s;
    Shaper shaper = fixed.per_point_design ? design_for(c, &period) : fixed.shaper;
    TrajectoryPtr shaped = fixed.shaped;
    if (!shaped) shaped = make_shaped(make_trajectory(c.move), shaper);
    require_valid(c.simulation);
    config_checks::require_covers_move(c.simulation, *shaped);
    SimOptions opt = c.simulation;
    opt.record_samples = false;
    pt.metrics = simulate(c.crane, *shaped, *shaped, opt).metrics;
    pt.design_period_s = period;
    pt.ok = true;
  } catch (const std::exception& e) {
    pt.ok = false;
    pt.error = e.what();
  }
  return pt;
}

void check_axes(const Config& base, const SweepAxis& a1, const std::optional<SweepAxis>& a2) {
  check_axis(base, a1, "param");
  if (a2) {
    check_axis(base, *a2, "param2");
    if (a2->param == a1.param)
      throw InputError("sweep.param2",
                       "sweep.param2 = \"" + a2->param + "\" is the same parameter as sweep.param");
  }
}

// What no swept parameter changes, computed (and checked, as errors of the whole sweep) once.
Fixed fix(const Config& frozen, const SweepAxis& a1, const std::optional<SweepAxis>& a2) {
  Fixed fixed;
  const auto touches = [&](const char* prefix) {
    return starts_with(a1.param, prefix) || (a2 && starts_with(a2->param, prefix));
  };
  fixed.per_point_design = touches("design.") || touches("shaper.");
  fixed.per_point_move = touches("move.");
  if (!touches("simulation.")) require_valid(frozen.simulation);
  if (!fixed.per_point_move) make_trajectory(frozen.move);
  if (!fixed.per_point_design) {
    fixed.shaper = design_for(frozen, &fixed.period_s);
    if (!fixed.per_point_move)
      fixed.shaped = make_shaped(make_trajectory(frozen.move), fixed.shaper);
  }
  return fixed;
}

// Every point of `result` on `threads` threads (0: all cores), the calling one among them,
// until done, cancelled or the progress callback throws (rethrown here). Returns the points
// done.
std::size_t evaluate_all(const Config& frozen, const Fixed& fixed, SweepResult& result,
                         const std::function<void(std::size_t, std::size_t)>& progress,
                         const std::atomic<bool>* cancel, unsigned threads) {
  const SweepAxis& a1 = result.axis1;
  const std::optional<SweepAxis>& a2 = result.axis2;
  const std::size_t total = result.points.size();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex report_mutex;
  std::size_t done = 0;
  std::exception_ptr callback_error;

  const auto worker = [&] {
    for (;;) {
      if (stop.load()) return;
      if (cancel != nullptr && cancel->load()) {
        stop = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= total) return;
      result.points[i] = evaluate(frozen, fixed, a1, a2, i);
      std::lock_guard<std::mutex> lock(report_mutex);
      ++done;
      if (progress && !callback_error) {
        try {
          progress(done, total);
        } catch (...) {
          callback_error = std::current_exception();
          stop = true;
        }
      }
    }
  };

  unsigned n = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  if (n > total) n = static_cast<unsigned>(total);
  std::vector<std::thread> pool;
  pool.reserve(n > 0 ? n - 1 : 0);
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();  // the calling thread works too instead of idling in join()
  for (auto& t : pool) t.join();
  if (callback_error) std::rethrow_exception(callback_error);
  return done;
}

// A cancelled sweep's points that were never computed say so, at their values.
void mark_not_computed(SweepResult& result) {
  const std::optional<SweepAxis>& a2 = result.axis2;
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    SweepPoint& p = result.points[i];
    if (p.ok || !p.error.empty()) continue;
    const int steps2 = a2 ? a2->steps : 1;
    p.value1 = result.axis1.value(static_cast<int>(i / static_cast<std::size_t>(steps2)));
    p.value2 = a2 ? a2->value(static_cast<int>(i % static_cast<std::size_t>(steps2))) : 0.0;
    p.error = "not computed: the sweep was cancelled";
  }
}

}  // namespace

SweepResult sweep(const Config& base, const SweepAxis& a1, const std::optional<SweepAxis>& a2,
                  const std::function<void(std::size_t, std::size_t)>& progress,
                  const std::atomic<bool>* cancel, unsigned threads) {
  check_axes(base, a1, a2);
  const std::size_t total =
      static_cast<std::size_t>(a1.steps) * static_cast<std::size_t>(a2 ? a2->steps : 1);

  // Freezing the design at the unswept plant makes a crane.* sweep a study of plant errors
  // against one shaper (paper Table 2), not of a shaper that follows the plant around.
  Config frozen = base;
  if (!frozen.design) frozen.design = frozen.crane;
  const Fixed fixed = fix(frozen, a1, a2);

  SweepResult result;
  result.axis1 = a1;
  result.axis2 = a2;
  result.points.resize(total);
  const std::size_t done = evaluate_all(frozen, fixed, result, progress, cancel, threads);
  result.cancelled = done < total;
  if (result.cancelled) mark_not_computed(result);
  return result;
}

}  // namespace dualcrane
