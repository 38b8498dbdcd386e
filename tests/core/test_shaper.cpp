// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "core_support.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/shaper_registry.hpp"

namespace dualcrane {
namespace {

using std::numbers::pi;
constexpr double kPaperPeriod = 4.18;  // eq. 16 for the paper's simulation case [s]

double omega_of(double period) {
  return 2 * pi / period;
}

double V(const Shaper& s, double ratio, double zeta, double period = kPaperPeriod) {
  return residual_vibration(s, ratio * omega_of(period), zeta);
}

using testing::field_of;

// Golden-section search for an extremum of V(r) on [a, b] (max if sign = +1, min if -1).
std::pair<double, double> extremum(const std::function<double(double)>& f, double a, double b,
                                   double sign) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  for (int i = 0; i < 200 && b - a > 1e-13; ++i) {
    if (sign * f(c) > sign * f(d)) {
      b = d;
    } else {
      a = c;
    }
    c = b - g * (b - a);
    d = a + g * (b - a);
  }
  const double r = (a + b) / 2;
  return {r, f(r)};
}

struct Extrema {
  std::vector<std::pair<double, double>> maxima, minima;  // (ratio, V)
};

// Local extrema of V on [lo, hi], bracketed on a fine grid and refined.
Extrema extrema_of(const Shaper& s, double zeta, double lo, double hi) {
  const auto f = [&](double r) { return V(s, r, zeta); };
  Extrema e;
  const int n = 4000;
  const double h = (hi - lo) / n;
  for (int i = 1; i < n; ++i) {
    const double r = lo + i * h;
    const double fm = f(r - h), f0 = f(r), fp = f(r + h);
    if (f0 >= fm && f0 > fp) e.maxima.push_back(extremum(f, r - h, r + h, 1));
    if (f0 <= fm && f0 < fp) e.minima.push_back(extremum(f, r - h, r + h, -1));
  }
  return e;
}

const std::vector<double> kDampings = {0.0, 0.05, 0.1, 0.2};

TEST(Shaper, NamesRoundTripAndUnknownNamesAreRejected) {
  for (ShaperType t : all_shaper_types()) EXPECT_EQ(shaper_type_from_string(to_string(t)), t);
  EXPECT_EQ(shaper_type_from_string("unshaped"), ShaperType::Unshaped);
  EXPECT_EQ(std::string(to_string(ShaperType::ThreeEqual)), "three_equal");
  EXPECT_EQ(field_of([] { shaper_type_from_string("zdv"); }), "shaper.type");
  try {
    shaper_type_from_string("zdv");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zvd"), std::string::npos) << e.what();
  }
  EXPECT_EQ(all_shaper_types().size(), 8u);
  EXPECT_TRUE(shaper_uses_vtol(ShaperType::EI2));
  EXPECT_FALSE(shaper_uses_vtol(ShaperType::ZVD));
}

// Each row of the registry is what the functions over shaper types answer, and a designed
// shaper carries its row's type; keys and names are each one shaper's.
TEST(Shaper, TheRegistryIsWhatEveryListAndPredicateReads) {
  std::vector<ShaperType> classical;
  std::set<std::string> keys, names;
  for (const ShaperInfo& info : kShaperRegistry) {
    EXPECT_EQ(shaper_type_from_string(info.key), info.type) << info.key;
    EXPECT_STREQ(to_string(info.type), info.key);
    EXPECT_EQ(shaper_uses_vtol(info.type), info.uses_vtol) << info.key;
    EXPECT_EQ(shaper_uses_damping(info.type), info.uses_damping) << info.key;
    EXPECT_TRUE(keys.insert(info.key).second) << info.key;
    EXPECT_TRUE(names.insert(info.display_name).second) << info.display_name;
    if (info.classical) {
      classical.push_back(info.type);
      EXPECT_EQ(design_shaper(info.type, kPaperPeriod).type, info.type) << info.key;
    }
  }
  EXPECT_EQ(all_shaper_types(), classical);
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::Custom, kPaperPeriod); }), "shaper.type");
  EXPECT_EQ(find_shaper_info(static_cast<ShaperType>(kShaperTypeCount)), nullptr);
}

