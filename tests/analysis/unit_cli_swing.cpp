// The field procedures through the magfx command itself: `magfx swing` on a simulated swing
// (known A..E recovered within the printed standard errors, the deviation JSON taken by
// `magfx heading`), a degenerate swing refused by name, `magfx wmm`, and --site/--date in place
// of --declination.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "cli_support.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "support/seed.hpp"
#include "swing_support.hpp"

using namespace magfx;
using test_support::run_magfx;

namespace {
const ref::deviation_model truth{-0.4, 1.1, -0.7, 0.25, 0.45};

/// The value and standard error printed on the line "  X = value +- se".
std::pair<double, double> printed(const std::string& out, char name) {
  const std::string key = std::string("  ") + name + " = ";
  const auto at = out.find(key);
  if (at == std::string::npos) return {NAN, NAN};
  double v = NAN, se = NAN;
  std::sscanf(out.c_str() + at + key.size(), "%lf +- %lf", &v, &se);
  return {v, se};
}
}  // namespace

TEST(CliSwing, swing_recovers_known_coefficients_and_writes_the_deviation_json) {
  std::mt19937_64 rng(test_support::test_seed(1616));
  const auto dir = test_support::scratch_dir("cli-swing");
  test_support::write_pairs(dir / "swing.csv",
                            test_support::simulated_swing(truth, 12, 3, 0.1, rng));
  const auto r = run_magfx("swing --in '" + (dir / "swing.csv").string() + "' --out '" +
                           (dir / "dev.json").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const ref::deviation_model got = ref::read_deviation_json((dir / "dev.json").string());
  const double want[] = {truth.A, truth.B, truth.C, truth.D, truth.E};
  const double json[] = {got.A, got.B, got.C, got.D, got.E};
  for (int k = 0; k < 5; ++k) {
    const auto [v, se] = printed(r.output, "ABCDE"[k]);
    ASSERT_TRUE(se > 0) << r.output;
    EXPECT_NEAR(v, json[k], 5e-5) << "printed and written "
                                  << "ABCDE"[k] << " agree";
    EXPECT_LE(std::abs(json[k] - want[k]), 4 * se) << "ABCDE"[k] << "\n" << r.output;
  }
}

TEST(CliSwing, degenerate_swing_is_refused_with_its_reason) {
  const auto dir = test_support::scratch_dir("cli-swing-degenerate");
  std::vector<ref::swing_point> pts;
  for (double mk : {10.0, 40.0, 70.0, 100.0, 130.0, 160.0}) pts.push_back({mk, mk});
  test_support::write_pairs(dir / "swing.csv", pts);
  const auto r = run_magfx("swing --in '" + (dir / "swing.csv").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("half-circle"), std::string::npos) << r.output;
}

TEST(CliWmm, prints_the_field_and_zone_and_refuses_a_date_outside_the_models) {
  const auto r = run_magfx("wmm --site 48.1,11.6,0.5 --date 2026-03-01");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* key : {"\nX ", "\nY ", "\nZ ", "\nH ", "\nF ", "\nD ", "\nI ", "\nzone usable"})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
  const auto j = run_magfx("wmm --site 89.9,0 --date 2026-03-01 --json -");
  EXPECT_NE(j.output.find("\"zone\": \"blackout\""), std::string::npos) << j.output;
  const auto late = run_magfx("wmm --site 0,0 --date 2031-01-01");
  EXPECT_EQ(late.status, 1);
  EXPECT_NE(late.output.find("2031"), std::string::npos) << late.output;
}

TEST(CliWmm, site_and_declination_are_mutually_exclusive) {
  const auto r = run_magfx(
      "heading --calib x.json --in y.txt --out z.txt --declination 3 --site "
      "0,0 --date 2026-01-01");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--declination and --site/--date"), std::string::npos) << r.output;
  const auto v = run_magfx(
      "vectors --spec default-16 --scenario random --count 4 --out /tmp/x "
      "--site 0,0");
  EXPECT_EQ(v.status, 1);
  EXPECT_NE(v.output.find("--site needs --date"), std::string::npos) << v.output;
}

TEST(CliWmm, heading_with_site_and_date_adds_the_model_declination) {
  const auto dir = test_support::scratch_dir("cli-heading-site");
  {
    std::ofstream(dir / "cal.json") << R"({"method": "ellipsoid-lm", "offset": [0, 0, 0],
      "matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "field_radius": 1})";
    std::ofstream(dir / "mag.txt") << "1 0 0.5\n";  // level, pointing at magnetic north
    std::ofstream(dir / "att.txt") << "0 0\n";
  }
  const auto w = run_magfx("wmm --site 60,-100 --date 2026-03-01 --json -");
  ASSERT_EQ(w.status, 0) << w.output;
  const auto at = w.output.find("\"declination_deg\": ");
  ASSERT_NE(at, std::string::npos) << w.output;
  const double declination = std::stod(w.output.substr(at + 19));
  ASSERT_GT(std::abs(declination), 1.0);  // a site where the declination is not negligible
  const auto h =
      run_magfx("heading --calib '" + (dir / "cal.json").string() + "' --in '" +
                (dir / "mag.txt").string() + "' --attitude '" + (dir / "att.txt").string() +
                "' --out '" + (dir / "out.txt").string() + "' --site 60,-100 --date 2026-03-01");
  ASSERT_EQ(h.status, 0) << h.output;
  std::ifstream in(dir / "out.txt");
  std::string line;
  std::getline(in, line);  // the command line
  EXPECT_NE(line.find("(WMM at 60,-100 on 2026-03-01)"), std::string::npos) << line;
  std::getline(in, line);  // the column names
  double heading = NAN;
  in >> heading;
  EXPECT_NEAR(heading, std::fmod(declination + 360.0, 360.0), 1e-6);  // printed to 1e-6
}
