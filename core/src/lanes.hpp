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
// of sin d and cos d truncated where the next term is below half an ulp for |d| <= 0.5. The
// polynomials in z = d^2 are evaluated by Estrin's scheme (pairs of terms, combined with z^2 and
// z^4) rather than Horner's: an integrator stage waits for this result, and the pairs do not
// wait for each other.
template <class T>
void rotate_sincos(const T& d, const T& ref_s, const T& ref_c, T& s, T& c) {
  const T z = d * d;
  const T z2 = z * z;
  const T z4 = z2 * z2;
  // sin d / d = sum_{i<=6} (-z)^i / (2i+1)!
  const T s01 = 1 + z * (-1.0 / 6);
  const T s23 = 1.0 / 120 + z * (-1.0 / 5040);
  const T s45 = 1.0 / 362880 + z * (-1.0 / 39916800);
  const T s6 = z2 * (1.0 / 6227020800.0);
  const T sin_d = d * ((s01 + z2 * s23) + z4 * (s45 + s6));
  // cos d = sum_{i<=7} (-z)^i / (2i)!
  const T c01 = 1 + z * (-1.0 / 2);
  const T c23 = 1.0 / 24 + z * (-1.0 / 720);
  const T c45 = 1.0 / 40320 + z * (-1.0 / 3628800);
  const T c67 = 1.0 / 479001600 + z * (-1.0 / 87178291200.0);
  const T cos_d = (c01 + z2 * c23) + z4 * (c45 + z2 * c67);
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
