// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "dualcrane/params.hpp"

// A property that does not hold aborts, so libFuzzer keeps the input as a crash and prints the
// sanitizer's stack; a return would let the run carry on as if all were well.
#define FUZZ_CHECK(cond, what)                                                            \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "property violated at %s:%d: %s\n", __FILE__, __LINE__, what); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)

// Room for the longest sentence (ten clipped unknown keys, a clipped value, a JSON position).
constexpr std::size_t kMaxMessageBytes = 2048;

// How a parser refuses bad input: an InputError whose message says something and stays short
// whatever the input's size.
inline void check_refusal(const dualcrane::InputError& e) {
  const std::string what = e.what();
  FUZZ_CHECK(!what.empty(), "InputError without a message");
  FUZZ_CHECK(what.size() <= kMaxMessageBytes, "InputError message not bounded");
}

// What the input parses to (parse(text, source)), or none when the parser refuses it the way it
// should (check_refusal).
template <class Parse>
auto parsed_or_refused(const std::uint8_t* data, std::size_t size, Parse parse)
    -> std::optional<decltype(parse(std::string(), ""))> {
  try {
    return parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const dualcrane::InputError& e) {
    check_refusal(e);
    return std::nullopt;
  }
}

// `once`, the text a parsed value is written out as, parses back (parse(text, source)) to a value
// written out (write) as the same text; `refused` and `changed` say which property failed.
template <class Parse, class Write>
void check_round_trip(const std::string& once, Parse parse, Write write, const char* refused,
                      const char* changed) {
  std::string twice;
  try {
    twice = write(parse(once, "round trip"));
  } catch (const dualcrane::InputError& e) {
    std::fprintf(stderr, "%s\n%s\n", once.c_str(), e.what());
    FUZZ_CHECK(false, refused);
  }
  FUZZ_CHECK(twice == once, changed);
}