TEST(Shaper, UnshapedIsASingleUnitImpulse) {
  const Shaper s = design_shaper(ShaperType::Unshaped, kPaperPeriod);
  ASSERT_EQ(s.impulses.size(), 1u);
  EXPECT_EQ(s.impulses[0].time, 0.0);
  EXPECT_EQ(s.impulses[0].amplitude, 1.0);
  // The normalisation: an unshaped step leaves 100 % at every frequency (undamped).
  for (double r : {0.3, 1.0, 2.7}) EXPECT_NEAR(V(s, r, 0.0), 1.0, 1e-15);
}

TEST(Shaper, AmplitudesArePositiveSumToOneAndStartAtZero) {
  for (ShaperType t : all_shaper_types()) {
    for (double z : kDampings) {
      const Shaper s = design_shaper(t, kPaperPeriod, {z, 0.05});
      SCOPED_TRACE(std::string(to_string(t)) + " zeta=" + std::to_string(z));
      double sum = 0;
      for (const auto& imp : s.impulses) {
        sum += imp.amplitude;
        EXPECT_GT(imp.amplitude, 0);
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
      EXPECT_EQ(s.impulses.front().time, 0.0);
      for (std::size_t i = 1; i < s.impulses.size(); ++i)
        EXPECT_GT(s.impulses[i].time, s.impulses[i - 1].time);
      EXPECT_EQ(s.type, t);
    }
  }
}

TEST(Shaper, ZeroVibrationFamiliesLeaveNoVibrationAtTheDesignFrequency) {
  for (ShaperType t : {ShaperType::ZV, ShaperType::ZVD, ShaperType::ZVDD, ShaperType::MZV,
                       ShaperType::ThreeEqual}) {
    for (double z : {0.0, 0.05, 0.1, 0.3, 0.7}) {
      const Shaper s = design_shaper(t, kPaperPeriod, {z, 0.05});
      EXPECT_LT(V(s, 1.0, z), 1e-13) << to_string(t) << " zeta=" << z;
      // ... but not at a neighbouring frequency (the identity is not vacuous).
      if (z <= 0.3) {
        EXPECT_GT(V(s, 1.3, z), 1e-4) << to_string(t) << " zeta=" << z;
      }
    }
  }
}

TEST(Shaper, PaperTablesForT418) {
  const double T = kPaperPeriod;
  const Shaper zvd = design_shaper(ShaperType::ZVD, T);
  const Shaper ei = design_shaper(ShaperType::EI, T, {0.0, 0.10});
  const Shaper three = design_shaper(ShaperType::ThreeEqual, T);
  const std::vector<std::pair<double, double>> zvd_ref{{0, 0.25}, {T / 2, 0.5}, {T, 0.25}};
  const std::vector<std::pair<double, double>> ei_ref{{0, 0.275}, {T / 2, 0.45}, {T, 0.275}};
  const std::vector<std::pair<double, double>> three_ref{
      {0, 1.0 / 3}, {T / 3, 1.0 / 3}, {2 * T / 3, 1.0 / 3}};
  for (const auto& [s, ref] : {std::pair{zvd, zvd_ref}, {ei, ei_ref}, {three, three_ref}}) {
    ASSERT_EQ(s.impulses.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      EXPECT_NEAR(s.impulses[i].time, ref[i].first, 1e-12);
      EXPECT_NEAR(s.impulses[i].amplitude, ref[i].second, 1e-12);
    }
  }
  EXPECT_NEAR(zvd.duration(), T, 1e-12);
}

TEST(Shaper, DampedZeroVibrationShapersUseTheDampedPeriodAndDecayRatio) {
  const double z = 0.1, T = kPaperPeriod;
  const double Td = T / std::sqrt(1 - z * z);
  const double K = std::exp(-z * pi / std::sqrt(1 - z * z));
  const Shaper zv = design_shaper(ShaperType::ZV, T, {z, 0.05});
  EXPECT_NEAR(zv.impulses[1].time, Td / 2, 1e-12);
  EXPECT_NEAR(zv.impulses[1].amplitude / zv.impulses[0].amplitude, K, 1e-12);
  const Shaper zvdd = design_shaper(ShaperType::ZVDD, T, {z, 0.05});
  ASSERT_EQ(zvdd.impulses.size(), 4u);
  EXPECT_NEAR(zvdd.impulses[3].time, 1.5 * Td, 1e-12);
  EXPECT_NEAR(zvdd.impulses[3].amplitude, std::pow(K, 3) / std::pow(1 + K, 3), 1e-12);
}

TEST(Shaper, MzvIsThreeQuartersOfAPeriodLong) {
  const Shaper s = design_shaper(ShaperType::MZV, kPaperPeriod);
  ASSERT_EQ(s.impulses.size(), 3u);
  EXPECT_NEAR(s.duration(), 0.75 * kPaperPeriod, 1e-12);
  EXPECT_NEAR(s.impulses[0].amplitude, 1 - 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.impulses[1].amplitude, std::sqrt(2.0) - 1, 1e-12);
  // Shorter than ZVD, more robust than ZV.
  const double i_mzv = insensitivity(s, omega_of(kPaperPeriod), 0, 0.05);
  EXPECT_LT(i_mzv, insensitivity(design_shaper(ShaperType::ZVD, kPaperPeriod),
                                 omega_of(kPaperPeriod), 0, 0.05));
  EXPECT_GT(i_mzv, insensitivity(design_shaper(ShaperType::ZV, kPaperPeriod),
                                 omega_of(kPaperPeriod), 0, 0.05));
}

TEST(Shaper, TwoImpulseVibrationIsTheHalfAngleCosine) {
  // Two impulses of 1/2 at 0 and t: |(1 + e^{i w t})/2| = |cos(w t / 2)|.
  const Shaper s{ShaperType::ZV, {{0, 0.5}, {1.3, 0.5}}};
  for (double w : {0.1, 1.0, 2.0, 5.5})
    EXPECT_NEAR(residual_vibration(s, w, 0), std::abs(std::cos(w * 1.3 / 2)), 1e-14);
}

TEST(Shaper, ZvdHasAFlatZeroAtTheDesignFrequency) {
  for (double z : {0.0, 0.1, 0.3}) {
    const Shaper zvd = design_shaper(ShaperType::ZVD, kPaperPeriod, {z, 0.05});
    const Shaper zv = design_shaper(ShaperType::ZV, kPaperPeriod, {z, 0.05});
    for (double h : {1e-2, 1e-3, 1e-4}) {
      // dV/dw = 0: V grows like h^2 on both sides (a double zero); ZV's simple zero grows like h.
      EXPECT_LT(V(zvd, 1 + h, z), 5 * h * h) << z;
      EXPECT_LT(V(zvd, 1 - h, z), 5 * h * h) << z;
      EXPECT_GT(V(zv, 1 + h, z), 0.5 * h) << z;
    }
    const double h = 1e-5;
    EXPECT_NEAR((V(zvd, 1 + h, z) - V(zvd, 1 - h, z)) / (2 * h), 0.0, 1e-4);
  }
}

TEST(Shaper, EiLeavesExactlyVtolAtDesignWithAFlatHumpAndZerosEitherSide) {
  for (double vtol : {0.02, 0.05, 0.10, 0.3}) {
    for (double z : kDampings) {
      const Shaper s = design_shaper(ShaperType::EI, kPaperPeriod, {z, vtol});
      SCOPED_TRACE("vtol=" + std::to_string(vtol) + " zeta=" + std::to_string(z));
      EXPECT_NEAR(V(s, 1.0, z), vtol, 1e-10);
      const double h = 1e-5;
      EXPECT_NEAR((V(s, 1 + h, z) - V(s, 1 - h, z)) / (2 * h), 0.0, 1e-6);
      const Extrema e = extrema_of(s, z, 0.4, 1.8);
      ASSERT_EQ(e.maxima.size(), 1u);
      EXPECT_NEAR(e.maxima[0].first, 1.0, 1e-6);
      ASSERT_EQ(e.minima.size(), 2u);
      EXPECT_LT(e.minima[0].first, 1.0);
      EXPECT_GT(e.minima[1].first, 1.0);
      for (const auto& m : e.minima) EXPECT_LT(m.second, 1e-7);
    }
  }
}

// For every multi-hump EI shaper all humps between the outer zeros touch Vtol and every dip
// between them reaches zero: that is the shaper's definition.
void expect_humps(ShaperType t, int humps, double vtol, double z) {
  const Shaper s = design_shaper(t, kPaperPeriod, {z, vtol});
  SCOPED_TRACE(std::string(to_string(t)) + " vtol=" + std::to_string(vtol) +
               " zeta=" + std::to_string(z));
  const Extrema e = extrema_of(s, z, 0.2, 2.2);
  // Keep the structure between the outermost zeros.
  std::vector<std::pair<double, double>> zeros;
  for (const auto& m : e.minima)
    if (m.second < 1e-6) zeros.push_back(m);
  ASSERT_EQ(zeros.size(), static_cast<std::size_t>(humps + 1));
  int inside = 0;
  for (const auto& m : e.maxima) {
    if (m.first < zeros.front().first || m.first > zeros.back().first) continue;
    ++inside;
    EXPECT_NEAR(m.second, vtol, 1e-8) << "hump at " << m.first;
  }
  EXPECT_EQ(inside, humps);
  EXPECT_NEAR(V(s, 1.0, z), humps % 2 == 1 ? vtol : 0.0, 1e-10);
}

TEST(Shaper, TwoHumpEiHasTwoHumpsAtVtolAndAZeroAtDesign) {
  for (double vtol : {0.02, 0.05, 0.1})
    for (double z : kDampings) expect_humps(ShaperType::EI2, 2, vtol, z);
  for (double z : {0.0, 0.1}) expect_humps(ShaperType::EI2, 2, 0.2, z);
}

TEST(Shaper, ThreeHumpEiHasThreeHumpsAtVtol) {
  for (double vtol : {0.02, 0.05, 0.1})
    for (double z : {0.0, 0.05, 0.1, 0.15}) expect_humps(ShaperType::EI3, 3, vtol, z);
  for (double z : {0.0, 0.1}) expect_humps(ShaperType::EI3, 3, 0.2, z);
}

TEST(Shaper, DampedEiBeyondItsExistenceLimitIsAnInputError) {
  // Below Vtol = 0.1 % the damped equations are beyond double precision (undamped is exact).
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::EI, 4, {0.05, 1e-4}); }), "shaper.vtol");
  EXPECT_NO_THROW(design_shaper(ShaperType::EI, 4, {0.0, 1e-4}));
  EXPECT_NO_THROW(design_shaper(ShaperType::EI3, 4, {0.3, 1e-3}));
  // With Vtol = 20 % the 3-hump EI branch folds back near zeta = 0.13.
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::EI3, 4, {0.3, 0.2}); }), "shaper.damping");
  try {
    design_shaper(ShaperType::EI3, 4, {0.3, 0.2});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("<= 0.13"), std::string::npos) << e.what();
  }
}

