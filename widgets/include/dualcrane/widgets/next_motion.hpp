// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QVector>
#include <array>
#include <optional>

#include "dualcrane/drivers/motion_plan.hpp"

// The console's next motion: the one plan the Move panel shows and its Start button runs
// (the case's move, a go-to, a return, a settle or the calibration's test move), and what the
// model predicts for it.
namespace dualcrane {

// Which motion the operator chose. A go-to or a return is planned again from where the
// trolleys stand whenever the console rechecks; a settle or a test move is the plan as made
// when it was chosen.
struct NextMotion {
  drivers::MotionPurpose purpose = drivers::MotionPurpose::Move;
  double x1_m = 0;                          // go-to and return: trolley 1's target
  std::optional<drivers::MotionPlan> plan;  // settle and calibration
  QString title;  // a calibration's own ("Verification move (old config)"); empty: the purpose's
  // The config a calibration's plan was made from where it is not the case (a verification's
  // old config, after Apply changed the case): the run's record names its shaper and config.
  std::optional<Config> config;
  bool isCase() const { return purpose == drivers::MotionPurpose::Move; }
};

// The plan's θ1 swing from its static equilibrium [deg] and each crane's hook load range,
// simulated from plan.initial_swing (off the GUI thread: a simulation of the move).
struct PlanPrediction {
  QVector<double> t_s, theta1_deg;
  std::array<double, 2> load_min_n{}, load_max_n{};
  double theta1_max_deg = 0;
  QString error;  // the model could not predict this plan
  bool ok() const { return error.isEmpty() && !t_s.isEmpty(); }
};
PlanPrediction predict_plan(const drivers::MotionPlan& plan);

// "Move", "Go to", "Return", "Settle", "Calibration test move", translated.
QString purpose_text(drivers::MotionPurpose p);
// What Start runs, in a line: "Go to x1 = 10.000 m", "Settle", "Case move".
QString next_motion_title(const NextMotion& m);
// Both cranes' predicted hook-load ranges and the largest swing, in a line.
QString prediction_line(const PlanPrediction& p);

}  // namespace dualcrane
