// The word-serial rtl-model equals fixed/'s heading_pipeline sample for sample (every intermediate,
// ==) on MAGFX_EQUIV_SAMPLES (default 10^6) random samples per shipped spec and variant.
#include "magfx/rtl_model/serial.hpp"
#include "rtl_test_support.hpp"
#include "support/seed.hpp"

namespace {

class SerialEquivalence : public ::testing::TestWithParam<std::string> {};

TEST_P(SerialEquivalence, outputs_equal_fixed_pipeline_sample_for_sample) {
  const auto s = rtl_test::spec(GetParam());
  const std::uint64_t n = rtl_test::equivalence_samples();
  std::uint64_t cycles = 0;
  EXPECT_EQ(rtl_test::run_equivalence<magfx::rtl_model::serial_model>(
                s, n, magfx::test::test_seed(0x5eed0002), &cycles),
            0U);
  std::printf("%s: %llu samples in %llu clocks\n", s.name.c_str(),
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(cycles));
}

INSTANTIATE_TEST_SUITE_P(Specs, SerialEquivalence,
                         ::testing::Values("default-16", "low-power-12", "precise-24", "dual-16",
                                           "accel-16", "accel-rot-12"),
                         [](const auto& p) {
                           std::string n = p.param;
                           for (auto& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