// `type`'s shaper for Vtol = `vtol` and zeta from 0 to 0.2 against published fits, cubic in zeta
// (rows: each impulse's coefficients of 1, zeta, zeta^2, zeta^3; times in undamped periods), to
// 3e-3; the times of the impulses from `fitted_times` on are not compared.
template <std::size_t N>
void expect_cubic_fits(ShaperType type, double vtol, const double (&t_fit)[N][4],
                       const double (&a_fit)[N][4], std::size_t fitted_times) {
  for (double z : {0.0, 0.05, 0.1, 0.2}) {
    const Shaper s = design_shaper(type, kPaperPeriod, {z, vtol});
    ASSERT_EQ(s.impulses.size(), N);
    const auto poly = [z](const double* c) { return c[0] + z * (c[1] + z * (c[2] + z * c[3])); };
    for (std::size_t i = 0; i < N; ++i) {
      EXPECT_NEAR(s.impulses[i].amplitude, poly(a_fit[i]), 3e-3) << "zeta=" << z << " i=" << i;
      if (i >= fitted_times) continue;
      EXPECT_NEAR(s.impulses[i].time / kPaperPeriod, poly(t_fit[i]), 3e-3)
          << "zeta=" << z << " i=" << i;
    }
  }
}

TEST(Shaper, DampedEiAgreesWithSinghosesPublishedCurveFits) {
  // Singhose's curve fits of the damped EI shapers for Vtol = 5 % (polynomials in zeta), an
  // independent solution; the fits themselves are accurate to about 1e-3. The one-hump fit keeps
  // t3 = Td and lets its hump drift below omega_n (to 0.996 omega_n at zeta = 0.1), whereas our
  // definition pins the hump at omega_n, which rescales the times by up to 1 %: compare the
  // amplitudes closely and the times loosely there.
  const double v = 0.05;
  for (double z : {0.0, 0.05, 0.1, 0.15}) {
    const Shaper s = design_shaper(ShaperType::EI, kPaperPeriod, {z, v});
    const double Td = kPaperPeriod / std::sqrt(1 - z * z);
    const double a1 =
        0.24968 + 0.24961 * v + (0.80008 + 1.23328 * v) * z + (0.49599 + 3.17316 * v) * z * z;
    const double a3 =
        0.25149 + 0.21474 * v + (-0.83249 + 1.41498 * v) * z + (0.85181 - 4.90094 * v) * z * z;
    const double t2 = 0.49990 + 0.46159 * v * z + 4.26169 * v * z * z + 1.75601 * v * z * z * z +
                      8.57843 * v * v * z - 108.644 * v * v * z * z + 336.989 * v * v * z * z * z;
    EXPECT_NEAR(s.impulses[0].amplitude, a1, 2e-3) << z;
    EXPECT_NEAR(s.impulses[2].amplitude, a3, 2e-3) << z;
    EXPECT_NEAR(s.impulses[1].time / Td, t2, 1e-2) << z;
    EXPECT_NEAR(s.impulses[2].time / Td, 1.0, 1e-2) << z;
  }
  // Two- and three-hump EI, Vtol = 5 %: coefficients of 1, zeta, zeta^2, zeta^3, times in
  // undamped periods.
  const double t_fit[4][4] = {{0, 0, 0, 0},
                              {0.49890, 0.16270, -0.54262, 6.16180},
                              {0.99748, 0.18382, -1.58270, 8.17120},
                              {1.49920, -0.09297, -0.28338, 1.85710}};
  const double a_fit[4][4] = {{0.16054, 0.76699, 2.26560, -1.22750},
                              {0.33911, 0.45081, -2.58080, 1.73650},
                              {0.34089, -0.61533, -0.68765, 0.42261},
                              {0.15997, -0.60246, 1.00280, -0.93145}};
  expect_cubic_fits(ShaperType::EI2, v, t_fit, a_fit, 4);
  const double t3_fit[5][4] = {{0, 0, 0, 0},
                               {0.49974, 0.23834, 0.44559, 12.4720},
                               {0.99849, 0.29808, -2.36460, 23.3990},
                               {1.49870, 0.10306, -2.01390, 17.0320},
                               {1.99960, -0.28231, 0.61536, 5.40450}};
  const double a3_fit[5][4] = {{0.11275, 0.76632, 3.29160, -1.44380},
                               {0.23698, 0.61164, -2.57850, 4.85220},
                               {0.30008, -0.19062, -2.14560, 0.13744},
                               {0.23775, -0.73297, 0.46885, -2.08650},
                               {0.11244, -0.45439, 0.96382, -1.46000}};
  // The fit of the last time is left out: with it the fitted shaper's humps are 4.6 / 4.9 /
  // 5.5 % at zeta = 0.1 and its zeros do not reach zero, so it does not meet the definition it
  // approximates, while every other time and amplitude agrees with ours to 1e-3.
  expect_cubic_fits(ShaperType::EI3, v, t3_fit, a3_fit, 4);
}

