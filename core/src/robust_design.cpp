// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the shortest robust sequence is found (issue 11):
//  1. The box's corners and a fine grid inside it give the range [Tmin, Tmax] of the exact
//     linearised period (it need not be monotonic in every key, so corners alone are not enough).
//  2. Starts, specified-insensitivity style: EI, 2-hump and 3-hump EI at the band's centre with
//     Vtol set to what the limit allows, ZVD and MZV at the centre, and ZV(Tmin) * ZV(Tmax).
//  3. Each start is first shaped on the linear model (residual = the largest unshaped residual
//     of the box times V(omega) over the band, microseconds per evaluation), then refined
//     against full nonlinear simulations of the config's move on a training set (corners,
//     centre, and plants spread over the period range), both by Nelder-Mead on a penalised
//     objective: duration / Tc + rho (h + 10 h^2), h = relative excess of the worst residual
//     over the limit less a margin. Nelder-Mead needs no derivative, which a maximum over
//     simulations does not have, and is deterministic.
//  4. Every refined sequence and every start is checked on the verification grid; when the
//     refined one misses the limit there, its worst grid point joins the training set and the
//     refinement continues from where it stopped (at most twice).
// Parameters for n impulses (2n - 2 numbers): log duration, n - 2 gap logits and n - 1
// amplitude logits (the last of each is fixed at 0), so every point is a valid sequence:
// times ascending from 0, amplitudes positive and summing to 1.
#include "dualcrane/robust_design.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <thread>

#include "dualcrane/angles.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane {
namespace {

constexpr double kInfeasible = 1e6;      // residual [deg] of a plant that could not be simulated
constexpr double kTrainingMargin = 0.9;  // refine to 90 % of the limit: the grid lies between
constexpr double kPenalty = 20.0;
constexpr int kActiveSetRounds = 2;
constexpr double kMinGapFraction = 1e-4;  // impulses closer than this share of D merge anyway

[[noreturn]] void spec_error(const std::string& field, const std::string& spec,
                             const std::string& why) {
  throw InputError(field, field + " " + clipped(spec, 60) + ": " + why);
}

// ---- the box ------------------------------------------------------------------------------

std::string box_text(const std::vector<Uncertainty>& box) {
  std::string s;
  for (const auto& u : box)
    s += (s.empty() ? "" : " ") + std::string("crane.") + u.key + "=" + number_text(u.lo) + ".." +
         number_text(u.hi);
  return s;
}

CraneParams at(const CraneParams& nominal, const std::vector<Uncertainty>& box,
               const std::vector<double>& values) {
  CraneParams p = nominal;
  for (std::size_t k = 0; k < box.size(); ++k) set_param(p, box[k].key, values[k]);
  return p;
}

std::vector<double> grid_values(const Uncertainty& u, int steps) {
  std::vector<double> v;
  for (int i = 0; i < steps; ++i)
    v.push_back(steps <= 1 ? u.nominal : u.lo + (u.hi - u.lo) * i / (steps - 1));
  return v;
}

// Every combination of per-key values, row-major in box order.
std::vector<std::vector<double>> combinations(const std::vector<Uncertainty>& box,
                                              const std::vector<int>& steps) {
  std::vector<std::vector<double>> out{{}};
  for (std::size_t k = 0; k < box.size(); ++k) {
    std::vector<std::vector<double>> next;
    for (const auto& head : out)
      for (double v : grid_values(box[k], steps[k])) {
        auto row = head;
        row.push_back(v);
        next.push_back(std::move(row));
      }
    out = std::move(next);
  }
  return out;
}

// ---- parallel evaluation ------------------------------------------------------------------

void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) fn(i);
  };
  unsigned t = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  t = static_cast<unsigned>(std::min<std::size_t>(t, n));
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < t; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
}

// Thrown by the Evaluator when the design's cancel flag is raised; caught at the top.
struct DesignCancelled {};

class Evaluator {
 public:
  Evaluator(const Config& base, const RobustDesignOptions& opt)
      : base_(base), threads_(opt.threads), progress_(opt.progress), cancel_(opt.cancel) {}

