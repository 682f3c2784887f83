// Unit tests of tests/support/seed.hpp: the one MAGFX_SEED parser (decimal or 0x hex, junk
// rejected) and the environment override.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "support/seed.hpp"

namespace {

using magfx::test_support::parse_seed;
using magfx::test_support::test_seed;

TEST(Seed, parses_decimal_and_hex) {
  EXPECT_EQ(parse_seed("0"), 0U);
  EXPECT_EQ(parse_seed("42"), 42U);
  EXPECT_EQ(parse_seed("010"), 10U);  // decimal, not octal
  EXPECT_EQ(parse_seed("0x10"), 16U);
  EXPECT_EQ(parse_seed("0X5eed0001"), 0x5eed0001U);
  EXPECT_EQ(parse_seed("0xFFFFFFFFFFFFFFFF"), 0xFFFFFFFFFFFFFFFFU);
  EXPECT_EQ(parse_seed("18446744073709551615"), 18446744073709551615U);
}

TEST(Seed, rejects_junk_and_overflow) {
  for (const char* junk : {"", "12x", "-1", "+1", " 1", "1 ", "0x", "0x1g", "abc", "1e3",
                           "18446744073709551616", "0x10000000000000000"})
    EXPECT_THROW(parse_seed(junk), std::invalid_argument) << "'" << junk << "'";
}

TEST(Seed, environment_overrides_the_fallback) {
  const char* old = std::getenv("MAGFX_SEED");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("MAGFX_SEED", "0x10", 1);
  EXPECT_EQ(test_seed(1), 16U);
  ::setenv("MAGFX_SEED", "12x", 1);
  EXPECT_THROW(test_seed(1), std::invalid_argument);
  ::setenv("MAGFX_SEED", "", 1);
  EXPECT_EQ(test_seed(1, "empty means unset"), 1U);
  ::unsetenv("MAGFX_SEED");
  EXPECT_EQ(test_seed(7), 7U);
  if (old != nullptr) ::setenv("MAGFX_SEED", saved.c_str(), 1);
}

}  // namespace
