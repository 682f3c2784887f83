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
#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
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

// Directed attack on the accelerometer attitude bounds (accel-16, docs/error-budget.md): integer
// accelerometer words at the weakest |a| and the largest roll the conditions allow, every octant
// of (a_x, -a_z), and magnitudes on the pitch unit's rounding ties, checked unit by unit against
// budget_model::attitude_bounds(). Each bound must hold; the magnitude's must be approached (the
// output rounding alone reaches 1/2 count).
TEST(ErrorBudget, accel16_attitude_bounds_hold_on_directed_worst_cases) {
  const auto spec = load_spec("accel-16");
  const budget_conditions c = conditions_for(default_envelope(spec));
  const budget_model model(spec, c);
  const attitude_cordic_bounds& b = model.attitude_bounds();
  ASSERT_GT(b.magnitude_counts, 0.5);
  const fixed::elaborated_spec e(spec);
  const fixed::cordic_atan2 pitch_unit(*e.attitude_pitch), roll_unit(*e.attitude_roll);
  const double pi = std::numbers::pi;
  const double a_min = c.min_accel_g * std::ldexp(1.0, spec.accel_bits - 2) - std::sqrt(3.0) / 2.0;
  const double max_roll = c.max_roll_deg * pi / 180.0;
  const double turn = std::ldexp(1.0, spec.attitude_bits);
  auto angle_error = [&](std::uint64_t a, double exact) {
    return std::abs(std::remainder(static_cast<double>(a) / turn * 2.0 * pi - exact, 2.0 * pi));
  };
  double worst_pitch = 0, worst_mag = 0, worst_roll = 0;
  std::size_t checked = 0;
  auto check = [&](std::int64_t ax, std::int64_t ay, std::int64_t az) {
    const double r = std::hypot(static_cast<double>(ax), static_cast<double>(az));
    const double roll = std::atan2(-static_cast<double>(ay), r);
    if (std::hypot(r, static_cast<double>(ay)) < a_min || std::abs(roll) > max_roll) return;
    const fixed::cordic_atan2_result p = pitch_unit(ax, -az);
    const double ep =
        angle_error(p.angle, std::atan2(static_cast<double>(ax), -static_cast<double>(az)));
    const double em = std::abs(static_cast<double>(p.magnitude) - r);
    const double er = angle_error(roll_unit(-ay, p.magnitude).angle, roll);
    EXPECT_LE(ep, b.pitch_rad) << ax << " " << ay << " " << az;
    EXPECT_LE(em, b.magnitude_counts) << ax << " " << ay << " " << az;
    EXPECT_LE(er, b.roll_rad) << ax << " " << ay << " " << az;
    worst_pitch = std::max(worst_pitch, ep);
    worst_mag = std::max(worst_mag, em);
    worst_roll = std::max(worst_roll, er);
    ++checked;
  };
  // The weakest |a| at rolls up to the largest, pitch around the circle (all octants).
  for (const double mag : {a_min + 1.0, a_min + 2.0, a_min + 40.0}) {
    for (const double roll_deg : {c.max_roll_deg - 0.01, c.max_roll_deg - 1.0, 30.0, 0.0}) {
      for (int k = 0; k < 2048; ++k) {
        const double th = 2.0 * pi * (k + 0.37) / 2048.0, ro = roll_deg * pi / 180.0;
        const double rr = mag * std::cos(ro);
        for (const double sgn : {1.0, -1.0})
          check(std::llround(rr * std::sin(th)), std::llround(-sgn * mag * std::sin(ro)),
                std::llround(-rr * std::cos(th)));
      }
    }
  }
  // Magnitudes within 1/64 count of a rounding tie k + 1/2, at the largest allowed roll.
  for (std::int64_t ax = 0; ax < 16000; ax += 37) {
    for (double rt = a_min * std::cos(max_roll) + 1.5; rt < 16000.0; rt += 997.0) {
      const double tie = std::floor(rt) + 0.5;
      if (tie <= static_cast<double>(ax)) continue;
      const auto az = std::llround(std::sqrt(tie * tie - static_cast<double>(ax * ax)));
      const double r = std::hypot(static_cast<double>(ax), static_cast<double>(az));
      if (std::abs(r - std::floor(r) - 0.5) > 1.0 / 64) continue;
      const auto ay = static_cast<std::int64_t>(std::floor(r * std::tan(max_roll)));
      for (const std::int64_t y : {ay, -ay, ay / 2}) check(ax, y, az);
    }
  }
  std::printf(
      "%zu words: pitch %.3g of %.3g rad, magnitude %.3g of %.3g counts, roll %.3g of %.3g rad\n",
      checked, worst_pitch, b.pitch_rad, worst_mag, b.magnitude_counts, worst_roll, b.roll_rad);
  EXPECT_GT(checked, 20000U);
  EXPECT_GT(worst_mag, 0.45);  // the attack reaches the output rounding's half count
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
