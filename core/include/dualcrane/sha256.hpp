// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>

// SHA-256 (FIPS 180-4) of a file's bytes, so the commissioning record names the config and the
// drives file it was made with in builds without Qt too (the lift plan's identity hashes with
// Qt; both give the same lower-case hex digits).
namespace dualcrane {

std::string sha256_hex(std::string_view bytes);

}  // namespace dualcrane
