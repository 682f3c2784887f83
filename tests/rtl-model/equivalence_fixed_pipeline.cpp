// Each rtl-model architecture (pipelined, word-serial) equals fixed/'s heading_pipeline sample for
// sample (every intermediate, ==) on MAGFX_EQUIV_SAMPLES (default 10^6) random samples per shipped
// spec and variant: one parameterised test over (architecture x spec).
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <tuple>

#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"
#include "rtl_test_support.hpp"
#include "support/seed.hpp"
#include "support/test_name.hpp"

namespace {

using magfx::fixed::pipeline_spec;

/// One architecture under test: its model's equivalence driver and its own default seed.
struct architecture {
  const char* name;
  std::uint64_t seed;
  std::uint64_t (*run)(const pipeline_spec&, std::uint64_t count, std::uint64_t seed,
                       std::uint64_t* cycles);
};

void PrintTo(const architecture& a, std::ostream* os) {
  *os << a.name;
}

const architecture architectures[] = {
    {"pipelined", 0x5eed0001, &rtl_test::run_equivalence<magfx::rtl_model::pipelined_model>},
    {"serial", 0x5eed0002, &rtl_test::run_equivalence<magfx::rtl_model::serial_model>},
};

class Equivalence : public ::testing::TestWithParam<std::tuple<architecture, std::string>> {};

TEST_P(Equivalence, outputs_equal_fixed_pipeline_sample_for_sample) {
  const auto& [arch, spec_name] = GetParam();
  const auto s = rtl_test::spec(spec_name);
  const std::uint64_t n = rtl_test::equivalence_samples();
  std::uint64_t cycles = 0;
  EXPECT_EQ(arch.run(s, n, magfx::test_support::test_seed(arch.seed), &cycles), 0U);
  std::printf("%s %s: %llu samples in %llu clocks\n", arch.name, s.name.c_str(),
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(cycles));
}

INSTANTIATE_TEST_SUITE_P(ArchitecturesAndSpecs, Equivalence,
                         ::testing::Combine(::testing::ValuesIn(architectures),
                                            ::testing::Values("default-16", "low-power-12",
                                                              "precise-24", "dual-16", "accel-16",
                                                              "accel-rot-12")),
                         [](const auto& p) {
                           return magfx::test_support::gtest_name(
                               std::string(std::get<0>(p.param).name) + "_" + std::get<1>(p.param));
                         });

}  // namespace
