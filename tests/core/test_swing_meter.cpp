// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dualcrane/swing_meter.hpp"

namespace dualcrane {
namespace {

// A load hanging at 11.5 deg (plus a sensor bias), swinging with amplitude 2 deg while the
// trolleys move and 0.3 deg after they stop: the meter finds both without knowing the
// equilibrium or the bias.
TEST(SwingMeter, MaxSwingFromTheStillStartAndResidualAboutWhereverItSettles) {
  SwingMeter m;
  const double eq = 11.5 + 0.4, w = 2 * std::numbers::pi / 6.3;
  for (int k = 0; k < 200; ++k) m.add(k * 0.02, eq, false);  // at rest before the move
  EXPECT_EQ(m.max_swing_deg(), 0.0);
  EXPECT_NEAR(m.residual_swing_deg(), 0.0, 1e-9);
  for (int k = 0; k <= 1000; ++k) {
    const double t = 4 + k * 0.02;
    m.add(t, eq + 2 * std::sin(w * (t - 4)), true);
  }
  EXPECT_NEAR(m.max_swing_deg(), 2.0, 1e-3);
  EXPECT_TRUE(std::isnan(m.residual_swing_deg())) << "still moving";
  // After the stop the equilibrium differs (new spacing): -0.8 deg, swinging 0.3 deg.
  for (int k = 1; k <= 1500; ++k) {
    const double t = 24 + k * 0.02;
    m.add(t, eq - 0.8 + 0.3 * std::cos(w * (t - 24)), false);
  }
  EXPECT_NEAR(m.residual_swing_deg(), 0.3, 3e-3);
  EXPECT_NEAR(m.residual_peak_deg(), 0.3, 1e-3);
  EXPECT_NEAR(m.residual_window_s(), 1499 * 0.02, 1e-9);
  EXPECT_NEAR(m.last_moving_s(), 24.0, 1e-9);
  EXPECT_NEAR(m.max_swing_deg(), 2.0, 1e-3);
  EXPECT_EQ(m.readings(), 200u + 1001u + 1500u);
}

TEST(SwingMeter, CyclesWithoutAReadingAreSkipped) {
  SwingMeter m;
  m.add(0, 10, false);
  m.add(0.02, std::nan(""), false);
  m.add(0.04, 10.5, false);
  EXPECT_EQ(m.readings(), 2u);
  EXPECT_NEAR(m.residual_peak_deg(), 0.25, 1e-12);
  EXPECT_NEAR(m.max_swing_deg(), 0.5, 1e-12);
}

// A 0.05 deg sensor on a load swinging 0.06 deg: the peak-to-peak reads mostly noise, the
// amplitude estimate does not; and a load hanging still reads as (almost) no swing.
TEST(SwingMeter, SensorNoiseIsNotReportedAsSwing) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  const double w = 2 * std::numbers::pi / 4.3;
  for (double amp : {0.0, 0.06, 0.5}) {
    SwingMeter m;
    for (int k = 0; k < 1500; ++k) {  // 30 s at 50 Hz
      const double t = k * 0.02;
      m.add(t, 10.8 + amp * std::cos(w * t + 0.4) + noise(rng), false);
    }
    EXPECT_NEAR(m.residual_swing_deg(), amp, 0.02 + 0.05 * amp) << amp;
    EXPECT_GT(m.residual_peak_deg(), amp + 0.1) << "the peak-to-peak includes the noise";
  }
}

}  // namespace
}  // namespace dualcrane
