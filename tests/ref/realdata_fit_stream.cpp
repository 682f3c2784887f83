// fit_stream (the streaming fit of magfx calibrate) against the batch fit() on the shipped
// recordings: identical while the reservoir holds every sample, the same least-squares solution
// from the moments beyond it, and an LM refinement on the reservoir that calibrates the same
// directions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/ref/fit.hpp"
#include "magfx/ref/fit_stream.hpp"
#include "magfx/ref/samples_io.hpp"

namespace {

using magfx::ref::fit_method;
using magfx::ref::fit_result;
using magfx::ref::fit_stream;
using magfx::ref::vec3;

const std::string bazhin = std::string(MAGFX_DATA_DIR) + "/bazhin/mag_out.txt";
const std::string hmc = std::string(MAGFX_DATA_DIR) + "/sunsided-fullsphere/hmc5883l_compass.csv";
constexpr fit_method methods[] = {fit_method::six_parameter, fit_method::ellipsoid,
                                  fit_method::ellipsoid_lm};

fit_stream stream_of(const std::vector<vec3>& raw, std::size_t capacity) {
  fit_stream s(capacity);
  for (const vec3& m : raw) s.add(m);
  return s;
}

// Largest distance between the two calibrations' outputs over the samples, relative to the field
// radius: how differently they calibrate the recording.
double largest_calibrated_difference(const std::vector<vec3>& raw, const fit_result& a,
                                     const fit_result& b) {
  double worst = 0;
  for (const vec3& m : raw)
    worst = std::max(worst, (a.calibration.apply(m) - b.calibration.apply(m)).norm());
  return worst / a.calibration.field_radius;
}

TEST(FitStream, equals_the_batch_fit_bit_for_bit_while_the_reservoir_holds_every_sample) {
  for (const auto& path : {bazhin, hmc}) {
    const auto raw = magfx::ref::read_samples(path);
    const fit_stream s = stream_of(raw, fit_stream::default_reservoir_capacity);
    ASSERT_TRUE(s.holds_all()) << path;
    for (fit_method method : methods) {
      const fit_result batch = magfx::ref::fit(raw, method);
      const fit_result streamed = s.fit(method);
      EXPECT_TRUE(streamed.calibration.offset == batch.calibration.offset) << path;
      EXPECT_TRUE(streamed.calibration.matrix == batch.calibration.matrix) << path;
      EXPECT_EQ(streamed.calibration.field_radius, batch.calibration.field_radius) << path;
      EXPECT_EQ(streamed.quality.residual_spread_pct, batch.quality.residual_spread_pct) << path;
      EXPECT_EQ(streamed.quality.samples, raw.size()) << path;
      EXPECT_EQ(streamed.iterations, batch.iterations) << path;
    }
  }
}

// Beyond the reservoir the algebraic fits solve the same least-squares problem from the moment
// matrix D^T D (normal equations, accumulated in a provisional frame and mapped to the final one)
// instead of a QR/SVD of D: the same solution up to rounding, amplified by the squared condition
// number of D: measured 2e-15 to 7e-14 of the field radius, required 1e-11.
TEST(FitStream, moment_fits_beyond_the_reservoir_match_the_batch_fit_of_all_samples) {
  for (const auto& path : {bazhin, hmc}) {
    const auto raw = magfx::ref::read_samples(path);
    const fit_stream s = stream_of(raw, 64);
    ASSERT_FALSE(s.holds_all());
    for (fit_method method : {fit_method::six_parameter, fit_method::ellipsoid}) {
      const fit_result batch = magfx::ref::fit(raw, method);
      const fit_result streamed = s.fit(method);
      const double r = batch.calibration.field_radius;
      EXPECT_LE((streamed.calibration.offset - batch.calibration.offset).norm(), 1e-11 * r) << path;
      EXPECT_LE((streamed.calibration.matrix - batch.calibration.matrix).norm(), 1e-11) << path;
      EXPECT_NEAR(streamed.calibration.field_radius, r, 1e-11 * r) << path;
      EXPECT_NEAR(streamed.quality.condition_number, batch.quality.condition_number,
                  1e-6 * batch.quality.condition_number)
          << path;
      EXPECT_EQ(streamed.quality.samples, raw.size()) << path;
      std::printf("%s %s: moments vs batch: offset %.3g, matrix %.3g of the radius\n",
                  path.substr(path.rfind('/') + 1).c_str(), std::string(to_string(method)).c_str(),
                  (streamed.calibration.offset - batch.calibration.offset).norm() / r,
                  (streamed.calibration.matrix - batch.calibration.matrix).norm());
    }
  }
}

// The LM refinement runs on a uniform reservoir: a sample of the recording, so its calibration
// differs from the batch refinement by sampling noise, not by method. 2048 of the 8190 HMC5883L
// samples (a quarter): every calibrated sample within 0.2 % of the field radius of the batch one
// (about 0.1 degree of direction; the fit's own residual spread is 0.4 %).
TEST(FitStream, lm_on_the_reservoir_calibrates_like_the_batch_refinement) {
  const auto raw = magfx::ref::read_samples(hmc);
  const fit_stream s = stream_of(raw, 2048);
  ASSERT_FALSE(s.holds_all());
  const fit_result batch = magfx::ref::fit(raw, fit_method::ellipsoid_lm);
  const fit_result streamed = s.fit(fit_method::ellipsoid_lm);
  const double difference = largest_calibrated_difference(raw, batch, streamed);
  std::printf(
      "LM on 2048 of %zu samples vs all: largest calibrated difference %.3g of the radius\n",
      raw.size(), difference);
  EXPECT_LE(difference, 0.002);
  EXPECT_EQ(streamed.quality.samples, raw.size());
  EXPECT_GT(streamed.iterations, 0);
  // Seeded: the same samples give the same reservoir and the same bits.
  const fit_result again = stream_of(raw, 2048).fit(fit_method::ellipsoid_lm);
  EXPECT_TRUE(again.calibration.matrix == streamed.calibration.matrix);
  EXPECT_TRUE(again.calibration.offset == streamed.calibration.offset);
}

TEST(FitStream, refuses_a_non_finite_sample_by_number_and_too_few_samples) {
  const auto raw = magfx::ref::read_samples(bazhin);
  for (std::size_t capacity : {std::size_t{16}, fit_stream::default_reservoir_capacity}) {
    fit_stream s(capacity);
    for (std::size_t i = 0; i < raw.size(); ++i) s.add(i == 99 ? vec3(1, NAN, 2) : raw[i]);
    try {
      (void)s.fit(fit_method::ellipsoid);
      ADD_FAILURE() << "a NaN sample was accepted";
    } catch (const magfx::ref::fit_error& e) {
      EXPECT_EQ(e.reason(), magfx::ref::fit_refusal::not_finite);
      EXPECT_NE(std::string(e.what()).find("sample 100 "), std::string::npos) << e.what();
    }
  }
  fit_stream few(4);
  for (std::size_t i = 0; i < 10; ++i) few.add(raw[i]);
  EXPECT_THROW((void)few.fit(fit_method::ellipsoid), magfx::ref::fit_error);
  EXPECT_THROW(fit_stream(0), std::invalid_argument);
}

}  // namespace
