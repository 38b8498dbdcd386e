// SPDX-License-Identifier: GPL-3.0-or-later
#include "range_messages.hpp"

#include <cmath>

#include "dualcrane/params.hpp"

namespace dualcrane::range_messages {

void fail(const std::string& field, double value, const std::string& allowed,
          const std::string& unit) {
  throw InputError(field, out_of_range_text(field, value, unit, allowed), value, unit, allowed);
}

void require_finite(std::string_view field, double value, const std::string& allowed) {
  if (!std::isfinite(value)) fail(std::string(field), value, allowed);
}

void require_positive(std::string_view field, double value, const std::string& unit) {
  if (!std::isfinite(value) || !(value > 0))
    fail(std::string(field), value, "> " + number_text(0, unit), unit);
}

void require_nonzero(std::string_view field, double value, const std::string& unit) {
  if (!std::isfinite(value) || value == 0) fail(std::string(field), value, "non-zero", unit);
}

void require_in(std::string_view field, double value, double lo, bool lo_inclusive, double hi,
                bool hi_inclusive, const std::string& unit) {
  const bool ok_lo = lo_inclusive ? value >= lo : value > lo;
  const bool ok_hi = hi_inclusive ? value <= hi : value < hi;
  if (std::isfinite(value) && ok_lo && ok_hi) return;
  fail(std::string(field), value, bounds_text(lo, lo_inclusive, hi, hi_inclusive, unit), unit);
}

}  // namespace dualcrane::range_messages
