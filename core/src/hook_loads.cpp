// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/hook_loads.hpp"

#include <cmath>
#include <sstream>

#include "dualcrane/messages.hpp"
#include "dualcrane/simulation.hpp"

namespace dualcrane {

namespace {

// Each crane's rope tension of a simulated run, with the crane's limits.
HookLoadSeries hook_load_series(const CraneParams& p, const SimResult& r) {
  HookLoadSeries s;
  s.rating = p.rating;
  for (int i = 0; i < 2; ++i) s.limit[static_cast<std::size_t>(i)] = hook_load_limit(p.rating, i);
  s.t_s.reserve(r.samples.size());
  for (auto& l : s.load) l.reserve(r.samples.size());
  for (const SimSample& x : r.samples) {
    s.t_s.push_back(x.t);
    s.load[0].push_back(x.tension1);
    s.load[1].push_back(x.tension2);
  }
  return s;
}

}  // namespace

HookLoadSeries predict_hook_loads(const CraneParams& p, const Trajectory& x1_traj,
                                  const Trajectory& x2_traj, double duration_s,
                                  const SwingStart& start, double step_s) {
  SimOptions opt;
  opt.duration = duration_s;
  opt.output_step = step_s;
  return hook_load_series(p,
                          simulate_from(p, x1_traj, x2_traj, start.dtheta1, start.theta1_dot, opt));
}

HookLoadSeries predict_hook_loads(const CraneParams& p, const Trajectory& x1_traj,
                                  const Trajectory& x2_traj, const RopeSchedule& ropes,
                                  double duration_s, double step_s) {
  SimOptions opt;
  opt.duration = duration_s;
  opt.output_step = step_s;
  return hook_load_series(p, simulate_hoisting(p, x1_traj, x2_traj, ropes, opt));
}

std::optional<double> hook_utilisation(const CraneRating& r, double peak_n, int i) {
  return hook_utilisation(peak_n, hook_load_limit(r, i));
}

std::optional<double> hook_utilisation(std::optional<double> peak_n,
                                       std::optional<double> limit_n) {
  if (!peak_n || !limit_n || !(*limit_n > 0)) return std::nullopt;
  return *peak_n / *limit_n;
}

std::vector<HookLoadExcess> hook_load_excesses(const HookLoadSeries& s) {
  std::vector<HookLoadExcess> out;
  for (std::size_t c = 0; c < 2; ++c) {
    if (!s.limit[c]) continue;
    const double limit = *s.limit[c];
    std::size_t worst = 0;
    for (std::size_t k = 1; k < s.load[c].size(); ++k)
      if (s.load[c][k] > s.load[c][worst]) worst = k;
    if (s.load[c].empty() || !(s.load[c][worst] > limit)) continue;
    HookLoadExcess e;
    e.crane = static_cast<int>(c);
    e.at_s = s.t_s[worst];
    e.load = s.load[c][worst];
    e.limit = limit;
    e.margin = limit - e.load;
    e.field = "crane.rated_loads." + std::to_string(c);
    const auto kn = [](double n) { return figure_text(n * 1e-3, 4) + " kN"; };
    std::ostringstream m;
    m << "crane " << c + 1 << ": predicted hook load " << kn(e.load)
      << " at t = " << figure_text(e.at_s, 4) << " s exceeds its limit " << kn(limit) << " ("
      << e.field << " = " << kn((*s.rating.rated_loads)[c])
      << " x crane.tandem_derating = " << figure_text(s.rating.tandem_derating) << ") by "
      << kn(-e.margin) << " (margin " << kn(e.margin) << ")";
    e.message = m.str();
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace dualcrane