  // The simulations the whole design is expected to take, for the progress's fraction.
  void expect(std::size_t total) { expected_ = std::max<std::size_t>(total, 1); }
  void finished() const {
    if (progress_) progress_(1.0);
  }

  // theta1 residual [deg] of `s` on each plant (kInfeasible where it cannot be simulated, e.g.
  // a sequence too long for simulation.duration); `errors` gets the first reason per plant.
  std::vector<double> residuals(const Shaper& s, const std::vector<CraneParams>& plants,
                                std::vector<std::string>* errors = nullptr) {
    std::vector<double> out(plants.size(), kInfeasible);
    if (errors) errors->assign(plants.size(), {});
    Config e = base_;
    if (s.type == ShaperType::Custom) {
      e.shaper.type = ShaperType::Custom;
      set_impulses(e.shaper, s);
    } else {
      e.shaper.type = s.type;  // designed by run_case at base_.design, the nominal plant
      e.shaper.times.clear();
      e.shaper.amplitudes.clear();
    }
    if (!warp_trimmed(e, errors, out)) return out;
    checkCancel();
    parallel_for(plants.size(), threads_, [&](std::size_t i) {
      if (cancel_ && cancel_->load()) return;  // the batch is dropped below
      Config ci = e;
      ci.crane = plants[i];
      try {
        out[i] = run_case(ci).sim.metrics.theta1_res * kDegPerRad;
      } catch (const std::exception& ex) {
        if (errors) (*errors)[i] = ex.what();
      }
    });
    checkCancel();
    simulations_ += plants.size();
    report();
    return out;
  }

  std::size_t simulations() const { return simulations_; }

 private:
  void checkCancel() const {
    if (cancel_ && cancel_->load()) throw DesignCancelled{};
  }
  // The share done, never less than the last one reported and below 1 until the end.
  void report() {
    if (!progress_ || expected_ == 0) return;
    const double f =
        std::min(0.99, static_cast<double>(simulations_) / static_cast<double>(expected_));
    if (f <= reported_) return;
    reported_ = f;
    progress_(f);
  }

  // A move with hoisting shaped with shaper.rope_schedule "phase" trims its sequence on the
  // nominal design values: the trim is done once here, and the trimmed sequence is what every
  // plant of the box follows, warped along its ropes (run_case would trim it again per plant on
  // the same nominal values). False, with every plant infeasible, when the nominal case fails.
  bool warp_trimmed(Config& e, std::vector<std::string>* errors, std::vector<double>& out) {
    if (!e.move.hoist || e.shaper.rope_schedule != RopeScheduleMode::Phase) return true;
    try {
      const CaseResult nominal = run_case(e);
      simulations_ += static_cast<std::size_t>(nominal.trim_simulations) + 1;
      e.shaper.type = ShaperType::Custom;
      set_impulses(e.shaper, nominal.shaper);
      e.shaper.rope_schedule = RopeScheduleMode::Warp;
      return true;
    } catch (const std::exception& ex) {
      if (errors) errors->assign(out.size(), ex.what());
      return false;
    }
  }

  Config base_;
  unsigned threads_;
  std::function<void(double)> progress_;
  const std::atomic<bool>* cancel_;
  std::size_t simulations_ = 0;
  std::size_t expected_ = 0;
  double reported_ = 0;
};

double worst_of(const std::vector<double>& r) {
  return r.empty() ? 0.0 : *std::max_element(r.begin(), r.end());
}

// ---- sequences and their parameters -------------------------------------------------------

struct Param {
  std::size_t n;   // impulses, >= 2
  double scale_s;  // duration unit (the band's centre period)
};

