// SPDX-License-Identifier: GPL-3.0-or-later
#include "input_messages.hpp"

#include <cmath>

#include "dualcrane/params.hpp"

namespace dualcrane::drivers::detail {

void fail_range(const std::string& field, double value, const std::string& allowed,
                const std::string& unit) {
  throw InputError(field, out_of_range_text(field, value, unit, allowed), value, unit, allowed);
}

void require_in(const std::string& field, double value, double lo, bool lo_inclusive, double hi,
                bool hi_inclusive, const std::string& unit) {
  const bool ok_lo = lo_inclusive ? value >= lo : value > lo;
  const bool ok_hi = hi_inclusive ? value <= hi : value < hi;
  if (std::isfinite(value) && ok_lo && ok_hi) return;
  fail_range(field, value, bounds_text(lo, lo_inclusive, hi, hi_inclusive, unit), unit);
}

void fail_text(const std::string& field, const std::string& value, const std::string& allowed) {
  throw InputError(field, not_allowed_text(field, value, "is not allowed", allowed));
}

}  // namespace dualcrane::drivers::detail
