// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Throwing helpers for the core's range checks, in the one sentence shape of
// dualcrane/messages.hpp: "<field> = <value>[ unit] is out of range (allowed: <allowed>)". The
// InputError carries value, unit and allowed apart too (InputError::allowed()).

#include <string>
#include <string_view>

#include "dualcrane/messages.hpp"

namespace dualcrane::range_messages {

using dualcrane::number_text;

[[noreturn]] void fail(const std::string& field, double value, const std::string& allowed,
                       const std::string& unit = "");

// Each throws InputError(field, "<field> = <value> is out of range (allowed: <allowed>)").
// The field is a view, made a string only for the error: a value in range costs no allocation
// (simulate() checks its options per run, and a sweep runs thousands).
void require_finite(std::string_view field, double value, const std::string& allowed);
void require_positive(std::string_view field, double value, const std::string& unit = "");
void require_nonzero(std::string_view field, double value, const std::string& unit = "");
void require_in(std::string_view field, double value, double lo, bool lo_inclusive, double hi,
                bool hi_inclusive, const std::string& unit = "");

}  // namespace dualcrane::range_messages
