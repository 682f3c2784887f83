// Unit tests of the eq. 4 deviation model, its fit from a swing (with standard errors, the
// residual-deviation table and the refusal of degenerate swings), and declination.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/ref/deviation.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/heading_pipeline.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/tilt.hpp"
#include "support/seed.hpp"

using namespace magfx::ref;

namespace {
std::uint64_t seed() {
  return magfx::test_support::test_seed(31337);
}

const deviation_model truth{1.5, -2.0, 3.0, 0.8, -1.2};

// The compass heading CK a compass with deviation `m` shows on magnetic heading MK: solves
// CK + Delta(CK) = MK by fixed-point iteration (|dDelta/dCK| < 1 for these coefficients).
double compass_for(const deviation_model& m, double mk) {
  double ck = mk;
  for (int i = 0; i < 200; ++i) ck = wrap_deg(mk - m.delta(ck));
  return ck;
}

std::vector<swing_point> swing(const deviation_model& m, int per_heading = 1) {
  std::vector<swing_point> out;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < per_heading; ++j) out.push_back({compass_for(m, 45.0 * k), 45.0 * k});
  return out;
}

// A swing over the given known headings, `per_heading` readings each, with Gaussian noise of
// `sigma` degrees on every compass reading.
std::vector<swing_point> noisy_swing(const deviation_model& m, const std::vector<double>& headings,
                                     int per_heading, double sigma, std::mt19937_64& rng) {
  std::vector<swing_point> out;
  for (double mk : headings)
    for (int j = 0; j < per_heading; ++j)
      out.push_back({wrap_deg(compass_for(m, mk) + sigma * gaussian(rng)), mk});
  return out;
}

std::vector<swing_point> swing_at(const std::vector<double>& headings) {
  std::vector<swing_point> out;
  for (double mk : headings) out.push_back({compass_for(truth, mk), mk});
  return out;
}

