// Unit tests of the World Magnetic Model synthesis: every official test point of the shipped
// data/wmm/test-values.csv to its printed rounding, the refusals (dates outside the validity
// window, malformed dates, sites out of range), the compass zones and the decimal-year helper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/ref/wmm.hpp"

using namespace magfx::ref;

namespace {
const std::vector<wmm_model>& models() {
  static const std::vector<wmm_model> loaded = load_wmm_models(MAGFX_DATA_DIR "/wmm");
  return loaded;
}

const wmm_model& model_named(const std::string& name) {
  for (const wmm_model& m : models())
    if (m.name == name) return m;
  throw std::runtime_error("no model " + name);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  return cells;
}

int printed_decimals(const std::string& text) {
  const std::size_t dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

// Half a unit in the last printed digit, but never finer than the official rounding (0.1 nT,
// 0.01 degree), plus a margin for the double-precision sums. The WMM-2025 rows print six decimals
// of nT, more than the reference computation behind them resolves: an independent 30-digit
// evaluation of the same equations agrees with this synthesis to 1e-9 nT and differs from those
// digits by up to 1e-3 nT (docs/wmm.md), so they are held to 1e-3 nT separately below.
double printed_tolerance(const std::string& text, double official_rounding) {
  return std::max(0.5 * std::pow(10.0, -printed_decimals(text)), 0.5 * official_rounding) + 1e-9;
}

std::string error_of(auto&& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// The CSV's columns: date, alt, lat, lon, x, y, z, h, f, incl, decl, gv (grid variation: unused).
constexpr int kYear = 0, kAlt = 1, kLat = 2, kLon = 3, kX = 4, kIncl = 9, kDecl = 10;
}  // namespace

TEST(Wmm, ships_wmm_2020_and_wmm_2025_with_their_windows) {
  ASSERT_EQ(models().size(), 2u);
  EXPECT_EQ(models()[0].describe(), "WMM-2020 (valid 2019-12-10 .. 2024-12-10)");
  EXPECT_EQ(models()[1].describe(), "WMM-2025 (valid 2024-11-13 .. 2029-11-13)");
  for (const wmm_model& m : models()) EXPECT_EQ(m.n_max, 12);
}

// Each row is checked against the newest shipped model covering its year; the WMM-2015 rows
// (2015..2019) have no shipped model and are skipped, counted and reported.
TEST(Wmm, agrees_with_every_official_test_value_to_its_printed_rounding) {
  std::ifstream in(MAGFX_DATA_DIR "/wmm/test-values.csv");
  ASSERT_TRUE(in) << "cannot open data/wmm/test-values.csv";
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "date,alt,lat,lon,x,y,z,h,f,incl,decl,gv");
  int checked = 0, skipped_wmm2015 = 0, rows_2020_to_2029 = 0;
  double worst_nt = 0.0, worst_six_decimal_nt = 0.0, worst_deg = 0.0;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = split(line);
    ASSERT_EQ(c.size(), 12u) << line;
    const double year = std::stod(c[kYear]);
    if (year >= 2020.0 && year <= 2029.5) ++rows_2020_to_2029;
    if (year < 2020.0) {
      ++skipped_wmm2015;
      continue;
    }
    const geodetic_site site{std::stod(c[kLat]), std::stod(c[kLon]), std::stod(c[kAlt])};
    const geomagnetic_field b = wmm_field(model_covering(models(), year), site, year);
    const double field[5] = {b.x_nt, b.y_nt, b.z_nt, b.horizontal_nt, b.total_nt};
    const char* names[5] = {"X", "Y", "Z", "H", "F"};
    for (int k = 0; k < 5; ++k) {
      const std::string& printed = c[static_cast<std::size_t>(kX) + static_cast<std::size_t>(k)];
      const double error = std::abs(field[k] - std::stod(printed));
      EXPECT_LE(error, printed_tolerance(printed, 0.1)) << names[k] << ": " << line;
      worst_nt = std::max(worst_nt, error);
      if (printed_decimals(printed) == 6)
        worst_six_decimal_nt = std::max(worst_six_decimal_nt, error);
    }
    EXPECT_NEAR(b.inclination_deg, std::stod(c[kIncl]), printed_tolerance(c[kIncl], 0.01)) << line;
    EXPECT_NEAR(b.declination_deg, std::stod(c[kDecl]), printed_tolerance(c[kDecl], 0.01)) << line;
    worst_deg = std::max({worst_deg, std::abs(b.inclination_deg - std::stod(c[kIncl])),
                          std::abs(b.declination_deg - std::stod(c[kDecl]))});
    ++checked;
  }
  std::printf(
      "checked %d rows (WMM-2020, WMM-2025), skipped %d WMM-2015 rows; worst |error| %.3g nT "
      "(%.3g nT on the six-decimal rows), %.3g deg\n",
      checked, skipped_wmm2015, worst_nt, worst_six_decimal_nt, worst_deg);
  EXPECT_EQ(checked, rows_2020_to_2029);
  EXPECT_EQ(checked, 200);
  EXPECT_EQ(skipped_wmm2015, 13);
  EXPECT_LT(worst_six_decimal_nt, 1e-3);
}

