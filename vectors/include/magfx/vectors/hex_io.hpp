// Writing and reading $readmemh files: `//` comment header, then one fixed-width hex word per line.
// The writer is built for throughput (a 256-entry digit-pair table, one large buffer per file,
// SHA-256 computed on the buffer as it is flushed, no iostreams).
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "magfx/ref/output_file.hpp"
#include "magfx/vectors/column.hpp"
#include "magfx/vectors/sha256.hpp"

namespace magfx::vectors {

namespace detail {
/// "000102..ff": the two hex digits of every byte, built at compile time.
inline constexpr std::array<char, 512> hex_pairs = [] {
  std::array<char, 512> t{};
  constexpr char d[] = "0123456789abcdef";
  for (std::size_t i = 0; i < 256; ++i) {
    t[2 * i] = d[i >> 4];
    t[2 * i + 1] = d[i & 15U];
  }
  return t;
}();
}  // namespace detail

/// A word as messages show it: "0x" and its low 4 * `digits` bits as `digits` lower-case digits.
std::string word_text(std::uint64_t w, int digits);

/// Writes one column's file. Every byte written goes through the SHA-256 as well. The file is a
/// magfx::ref::output_file: it appears under its name only when committed (a failed run leaves
/// none), and a symbolic link in its place is refused.
class hex_writer {
 public:
  /// Opens `path` for writing (std::runtime_error naming it on failure).
  hex_writer(const std::string& path, const column& col);
  ~hex_writer();
  hex_writer(const hex_writer&) = delete;
  hex_writer& operator=(const hex_writer&) = delete;

  /// A header line: "// " + text + "\n" (text must not contain a newline).
  void comment(const std::string& text);
  /// One record: the low `width` bits of v as hex_digits() lower-case digits and a newline.
  void put(std::int64_t v) {
    if (end_ - pos_ < 24) flush_buffer();
    std::uint64_t w = static_cast<std::uint64_t>(v) & mask_;
    char* p = pos_ + digits_;
    *p = '\n';
    int d = digits_;
    while (d >= 2) {  // two digits per table lookup, from the low end
      p -= 2;
      const char* t = detail::hex_pairs.data() + 2 * (w & 0xFFU);
      p[0] = t[0];
      p[1] = t[1];
      w >>= 8;
      d -= 2;
    }
    if (d == 1) *--p = "0123456789abcdef"[w & 0xFU];
    pos_ += digits_ + 1;
  }
  /// Flushes and closes the file (still under its temporary name); returns its SHA-256 (hex).
  /// Throws on a write error.
  std::string close();
  /// Gives the closed file its name.
  void commit() { file_.commit(); }
  /// close() and commit().
  std::string finish();

 private:
  void flush_buffer();

  std::string path_;
  ref::output_file file_;
  std::vector<char> buf_;
  char* pos_ = nullptr;
  char* end_ = nullptr;
  std::uint64_t mask_ = 0;
  int digits_ = 0;
  sha256 hash_;
};

/// A parsed $readmemh file: the words in address order and the line each came from.
struct hex_file {
  std::string path;
  std::vector<std::uint64_t> words;
  std::vector<std::uint32_t> lines;   ///< 1-based source line of each word
  std::vector<std::string> comments;  ///< text of the `//` lines, without the "// "
};

/// Reads a $readmemh file word by word with a bounded buffer (the file's size does not matter):
/// the format and the errors of read_hex_file below.
class hex_reader {
 public:
  /// Opens `path` (std::runtime_error naming it on failure).
  hex_reader(const std::string& path, int max_digits = 16);
  ~hex_reader();
  hex_reader(const hex_reader&) = delete;
  hex_reader& operator=(const hex_reader&) = delete;

  /// The next word and its 1-based line; false at the end of the file. Throws
  /// std::runtime_error naming the file, line and text on a format error.
  bool next(std::uint64_t& word, std::uint32_t& line);
  /// Words read so far.
  [[nodiscard]] std::uint64_t words() const noexcept { return words_; }
  /// Collect the `//` comment lines (off by default).
  void keep_comments(bool on) noexcept { keep_comments_ = on; }
  [[nodiscard]] const std::vector<std::string>& comments() const noexcept { return comments_; }

 private:
  bool refill();
  bool line_in_buffer();
  std::uint64_t parse_word(bool addr);
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  std::FILE* f_ = nullptr;
  int max_digits_ = 16;
  std::string text_;  // unparsed text from pos_ on: at least up to the end of the current line
  std::size_t pos_ = 0;
  bool eof_ = false, keep_comments_ = false;
  std::uint32_t line_ = 1;
  std::uint64_t words_ = 0;
  std::string last_token_;
  std::vector<std::string> comments_;
};

/// Reads a $readmemh file: `//` and `/* */` comments, blanks, `@addr` address jumps (hex, word
/// addresses; only forward or contiguous use is accepted), hex words of at most `max_digits`
/// digits. Underscores inside words are allowed (Verilog). Throws std::runtime_error naming the
/// file, line and text for anything else (x/z digits, over-long words, holes left by `@`).
hex_file read_hex_file(const std::string& path, int max_digits = 16);

}  // namespace magfx::vectors
