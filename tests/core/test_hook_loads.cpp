// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dualcrane/config.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/simulation.hpp"
#include "test_motions.hpp"

namespace dualcrane {
namespace {

using testing::AtRest;
using testing::ExponentialMove;

// The paper's crane (l = 10 m, a = b = 1 m, D = 6 m, m = 1000 kg, g = 9.8).
CraneParams paper() {
  return CraneParams{};
}

// Statics of a level payload hanging still on two ropes: symmetric geometry puts each rope at
// sin(theta) = (D - 2a) / (2l) from the vertical; the horizontal pulls cancel and the vertical
// ones carry m g, so each rope pulls m g / (2 cos(theta)).
TEST(HookLoads, StillPayloadCarriesItsWeightOnBothRopes) {
  for (double D : {6.0, 4.5, 2.5}) {
    CraneParams p = paper();
    p.trolley_spacing = D;
    const double theta = std::asin((D - 2 * p.attachment_half_span) / (2 * p.rope_length));
    const double mg = p.payload_mass * p.gravity;
    const AtRest still;
    const HookLoadSeries s = predict_hook_loads(p, still, still, 5.0);
    ASSERT_GT(s.t_s.size(), 400u);
    for (std::size_t k = 0; k < s.t_s.size(); k += 50) {
      for (int c = 0; c < 2; ++c) {
        const double T = s.load[static_cast<std::size_t>(c)][k];
        EXPECT_NEAR(T, mg / (2 * std::cos(theta)), 1e-6 * mg) << "D " << D << " crane " << c;
      }
      // Vertical components sum to the weight; the horizontal ones cancel.
      const double T1 = s.load[0][k], T2 = s.load[1][k];
      EXPECT_NEAR(T1 * std::cos(theta) + T2 * std::cos(theta), mg, 1e-6 * mg) << D;
      EXPECT_NEAR(T1 * std::sin(theta) - T2 * std::sin(theta), 0.0, 1e-6 * mg) << D;
    }
    EXPECT_FALSE(s.limit[0] || s.limit[1]);  // unrated
    EXPECT_TRUE(hook_load_excesses(s).empty());
  }
}

// During the paper's move the hook loads are what accelerates the payload: Newton's second law
// with the ropes pulling from the attachments towards the trolleys (rope i at theta_i from the
// vertical, y down), m x'' = -T1 sin(theta1) - T2 sin(theta2), m y'' = m g - T1 cos(theta1) -
// T2 cos(theta2), the payload's acceleration differentiated from its simulated positions. The
// loads shift between the cranes by several kN, far more than m a: the ropes stand only
// 11.5 deg from the vertical, so a horizontal pull takes a large difference in tension.
TEST(HookLoads, DuringAMoveTheLoadsAccelerateThePayload) {
  const CraneParams p = paper();  // J = 0: the forces alone balance
  const ExponentialMove move(10, 0.08);
  SimOptions o;
  o.duration = 20;
  o.output_step = 0.01;
  const SimResult r = simulate(p, move, move, o);
  const double m = p.payload_mass, g = p.gravity, h = o.output_step;
  double spread = 0;
  for (std::size_t k = 5; k + 1 < r.samples.size(); ++k) {
    const SimSample &a = r.samples[k - 1], &x = r.samples[k], &b = r.samples[k + 1];
    const double ax = (b.payload_x - 2 * x.payload_x + a.payload_x) / (h * h);
    const double ay = (b.payload_y - 2 * x.payload_y + a.payload_y) / (h * h);
    const double fx = -x.tension1 * std::sin(x.theta1) - x.tension2 * std::sin(x.theta2);
    const double fy = m * g - x.tension1 * std::cos(x.theta1) - x.tension2 * std::cos(x.theta2);
    ASSERT_NEAR(fx, m * ax, 2.0) << "t " << x.t;
    ASSERT_NEAR(fy, m * ay, 2.0) << "t " << x.t;
    spread = std::max(spread, std::fabs(x.tension1 - x.tension2));
  }
  EXPECT_GT(spread, 1000.0);
  // The predicted series are these tensions.
  const HookLoadSeries s = predict_hook_loads(p, move, move, 20.0);
  ASSERT_EQ(s.t_s.size(), r.samples.size());
  EXPECT_DOUBLE_EQ(s.load[1][300], r.samples[300].tension2);
}

TEST(HookLoads, ALoadOverRatingTimesDeratingNamesTheCraneTimeAndMargin) {
  CraneParams p = paper();
  const double static_load = 9800 / (2 * std::cos(std::asin(0.2)));  // 5001.0 N
  // Crane 1 rated well above, crane 2 so that 0.8 x R2 is just under the static load.
  p.rating.rated_loads = std::array<double, 2>{20000.0, static_load / 0.8 - 10};
  const AtRest still;
  const HookLoadSeries s = predict_hook_loads(p, still, still, 2.0);
  ASSERT_TRUE(s.limit[0] && s.limit[1]);
  EXPECT_DOUBLE_EQ(*s.limit[0], 16000.0);
  const auto e = hook_load_excesses(s);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].crane, 1);
  EXPECT_EQ(e[0].field, "crane.rated_loads.1");
  EXPECT_NEAR(e[0].margin, -8.0, 0.01);  // 0.8 x 10 N
  EXPECT_NE(e[0].message.find("crane 2"), std::string::npos) << e[0].message;
  EXPECT_NE(e[0].message.find("at t = "), std::string::npos) << e[0].message;
  EXPECT_NE(e[0].message.find("crane.tandem_derating = 0.8"), std::string::npos) << e[0].message;
  // A derating of 1 lets the same crane carry it.
  p.rating.tandem_derating = 1.0;
  EXPECT_TRUE(hook_load_excesses(predict_hook_loads(p, still, still, 2.0)).empty());
}

