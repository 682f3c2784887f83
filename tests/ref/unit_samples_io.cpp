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

/// The error of reading the file at `path` ("" when it was read).
std::string file_error_of(const std::string& path) {
  try {
    magfx::ref::read_samples(path);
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

// Issue 15's recordings rows: each input below was accepted, misread or badly named.
TEST(SamplesIo, a_column_named_twice_is_refused) {
  EXPECT_EQ(error_of("x,y,z,x\n1,2,3,4\n"),
            "t.txt:1: header names column 'x' twice (fields 1 and 4)");
  EXPECT_EQ(error_of("# c\nX y Z z\n1 2 3 4\n"),
            "t.txt:2: header names column 'z' twice (fields 3 and 4)");
  std::istringstream table("heading,x,Heading\n1,2,3\n");
  EXPECT_THROW(magfx::ref::parse_column_table(table, "s.csv"), std::runtime_error);
}

TEST(SamplesIo, huge_values_name_the_line_not_a_fit_failure) {
  EXPECT_EQ(error_of("1 2 3\n1e308 0 0\n"),
            "t.txt:2: field 1: '1e308': magnitude above 1e+15 (no sensor reads this; is the file's "
            "scale wrong?)");
  EXPECT_NE(error_of("1e300 0 0\n0 1e300 0\n").find("t.txt:1: field 1: '1e300': magnitude"),
            std::string::npos);
  EXPECT_EQ(error_of("1 2 3\n0 0 -1e15\n"), "");  // the limit itself is taken
}

TEST(SamplesIo, beyond_double_is_out_of_range_not_not_a_number) {
  EXPECT_EQ(error_of("1 2 3\n1e400 2 3\n"), "t.txt:2: field 1: '1e400': out of range for a double");
  EXPECT_EQ(error_of("1 2 3\n1 -1e400 3\n"),
            "t.txt:2: field 2: '-1e400': out of range for a double");
}

TEST(SamplesIo, utf8_byte_order_mark_is_skipped) {
  const auto v = parse(
      "\xEF\xBB\xBF"
      "1 2 3\n4 5 6\n");
  ASSERT_EQ(v.size(), 2U);
  EXPECT_EQ(v[0], magfx::ref::vec3(1, 2, 3));
  EXPECT_EQ(parse("\xEF\xBB\xBFx,y,z\n7,8,9\n").at(0), magfx::ref::vec3(7, 8, 9));
  // Only at the start of the file: elsewhere it is a malformed field.
  EXPECT_NE(error_of("1 2 3\n\xEF\xBB\xBF"
                     "4 5 6\n")
                .find("t.txt:2: field 1"),
            std::string::npos);
}

TEST(SamplesIo, utf16_and_nul_bytes_are_refused_at_the_first_nul) {
  const std::string le(
      "\xFF\xFE"
      "1\0 \0"
      "2\0\n\0",
      10);
  EXPECT_EQ(error_of(le), "t.txt:1: UTF-16 text (byte-order mark): save it as ASCII or UTF-8");
  const std::string be(
      "\xFE\xFF\0"
      "1\0 ",
      6);
  EXPECT_EQ(error_of(be), "t.txt:1: UTF-16 text (byte-order mark): save it as ASCII or UTF-8");
  const std::string bare("1 2 3\n4\0 5 6\n", 13);
  EXPECT_EQ(error_of(bare),
            "t.txt:2: NUL byte at column 2: not a text file (UTF-16 or binary data?); samples are "
            "ASCII or UTF-8 text");
}

TEST(SamplesIo, dev_zero_is_refused_without_reading_it) {
  // /dev/zero never ends: the reader must stop at the first NUL, not look for a newline.
  const std::string e = file_error_of("/dev/zero");
  EXPECT_NE(e.find("/dev/zero:1: NUL byte at column 1"), std::string::npos) << e;
}

TEST(SamplesIo, a_long_field_is_shown_cut) {
  const std::string field(5000000, 'a');
  const std::string e = error_of("1 " + field + " 3\n");
  EXPECT_EQ(e, "t.txt:1: field 2: '" + std::string(40, 'a') + "... (5000000 bytes)': not a number");
}

TEST(SamplesIo, a_directory_is_named_as_one) {
  EXPECT_EQ(file_error_of("/"), "/: cannot open: a directory, not a file");
}

TEST(SamplesIo, missing_file_is_named) {
  EXPECT_EQ(file_error_of("/nonexistent/mag.txt"),
            "/nonexistent/mag.txt: cannot open: no such file");
}

}  // namespace
