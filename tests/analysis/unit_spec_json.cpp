// Pipeline spec JSON: shipped specs load and round-trip; bad specs are refused by key and value.
#include <gtest/gtest.h>

#include <string>

#include "magfx/analysis/spec_json.hpp"

namespace {

using magfx::analysis::load_spec;
using magfx::analysis::parse_spec;
using magfx::analysis::spec_to_json;
using magfx::fixed::spec_error;

std::string error_of(const std::string& text) {
  try {
    parse_spec(text, "test.json");
  } catch (const spec_error& e) {
    return e.what();
  }
  return "(accepted)";
}

/// default-16 with one substring replaced: the way each bad spec below is made.
std::string default_with(const std::string& from, const std::string& to) {
  std::string s = spec_to_json(load_spec("default-16"));
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

TEST(SpecJson, shipped_specs_exist_and_load) {
  const auto names = magfx::analysis::shipped_spec_names();
  for (const char* n : {"default-16", "low-power-12", "precise-24"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  for (const auto& n : names) EXPECT_EQ(load_spec(n).name, n);
}

TEST(SpecJson, canonical_json_round_trips) {
  for (const auto& n : magfx::analysis::shipped_spec_names()) {
    const std::string once = spec_to_json(load_spec(n));
    EXPECT_EQ(spec_to_json(parse_spec(once)), once) << n;
  }
}

TEST(SpecJson, unknown_key_is_named) {
  const std::string e =
      error_of(default_with("\"level\": {\"width\"", "\"level\": {\"widht\": 3, \"width\""));
  EXPECT_NE(e.find("test.json: level.widht: unknown key"), std::string::npos) << e;
}

TEST(SpecJson, missing_key_is_named) {
  const std::string e = error_of(default_with("\"sensors\": 1,", ""));
  EXPECT_NE(e.find("test.json: sensors: missing"), std::string::npos) << e;
}

TEST(SpecJson, width_out_of_range_is_named_with_value) {
  const std::string e =
      error_of(default_with("\"level\": {\"width\": 25", "\"level\": {\"width\": 70"));
  EXPECT_NE(e.find("level"), std::string::npos) << e;
  EXPECT_NE(e.find("70"), std::string::npos) << e;
}

TEST(SpecJson, unknown_rounding_mode_lists_the_valid_ones) {
  const std::string e = error_of(default_with("\"half_to_even\"", "\"nearest\""));
  EXPECT_NE(e.find("'nearest' is not one of"), std::string::npos) << e;
  EXPECT_NE(e.find("half_to_odd"), std::string::npos) << e;
}

TEST(SpecJson, inconsistent_trig_format_is_refused) {
  const std::string e = error_of(default_with("\"trig\": {\"width\": 20, \"frac\": 18",
                                              "\"trig\": {\"width\": 20, \"frac\": 19"));
  EXPECT_NE(e.find("tilt.trig"), std::string::npos) << e;
}

TEST(SpecJson, syntax_error_reports_line_and_column) {
  const std::string e = error_of("{\n  \"name\": \"x\",\n  oops\n}");
  EXPECT_NE(e.find("test.json: line 3"), std::string::npos) << e;
}

TEST(SpecJson, wrong_type_is_named) {
  const std::string e = error_of(default_with("\"sensors\": 1", "\"sensors\": \"one\""));
  EXPECT_NE(e.find("sensors: '\"one\"' is not an integer"), std::string::npos) << e;
}

TEST(SpecJson, unknown_spec_name_lists_shipped_ones) {
  try {
    load_spec("default-17");
    FAIL() << "accepted";
  } catch (const spec_error& e) {
    EXPECT_NE(std::string(e.what()).find("default-16"), std::string::npos) << e.what();
  }
}

}  // namespace