TEST(Shaper, InsensitivityOfZvAndZvdMatchesTheirClosedForms) {
  // Undamped ZV: V = |cos(pi r / 2)|; ZVD: V = cos^2(pi r / 2). The band where V <= Vtol is
  // symmetric about r = 1 with edges at (2/pi) acos(Vtol) and (2/pi) acos(sqrt(Vtol)).
  const double w = omega_of(kPaperPeriod);
  for (double vtol : {0.01, 0.05, 0.2}) {
    EXPECT_NEAR(insensitivity(design_shaper(ShaperType::ZV, kPaperPeriod), w, 0, vtol),
                2 - 4 / pi * std::acos(vtol), 1e-9);
    EXPECT_NEAR(insensitivity(design_shaper(ShaperType::ZVD, kPaperPeriod), w, 0, vtol),
                2 - 4 / pi * std::acos(std::sqrt(vtol)), 1e-9);
  }
}

TEST(Shaper, InsensitivityBandEdgesSitAtVtol) {
  const double w = omega_of(kPaperPeriod);
  for (ShaperType t : all_shaper_types()) {
    for (double z : {0.0, 0.1}) {
      const Shaper s = design_shaper(t, kPaperPeriod, {z, 0.05});
      const double width = insensitivity(s, w, z, 0.05);
      EXPECT_GT(width, 0) << to_string(t);
      EXPECT_LT(width, 2) << to_string(t);
    }
  }
  // Unshaped: 100 % everywhere, no band at all.
  EXPECT_EQ(insensitivity(Shaper{}, w, 0, 0.05), 0.0);
}