Shaper to_shaper(const Param& p, const std::vector<double>& x) {
  const std::size_t n = p.n;
  const double duration = p.scale_s * std::exp(std::clamp(x[0], -5.0, 5.0));
  std::vector<double> g(n - 1, 0.0), a(n, 0.0);
  for (std::size_t i = 0; i + 1 < n - 1; ++i) g[i] = x[1 + i];
  for (std::size_t i = 0; i + 1 < n; ++i) a[i] = x[1 + (n - 2) + i];
  const auto softmax = [](std::vector<double> v, double floor) {
    const double m = *std::max_element(v.begin(), v.end());
    double sum = 0;
    for (double& e : v) sum += (e = std::exp(e - m));
    for (double& e : v) e = std::max(e / sum, floor);
    sum = 0;
    for (double e : v) sum += e;
    for (double& e : v) e /= sum;
    return v;
  };
  const auto gaps = softmax(g, kMinGapFraction);
  const auto amps = softmax(a, 0.0);
  Shaper s{ShaperType::Custom, {}};
  double t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) t += gaps[i - 1] * duration;
    s.impulses.push_back({t, amps[i]});
  }
  // Amplitudes summing to 1 to the last bit, so the sequence passes custom_shaper.
  double sum = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) sum += s.impulses[i].amplitude;
  s.impulses.back().amplitude = 1 - sum;
  return s;
}

std::vector<double> to_params(const Param& p, const Shaper& s) {
  const std::size_t n = p.n;
  std::vector<double> x(2 * n - 2, 0.0);
  const double duration = s.duration();
  x[0] = std::log(duration / p.scale_s);
  const auto gap = [&](std::size_t i) {
    return std::max((s.impulses[i + 1].time - s.impulses[i].time) / duration, kMinGapFraction);
  };
  for (std::size_t i = 0; i + 1 < n - 1; ++i) x[1 + i] = std::log(gap(i) / gap(n - 2));
  for (std::size_t i = 0; i + 1 < n; ++i)
    x[1 + (n - 2) + i] = std::log(std::max(s.impulses[i].amplitude, 1e-9) /
                                  std::max(s.impulses.back().amplitude, 1e-9));
  return x;
}

// ---- Nelder-Mead --------------------------------------------------------------------------

struct Minimum {
  std::vector<double> x;
  double f = std::numeric_limits<double>::infinity();
};

