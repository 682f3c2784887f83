// The seed of a randomised test, read one way by every test: MAGFX_SEED from the environment
// (decimal, or hexadecimal after 0x), else the test's own fallback; printed with the test's name
// so that a failure can be replayed with MAGFX_SEED=<seed>.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace magfx::test_support {

/// Parses a seed: decimal digits, or 0x / 0X followed by hexadecimal digits, with a value that
/// fits in 64 bits. Nothing else is accepted (no sign, no blanks, no suffix); throws
/// std::invalid_argument naming the text otherwise.
inline std::uint64_t parse_seed(std::string_view text) {
  const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  const std::string_view digits = hex ? text.substr(2) : text;
  const std::uint64_t base = hex ? 16 : 10;
  const auto bad = [&] {
    return std::invalid_argument("MAGFX_SEED='" + std::string(text) +
                                 "' is not a seed: use decimal digits or 0x and hex digits, "
                                 "at most 2^64 - 1");
  };
  if (digits.empty()) throw bad();
  std::uint64_t value = 0;
  for (const char c : digits) {
    std::uint64_t d = base;
    if (c >= '0' && c <= '9') d = static_cast<std::uint64_t>(c - '0');
    if (hex && c >= 'a' && c <= 'f') d = static_cast<std::uint64_t>(c - 'a') + 10;
    if (hex && c >= 'A' && c <= 'F') d = static_cast<std::uint64_t>(c - 'A') + 10;
    if (d >= base || value > (std::numeric_limits<std::uint64_t>::max() - d) / base) throw bad();
    value = value * base + d;
  }
  return value;
}

/// The seed for a randomised test: MAGFX_SEED if set and not empty, else `fallback`. Prints it
/// with the running test's name and `what` (to tell several seeds of one test apart).
inline std::uint64_t test_seed(std::uint64_t fallback, std::string_view what = {}) {
  const char* env = std::getenv("MAGFX_SEED");
  const std::uint64_t seed = env != nullptr && *env != '\0' ? parse_seed(env) : fallback;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info != nullptr
                               ? std::string(info->test_suite_name()) + "." + info->name()
                               : std::string("(no test)");
  std::printf("[seed] %s%s%.*s: %llu (replay with MAGFX_SEED=%llu)\n", test.c_str(),
              what.empty() ? "" : " ", static_cast<int>(what.size()), what.data(),
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed));
  return seed;
}

}  // namespace magfx::test_support