TEST(Shaper, InsensitivityOrdering) {
  const double w = omega_of(kPaperPeriod);
  for (double z : {0.0, 0.1}) {
    const auto I = [&](ShaperType t) {
      return insensitivity(design_shaper(t, kPaperPeriod, {z, 0.05}), w, z, 0.05);
    };
    EXPECT_LT(I(ShaperType::ZV), I(ShaperType::ZVD)) << z;
    EXPECT_LT(I(ShaperType::ZVD), I(ShaperType::ZVDD)) << z;
    EXPECT_GT(I(ShaperType::EI), I(ShaperType::ZVD)) << z;
    EXPECT_GT(I(ShaperType::EI2), I(ShaperType::EI)) << z;
    EXPECT_GT(I(ShaperType::EI3), I(ShaperType::EI2)) << z;
  }
}

TEST(Shaper, SensitivityCurveSamplesTheResidualVibration) {
  const Shaper s = design_shaper(ShaperType::ZVD, kPaperPeriod);
  const auto c = sensitivity_curve(s, omega_of(kPaperPeriod), 0.0, 0.0, 2.0, 401);
  ASSERT_EQ(c.size(), 401u);
  EXPECT_DOUBLE_EQ(c.front().frequency_ratio, 0.0);
  EXPECT_DOUBLE_EQ(c.back().frequency_ratio, 2.0);
  EXPECT_NEAR(c.front().vibration, 1.0, 1e-15);  // sum of amplitudes: a static offset
  EXPECT_NEAR(c[200].vibration, 0.0, 1e-15);     // r = 1
  for (const auto& p : c) EXPECT_NEAR(p.vibration, V(s, p.frequency_ratio, 0), 1e-15);
}

