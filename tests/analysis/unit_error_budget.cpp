// The analytic error budget, the mergeable statistics, the cost model and the spec search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/error_budget.hpp"
#include "magfx/analysis/error_stats.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/spec_search.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/simulator.hpp"
#include "support/seed.hpp"

namespace {

using namespace magfx;
using namespace magfx::analysis;

std::vector<double> random_errors(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i)
    v.push_back(std::ldexp(ref::uniform01(rng), static_cast<int>(rng() % 20) - 10));
  return v;
}

TEST(ErrorStats, merge_is_exact_in_any_order) {
  const std::uint64_t seed = magfx::test_support::test_seed(11);
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  const auto v = random_errors(seed, 5000);
  error_stats all, a, b, c;
  for (double e : v) all.add(e);
  for (std::size_t i = 0; i < v.size(); ++i) (i % 3 == 0 ? a : i % 3 == 1 ? b : c).add(v[i]);
  error_stats x = c, y = a;
  x.merge(a);
  x.merge(b);
  y.merge(c);
  y.merge(b);
  EXPECT_TRUE(x == all);
  EXPECT_TRUE(y == all);
}

TEST(ErrorStats, quantile_is_within_one_bin_above_the_exact_quantile) {
  const std::uint64_t seed = magfx::test_support::test_seed(12);
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  auto v = random_errors(seed, 20000);
  error_stats s;
  for (double e : v) s.add(e);
  std::sort(v.begin(), v.end());
  for (double q : {0.5, 0.9, 0.999}) {
    const double exact =
        v[static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1];
    EXPECT_GE(s.quantile(q), exact) << q;
    EXPECT_LE(s.quantile(q), exact * std::exp2(1.0 / error_stats::bins_per_octave) * (1 + 1e-12))
        << q;
  }
  EXPECT_EQ(s.quantile(1.0), v.back());
  double sq = 0;
  for (double e : v) sq += e * e;
  EXPECT_NEAR(s.rms(), std::sqrt(sq / static_cast<double>(v.size())), 1e-9);
}

TEST(ErrorBudget, enumerated_sincos_error_is_within_the_cordic_bound) {
  const auto spec = load_spec("default-16");
  const fixed::cordic_rotate_config& tilt = fixed::elaborated_spec(spec).tilt_sincos;
  const double exhaustive = sincos_max_error(tilt);
  const fixed::cordic_rotate u(tilt);
  const double analytic =
      u.error_bound_lsb(std::ldexp(1.0, spec.trig.frac)) * std::ldexp(1.0, -spec.trig.frac);
  EXPECT_LE(exhaustive, analytic);
  EXPECT_GE(exhaustive, 0.5 * std::ldexp(1.0, -spec.trig.frac) * 0.9)
      << "the final rounding is reached";
}

TEST(ErrorBudget, bound_grows_as_the_horizontal_field_weakens) {
  for (const std::string& name : shipped_spec_names()) {
    const auto spec = load_spec(name);
    budget_conditions c = conditions_for(default_envelope(spec));
    const double strong = analyse(spec, c).datapath.heading_lsb;
    c.h_min_counts /= 4;
    const double weak = analyse(spec, c).datapath.heading_lsb;
    EXPECT_GT(weak, strong) << name;
  }
}

TEST(ErrorBudget, more_fraction_bits_tighten_the_bound) {
  const auto spec = load_spec("default-16");
  const budget_conditions c = conditions_for(default_envelope(spec));
  auto coarse = spec;
  coarse.level.frac -= 4;
  coarse.level.width -= 4;
  coarse.calibrated.frac -= 4;
  coarse.calibrated.width -= 4;
  EXPECT_GT(analyse(coarse, c).datapath.heading_lsb, analyse(spec, c).datapath.heading_lsb);
}

TEST(ErrorBudget, scopes_are_nested_datapath_implementation_end_to_end) {
  for (const std::string& name : shipped_spec_names()) {
    const auto spec = load_spec(name);
    const error_budget b = analyse(spec, conditions_for(default_envelope(spec)));
    EXPECT_LT(b.datapath.heading_lsb, b.implementation.heading_lsb) << name;
    EXPECT_LT(b.implementation.heading_lsb, b.end_to_end.heading_lsb) << name;
    EXPECT_FALSE(b.terms.empty());
    for (const budget_term& t : b.terms) EXPECT_GE(t.value, 0.0) << name << " " << t.name;
  }
}

TEST(ErrorBudget, default16_bound_is_within_two_lsb_over_the_envelope) {
  const auto spec = load_spec("default-16");
  const envelope env = default_envelope(spec);
  EXPECT_NEAR(env.h_min(), 300 * std::cos(75 * std::numbers::pi / 180), 1e-9);
  EXPECT_LE(analyse(spec, conditions_for(env)).datapath.heading_lsb, 2.0);
}

TEST(SpecSearch, cost_grows_with_word_length) {
  const auto a = cost_of(spec_from_knobs({}, 16, 16, "a"));
  spec_knobs k;
  k.trig_frac += 4;
  k.field_frac += 2;
  const auto b = cost_of(spec_from_knobs(k, 16, 16, "b"));
  EXPECT_GT(b.area, a.area);
  EXPECT_GT(b.bits, a.bits);
}

TEST(SpecSearch, target_of_a_hundredth_degree_is_met_when_rerun_through_the_cross_check) {
  search_options o;
  o.target_deg = 0.01;
  fixed::pipeline_spec probe;
  o.env = default_envelope(probe);
  const search_result r = search_spec(o);
  ASSERT_TRUE(r.found);
  EXPECT_LE(r.best.bound_deg, 0.01);
  EXPECT_NO_THROW(r.best.spec.validate());
  // A tighter target costs more.
  o.target_deg = 0.002;
  const search_result tight = search_spec(o);
  ASSERT_TRUE(tight.found);
  EXPECT_GT(tight.best.cost.area, r.best.cost.area);
  // Confirmation: the measured implementation error of the chosen spec meets the target.
  cross_check_options c;
  c.samples = 20000;
  c.seed = magfx::test_support::test_seed(5);
  std::printf("confirmation seed %llu\n", static_cast<unsigned long long>(c.seed));
  const cross_check_result m = run_cross_check(r.best.spec, o.env, c);
  const double lsb_deg = 360.0 / std::ldexp(1.0, r.best.spec.heading_bits);
  EXPECT_LE(m.implementation.heading.max * lsb_deg, 0.01);
  EXPECT_EQ(m.bound_violations, 0U);
}

TEST(SpecSearch, pareto_front_trades_cost_for_error_monotonically) {
  search_options o;
  fixed::pipeline_spec probe;
  o.env = default_envelope(probe);
  const auto front = pareto_front(o);
  ASSERT_GE(front.size(), 3U);
  for (std::size_t i = 1; i < front.size(); ++i) {
    EXPECT_GT(front[i].cost.area, front[i - 1].cost.area);
    EXPECT_LT(front[i].bound_deg, front[i - 1].bound_deg);
  }
}

}  // namespace