TEST(Wmm, refuses_dates_outside_the_validity_window_naming_date_and_window) {
  const wmm_model& wmm2025 = model_named("WMM-2025");
  const geodetic_site site{45.0, 10.0, 0.0};
  EXPECT_EQ(error_of([&] { wmm_field(wmm2025, site, parse_date("2030-01-01")); }),
            "wmm_field: date 2030-01-01 is outside the validity window of WMM-2025 (valid "
            "2024-11-13 .. 2029-11-13)");
  EXPECT_EQ(error_of([&] { wmm_field(wmm2025, site, 2024.5); }),
            "wmm_field: date 2024.500 (decimal year) is outside the validity window of WMM-2025 "
            "(valid 2024-11-13 .. 2029-11-13)");
  EXPECT_EQ(error_of([&] { wmm_field(wmm2025, site, parse_date("2024-11-12")); }).substr(0, 27),
            "wmm_field: date 2024-11-12 ");
  EXPECT_NO_THROW(wmm_field(wmm2025, site, parse_date("2024-11-13")));
  EXPECT_NO_THROW(wmm_field(wmm2025, site, parse_date("2029-11-13")));
  EXPECT_NE(error_of([&] {
              wmm_field(model_named("WMM-2020"), site, 2025.0);
            }).find("WMM-2020 (valid 2019-12-10 .. 2024-12-10)"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              model_covering(models(), 2031.0);
            }).find("decimal year 2031.000 is outside every World Magnetic Model loaded"),
            std::string::npos);
  EXPECT_THROW(wmm_field(wmm2025, site, NAN), std::invalid_argument);
}

TEST(Wmm, model_covering_prefers_the_newest_model_in_the_overlap) {
  EXPECT_EQ(model_covering(models(), 2024.5).name, "WMM-2020");
  EXPECT_EQ(model_covering(models(), decimal_year("2024-12-01")).name, "WMM-2025");
  EXPECT_EQ(model_covering(models(), 2029.5).name, "WMM-2025");
}

TEST(Wmm, refuses_malformed_dates_naming_the_problem) {
  EXPECT_EQ(error_of([] { parse_date("2026/01/01"); }), "date '2026/01/01': expected YYYY-MM-DD");
  EXPECT_EQ(error_of([] { parse_date("26-01-01"); }), "date '26-01-01': expected YYYY-MM-DD");
  EXPECT_EQ(error_of([] { parse_date("2026-1a-01"); }), "date '2026-1a-01': expected YYYY-MM-DD");
  EXPECT_EQ(error_of([] { parse_date(""); }), "date '': expected YYYY-MM-DD");
  EXPECT_EQ(error_of([] { parse_date("2026-13-01"); }), "date '2026-13-01': month must be 01..12");
  EXPECT_EQ(error_of([] { parse_date("2026-02-29"); }),
            "date '2026-02-29': day must be 01..28 in that month");
  EXPECT_EQ(error_of([] { parse_date("2026-04-00"); }),
            "date '2026-04-00': day must be 01..30 in that month");
  EXPECT_EQ(error_of([] { parse_date("1899-12-31"); }),
            "date '1899-12-31': year outside 1900..2100");
  EXPECT_EQ(error_of([] {
              decimal_year(calendar_date{2026, 0, 1});
            }),
            "date '2026-00-01': month must be 01..12");
  EXPECT_NO_THROW(parse_date("2028-02-29"));
  EXPECT_THROW(parse_date("2100-02-29"), std::invalid_argument);  // not a leap year
}

TEST(Wmm, decimal_year_counts_days_from_1_january) {
  EXPECT_EQ(decimal_year("2025-01-01"), 2025.0);
  EXPECT_EQ(decimal_year("2024-07-02"), 2024.5);  // day 184 of 366
  EXPECT_DOUBLE_EQ(decimal_year("2027-12-31"), 2027.0 + 364.0 / 365.0);
  EXPECT_DOUBLE_EQ(decimal_year("2000-03-01"), 2000.0 + 60.0 / 366.0);
  EXPECT_EQ(to_string(parse_date("2026-03-09")), "2026-03-09");
}