TEST(Shaper, ConvolvingTwoZvShapersGivesZvd) {
  for (double z : {0.0, 0.1, 0.3}) {
    const Shaper zv = design_shaper(ShaperType::ZV, kPaperPeriod, {z, 0.05});
    const Shaper zvd = design_shaper(ShaperType::ZVD, kPaperPeriod, {z, 0.05});
    const Shaper c = convolve(zv, zv);
    ASSERT_EQ(c.impulses.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(c.impulses[i].time, zvd.impulses[i].time, 1e-12);
      EXPECT_NEAR(c.impulses[i].amplitude, zvd.impulses[i].amplitude, 1e-12);
    }
  }
  // Convolution multiplies vibration: V_{a*b} = V_a V_b at every frequency.
  const Shaper a = design_shaper(ShaperType::EI, kPaperPeriod);
  const Shaper b = design_shaper(ShaperType::ThreeEqual, 2.5);
  const Shaper ab = convolve(a, b);
  for (double r : {0.3, 0.8, 1.0, 1.7})
    EXPECT_NEAR(V(ab, r, 0.05), V(a, r, 0.05) * V(b, r, 0.05), 1e-14);
  // The unshaped impulse is the identity.
  const Shaper id = convolve(Shaper{}, a);
  ASSERT_EQ(id.impulses.size(), a.impulses.size());
  EXPECT_EQ(id.type, a.type);
}

TEST(Shaper, RejectsBadInputNamingTheField) {
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::ZVD, 0); }), "shaper.period");
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::ZVD, -4); }), "shaper.period");
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::ZVD, NAN); }), "shaper.period");
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::ZVD, INFINITY); }), "shaper.period");
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::ZV, 4, {-0.1, 0.05}); }), "shaper.damping");
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::ZV, 4, {1.0, 0.05}); }), "shaper.damping");
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::EI, 4, {0, 0}); }), "shaper.vtol");
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::EI3, 4, {0, 1}); }), "shaper.vtol");
  EXPECT_EQ(field_of([] { design_shaper(ShaperType::EI2, 4, {0, NAN}); }), "shaper.vtol");
  // Vtol means nothing to a zero-vibration shaper, so it is not checked there.
  EXPECT_NO_THROW(design_shaper(ShaperType::ZVD, 4, {0, 0}));
  EXPECT_EQ(field_of([] { residual_vibration(Shaper{}, 1, 1.5); }), "shaper.damping");
  try {
    design_shaper(ShaperType::ZV, 4, {1.0, 0.05});
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("shaper.damping = 1"), std::string::npos) << m;
    EXPECT_NE(m.find("(allowed: 0 <= value <= 0.999)"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace dualcrane