Minimum nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                    const std::vector<double>& x0, const std::vector<double>& step, int max_evals) {
  const std::size_t d = x0.size();
  std::vector<std::vector<double>> pts{x0};
  for (std::size_t i = 0; i < d; ++i) {
    auto p = x0;
    p[i] += step[i];
    pts.push_back(std::move(p));
  }
  std::vector<double> fv;
  int evals = 0;
  const auto eval = [&](const std::vector<double>& x) {
    ++evals;
    return f(x);
  };
  for (const auto& p : pts) fv.push_back(eval(p));
  std::vector<std::size_t> order(d + 1);
  while (evals < max_evals) {
    for (std::size_t i = 0; i <= d; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return fv[a] < fv[b]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[d - 1];
    if (std::abs(fv[worst] - fv[best]) < 1e-9 * (1 + std::abs(fv[best]))) break;
    std::vector<double> c(d, 0.0);
    for (std::size_t i = 0; i <= d; ++i)
      if (i != worst)
        for (std::size_t k = 0; k < d; ++k) c[k] += pts[i][k] / static_cast<double>(d);
    const auto along = [&](double t) {
      std::vector<double> p(d);
      for (std::size_t k = 0; k < d; ++k) p[k] = c[k] + t * (pts[worst][k] - c[k]);
      return p;
    };
    const auto xr = along(-1.0);
    const double fr = eval(xr);
    if (fr < fv[best]) {
      const auto xe = along(-2.0);
      const double fe = eval(xe);
      if (fe < fr) {
        pts[worst] = xe;
        fv[worst] = fe;
      } else {
        pts[worst] = xr;
        fv[worst] = fr;
      }
    } else if (fr < fv[second]) {
      pts[worst] = xr;
      fv[worst] = fr;
    } else {
      const bool outside = fr < fv[worst];
      const auto xc = along(outside ? -0.5 : 0.5);
      const double fc = eval(xc);
      if (fc < (outside ? fr : fv[worst])) {
        pts[worst] = xc;
        fv[worst] = fc;
      } else {
        for (std::size_t i = 0; i <= d; ++i) {
          if (i == best) continue;
          for (std::size_t k = 0; k < d; ++k)
            pts[i][k] = pts[best][k] + 0.5 * (pts[i][k] - pts[best][k]);
          fv[i] = eval(pts[i]);
        }
      }
    }
  }
  const auto it = std::min_element(fv.begin(), fv.end());
  return {pts[static_cast<std::size_t>(it - fv.begin())], *it};
}

double penalised(double duration_s, double scale_s, double worst_deg, double target_deg) {
  const double h = std::max(0.0, worst_deg / target_deg - 1);
  return duration_s / scale_s + kPenalty * (h + 10 * h * h);
}

// ---- results ------------------------------------------------------------------------------

ShaperOnBox on_grid(Evaluator& ev, std::string name, const Shaper& s,
                    const std::vector<CraneParams>& grid, const std::vector<Uncertainty>& box,
                    double limit_deg) {
  ShaperOnBox r;
  r.name = std::move(name);
  r.shaper = s;
  r.duration_s = s.duration();
  std::vector<std::string> errors;
  const auto res = ev.residuals(s, grid, &errors);
  std::size_t w = 0;
  for (std::size_t i = 0; i < res.size(); ++i) {
    if (!errors[i].empty() && r.error.empty()) r.error = errors[i];
    if (res[i] > res[w]) w = i;
  }
  r.ok = r.error.empty();
  r.worst_residual_deg = res.empty() ? 0 : res[w];
  for (const auto& u : box) r.worst_at[u.key] = get_param(grid[w], u.key);
  r.meets_limit = r.ok && r.worst_residual_deg <= limit_deg;
  return r;
}

bool better(const ShaperOnBox& a, const ShaperOnBox& b) {
  if (a.meets_limit != b.meets_limit) return a.meets_limit;
  if (a.meets_limit) {
    if (a.duration_s != b.duration_s) return a.duration_s < b.duration_s;
    return a.worst_residual_deg < b.worst_residual_deg;
  }
  return a.worst_residual_deg < b.worst_residual_deg;
}

Shaper as_custom(Shaper s) {
  s.type = ShaperType::Custom;
  return s;
}

void check_options(const RobustDesignOptions& o) {
  if (!std::isfinite(o.max_residual_deg) || !(o.max_residual_deg > 0) || o.max_residual_deg > 10)
    throw InputError(o.max_residual_field,
                     out_of_range_text(o.max_residual_field, o.max_residual_deg, "deg",
                                       bounds_text(0, false, 10, true, "deg")));
  if (o.refine_evaluations < 20 || o.refine_evaluations > 5000)
    throw InputError("refine_evaluations",
                     out_of_range_text("refine_evaluations", o.refine_evaluations, "",
                                       bounds_text(20, true, 5000, true)));
}

// ---- the search's phases ------------------------------------------------------------------

void check_box(const std::vector<Uncertainty>& box, const std::string& field) {
  if (box.empty()) throw InputError(field, field + ": at least one crane.KEY=±WIDTH is needed");
  if (box.size() > kMaxUncertainties)
    throw InputError(field, field + " given " + std::to_string(box.size()) +
                                " times (allowed: 1 to " + std::to_string(kMaxUncertainties) +
                                " keys)");
  for (std::size_t i = 0; i < box.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (box[i].key == box[j].key)
        throw InputError(
            field, field + " crane." + box[i].key + " is given twice (allowed: each key once)");
}

// Step 1: the plants of a fine grid over the box (corners included), each with its period.
struct PeriodScan {
  std::vector<std::vector<double>> values;  // per plant, its value of each key in box order
  std::vector<CraneParams> plants;
  std::vector<double> periods;  // exact linearised [s]
  double min_s = std::numeric_limits<double>::infinity();
  double max_s = 0;
};

// Every point must be a valid plant: one that is not is named with the box.
PeriodScan scan_periods(const CraneParams& nominal, const std::vector<Uncertainty>& box,
                        const std::string& field) {
  const int fine = box.size() <= 2 ? 9 : box.size() == 3 ? 5 : 4;
  PeriodScan scan;
  scan.values = combinations(box, std::vector<int>(box.size(), fine));
  for (const auto& v : scan.values) {
    CraneParams p = at(nominal, box, v);
    double t = 0;
    try {
      require_valid(p, "crane.");
      t = compute_periods(p).linearized_s;
    } catch (const InputError& e) {
      std::string where;
      for (std::size_t k = 0; k < box.size(); ++k)
        where += (where.empty() ? "" : ", ") + box[k].key + " = " + number_text(v[k]);
      throw InputError(field, field + " " + box_text(box) +
                                  ": the box holds a plant that cannot be used (" + where +
                                  "): " + e.what());
    }
    scan.plants.push_back(p);
    scan.periods.push_back(t);
    scan.min_s = std::min(scan.min_s, t);
    scan.max_s = std::max(scan.max_s, t);
  }
  return scan;
}

// Step 2's training plants: corners, centre, and the grid plants nearest to periods spread
// evenly over [Tmin, Tmax] (the residual of a shaper is mostly a function of the period).
std::vector<CraneParams> training_plants(const PeriodScan& scan,
                                         const std::vector<Uncertainty>& box) {
  std::vector<CraneParams> train;
  std::vector<std::size_t> picked;
  const auto pick = [&](std::size_t i) {
    if (std::find(picked.begin(), picked.end(), i) == picked.end()) {
      picked.push_back(i);
      train.push_back(scan.plants[i]);
    }
  };
  for (std::size_t i = 0; i < scan.values.size(); ++i) {
    bool corner = true;
    for (std::size_t k = 0; k < box.size(); ++k)
      corner = corner && (scan.values[i][k] == box[k].lo || scan.values[i][k] == box[k].hi);
    if (corner) pick(i);
  }
  pick(scan.values.size() / 2);  // the centre (odd steps per key)
  constexpr int kPeriodLevels = 7;
  for (int l = 0; l < kPeriodLevels; ++l) {
    const double target = scan.min_s + (scan.max_s - scan.min_s) * l / (kPeriodLevels - 1);
    std::size_t best = 0;
    for (std::size_t i = 1; i < scan.periods.size(); ++i)
      if (std::abs(scan.periods[i] - target) < std::abs(scan.periods[best] - target)) best = i;
    pick(best);
  }
  return train;
}

// The linear model: a sequence's worst residual over the box is its V(omega) over the band
// [w_lo, w_hi], scaled by the largest unshaped residual in the box.
struct LinearModel {
  double unshaped_worst;  // [deg]
  double w_lo, w_hi;      // [rad/s]
  double worst(const Shaper& s) const {
    double v = 0;
    constexpr int kBand = 61;
    for (int i = 0; i < kBand; ++i)
      v = std::max(v, residual_vibration(s, w_lo + (w_hi - w_lo) * i / (kBand - 1), 0.0));
    return v * unshaped_worst;
  }
};

using Starts = std::vector<std::pair<std::string, Shaper>>;

// Starts (SI-style): EI family at the band's centre t_c with the Vtol the limit allows, ZVD and
// MZV at the centre, ZV(Tmin) * ZV(Tmax). A start that cannot be designed is left out.
Starts design_starts(double t_c, double vtol, double t_min, double t_max) {
  Starts starts;
  const auto add_start = [&](const std::string& name, const std::function<Shaper()>& make) {
    try {
      starts.emplace_back(name, as_custom(make()));
    } catch (const InputError&) {
    }
  };
  add_start("ei at the band centre", [&] {
    return design_shaper(ShaperType::EI, t_c, {0.0, vtol});
  });
  add_start("ei2 at the band centre", [&] {
    return design_shaper(ShaperType::EI2, t_c, {0.0, vtol});
  });
  add_start("ei3 at the band centre", [&] {
    return design_shaper(ShaperType::EI3, t_c, {0.0, vtol});
  });
  add_start("zvd at the band centre", [&] { return design_shaper(ShaperType::ZVD, t_c); });
  add_start("mzv at the band centre", [&] { return design_shaper(ShaperType::MZV, t_c); });
  add_start("zv(Tmin) * zv(Tmax)", [&] {
    return convolve(design_shaper(ShaperType::ZV, t_min), design_shaper(ShaperType::ZV, t_max));
  });
  return starts;
}

// Step 3's shared inputs.
struct Search {
  Evaluator& ev;
  const CraneParams& nominal;
  const std::vector<Uncertainty>& box;
  const std::vector<CraneParams>& train;
  const std::vector<CraneParams>& grid;  // the verification grid
  const LinearModel& linear;
  double t_c;     // the band's centre period, the duration unit [s]
  double target;  // the residual refined to [deg]
  double limit;   // the residual the grid is checked against [deg]
  int refine_evaluations;
};

std::vector<double> steps_for(std::size_t d) {
  std::vector<double> s(d, 0.3);
  s[0] = 0.05;
  return s;
}

// The start with p.n impulses that shapes best on the linear model, and its name; no start
// with that many impulses leaves the minimum's x empty.
std::pair<Minimum, std::string> best_linear_start(const Search& s, const Starts& starts,
                                                  const Param& p) {
  const auto linear_f = [&](const std::vector<double>& x) {
    const Shaper sh = to_shaper(p, x);
    return penalised(sh.duration(), s.t_c, s.linear.worst(sh), s.target);
  };
  Minimum best;
  std::string from;
  for (const auto& [name, start] : starts) {
    if (start.impulses.size() != p.n) continue;
    Minimum m{to_params(p, start), 0};
    for (int restart = 0; restart < 3; ++restart)
      m = nelder_mead(linear_f, m.x, steps_for(m.x.size()), 1500);
    if (m.f < best.f) {
      best = m;
      from = name;
    }
  }
  return {best, from};
}

// `best` refined on nonlinear simulations of the training plants, checked on the grid; a miss
// adds its worst grid point to the plants and refines again (kActiveSetRounds times at most).
ShaperOnBox refine_on_plants(const Search& s, const Param& p, Minimum best,
                             const std::string& from) {
  std::vector<CraneParams> active = s.train;
  ShaperOnBox checked;
  int budget = s.refine_evaluations;
  for (int round = 0; round <= kActiveSetRounds; ++round) {
    const auto nonlinear_f = [&](const std::vector<double>& x) {
      const Shaper sh = to_shaper(p, x);
      return penalised(sh.duration(), s.t_c, worst_of(s.ev.residuals(sh, active)), s.target);
    };
    std::vector<double> step = steps_for(best.x.size());
    for (double& st : step) st *= 0.3;  // a local correction of the linear design
    best = nelder_mead(nonlinear_f, best.x, step, budget);
    checked = on_grid(s.ev, std::to_string(p.n) + " impulses refined from " + from,
                      to_shaper(p, best.x), s.grid, s.box, s.limit);
    if (checked.meets_limit || !checked.ok) break;
    active.push_back(at(s.nominal, s.box, [&] {
      std::vector<double> v;
      for (const auto& u : s.box) v.push_back(checked.worst_at.at(u.key));
      return v;
    }()));
    budget = std::max(20, s.refine_evaluations / 2);
  }
  return checked;
}

// Step 4: each classical shaper designed at the nominal plant (base.design), on the grid.
std::vector<ShaperOnBox> classical_on_grid(Evaluator& ev, const Config& base,
                                           const std::vector<CraneParams>& grid,
                                           const std::vector<Uncertainty>& box, double limit) {
  std::vector<ShaperOnBox> out;
  for (ShaperType t : all_shaper_types()) {
    Config e = base;
    e.shaper.type = t;
    ShaperOnBox r;
    try {
      r = on_grid(ev, to_string(t), design_for(e), grid, box, limit);
    } catch (const InputError& ex) {
      r.name = to_string(t);
      r.error = ex.what();
    }
    out.push_back(std::move(r));
  }
  return out;
}

// The result against the shortest classical shaper within the limit; sets
// out.shorter_than_classical.
std::string design_note(RobustDesign& out, double limit) {
  const ShaperOnBox* shortest = nullptr;
  for (const auto& r : out.classical)
    if (r.meets_limit && (!shortest || r.duration_s < shortest->duration_s)) shortest = &r;

  const ShaperOnBox& res = out.result;
  const std::string mine = figure_text(res.duration_s, 4) + " s, worst " +
                           figure_text(res.worst_residual_deg, 3) + " deg";
  if (!res.meets_limit)
    return "no sequence found keeps the worst residual within " + number_text(limit) +
           " deg on the grid; the best reaches " + mine;
  if (!shortest) {
    out.shorter_than_classical = true;
    return "the designed sequence (" + mine + ") meets " + number_text(limit) +
           " deg; no classical shaper does on this box";
  }
  out.shorter_than_classical = res.duration_s < shortest->duration_s;
  return std::string(out.shorter_than_classical ? "shorter than" : "none is shorter than") +
         " the shortest classical shaper within the limit, " + shortest->name + " (" +
         figure_text(shortest->duration_s, 4) + " s, worst " +
         figure_text(shortest->worst_residual_deg, 3) + " deg): designed " + mine;
}

}  // namespace

Uncertainty parse_uncertainty(const std::string& spec, const CraneParams& nominal,
                              const std::string& field) {
  const std::string form =
      "expected crane.KEY=±WIDTH (absolute, in the parameter's unit) or crane.KEY=±PERCENT%";
  const auto eq = spec.find('=');
  if (eq == std::string::npos) spec_error(field, spec, form);
  const std::string path = spec.substr(0, eq);
  std::string width = spec.substr(eq + 1);
  const std::string prefix = "crane.";
  if (path.rfind(prefix, 0) != 0) spec_error(field, spec, "the key must be crane.<key>; " + form);
  Uncertainty u;
  u.key = path.substr(prefix.size());
  const ParamInfo* info = find_param_info(u.key);
  if (info == nullptr) {
    std::string keys;
    for (const auto& p : crane_param_table()) keys += (keys.empty() ? "" : ", ") + p.key;
    spec_error(field, spec,
               "unknown crane parameter \"" + clipped(u.key) + "\" (allowed: " + keys + ")");
  }
  for (const char* sign : {"\xC2\xB1", "+-"}) {
    const std::string s = sign;
    if (width.rfind(s, 0) == 0) {
      width = width.substr(s.size());
      u.key = info->key;
      break;
    }
    if (s == "+-") spec_error(field, spec, "the width must start with ± or +-; " + form);
  }
  const bool percent = !width.empty() && width.back() == '%';
  if (percent) width.pop_back();
  char* end = nullptr;
  const double x = width.empty() ? std::nan("") : std::strtod(width.c_str(), &end);
  if (width.empty() || end != width.c_str() + width.size() ||
      width.find_first_of(" \t") != std::string::npos)
    spec_error(field, spec, "\"" + clipped(width) + "\" is not a number; " + form);
  u.nominal = get_param(nominal, u.key);
  const double w = percent ? std::abs(u.nominal) * x / 100 : x;
  if (!std::isfinite(x) || !(x > 0) || !std::isfinite(w) || !(w > 0))
    spec_error(field, spec,
               "the width " + number_text(x) + (percent ? "%" : "") +
                   " is out of range (allowed: a finite number > 0" +
                   (percent ? std::string(" of a non-zero value; crane.") + u.key + " = " +
                                  number_text(u.nominal)
                            : std::string()) +
                   ")");
  u.lo = u.nominal - w;
  u.hi = u.nominal + w;
  for (double v : {u.lo, u.hi}) {
    if (auto issue = range_issue(*info, v, "crane."))
      spec_error(field, spec,
                 "the box reaches crane." + u.key + " = " + number_text(v, info->unit) +
                     ", outside the parameter's range (allowed: " + allowed_text(*info) + ")");
  }
  return u;
}

std::vector<int> verification_steps(std::size_t keys) {
  const int per = keys <= 1 ? 13 : keys == 2 ? 7 : keys == 3 ? 4 : 3;
  return std::vector<int>(keys, per);
}

std::vector<CraneParams> box_grid(const CraneParams& nominal, const std::vector<Uncertainty>& box,
                                  const std::vector<int>& steps) {
  std::vector<CraneParams> out;
  for (const auto& v : combinations(box, steps)) out.push_back(at(nominal, box, v));
  return out;
}

namespace {

RobustDesign design_uncancelled(const Config& c, const std::vector<Uncertainty>& box,
                                const RobustDesignOptions& opt) {
  check_options(opt);
  check_box(box, opt.box_field);
  require_valid(c.crane, "crane.");
  const double limit = opt.max_residual_deg;

  RobustDesign out;
  out.box = box;

  // 1. The period range.
  const PeriodScan scan = scan_periods(c.crane, box, opt.box_field);
  out.period_min_s = scan.min_s;
  out.period_max_s = scan.max_s;
  const double t_c = 0.5 * (out.period_min_s + out.period_max_s);

  Config base = c;
  base.design = c.crane;  // the classical shapers are designed at the nominal plant
  base.simulation.record_samples = false;
  Evaluator ev(base, opt);
  // The nominal case must run as configured (move, simulation) before anything is designed.
  {
    Config nominal = base;
    nominal.shaper.type = ShaperType::Unshaped;
    (void)run_case(nominal);
  }

  // 2. The training plants, the linear model and the starts.
  const std::vector<CraneParams> train = training_plants(scan, box);
  const LinearModel linear{worst_of(ev.residuals(Shaper{}, train)),
                           2 * std::numbers::pi / out.period_max_s * 0.995,
                           2 * std::numbers::pi / out.period_min_s * 1.005};
  const double target = limit * kTrainingMargin;
  const double vtol = std::clamp(target / std::max(linear.unshaped_worst, 1e-12), 1e-3, 0.5);
  const Starts starts = design_starts(t_c, vtol, out.period_min_s, out.period_max_s);

  // 3. Per impulse count: the best start shaped on the linear model, then refined on the
  // nonlinear one; every start is checked on the grid too.
  out.grid_steps = verification_steps(box.size());
  const auto grid = box_grid(c.crane, box, out.grid_steps);
  const Search search{ev,     c.crane, box,    train, grid,
                      linear, t_c,     target, limit, opt.refine_evaluations};
  // Three refinements on the training plants, then the starts and the classical shapers on
  // the grid (the active-set rounds come on top: the fraction stops short of 1 until the end).
  ev.expect(ev.simulations() + 3 * train.size() * static_cast<std::size_t>(opt.refine_evaluations) +
            grid.size() * (3 + starts.size() + all_shaper_types().size()));
  std::vector<ShaperOnBox> found;
  for (std::size_t n = 3; n <= 5; ++n) {
    const Param p{n, t_c};
    auto [best, from] = best_linear_start(search, starts, p);
    if (best.x.empty()) continue;
    found.push_back(refine_on_plants(search, p, std::move(best), from));
  }
  for (const auto& [name, s] : starts) found.push_back(on_grid(ev, name, s, grid, box, limit));

  out.result = found.front();
  for (const auto& f : found)
    if (better(f, out.result)) out.result = f;

  // 4. The classical shapers at the nominal plant, on the same grid.
  out.classical = classical_on_grid(ev, base, grid, box, limit);
  out.note = design_note(out, limit);
  out.result.shaper.type = ShaperType::Custom;
  out.simulations = ev.simulations();
  ev.finished();
  return out;
}

}  // namespace

RobustDesign design_robust_shaper(const Config& c, const std::vector<Uncertainty>& box,
                                  const RobustDesignOptions& opt) {
  try {
    return design_uncancelled(c, box, opt);
  } catch (const DesignCancelled&) {
    RobustDesign out;
    out.box = box;
    out.cancelled = true;
    return out;
  }
}

}  // namespace dualcrane
