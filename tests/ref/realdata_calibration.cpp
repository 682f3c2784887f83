// Real-data calibration: the shipped bazhin and HMC5883L full-sphere recordings, every method.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "magfx/ref/fit.hpp"
#include "magfx/ref/samples_io.hpp"

namespace {

using magfx::ref::fit_method;

const std::string bazhin = std::string(MAGFX_DATA_DIR) + "/bazhin/mag_out.txt";
const std::string hmc = std::string(MAGFX_DATA_DIR) + "/sunsided-fullsphere/hmc5883l_compass.csv";

magfx::ref::fit_result fit_file(const std::string& path, fit_method method) {
  const auto raw = magfx::ref::read_samples(path);
  const auto r = magfx::ref::fit(raw, method);
  std::printf("%s %s: spread %.4f %%, fit error %.4f %%, coverage %.3f, cond %.3g, R %.6g, it %d\n",
              path.substr(path.rfind('/') + 1).c_str(), std::string(to_string(method)).c_str(),
              r.quality.residual_spread_pct, r.quality.fit_error_pct, r.quality.coverage,
              r.quality.condition_number, r.calibration.field_radius, r.iterations);
  return r;
}

// The acceptance figures: full fit spread <= 2.1 % on bazhin, <= 0.5 % on the HMC5883L.
TEST(RealDataCalibration, bazhin_full_fit_spread_at_most_2_1_pct) {
  EXPECT_LE(fit_file(bazhin, fit_method::ellipsoid).quality.residual_spread_pct, 2.1);
  EXPECT_LE(fit_file(bazhin, fit_method::ellipsoid_lm).quality.residual_spread_pct, 2.1);
}

TEST(RealDataCalibration, hmc5883l_full_fit_spread_at_most_0_5_pct) {
  EXPECT_LE(fit_file(hmc, fit_method::ellipsoid).quality.residual_spread_pct, 0.5);
  EXPECT_LE(fit_file(hmc, fit_method::ellipsoid_lm).quality.residual_spread_pct, 0.5);
}

// The paper's fit cannot model soft iron: its own figure is worse than the full fit's.
TEST(RealDataCalibration, six_parameter_spread_is_worse_than_full_fit) {
  for (const std::string& path : {bazhin, hmc}) {
    const double six = fit_file(path, fit_method::six_parameter).quality.residual_spread_pct;
    const double full = fit_file(path, fit_method::ellipsoid_lm).quality.residual_spread_pct;
    EXPECT_GT(six, full) << path;
  }
}

// RMS of |M1| / R - 1: exactly the cost LM minimises (its frame only rescales it).
double geometric_rms(const std::vector<magfx::ref::vec3>& raw,
                     const magfx::ref::sensor_calibration& c) {
  double ss = 0;
  for (const auto& m : raw) {
    const double e = c.apply(m).norm() / c.field_radius - 1;
    ss += e * e;
  }
  return std::sqrt(ss / static_cast<double>(raw.size()));
}

// LM starts from the algebraic fit and only accepts steps that lower its cost.
TEST(RealDataCalibration, lm_refinement_does_not_increase_geometric_residual) {
  for (const std::string& path : {bazhin, hmc}) {
    const auto raw = magfx::ref::read_samples(path);
    const double alg = geometric_rms(raw, fit_file(path, fit_method::ellipsoid).calibration);
    const double lm = geometric_rms(raw, fit_file(path, fit_method::ellipsoid_lm).calibration);
    std::printf("%s geometric rms: algebraic %.6g, lm %.6g\n", path.c_str(), alg, lm);
    EXPECT_LE(lm, alg) << path;
  }
}

// The HMC5883L file has a t_s,x,y,z header: the reader takes the named x, y, z columns.
TEST(RealDataCalibration, hmc5883l_reader_takes_named_xyz_columns) {
  const auto raw = magfx::ref::read_samples(hmc);
  ASSERT_EQ(raw.size(), 8190u);
  EXPECT_DOUBLE_EQ(raw[0].x(), 0.241284404);
  EXPECT_DOUBLE_EQ(raw[0].y(), -0.337614679);
  EXPECT_DOUBLE_EQ(raw[0].z(), -0.388990826);
}

}  // namespace