TEST(Wmm, refuses_sites_out_of_range_naming_the_coordinate) {
  const wmm_model& m = model_named("WMM-2025");
  EXPECT_EQ(error_of([&] {
              wmm_field(m, {91.0, 0.0, 0.0}, 2026.0);
            }),
            "wmm_field: latitude 91 is not in -90..90 degrees (geodetic, north positive)");
  EXPECT_NE(error_of([&] {
              wmm_field(m, {-90.5, 0.0, 0.0}, 2026.0);
            }).find("latitude -90.5"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              wmm_field(m, {NAN, 0.0, 0.0}, 2026.0);
            }).find("latitude nan"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              wmm_field(m, {0.0, INFINITY, 0.0}, 2026.0);
            }).find("longitude inf"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              wmm_field(m, {0.0, 0.0, 2000.0}, 2026.0);
            }).find("altitude 2000"),
            std::string::npos);
  wmm_model truncated = m;
  truncated.h_dot.pop_back();
  EXPECT_THROW(wmm_field(truncated, {0.0, 0.0, 0.0}, 2026.0), std::invalid_argument);
}

// Near the north magnetic pole the horizontal field, which a compass needs, fades: the official
// test points at 89N 121W (H 1504 nT) and 80N 96W (H 2164 nT) for 2025.0 fall in NOAA's blackout
// and caution zones; an equatorial site is usable.
TEST(Wmm, flags_blackout_and_caution_zones_near_the_magnetic_pole) {
  const wmm_model& m = model_named("WMM-2025");
  const geomagnetic_field pole = wmm_field(m, {89.0, -121.0, 28.0}, 2025.0);
  EXPECT_LT(pole.horizontal_nt, 2000.0);
  EXPECT_EQ(pole.zone, compass_zone::blackout);
  const geomagnetic_field arctic = wmm_field(m, {80.0, -96.0, 48.0}, 2025.0);
  EXPECT_GT(arctic.horizontal_nt, 2000.0);
  EXPECT_EQ(arctic.zone, compass_zone::caution);
  EXPECT_EQ(wmm_field(m, {0.0, 120.0, 0.0}, 2025.0).zone, compass_zone::usable);
  EXPECT_EQ(compass_zone_of(1999.9), compass_zone::blackout);
  EXPECT_EQ(compass_zone_of(2000.0), compass_zone::caution);
  EXPECT_EQ(compass_zone_of(5999.9), compass_zone::caution);
  EXPECT_EQ(compass_zone_of(6000.0), compass_zone::usable);
  EXPECT_STREQ(to_string(compass_zone::blackout), "blackout");
}

// The Legendre functions carry cos^m phi' factored out, so the geographic pole itself is finite
// and continuous with its neighbourhood (the 1 / cos phi' of Y' never divides by zero).
TEST(Wmm, is_finite_and_continuous_at_the_geographic_poles) {
  const wmm_model& m = model_named("WMM-2025");
  for (double lat : {90.0, -90.0}) {
    const geomagnetic_field at = wmm_field(m, {lat, 30.0, 0.0}, 2026.0);
    const geomagnetic_field near =
        wmm_field(m, {lat - std::copysign(1e-7, lat), 30.0, 0.0}, 2026.0);
    EXPECT_TRUE(std::isfinite(at.x_nt) && std::isfinite(at.y_nt) && std::isfinite(at.z_nt));
    EXPECT_NEAR(at.x_nt, near.x_nt, 1e-3);
    EXPECT_NEAR(at.y_nt, near.y_nt, 1e-3);
    EXPECT_NEAR(at.z_nt, near.z_nt, 1e-3);
  }
}

TEST(Wmm, model_file_errors_name_file_and_key) {
  auto message = [](const std::string& text) {
    try {
      parse_wmm_model(text, "m.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"epoch": 2025})"), "m.json: key 'name': missing");
  EXPECT_EQ(message(R"({"name": "x", "epoch": 2025, "n_max": 1, "n_max_sec_var": 1,
                        "main_field_coeff_g": [0, 1]})"),
            "m.json: key 'main_field_coeff_g': expected an array of 3 numbers");
  EXPECT_NE(message("{").find("m.json: incomplete JSON"), std::string::npos);
  EXPECT_THROW(read_wmm_model("/nonexistent/wmm.json"), std::runtime_error);
  EXPECT_THROW(load_wmm_models("/nonexistent"), std::runtime_error);
}