std::string refusal(const std::vector<swing_point>& pts) {
  try {
    fit_deviation(pts);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

std::array<double, 5> coefficients(const deviation_model& m) {
  return {m.A, m.B, m.C, m.D, m.E};
}

std::array<double, 5> coefficients(const deviation_standard_errors& e) {
  return {e.A, e.B, e.C, e.D, e.E};
}
}  // namespace

TEST(Deviation, fit_recovers_coefficients_exactly_without_noise) {
  const deviation_fit f = fit_deviation(swing(truth));
  EXPECT_NEAR(f.model.A, truth.A, 1e-9);
  EXPECT_NEAR(f.model.B, truth.B, 1e-9);
  EXPECT_NEAR(f.model.C, truth.C, 1e-9);
  EXPECT_NEAR(f.model.D, truth.D, 1e-9);
  EXPECT_NEAR(f.model.E, truth.E, 1e-9);
  EXPECT_LT(f.rms_residual_deg, 1e-9);
  EXPECT_LT(f.condition, 2.0);  // 8 equal steps: H^T H = diag(8, 4, 4, 4, 4)
}

// Noise sigma on each compass reading; with 8 headings x n repeats, H^T H = n diag(8, 4, 4, 4, 4),
// so sd(A) = sigma / sqrt(8n) and sd(B..E) = sigma / sqrt(4n). Tolerance: 5 standard deviations.
TEST(Deviation, fit_is_within_noise_derived_tolerance) {
  const auto s = seed();
  std::mt19937_64 rng(s);
  const double sigma = 0.3;
  const int n = 10;
  std::vector<swing_point> pts = swing(truth, n);
  for (swing_point& p : pts) p.compass_deg = wrap_deg(p.compass_deg + sigma * gaussian(rng));
  const deviation_fit f = fit_deviation(pts);
  const double sd_a = sigma / std::sqrt(8.0 * n), sd_b = sigma / std::sqrt(4.0 * n);
  EXPECT_NEAR(f.model.A, truth.A, 5 * sd_a);
  EXPECT_NEAR(f.model.B, truth.B, 5 * sd_b);
  EXPECT_NEAR(f.model.C, truth.C, 5 * sd_b);
  EXPECT_NEAR(f.model.D, truth.D, 5 * sd_b);
  EXPECT_NEAR(f.model.E, truth.E, 5 * sd_b);
  EXPECT_NEAR(f.rms_residual_deg, sigma, 0.3 * sigma);
}

TEST(Deviation, fit_works_on_five_unequal_headings) {
  std::vector<swing_point> pts;
  for (double mk : {10.0, 80.0, 150.0, 230.0, 300.0}) pts.push_back({compass_for(truth, mk), mk});
  const deviation_fit f = fit_deviation(pts);
  EXPECT_NEAR(f.model.D, truth.D, 1e-8);
  EXPECT_NEAR(f.model.E, truth.E, 1e-8);
}

TEST(Deviation, fit_refuses_fewer_than_five_points) {
  std::vector<swing_point> pts = swing(truth);
  pts.resize(4);
  EXPECT_THROW(fit_deviation(pts), std::invalid_argument);
}

TEST(Deviation, fit_refuses_ill_conditioned_headings) {
  std::vector<swing_point> same(8, {10.0, 12.0});
  EXPECT_THROW(fit_deviation(same), std::invalid_argument);
  std::vector<swing_point> opposite;  // sin CK = 0 and sin 2CK = 0 everywhere: B and D unknown
  for (int k = 0; k < 8; ++k) opposite.push_back({k % 2 ? 180.0 : 0.0, k % 2 ? 181.0 : 1.0});
  EXPECT_THROW(fit_deviation(opposite), std::invalid_argument);
}

TEST(Deviation, fit_refuses_nan) {
  std::vector<swing_point> pts = swing(truth);
  pts[3].magnetic_deg = NAN;
  EXPECT_THROW(fit_deviation(pts), std::invalid_argument);
}

TEST(Deviation, apply_and_declination_wrap_to_0_360) {
  const deviation_model a{10.0, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(a.apply(355.0), 5.0);
  EXPECT_DOUBLE_EQ(true_heading_deg(350.0, 15.0), 5.0);
  EXPECT_DOUBLE_EQ(true_heading_deg(5.0, -10.0), 355.0);
  EXPECT_DOUBLE_EQ(deviation_model{}.apply(123.0), 123.0);
}

TEST(Deviation, delta_uses_e_cos_2ck_not_the_printed_typo) {
  const deviation_model e{0, 0, 0, 0, 1.0};
  EXPECT_NEAR(e.delta(90.0), -1.0, 1e-15);  // cos(180) = -1; the typo cos(E) cos(MK) gives 0
  EXPECT_NEAR(e.delta(45.0), 0.0, 1e-15);
}

// A body-fixed residual field (left after calibration) produces semicircular deviation; a swing fit
// and eq. 4 correction removes most of it at headings the swing did not visit.
TEST(Deviation, swing_fit_reduces_residual_hard_iron_error) {
  const earth_field earth{50.0, 60.0, 0.0};
  const vec3 residual(3.0, -2.0, 1.0);  // body axes, field units
  auto compass = [&](double mk) {
    const vec3 m1 =
        body_to_level({deg2rad(mk), {}}).transpose() * earth.level_magnetic() + residual;
    return heading_deg(tilt_compensate(m1, {}));
  };
  std::vector<swing_point> pts;
  for (int k = 0; k < 8; ++k) pts.push_back({compass(45.0 * k), 45.0 * k});
  const deviation_fit f = fit_deviation(pts);
  double before = 0.0, after = 0.0;
  for (double mk = 22.5; mk < 360.0; mk += 45.0) {
    const double ck = compass(mk);
    before = std::max(before, std::abs(wrap_deg_signed(ck - mk)));
    after = std::max(after, std::abs(wrap_deg_signed(f.model.apply(ck) - mk)));
  }
  std::printf("max error before %.3f deg, after %.3f deg\n", before, after);
  EXPECT_GT(before, 3.0);
  EXPECT_LT(after, 0.1 * before);
}

TEST(Deviation, pipeline_applies_deviation_then_declination) {
  const earth_field earth{50.0, 60.0, 0.0};
  pipeline_config cfg;
  cfg.deviation = {2.0, 0, 0, 0, 0};
  cfg.declination_deg = -5.0;
  cfg.calibration.field_radius = earth.strength;
  const heading_pipeline p(cfg);
  const attitude_angles att{0.2, -0.3};
  const vec3 raw = body_to_level({deg2rad(100.0), att}).transpose() * earth.level_magnetic();
  const stage_outputs s = p.run(raw, att);
  EXPECT_NEAR(s.compass_heading_deg, 100.0, 1e-10);
  EXPECT_NEAR(s.magnetic_heading_deg, 102.0, 1e-10);
  EXPECT_NEAR(s.true_heading_deg, 97.0, 1e-10);
  EXPECT_LT((s.level - tilt_compensate(s.calibrated, att)).norm(), 1e-15);
  const stage_outputs t = p.run_accel(raw, accel_at_rest(att, 9.81));
  EXPECT_NEAR(t.true_heading_deg, 97.0, 1e-10);
  EXPECT_THROW(p.run_accel(raw, vec3::Zero()), std::invalid_argument);
}

TEST(Deviation, json_round_trips_exactly) {
  const deviation_model m = parse_deviation_json(deviation_to_json(truth), "mem");
  EXPECT_EQ(m.A, truth.A);
  EXPECT_EQ(m.B, truth.B);
  EXPECT_EQ(m.C, truth.C);
  EXPECT_EQ(m.D, truth.D);
  EXPECT_EQ(m.E, truth.E);
}

TEST(Deviation, json_errors_name_file_and_key) {
  auto message = [](const std::string& text) {
    try {
      parse_deviation_json(text, "dev.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"A":1,"B":2,"D":4,"E":5})"), "dev.json: key 'C': missing");
  EXPECT_EQ(message(R"({"A":1,"B":2,"C":"x","D":4,"E":5})"),
            "dev.json: key 'C': not a number: \"x\"");
  EXPECT_NE(message("{\"A\":").find("dev.json: incomplete JSON"), std::string::npos);
  EXPECT_THROW(read_deviation_json("/nonexistent/dev.json"), std::runtime_error);
}

// The standard errors follow from s^2 (H^T H)^-1: with 8 equal steps x n repeats that is
// sigma / sqrt(8n) for A and sigma / sqrt(4n) for B..E. Each known coefficient is recovered within
// 3 of its standard errors on an uneven 12-heading swing.
TEST(Deviation, fit_recovers_known_coefficients_within_three_standard_errors) {
  const auto s = seed();
  std::mt19937_64 rng(s);
  const double sigma = 0.3;
  const int n = 6;
  const deviation_fit even = fit_deviation(
      noisy_swing(truth, {kSwingHeadingsDeg.begin(), kSwingHeadingsDeg.end()}, n, sigma, rng));
  EXPECT_EQ(even.degrees_of_freedom, 8 * n - 5);
  EXPECT_NEAR(even.standard_error.A, sigma / std::sqrt(8.0 * n), 0.3 * sigma / std::sqrt(8.0 * n));
  EXPECT_NEAR(even.standard_error.E, sigma / std::sqrt(4.0 * n), 0.3 * sigma / std::sqrt(4.0 * n));
  const std::vector<double> uneven = {3, 31, 62, 95, 118, 152, 181, 209, 244, 268, 301, 333};
  for (const deviation_fit& f : {even, fit_deviation(noisy_swing(truth, uneven, 4, sigma, rng))}) {
    const auto fitted = coefficients(f.model), known = coefficients(truth);
    const auto se = coefficients(f.standard_error);
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_GT(se[k], 0.0);
      EXPECT_LE(std::abs(fitted[k] - known[k]), 3.0 * se[k]) << "coefficient "
                                                             << "ABCDE"[k];
    }
  }
}

// Over many seeded swings the errors, in units of their reported standard error, fall within one
// standard error about 68% of the time (t distribution on 43 degrees of freedom: 67.7%).
TEST(Deviation, standard_errors_have_the_nominal_coverage) {
  const auto s = seed();
  std::mt19937_64 rng(s);
  int inside = 0, total = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const deviation_fit f = fit_deviation(
        noisy_swing(truth, {kSwingHeadingsDeg.begin(), kSwingHeadingsDeg.end()}, 6, 0.3, rng));
    const auto fitted = coefficients(f.model), known = coefficients(truth);
    const auto se = coefficients(f.standard_error);
    for (std::size_t k = 0; k < 5; ++k, ++total) inside += std::abs(fitted[k] - known[k]) <= se[k];
  }
  const double coverage = static_cast<double>(inside) / total;
  std::printf("coverage of +-1 standard error: %.3f over %d coefficients\n", coverage, total);
  EXPECT_NEAR(coverage, 0.677, 0.06);
}

TEST(Deviation, table_gives_delta_at_the_eight_swing_headings) {
  const deviation_fit f = fit_deviation(swing(truth, 2));
  for (std::size_t k = 0; k < f.table.size(); ++k) {
    EXPECT_EQ(f.table[k].compass_deg, 45.0 * static_cast<double>(k));
    EXPECT_NEAR(f.table[k].delta_deg, truth.delta(45.0 * static_cast<double>(k)), 1e-9);
    EXPECT_LT(f.table[k].standard_error_deg, 1e-9);  // a noiseless swing: no residual variance
  }
}

TEST(Deviation, five_points_fit_exactly_with_unknown_standard_errors) {
  const deviation_fit f = fit_deviation(swing_at({10.0, 80.0, 150.0, 230.0, 300.0}));
  EXPECT_EQ(f.degrees_of_freedom, 0);
  EXPECT_TRUE(std::isnan(f.standard_error.A) && std::isnan(f.standard_error.E));
  EXPECT_TRUE(std::isnan(f.table[3].standard_error_deg));
  EXPECT_NEAR(f.table[3].delta_deg, truth.delta(135.0), 1e-8);
}

TEST(Deviation, fit_refuses_fewer_than_five_distinct_headings_by_name) {
  EXPECT_EQ(refusal(swing_at({0, 90, 180, 270, 0, 90, 180, 270})),
            "fit_deviation: the swing has 4 distinct known heading(s) (0, 90, 180, 270 degrees); "
            "eq. 4 needs at least 5 distinct headings to determine A..E");
  // Headings within kDistinctHeadingDeg are one, also across north.
  EXPECT_NE(refusal(swing_at({359.7, 0.2, 90, 180, 270, 90.5})).find("4 distinct known heading"),
            std::string::npos);
  EXPECT_EQ(refusal(swing_at({0, 0.5, 90, 180, 270, 45})), "no error");  // 0 and 0.5: one
}

TEST(Deviation, fit_refuses_headings_within_a_half_circle_by_name) {
  EXPECT_EQ(refusal(swing_at({0, 45, 90, 135, 180})),
            "fit_deviation: the known headings lie within a half-circle (0 to 180 degrees "
            "clockwise, leaving a gap of 180 degrees); eq. 4 needs headings all round the circle");
  EXPECT_NE(refusal(swing_at({300, 330, 0, 30, 60, 90, 110})).find("half-circle (300 to 110"),
            std::string::npos);
  EXPECT_EQ(refusal(swing_at({0, 45, 90, 135, 181})), "no error");  // just over half the circle
}
