// $readmemh writing and reading: fixed-width masked words, comments, address marks, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "magfx/vectors/hex_io.hpp"
#include "support/scratch.hpp"

namespace {

using namespace magfx::test_support;
using namespace magfx::vectors;
namespace fs = std::filesystem;

TEST(HexIo, negative_values_are_masked_to_the_width_with_fixed_digit_count) {
  const column c{"v", "input", direction::input, 18, 0, true, "counts", "test"};
  const std::string p = scratch_path("hexio", "mask.hex").string();
  hex_writer w(p, c);
  w.comment("header");
  for (const std::int64_t v : {0, 1, -1, -131072, 131071, 255}) w.put(v);
  const std::string hash = w.finish();
  EXPECT_EQ(file_bytes(p), "// header\n00000\n00001\n3ffff\n20000\n1ffff\n000ff\n");
  EXPECT_EQ(hash, sha256_file(p));
  const hex_file f = read_hex_file(p, c.hex_digits());
  ASSERT_EQ(f.words.size(), 6U);
  EXPECT_EQ(c.from_word(f.words[2]), -1);
  EXPECT_EQ(c.from_word(f.words[3]), -131072);
  EXPECT_EQ(f.lines[0], 2U);
  EXPECT_EQ(f.comments.at(0), "header");
}

TEST(HexIo, every_width_round_trips_through_write_and_read) {
  for (int width = 1; width <= 40; ++width)
    for (const bool is_signed : {true, false}) {
      const column c{"v", "s", direction::output, width, 0, is_signed, "", ""};
      const std::string p = scratch_path("hexio", "rt.hex").string();
      hex_writer w(p, c);
      const std::int64_t lo = is_signed ? -(std::int64_t{1} << (width - 1)) : 0;
      const std::int64_t hi =
          is_signed ? (std::int64_t{1} << (width - 1)) - 1 : (std::int64_t{1} << width) - 1;
      for (const std::int64_t v : {lo, hi, lo / 3, hi / 5}) w.put(v);
      (void)w.finish();
      const hex_file f = read_hex_file(p, c.hex_digits());
      ASSERT_EQ(f.words.size(), 4U);
      EXPECT_EQ(c.from_word(f.words[0]), lo) << width;
      EXPECT_EQ(c.from_word(f.words[1]), hi) << width;
      EXPECT_EQ(c.from_word(f.words[2]), lo / 3) << width;
    }
}

TEST(HexIo, reader_accepts_verilog_comments_underscores_and_contiguous_addresses) {
  const std::string p = scratch_path("hexio", "verilog.hex").string();
  std::ofstream(p) << "// a\n@0\n0a_b /* x\n y */ 0C\n@2 ff // tail\n\n";
  const hex_file f = read_hex_file(p, 4);
  ASSERT_EQ(f.words.size(), 3U);
  EXPECT_EQ(f.words[0], 0xabU);
  EXPECT_EQ(f.words[1], 0xcU);
  EXPECT_EQ(f.words[2], 0xffU);
  EXPECT_EQ(f.lines[2], 5U);
}

TEST(HexIo, reader_names_file_line_and_text_of_a_bad_word) {
  const std::string p = scratch_path("hexio", "bad.hex").string();
  std::ofstream(p) << "// h\n0001\n00x2\n";
  try {
    (void)read_hex_file(p, 4);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p + ":3:"), std::string::npos) << m;
    EXPECT_NE(m.find("00x2"), std::string::npos) << m;
  }
  std::ofstream(p) << "00012\n";
  EXPECT_THROW((void)read_hex_file(p, 4), std::runtime_error);  // too many digits
  std::ofstream(p) << "01\n@5\n02\n";
  EXPECT_THROW((void)read_hex_file(p, 4), std::runtime_error);  // hole
}

}  // namespace
