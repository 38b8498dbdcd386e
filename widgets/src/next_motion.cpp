// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/next_motion.hpp"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

#include "dualcrane/hoist.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/simulation.hpp"
#include "dualcrane/widgets/number_text.hpp"
#include "run_series.hpp"

namespace dualcrane {

using namespace drivers;

namespace {

constexpr const char* kContext = "dualcrane::DriveConsole";

QString tr(const char* text) {
  return QCoreApplication::translate(kContext, text);
}

}  // namespace

namespace {

// The plan simulated over prediction_span_s (as the hook-load check: that shows the swing it
// leaves), and theta1 about where rope 1 hangs at rest [deg]; a plan that hoists from rest on
// its ropes as they move, about the rest angle of each instant's ropes.
struct PlanRun {
  SimResult sim;
  QVector<double> swing_deg;
};
PlanRun simulate_plan(const MotionPlan& plan) {
  CraneParams p = *plan.crane;
  p.trolley_spacing = plan.start_m[1] - plan.start_m[0];
  SimOptions opt;
  opt.output_step = 0.02;
  const SwingStart& s = plan.initial_swing;
  PlanRun out;
  if (const auto ropes = plan.hoist_ropes(); ropes && s.dtheta1 == 0 && s.theta1_dot == 0) {
    opt.duration = prediction_span_s(plan, ropes);
    out.sim = simulate_hoisting(p, *plan.displacement[0], *plan.displacement[1], *ropes, opt);
    out.swing_deg = run_column(out.sim, [&](const SimSample& x) {
      return (x.theta1 - rest_at(p, *ropes, x.t).theta1) * kDegPerRad;
    });
    return out;
  }
  opt.duration = prediction_span_s(plan, std::nullopt);
  out.sim =
      simulate_from(p, *plan.displacement[0], *plan.displacement[1], s.dtheta1, s.theta1_dot, opt);
  const double eq = out.sim.equilibrium.theta1;
  out.swing_deg =
      run_column(out.sim, [eq](const SimSample& x) { return (x.theta1 - eq) * kDegPerRad; });
  return out;
}

}  // namespace

PlanPrediction predict_plan(const MotionPlan& plan) {
  PlanPrediction out;
  try {
    if (!plan.crane || !plan.displacement[0] || !plan.displacement[1])
      throw std::invalid_argument("the plan has no crane or trajectory");
    const PlanRun run = simulate_plan(plan);
    const SimResult& r = run.sim;
    out.t_s = run_times(r);
    out.theta1_deg = run.swing_deg;
    out.load_min_n = {INFINITY, INFINITY};
    out.load_max_n = {-INFINITY, -INFINITY};
    for (const SimSample& s : r.samples) {
      const std::array<double, 2> t{s.tension1, s.tension2};
      for (std::size_t i = 0; i < 2; ++i) {
        out.load_min_n[i] = std::min(out.load_min_n[i], t[i]);
        out.load_max_n[i] = std::max(out.load_max_n[i], t[i]);
      }
    }
    for (double th : out.theta1_deg)
      out.theta1_max_deg = std::max(out.theta1_max_deg, std::abs(th));
  } catch (const std::exception& e) {
    out = PlanPrediction{};
    out.error = QString::fromStdString(e.what());
  }
  return out;
}

QString purpose_text(MotionPurpose p) {
  switch (p) {
    case MotionPurpose::Move:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Case move"));
    case MotionPurpose::GoTo:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Go to target"));
    case MotionPurpose::Return:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Return to start"));
    case MotionPurpose::Settle:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Settle"));
    case MotionPurpose::Calibration:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Calibration test move"));
  }
  return {};
}

QString next_motion_title(const NextMotion& m) {
  if (!m.title.isEmpty()) return m.title;
  switch (m.purpose) {
    case MotionPurpose::GoTo:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Go to x1 = %1 m"))
          .arg(m.x1_m, 0, 'f', 3);
    case MotionPurpose::Return:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Return to start x1 = %1 m"))
          .arg(m.x1_m, 0, 'f', 3);
    default:
      return purpose_text(m.purpose);
  }
}

QString prediction_line(const PlanPrediction& p) {
  if (!p.ok()) {
    return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole", "Predicted: not possible (%1)."))
        .arg(p.error);
  }
  const auto kn = [](double n) { return shown_number(n * 1e-3); };
  return tr(QT_TRANSLATE_NOOP("dualcrane::DriveConsole",
                              "Predicted: θ1 up to %1°; hook load crane 1 %2 … %3 kN, crane 2 "
                              "%4 … %5 kN."))
      .arg(shown_number(p.theta1_max_deg), kn(p.load_min_n[0]), kn(p.load_max_n[0]),
           kn(p.load_min_n[1]), kn(p.load_max_n[1]));
}

}  // namespace dualcrane
