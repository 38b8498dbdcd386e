// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace dualcrane::detail {

// A batch of independent evaluations in structure-of-arrays form: enough independent work to
// hide the latency of square roots and divisions behind each other. Eight lanes measured fastest
// (fewer leave latency exposed, more spill the working set out of registers and L1 lines).
inline constexpr int kLanes = 8;
using Lanes = Eigen::Array<double, kLanes, 1>;

inline bool all_of(bool b) {
  return b;
}
template <class Derived>
bool all_of(const Eigen::ArrayBase<Derived>& b) {
  return b.all();
}

// sin and cos of ref + d from those of ref by the angle-sum identities, with the Taylor series
// of sin d and cos d truncated where the next term is below half an ulp for |d| <= 0.5.
template <class T>
void rotate_sincos(const T& d, const T& ref_s, const T& ref_c, T& s, T& c) {
  const T z = d * d;
  const T sin_d =
      d * (1 + z * (-1.0 / 6 +
                    z * (1.0 / 120 +
                         z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
                                                                     z * (1.0 / 6227020800.0)))))));
  const T cos_d =
      1 + z * (-1.0 / 2 +
               z * (1.0 / 24 +
                    z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 +
                                                              z * (1.0 / 479001600 +
                                                                   z * (-1.0 / 87178291200.0)))))));
  s = ref_s * cos_d + ref_c * sin_d;
  c = ref_c * cos_d - ref_s * sin_d;
}

// sin and cos of x from those of a nearby ref (see rotate_sincos). Vectorises where a library
// sincos per lane would not; lanes farther from their reference fall back to the library.
inline void sincos_near(const Lanes& x, const Lanes& ref, const Lanes& ref_s, const Lanes& ref_c,
                        Lanes& s, Lanes& c) {
  const Lanes d = x - ref;
  rotate_sincos<Lanes>(d, ref_s, ref_c, s, c);
  if (!(d.abs() <= 0.5).all()) {
    for (int i = 0; i < kLanes; ++i) {
      if (!(std::abs(d[i]) <= 0.5)) {
        s[i] = std::sin(x[i]);
        c[i] = std::cos(x[i]);
      }
    }
  }
}

// The same for one angle: an integrator stage, near its step's start.
inline void sincos_near(double x, double ref, double ref_s, double ref_c, double& s, double& c) {
  const double d = x - ref;
  if (std::abs(d) <= 0.5) {
    rotate_sincos(d, ref_s, ref_c, s, c);
  } else {
    s = std::sin(x);
    c = std::cos(x);
  }
}

}  // namespace dualcrane::detail
