// Tests of the compass swing (magfx/ref/swing_io.hpp, magfx/analysis/swing_report.hpp): simulated
// swings with known A..E recovered within their standard errors, in both file formats, the
// deviation JSON written, and the refusals of malformed and degenerate swings by name.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "magfx/analysis/swing_report.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "magfx/ref/samples_io.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/swing_io.hpp"
#include "support/seed.hpp"
#include "swing_support.hpp"

using namespace magfx;
using magfx::test_support::scratch_dir;

namespace {

const ref::deviation_model truth{0.6, -1.4, 0.9, 0.35, -0.5};

std::array<double, 5> coefficients(const ref::deviation_model& m) {
  return {m.A, m.B, m.C, m.D, m.E};
}
std::array<double, 5> coefficients(const ref::deviation_standard_errors& e) {
  return {e.A, e.B, e.C, e.D, e.E};
}

// Every coefficient within 4 standard errors of the truth (a 4-sigma miss of one of five
// coefficients has probability 3e-4; the seed is printed to replay one).
void expect_recovered(const ref::deviation_fit& f) {
  const auto got = coefficients(f.model), want = coefficients(truth);
  const auto se = coefficients(f.standard_error);
  for (std::size_t k = 0; k < 5; ++k) {
    ASSERT_TRUE(std::isfinite(se[k]) && se[k] > 0) << "coefficient " << k;
    EXPECT_LE(std::abs(got[k] - want[k]), 4.0 * se[k])
        << "coefficient "
        << "ABCDE"[k] << ": " << got[k] << " vs " << want[k] << " +- " << se[k];
  }
}

ref::column_table table(const std::string& text) {
  std::istringstream in(text);
  return ref::parse_column_table(in, "swing.csv");
}

std::string refusal(const std::string& text, bool with_calibration = false) {
  try {
    std::optional<ref::sensor_calibration> cal;
    if (with_calibration) cal = ref::sensor_calibration{};
    ref::swing_from_table(table(text), cal);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

/// A raw swing: a simulated sensor turned to compass heading CK (the deviation as a heading
/// dependent field rotation, CK + Delta(CK) = MK) at a random tilt, as a column table.
std::string raw_swing(bool accel_columns, std::uint64_t seed, ref::sensor_calibration& cal) {
  const ref::earth_field earth{50.0, 65.0, 0.0};
  ref::random_sensor_spec rs;
  rs.noise_frac = 0.002;
  rs.adc_bits = 0;
  ref::sensor_simulator sim(earth, ref::random_sensor(rs, earth, seed), seed + 1);
  cal = sim.sensor().true_calibration(earth);
  std::mt19937_64 rng(seed + 2);
  std::ostringstream os;
  os.precision(17);
  os << (accel_columns ? "known_deg x y z ax ay az\n" : "known_deg x y z pitch_deg roll_deg\n");
  constexpr double deg = std::numbers::pi / 180.0;
  for (int k = 0; k < 24; ++k) {
    const double mk = 15.0 * k;
    const ref::attitude_angles att{(ref::uniform01(rng) - 0.5) * 40 * deg,
                                   (ref::uniform01(rng) - 0.5) * 40 * deg};
    const double ck = test_support::compass_for(truth, mk);
    const ref::sim_sample s = sim.sample({ck * deg, att});
    os << mk << ' ' << s.raw.x() << ' ' << s.raw.y() << ' ' << s.raw.z() << ' ';
    if (accel_columns)
      os << s.accel.x() << ' ' << s.accel.y() << ' ' << s.accel.z() << '\n';
    else
      os << att.pitch / deg << ' ' << att.roll / deg << '\n';
  }
  return os.str();
}

}  // namespace

TEST(Swing, pairs_file_recovers_known_coefficients_within_standard_errors) {
  const std::uint64_t seed = test_support::test_seed(16);
  std::mt19937_64 rng(seed);
  const auto dir = scratch_dir("swing-pairs");
  test_support::write_pairs(dir / "swing.csv",
                            test_support::simulated_swing(truth, 8, 4, 0.1, rng));
  const analysis::swing_report r = analysis::run_swing(
      {(dir / "swing.csv").string(), "", (dir / "deviation.json").string(), ""});
  EXPECT_EQ(r.swing.format, ref::swing_format::pairs);
  EXPECT_EQ(r.fit.degrees_of_freedom, 32 - 5);
  expect_recovered(r.fit);
  // The JSON the other commands take holds exactly the fitted model.
  const ref::deviation_model back = ref::read_deviation_json((dir / "deviation.json").string());
  EXPECT_EQ(coefficients(back), coefficients(r.fit.model));
  // The printed table is the fit's table.
  EXPECT_NE(r.text.find("residual deviation"), std::string::npos);
  char row[64];
  std::snprintf(row, sizeof row, "%11.4f", r.fit.table[2].delta_deg);
  EXPECT_NE(r.text.find(row), std::string::npos) << r.text;
}

TEST(Swing, raw_samples_with_attitude_angles_recover_known_coefficients) {
  ref::sensor_calibration cal;
  const std::string text = raw_swing(false, test_support::test_seed(61), cal);
  const ref::swing_recording s = ref::swing_from_table(table(text), cal);
  EXPECT_EQ(s.format, ref::swing_format::raw);
  ASSERT_EQ(s.points.size(), 24U);
  expect_recovered(ref::fit_deviation(s.points));
}

TEST(Swing, raw_samples_with_specific_force_recover_known_coefficients) {
  ref::sensor_calibration cal;
  const std::string text = raw_swing(true, test_support::test_seed(62), cal);
  expect_recovered(ref::fit_deviation(ref::swing_from_table(table(text), cal).points));
}

TEST(Swing, raw_swing_without_calibration_is_refused) {
  EXPECT_EQ(refusal("known_deg,x,y,z\n0,1,2,3\n"),
            "swing.csv: raw magnetometer samples need a calibration (--calib)");
}

TEST(Swing, malformed_headers_are_refused_by_name) {
  EXPECT_EQ(refusal("measured_deg\n1\n"),
            "swing.csv: header has no column known_deg (the known magnetic heading, degrees)");
  EXPECT_EQ(refusal("known_deg,heading\n1,2\n"),
            "swing.csv: header must name either measured_deg (pairs) or x, y, z (raw samples), "
            "found neither");
  EXPECT_EQ(refusal("known_deg,measured_deg,x,y,z\n1,2,3,4,5\n", true),
            "swing.csv: header must name either measured_deg (pairs) or x, y, z (raw samples), "
            "not both");
  EXPECT_EQ(refusal("known_deg,x,y\n1,2,3\n", true),
            "swing.csv: header names some but not all of the columns x, y, z");
  EXPECT_EQ(refusal("known_deg,x,y,z,pitch_deg\n1,2,3,4,5\n", true),
            "swing.csv: header names some but not all of the columns pitch_deg, roll_deg");
  EXPECT_EQ(refusal("known_deg,x,y,z,ax,ay,az\n1,2,3,4,0,0,0\n", true),
            "swing.csv:2: specific force ax, ay, az is zero (no attitude)");
  EXPECT_EQ(refusal("known_deg,measured_deg\n1,nan\n"),
            "swing.csv:2: field 2: 'nan': not a finite number");
  EXPECT_EQ(refusal("1,2\n"), "swing.csv:1: expected a header naming the columns, found data");
}

TEST(Swing, degenerate_swings_are_refused_naming_file_and_reason) {
  const auto dir = scratch_dir("swing-degenerate");
  auto reason = [&](const std::vector<ref::swing_point>& pts) -> std::string {
    test_support::write_pairs(dir / "swing.csv", pts);
    try {
      analysis::run_swing({(dir / "swing.csv").string(), "", "", ""});
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string file = (dir / "swing.csv").string() + ": fit_deviation: ";
  // Four distinct headings, however many readings: five coefficients are not determined.
  std::vector<ref::swing_point> four;
  for (int rep = 0; rep < 3; ++rep)
    for (double mk : {0.0, 90.0, 180.0, 270.0}) four.push_back({mk + 0.5, mk});
  const std::string r4 = reason(four);
  EXPECT_EQ(r4.rfind(file, 0), 0U) << r4;
  EXPECT_NE(r4.find("distinct"), std::string::npos) << r4;
  // Six headings all within 150 degrees: the fit would extrapolate over the other half.
  std::vector<ref::swing_point> half;
  for (double mk : {0.0, 30.0, 60.0, 90.0, 120.0, 150.0}) half.push_back({mk + 1.0, mk});
  const std::string rh = reason(half);
  EXPECT_EQ(rh.rfind(file, 0), 0U) << rh;
  EXPECT_NE(rh.find("half-circle"), std::string::npos) << rh;
}
