// Pipeline spec JSON: shipped specs load and round-trip; bad specs are refused by key and value.
#include <gtest/gtest.h>

#include <filesystem>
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

struct spec_error_cases {
  const char* from;       // the format's text in canonical default-16
  std::string to_prefix;  // the same up to the frac value
  const char* key;        // its key path
  int width;
};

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

// Issue 15: frac outside the word was accepted (budget then showed 46 degree errors).
TEST(SpecJson, frac_outside_zero_to_width_is_refused_for_every_format_key) {
  const spec_error_cases cases[] = {
      {"\"level\": {\"width\": 25, \"frac\": 9", "\"level\": {\"width\": 25, \"frac\": ", "level",
       25},
      {"\"offset\": {\"width\": 25, \"frac\": 8",
       "\"offset\": {\"width\": 25, \"frac\": ", "offset", 25},
      {"\"coef\": {\"width\": 22, \"frac\": 20",
       "\"coef\": {\"width\": 22, \"frac\": ", "matrix.coef", 22},
      {"\"calibrated\": {\"width\": 30, \"frac\": 12",
       "\"calibrated\": {\"width\": 30, \"frac\": ", "calibrated", 30},
      {"\"trig\": {\"width\": 20, \"frac\": 18",
       "\"trig\": {\"width\": 20, \"frac\": ", "tilt.trig", 20},
      {"\"trig_product\": {\"width\": 20, \"frac\": 18",
       "\"trig_product\": {\"width\": 20, \"frac\": ", "tilt.trig_product", 20},
      {"\"coef\": {\"width\": 21, \"frac\": 4",
       "\"coef\": {\"width\": 21, \"frac\": ", "deviation.coef", 21},
      {"\"trig\": {\"width\": 18, \"frac\": 16",
       "\"trig\": {\"width\": 18, \"frac\": ", "deviation.trig", 18},
  };
  for (const auto& c : cases)
    for (const int frac : {c.width + 1, 40, -10, 1000, -1000}) {
      const std::string e = error_of(default_with(c.from, c.to_prefix + std::to_string(frac)));
      EXPECT_EQ(e, "test.json: " + std::string(c.key) + ".frac: " + std::to_string(frac) +
                       " is outside 0.." + std::to_string(c.width) + " (0 <= frac <= width)")
          << c.key << " " << frac;
    }
  // The library refuses it too, under the field's name, whoever built the spec.
  magfx::fixed::pipeline_spec s = load_spec("default-16");
  s.level.frac = 26;
  EXPECT_THROW(s.validate(), spec_error);
  s.level.frac = 25;
  EXPECT_NO_THROW(s.validate());
}

TEST(SpecJson, duplicate_keys_are_refused_with_their_position) {
  const std::string e =
      error_of(default_with("\"sensors\": 1,", "\"sensors\": 1, \"sensors\": 2,"));
  EXPECT_NE(e.find("test.json: line 4 column"), std::string::npos) << e;
  EXPECT_NE(e.find("duplicate key 'sensors'"), std::string::npos) << e;
  const std::string nested = error_of(
      default_with("\"level\": {\"width\": 25", "\"level\": {\"width\": 24, \"width\": 25"));
  EXPECT_NE(nested.find("duplicate key 'width'"), std::string::npos) << nested;
  // The same key in two different objects is fine (every format has a width).
  EXPECT_EQ(error_of(spec_to_json(load_spec("default-16"))), "(accepted)");
}

TEST(SpecJson, trailing_text_and_truncation_are_told_apart) {
  const std::string once = spec_to_json(load_spec("default-16"));
  const std::string trailing = error_of(once + "\n}\n");
  EXPECT_NE(trailing.find("test.json: trailing characters after the JSON value at line "),
            std::string::npos)
      << trailing;
  EXPECT_EQ(trailing.find("incomplete"), std::string::npos) << trailing;
  const std::string cut = error_of(once.substr(0, once.size() / 2));
  EXPECT_NE(cut.find("test.json: incomplete JSON"), std::string::npos) << cut;
  EXPECT_EQ(error_of("  \n"), "test.json: empty, expected a JSON value");
}

TEST(SpecJson, a_directory_is_named_as_one) {
  const std::string dir = testing::TempDir() + "spec_dir.json";
  std::filesystem::create_directories(dir);
  try {
    load_spec(dir);
    FAIL() << "accepted a directory";
  } catch (const spec_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": cannot open: a directory, not a file (a spec file)");
  }
}

// Issue 15: a newline or "*/" in the name went raw into Verilog comments, hex headers and VCDs.
TEST(SpecJson, name_and_description_are_kept_to_a_safe_character_set) {
  EXPECT_EQ(error_of(default_with("\"name\": \"default-16\"", "\"name\": \"a\\nb\"")),
            "test.json: name 'a\\x0ab': only printable ASCII characters are allowed");
  EXPECT_EQ(error_of(default_with("\"name\": \"default-16\"", "\"name\": \"a*/b\"")),
            "test.json: name 'a*/b': '/*' and '*/' are not allowed (they open and close Verilog "
            "comments)");
  const std::string d = error_of(default_with("\"description\": \"", "\"description\": \"x */ y "));
  EXPECT_NE(d.find("test.json: description 'x */ y "), std::string::npos) << d;
  EXPECT_NE(d.find("'/*' and '*/' are not allowed"), std::string::npos) << d;
  const std::string v = error_of(default_with("\"description\": \"", "\"description\": \"$end "));
  EXPECT_NE(v.find("'$' is not allowed"), std::string::npos) << v;
  const std::string tab = error_of(default_with("\"description\": \"", "\"description\": \"\\t"));
  EXPECT_NE(tab.find("description '\\x09"), std::string::npos) << tab;
  // Every shipped spec passes (names like modes/m0 keep their '/').
  for (const auto& n : magfx::analysis::shipped_spec_names()) EXPECT_NO_THROW(load_spec(n)) << n;
}

TEST(SpecJson, cordic_config_errors_name_the_file_and_the_key) {
  const std::string e =
      error_of(default_with("\"cordic\": {\"iterations\": 22, \"guard_bits\": 10",
                            "\"cordic\": {\"iterations\": 22, \"guard_bits\": 16"));
  EXPECT_EQ(e.rfind("test.json: tilt.cordic.guard_bits: cordic_rotate_config: xy_guard_bits = 16 "
                    "outside",
                    0),
            0U)
      << e;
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
