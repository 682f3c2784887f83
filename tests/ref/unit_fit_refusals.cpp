// Degenerate and bad inputs are refused by fit() with the reason, never answered with numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "magfx/ref/fit.hpp"
#include "magfx/ref/simulator.hpp"
#include "support/seed.hpp"

namespace {

using namespace magfx::ref;

std::vector<vec3> simulate(const std::vector<body_pose>& poses, std::uint64_t seed) {
  const earth_field earth{50.0, 60.0, 0.0};
  const sensor_model sensor = random_sensor(random_sensor_spec{}, earth, seed);
  sensor_simulator sim(earth, sensor, seed);
  std::vector<vec3> raw;
  for (const auto& s : sim.run(poses).samples) raw.push_back(s.raw);
  return raw;
}

// Runs fit and returns the fit_error (fails the test if none is thrown).
fit_error refusal(const std::vector<vec3>& raw, fit_method m, const fit_options& o = {}) {
  try {
    fit(raw, m, o);
  } catch (const fit_error& e) {
    return e;
  }
  ADD_FAILURE() << "fit returned numbers for degenerate data";
  return fit_error(fit_refusal::no_convergence, "none");
}

constexpr fit_method all_methods[] = {fit_method::six_parameter, fit_method::ellipsoid,
                                      fit_method::ellipsoid_lm};

TEST(FitRefusals, planar_spin_is_refused_as_poor_coverage) {
  const std::uint64_t seed = magfx::test_support::test_seed(3);
  SCOPED_TRACE("seed " + std::to_string(seed));
  const auto raw = simulate(level_flight(500, 0.0, 0.0, 2.0), seed);  // sensor flat on a table
  for (fit_method m : all_methods) {
    const fit_error e = refusal(raw, m);
    EXPECT_EQ(e.reason(), fit_refusal::poor_coverage) << e.what();
    EXPECT_NE(std::string(e.what()).find("plane"), std::string::npos) << e.what();
  }
}

TEST(FitRefusals, planar_spin_with_override_is_still_refused_by_a_later_check) {
  const auto raw = simulate(level_flight(500, 0.0, 0.0, 2.0), magfx::test_support::test_seed(3));
  fit_options o;
  o.allow_poor_coverage = true;
  for (fit_method m : {fit_method::ellipsoid, fit_method::ellipsoid_lm}) {
    const fit_error e = refusal(raw, m, o);
    EXPECT_NE(e.reason(), fit_refusal::poor_coverage) << e.what();
  }
}

TEST(FitRefusals, override_accepts_a_thick_partial_sphere) {
  // Half the sphere of attitudes (pitch within +-40 deg, roll within +-40 deg) is a weak but
  // honest fit: with the override the coverage check is skipped and numbers come back.
  const auto raw = simulate(level_flight(2000, 0.7, 0.7, 6.0), magfx::test_support::test_seed(4));
  fit_options o;
  o.allow_poor_coverage = true;
  const fit_result r = fit(raw, fit_method::ellipsoid_lm, o);
  EXPECT_GT(r.quality.coverage, 0.0);
  EXPECT_LT(r.quality.coverage, 1.0);
}

TEST(FitRefusals, five_samples_are_too_few) {
  const auto raw = simulate(random_rotations(5, 5), 5);
  for (fit_method m : all_methods) {
    const fit_error e = refusal(raw, m);
    EXPECT_EQ(e.reason(), fit_refusal::too_few_samples) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(min_samples(m))), std::string::npos)
        << e.what();
  }
}

TEST(FitRefusals, nan_and_inf_are_refused_naming_the_sample) {
  auto raw = simulate(random_rotations(200, 6), 6);
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    auto copy = raw;
    copy[41].y() = bad;
    for (fit_method m : all_methods) {
      const fit_error e = refusal(copy, m);
      EXPECT_EQ(e.reason(), fit_refusal::not_finite) << e.what();
      EXPECT_NE(std::string(e.what()).find("sample 42"), std::string::npos) << e.what();
    }
  }
}

TEST(FitRefusals, hyperboloid_is_not_an_ellipsoid) {
  // Points on x^2 + y^2 - z^2 = 1 (a one-sheet hyperboloid), well spread in every direction.
  std::vector<vec3> raw;
  for (int i = 0; i < 40; ++i)
    for (int k = -5; k <= 5; ++k) {
      const double t = 2 * 3.14159265358979323846 * i / 40.0, z = 0.4 * k;
      const double r = std::sqrt(1 + z * z);
      raw.emplace_back(100 * r * std::cos(t), 100 * r * std::sin(t), 100 * z);
    }
  fit_options o;
  o.allow_poor_coverage = true;
  const fit_error e = refusal(raw, fit_method::ellipsoid, o);
  EXPECT_EQ(e.reason(), fit_refusal::not_an_ellipsoid) << e.what();
}

TEST(FitRefusals, extreme_axis_ratio_is_an_implausible_radius) {
  // An ellipsoid with semi-axes 1 : 1 : 10 fits exactly but is no magnetometer.
  std::vector<vec3> raw;
  for (const body_pose& p : random_rotations(500, 7)) {
    const vec3 u = body_to_level(p).col(0);
    raw.emplace_back(100 * u.x(), 100 * u.y(), 1000 * u.z());
  }
  fit_options o;
  o.allow_poor_coverage = true;  // its covariance ratio 1/100 would be refused first
  const fit_error e = refusal(raw, fit_method::ellipsoid, o);
  EXPECT_EQ(e.reason(), fit_refusal::implausible_radius) << e.what();
}

TEST(FitRefusals, method_names_round_trip_and_unknown_is_rejected) {
  for (fit_method m : all_methods) EXPECT_EQ(parse_fit_method(to_string(m)), m);
  EXPECT_FALSE(parse_fit_method("ellipse").has_value());
}

}  // namespace