const char* kConfig = R"({ "crane": { "rope_length": 10, "attachment_half_span": 1,
  "com_offset": 1, "trolley_spacing": 6, "payload_mass": 1000, "payload_inertia": 0,
  "trolley_masses": [500, 500], "gravity": 9.8 %s },
  "move": { "profile": "exponential", "alpha": 10, "beta": 0.08 } })";

std::string with(const std::string& extra) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kConfig, extra.c_str());
  return buf;
}

TEST(HookLoads, TheConfigReadsValidatesAndWritesTheRating) {
  const Config plain = parse_config(with(""));
  EXPECT_FALSE(plain.crane.rating.rated_loads);
  EXPECT_DOUBLE_EQ(plain.crane.rating.tandem_derating, 0.8);
  EXPECT_EQ(to_json_text(plain).find("rated_loads"), std::string::npos);

  const Config c =
      parse_config(with(R"(, "rated_loads": [50000, 40000], "tandem_derating": 0.75)"));
  ASSERT_TRUE(c.crane.rating.rated_loads);
  EXPECT_DOUBLE_EQ((*c.crane.rating.rated_loads)[1], 40000);
  EXPECT_DOUBLE_EQ(*hook_load_limit(c.crane.rating, 1), 30000);
  const Config back = parse_config(to_json_text(c));
  EXPECT_EQ((*back.crane.rating.rated_loads), (*c.crane.rating.rated_loads));
  EXPECT_DOUBLE_EQ(back.crane.rating.tandem_derating, 0.75);

  const auto error = [](const std::string& text) -> std::pair<std::string, std::string> {
    try {
      parse_config(text);
    } catch (const InputError& e) {
      return {e.field(), e.what()};
    }
    return {"", ""};
  };
  auto e = error(with(R"(, "tandem_derating": 1.5)"));
  EXPECT_EQ(e.first, "crane.tandem_derating");
  EXPECT_NE(e.second.find("1.5"), std::string::npos) << e.second;
  EXPECT_NE(e.second.find("<= 1"), std::string::npos) << e.second;
  e = error(with(R"(, "rated_loads": [50000, -1])"));
  EXPECT_EQ(e.first, "crane.rated_loads.1");
  EXPECT_NE(e.second.find("-1"), std::string::npos) << e.second;
  e = error(with(R"(, "rated_loads": [50000])"));
  EXPECT_EQ(e.first, "crane.rated_loads");
  e = error(with(R"(, "tandem_derating": 0)"));
  EXPECT_EQ(e.first, "crane.tandem_derating");
}

}  // namespace
}  // namespace dualcrane
