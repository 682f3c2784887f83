// Calibration fits against H2's simulator: recovery of offset and matrix, six-parameter
// limits.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

#include "magfx/ref/fit.hpp"
#include "magfx/ref/fit_six_parameter.hpp"
#include "magfx/ref/simulator.hpp"
#include "support/seed.hpp"
#include "support/test_name.hpp"

// gtest prints a parameter without a printer as its bytes, which ctest puts into the test's
// name: the method's own name instead (found by argument-dependent lookup, so in its namespace).
namespace magfx::ref {
void PrintTo(fit_method m, std::ostream* os) {
  *os << to_string(m);
}
}  // namespace magfx::ref

namespace {

using namespace magfx::ref;

constexpr std::size_t n_samples = 2000;
constexpr double noise_frac = 0.005;  // the 0.5 % of the field per axis

// Error budget: each of the 9 (or 6) fitted parameters is a least-squares estimate from n
// samples with radial noise sigma = noise_frac * R per sample, so its standard error is about
// sigma * sqrt(k / n) with k <= 10 (the parameter count bounds the variance inflation on a full
// sphere). We allow 6 standard errors; quantisation (16-bit over 2.5 R full scale: lsb = 7.6e-5 R,
// sd lsb / sqrt 12) and the algebraic fit's O(sigma^2) bias are two orders below that.
const double tol = 6 * noise_frac * std::sqrt(10.0 / n_samples);  // relative to R

std::vector<vec3> raws(const sim_run& run) {
  std::vector<vec3> r;
  for (const auto& s : run.samples) r.push_back(s.raw);
  return r;
}

sim_run simulate(const sensor_model& sensor, std::uint64_t seed) {
  const earth_field earth{50.0, 60.0, 0.0};
  sensor_simulator sim(earth, sensor, seed);
  return sim.run(random_rotations(n_samples, seed + 1));
}

// Up to the rotation a sphere fit cannot see: compare the unit-form Gram matrices MR^T MR / R^2.
mat3 gram(const sensor_calibration& c) {
  return c.matrix.transpose() * c.matrix / (c.field_radius * c.field_radius);
}

class FitSimulated : public ::testing::TestWithParam<fit_method> {};

TEST_P(FitSimulated, full_fit_recovers_offset_and_gram_matrix_within_noise_budget) {
  const std::uint64_t seed = magfx::test_support::test_seed(20261213);
  const earth_field earth{50.0, 60.0, 0.0};
  for (std::uint64_t k = 0; k < 5; ++k) {
    SCOPED_TRACE("seed " + std::to_string(seed + 10 * k));
    const sensor_model sensor = random_sensor(random_sensor_spec{}, earth, seed + 10 * k);
    const sim_run run = simulate(sensor, seed + 10 * k);
    const fit_result r = fit(raws(run), GetParam());
    const sensor_calibration& truth = run.calibration;
    const double R = truth.field_radius;
    const double offset_err = (r.calibration.offset - truth.offset).cwiseAbs().maxCoeff() / R;
    const double gram_err = (gram(r.calibration) - gram(truth)).cwiseAbs().maxCoeff() * R * R;
    // The fits normalise det(MR) = 1; the simulator's truth need not, so compare the radius of
    // the same unit-sphere map MR / R: det(MR_truth / R)^(-1/3).
    const double radius_truth = std::cbrt(1.0 / (truth.matrix / R).determinant());
    const double radius_err = std::abs(r.calibration.field_radius / radius_truth - 1);
    std::printf(
        "seed %llu %s: offset err %.3g R, gram err %.3g, radius err %.3g (tol %.3g), "
        "spread %.3f %%\n",
        static_cast<unsigned long long>(seed) + 10 * k, std::string(to_string(GetParam())).c_str(),
        offset_err, gram_err, radius_err, tol, r.quality.residual_spread_pct);
    EXPECT_LT(offset_err, tol);
    EXPECT_LT(gram_err, 2 * tol);  // entries of MR^T MR carry two factors of MR's error
    EXPECT_LT(radius_err, tol);
    // The spread is the radial noise itself: noise_frac (+ 20 %), not the model error.
    EXPECT_LT(r.quality.residual_spread_pct, 100 * noise_frac * 1.2);
  }
}

INSTANTIATE_TEST_SUITE_P(FullFits, FitSimulated,
                         ::testing::Values(fit_method::ellipsoid, fit_method::ellipsoid_lm),
                         [](const ::testing::TestParamInfo<fit_method>& p) {
                           return magfx::test_support::gtest_name(std::string(to_string(p.param)));
                         });

sensor_model hand_sensor(double offdiag) {
  sensor_model s;
  s.hard_iron = vec3(15.0, -12.0, 9.0);  // up to 30 % of the 50-unit field
  s.soft_iron << 1.0, offdiag, -0.8 * offdiag, offdiag, 1.0, 0.6 * offdiag, -0.8 * offdiag,
      0.6 * offdiag, 1.0;
  s.scale = vec3(1.08, 0.95, 1.02);
  s.noise_sd = noise_frac * 50.0;
  s.adc_bits = 16;
  s.full_scale = 2.5 * 50.0;
  return s;
}

TEST(FitSixParameter, fails_with_soft_iron_spread_clearly_above_full_fit) {
  const std::uint64_t seed = magfx::test_support::test_seed(7);
  SCOPED_TRACE("seed " + std::to_string(seed));
  const auto raw = raws(simulate(hand_sensor(0.1), seed));
  const double six = fit(raw, fit_method::six_parameter).quality.residual_spread_pct;
  const double full = fit(raw, fit_method::ellipsoid_lm).quality.residual_spread_pct;
  std::printf("soft iron 0.1: six %.3f %%, full %.3f %%\n", six, full);
  EXPECT_GT(six, 3 * full);
}

TEST(FitSixParameter, works_without_soft_iron) {
  const std::uint64_t seed = magfx::test_support::test_seed(8);
  SCOPED_TRACE("seed " + std::to_string(seed));
  const sim_run run = simulate(hand_sensor(0.0), seed);
  const auto raw = raws(run);
  const fit_result six = fit(raw, fit_method::six_parameter);
  const double full = fit(raw, fit_method::ellipsoid_lm).quality.residual_spread_pct;
  const double R = run.calibration.field_radius;
  std::printf("no soft iron: six %.3f %%, full %.3f %%\n", six.quality.residual_spread_pct, full);
  EXPECT_LT(six.quality.residual_spread_pct, 1.1 * full);
  EXPECT_LT((six.calibration.offset - run.calibration.offset).cwiseAbs().maxCoeff() / R, tol);
  // Axis-aligned truth: the diagonal unit-sphere map itself (not only its Gram) is recovered.
  const mat3 unit_six = six.calibration.matrix / six.calibration.field_radius;
  const mat3 unit_truth = run.calibration.matrix / R;
  EXPECT_LT((unit_six - unit_truth).cwiseAbs().maxCoeff() * R, tol);
}

// The scaled QR solution is the paper's X: compare with eq. 12's normal equations solved in
// long double on the same (moderately sized) raw counts.
TEST(FitSixParameter, qr_solution_equals_normal_equations_of_eq_12) {
  const auto raw = raws(simulate(hand_sensor(0.0), magfx::test_support::test_seed(9)));
  Eigen::Matrix<long double, 6, 6> hth = Eigen::Matrix<long double, 6, 6>::Zero();
  Eigen::Matrix<long double, 6, 1> htw = Eigen::Matrix<long double, 6, 1>::Zero();
  for (const vec3& p : raw) {
    const long double x = p.x(), y = p.y(), z = p.z();
    Eigen::Matrix<long double, 6, 1> h;
    h << x, y, z, -y * y, -z * z, 1.0L;
    hth += h * h.transpose();
    htw += h * (x * x);
  }
  const Eigen::Matrix<long double, 6, 1> x_ne = hth.fullPivLu().solve(htw);
  const six_parameter_solution s = solve_six_parameter(raw);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(s.X[k], static_cast<double>(x_ne[k]), 1e-7 * std::abs(static_cast<double>(x_ne[k])))
        << "X" << k + 1;
  // Eq. 13-15 from X.
  EXPECT_NEAR(s.offset.x(), s.X[0] / 2, 1e-9 * std::abs(s.offset.x()));
  EXPECT_NEAR(s.offset.y(), s.X[1] / (2 * s.X[3]), 1e-9 * std::abs(s.offset.y()));
  EXPECT_NEAR(s.offset.z(), s.X[2] / (2 * s.X[4]), 1e-9 * std::abs(s.offset.z()));
}

// The fitted matrix is the symmetric one (the rotation is not observable).
TEST(FitDecomposition, full_fit_matrix_is_symmetric_and_decomposes_with_identity_rotation) {
  const auto raw = raws(simulate(hand_sensor(0.1), magfx::test_support::test_seed(11)));
  const fit_result r = fit(raw, fit_method::ellipsoid_lm);
  EXPECT_LT((r.calibration.matrix - r.calibration.matrix.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(r.calibration.matrix.determinant(), 1.0, 1e-12);
  EXPECT_LT((r.decomposition.rotation - mat3::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  const mat3 rebuilt =
      r.decomposition.rotation * r.decomposition.scale.asDiagonal() * r.decomposition.soft_iron;
  EXPECT_LT((rebuilt - r.calibration.matrix).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.decomposition.soft_iron.diagonal() - vec3::Ones()).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
