// Calibration JSON: exact round trip, and validation errors that name the key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "magfx/ref/calibration_json.hpp"
#include "magfx/ref/fit.hpp"
#include "magfx/ref/simulator.hpp"
#include "support/seed.hpp"

namespace {

using namespace magfx::ref;

fit_result some_fit() {
  const earth_field earth{50.0, 60.0, 0.0};
  const std::uint64_t seed = magfx::test_support::test_seed(21);
  sensor_simulator sim(earth, random_sensor(random_sensor_spec{}, earth, seed), seed);
  std::vector<vec3> raw;
  for (const auto& s : sim.run(random_rotations(300, seed + 1)).samples) raw.push_back(s.raw);
  return fit(raw, fit_method::ellipsoid_lm);
}

std::string error_of(const std::string& text) {
  try {
    parse_calibration_json(text, "c.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

const std::string good =
    R"({"method": "six", "offset": [1, 2, 3], "matrix": [[1,0,0],[0,1,0],[0,0,1]],
        "field_radius": 5})";

/// `good` with one substring replaced.
std::string with(const std::string& from, const std::string& to) {
  std::string s = good;
  s.replace(s.find(from), from.size(), to);
  return s;
}

// Within one ulp per number, not bit-exact: %.17g is written exactly, but Boost.JSON 1.81's
// parser is not correctly rounded (its precise number mode arrived in Boost 1.83).
bool within_one_ulp(double a, double b) {
  return a == b || std::nextafter(a, b) == b;
}

TEST(CalibrationJson, write_then_read_round_trips_within_one_ulp) {
  const fit_result r = some_fit();
  const std::string path = ::testing::TempDir() + "magfx_calib_roundtrip.json";
  write_calibration_json(r, path);
  const sensor_calibration c = read_calibration_json(path);
  std::remove(path.c_str());
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(within_one_ulp(c.offset(i), r.calibration.offset(i))) << i;
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(within_one_ulp(c.matrix(i, k), r.calibration.matrix(i, k))) << i << k;
  }
  EXPECT_TRUE(within_one_ulp(c.field_radius, r.calibration.field_radius));
}

TEST(CalibrationJson, written_file_holds_the_required_keys) {
  const std::string text = calibration_to_json(some_fit());
  for (const char* key :
       {"\"method\": \"ellipsoid-lm\"", "\"offset\"", "\"matrix\"", "\"field_radius\"",
        "\"residual_spread_pct\"", "\"fit_error_pct\"", "\"coverage\"", "\"samples\": 300"})
    EXPECT_NE(text.find(key), std::string::npos) << key;
}

TEST(CalibrationJson, reads_a_minimal_file) {
  const sensor_calibration c = parse_calibration_json(good, "c.json");
  EXPECT_EQ(c.offset, vec3(1, 2, 3));
  EXPECT_EQ(c.field_radius, 5.0);
}

TEST(CalibrationJson, bad_files_are_refused_naming_the_key) {
  EXPECT_NE(error_of("{").find("c.json: incomplete JSON"), std::string::npos);
  EXPECT_NE(error_of("{]").find("c.json: line 1 column 2: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(with("\"six\"", "\"fast\"")).find("key 'method'"), std::string::npos);
  EXPECT_NE(error_of(with("[1, 2, 3]", "[1, 2]")).find("key 'offset'"), std::string::npos);
  EXPECT_NE(error_of(with("[0,1,0]", "[0,1]")).find("key 'matrix': row 2"), std::string::npos);
  EXPECT_NE(error_of(with("[0,0,1]", "[0,\"a\",1]")).find("key 'matrix'"), std::string::npos);
  EXPECT_NE(
      error_of(with("\"field_radius\": 5", "\"field_radius\": -5")).find("key 'field_radius'"),
      std::string::npos);
  EXPECT_NE(error_of(with("\"field_radius\"", "\"radius\"")).find("key 'radius': unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"method": "six", "offset": [1, 2, 3], "matrix": [[1,0,0],[0,1,0],[0,0,1]]})")
          .find("key 'field_radius': missing"),
      std::string::npos);
}

// Issue 15: a misspelt key, a repeated key, and matrices that invert nothing were accepted.
TEST(CalibrationJson, misspelt_and_repeated_keys_are_refused_by_name) {
  EXPECT_EQ(error_of(with("\"matrix\"", "\"matrx\": 0, \"matrix\"")),
            "c.json: key 'matrx': unknown key (a calibration has method, offset, matrix, "
            "field_radius and the fit's quality figures)");
  const std::string twice =
      error_of(with("\"field_radius\": 5", "\"field_radius\": 5, \"field_radius\": 6"));
  EXPECT_NE(twice.find("c.json: line 2 column"), std::string::npos) << twice;
  EXPECT_NE(twice.find("duplicate key 'field_radius'"), std::string::npos) << twice;
  EXPECT_EQ(error_of(good + " x"),
            "c.json: trailing characters after the JSON value at line 2 column 28");
}

TEST(CalibrationJson, singular_ill_conditioned_and_absurd_matrices_are_refused) {
  const std::string identity = "[[1,0,0],[0,1,0],[0,0,1]]";
  EXPECT_EQ(error_of(with(identity, "[[0,0,0],[0,0,0],[0,0,0]]")),
            "c.json: key 'matrix': singular (rank 0 of 3): no calibration inverts it");
  EXPECT_EQ(error_of(with(identity, "[[1,0,0],[0,1,0],[1,1,0]]")),
            "c.json: key 'matrix': singular (rank 2 of 3): no calibration inverts it");
  EXPECT_NE(error_of(with(identity, "[[1,0,0],[0,1,0],[0,0,1e-8]]"))
                .find("key 'matrix': ill-conditioned (condition number 1e+08, above 1e+06)"),
            std::string::npos);
  EXPECT_NE(error_of(with(identity, "[[1e308,0,0],[0,1e308,0],[0,0,1e308]]"))
                .find("key 'matrix': singular values 1e+308 .. 1e+308 outside 1e-06 .. 1e+06"),
            std::string::npos);
  EXPECT_NE(
      error_of(with(identity, "[[1,0,0],[0,1,0],[0,0,1e999]]")).find("key 'matrix': not a finite"),
      std::string::npos);
  // A fit's matrix (det 1, near the identity, some soft iron) is taken.
  EXPECT_EQ(error_of(with(identity, "[[1.2,0.1,0],[0.1,0.9,0.05],[0,0.05,0.95]]")), "");
}

}  // namespace
