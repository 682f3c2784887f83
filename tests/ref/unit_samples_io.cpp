// read_samples: formats accepted, and every refusal names file, line, field and value.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "magfx/ref/samples_io.hpp"

namespace {

using magfx::ref::parse_samples;

std::vector<magfx::ref::vec3> parse(const std::string& text) {
  std::istringstream in(text);
  return parse_samples(in, "t.txt");
}

// The message of the error parse throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SamplesIo, reads_space_and_comma_separated_with_comments) {
  const auto v = parse("# a comment\n1 2 3\n\n4,5,6  # trailing\n 7 , 8 ,9\n-1e3\t+2.5 0\n");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[1], magfx::ref::vec3(4, 5, 6));
  EXPECT_EQ(v[2], magfx::ref::vec3(7, 8, 9));
  EXPECT_EQ(v[3], magfx::ref::vec3(-1000, 2.5, 0));
}

TEST(SamplesIo, header_naming_xyz_selects_those_columns) {
  const auto v = parse("t_s,x,y,z\n0.1,1,2,3\n0.2,4,5,6\n");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], magfx::ref::vec3(1, 2, 3));
  const auto w = parse("Z Y X\n3 2 1\n");  // any order, any case
  EXPECT_EQ(w[0], magfx::ref::vec3(1, 2, 3));
}

TEST(SamplesIo, three_field_header_without_names_is_skipped) {
  EXPECT_EQ(parse("mx my mz\n1 2 3\n").size(), 1u);
}

TEST(SamplesIo, empty_file_is_refused) {
  EXPECT_EQ(error_of(""), "t.txt: no samples (empty file)");
  EXPECT_EQ(error_of("# only a comment\n\n"), "t.txt: no samples (empty file)");
  EXPECT_EQ(error_of("x,y,z\n"), "t.txt: no samples (header only)");
}

TEST(SamplesIo, nan_and_inf_are_refused_with_line_field_and_value) {
  EXPECT_EQ(error_of("1 2 3\n4 nan 6\n"), "t.txt:2: field 2: 'nan': not a finite number");
  EXPECT_EQ(error_of("1 2 3\n4 5 -inf\n"), "t.txt:2: field 3: '-inf': not a finite number");
}

TEST(SamplesIo, malformed_line_reports_its_number) {
  EXPECT_EQ(error_of("1 2 3\n1 2 3\n# c\n1 2x 3\n"), "t.txt:4: field 2: '2x': not a number");
  EXPECT_EQ(error_of("1 2 3\n4 5\n"), "t.txt:2: expected 3 fields, found 2");
  EXPECT_EQ(error_of("1 2 3\n4 5 6 7\n"), "t.txt:2: expected 3 fields, found 4");
  EXPECT_EQ(error_of("1,,3\n"), "t.txt:1: field 2: '': not a number");
}

TEST(SamplesIo, four_columns_need_a_header_naming_xyz) {
  EXPECT_NE(error_of("0.1 1 2 3\n").find("t.txt:1: expected 3 fields (x y z), found 4"),
            std::string::npos);
  EXPECT_NE(error_of("a,b,c,d\n1,2,3,4\n").find("t.txt:1: header has 4 fields"), std::string::npos);
}

TEST(SamplesIo, unread_columns_are_still_checked) {
  EXPECT_EQ(error_of("t,x,y,z\nabc,1,2,3\n"), "t.txt:2: field 1: 'abc': not a number");
}

TEST(SamplesIo, missing_file_is_named) {
  try {
    magfx::ref::read_samples("/nonexistent/mag.txt");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/mag.txt: cannot open: no such file");
  }
}

}  // namespace
