// Tests of the command-line site and the field at a site and date (magfx/ref/wmm_site.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "magfx/ref/wmm_site.hpp"

using namespace magfx::ref;

namespace {
std::string refusal(const std::string& text) {
  try {
    parse_site(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(WmmSite, parses_latitude_longitude_and_optional_altitude) {
  const geodetic_site a = parse_site("48.1,-11.6");
  EXPECT_EQ(a.latitude_deg, 48.1);
  EXPECT_EQ(a.longitude_deg, -11.6);
  EXPECT_EQ(a.altitude_km, 0.0);
  const geodetic_site b = parse_site("+1,2,0.5");
  EXPECT_EQ(b.altitude_km, 0.5);
  EXPECT_EQ(to_string(b), "1,2,0.5");
}

TEST(WmmSite, malformed_sites_are_refused_naming_the_part) {
  EXPECT_EQ(refusal("48"), "site '48': expected LAT,LON or LAT,LON,ALT_KM (degrees, km)");
  EXPECT_EQ(refusal("1,2,3,4"), "site '1,2,3,4': expected LAT,LON or LAT,LON,ALT_KM (degrees, km)");
  EXPECT_EQ(refusal("north,2"), "site 'north,2': latitude 'north' is not a number");
  EXPECT_EQ(refusal("1,"), "site '1,': longitude '' is not a number");
  EXPECT_EQ(refusal("1,2,3km"), "site '1,2,3km': altitude '3km' is not a number");
  // The one number parser of ref/number_text.hpp: range and finiteness named apart.
  EXPECT_EQ(refusal("1e400,2"), "site '1e400,2': latitude '1e400' is out of range for a double");
  EXPECT_EQ(refusal("nan,2"), "site 'nan,2': latitude 'nan' is not a finite number");
  EXPECT_EQ(refusal("1,-inf"), "site '1,-inf': longitude '-inf' is not a finite number");
}

TEST(WmmSite, field_at_uses_the_model_covering_the_date) {
  const calendar_date d2022 = parse_date("2022-06-01"), d2027 = parse_date("2027-06-01");
  const site_field a = field_at(MAGFX_DATA_DIR "/wmm", {45, 10, 0}, d2022);
  const site_field b = field_at(MAGFX_DATA_DIR "/wmm", {45, 10, 0}, d2027);
  EXPECT_EQ(a.model, "WMM-2020");
  EXPECT_EQ(b.model, "WMM-2025");
  // The field is the model's at that site: H and F from X, Y, Z, as wmm_field gives them.
  EXPECT_NEAR(b.field.total_nt, std::hypot(b.field.horizontal_nt, b.field.z_nt), 1e-9);
  EXPECT_NE(field_text(b).find("WMM-2025 at 45,10,0"), std::string::npos) << field_text(b);
  EXPECT_NE(field_json(b).find("\"zone\": \"usable\""), std::string::npos) << field_json(b);
  EXPECT_THROW(field_at(MAGFX_DATA_DIR "/wmm", {45, 10, 0}, parse_date("2035-01-01")),
               std::invalid_argument);
}
