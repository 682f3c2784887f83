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
  auto with = [](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(error_of("{").find("c.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(with("\"six\"", "\"fast\"")).find("key 'method'"), std::string::npos);
  EXPECT_NE(error_of(with("[1, 2, 3]", "[1, 2]")).find("key 'offset'"), std::string::npos);
  EXPECT_NE(error_of(with("[0,1,0]", "[0,1]")).find("key 'matrix': row 2"), std::string::npos);
  EXPECT_NE(error_of(with("[0,0,1]", "[0,\"a\",1]")).find("key 'matrix'"), std::string::npos);
  EXPECT_NE(
      error_of(with("\"field_radius\": 5", "\"field_radius\": -5")).find("key 'field_radius'"),
      std::string::npos);
  EXPECT_NE(error_of(with("\"field_radius\"", "\"radius\"")).find("key 'field_radius': missing"),
            std::string::npos);
}

}  // namespace
