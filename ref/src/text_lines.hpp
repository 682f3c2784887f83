// The lines of a text input (samples, attitudes), read so that it fails fast and by name: a UTF-8
// byte-order mark at the start is skipped, and UTF-16 or binary input (a NUL byte) is refused at
// the first NUL, so that /dev/zero is not read on and on hunting for a newline.
#pragma once

#include <cstdio>
#include <istream>
#include <stdexcept>
#include <string>

namespace magfx::ref::detail {

class text_lines {
 public:
  text_lines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  /// The next line without its '\n' (false at the end of the input).
  bool next(std::string& line) {
    line.clear();
    std::streambuf* buf = in_.rdbuf();
    int c = buf == nullptr ? EOF : buf->sbumpc();
    if (c == EOF) {
      if (in_.bad()) throw std::runtime_error(name_ + ": read error");
      return false;
    }
    ++number_;
    for (; c != EOF && c != '\n'; c = buf->sbumpc()) {
      if (c == 0) refuse_nul(line);
      line.push_back(static_cast<char>(c));
    }
    if (number_ == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);  // UTF-8 BOM
    return true;
  }
  /// "name:line" of the line last read.
  [[nodiscard]] std::string where() const { return name_ + ":" + std::to_string(number_); }
  [[nodiscard]] std::size_t line() const { return number_; }

 private:
  [[noreturn]] void refuse_nul(const std::string& before) const {
    if (number_ == 1 && (before.starts_with("\xFF\xFE") || before.starts_with("\xFE\xFF")))
      throw std::runtime_error(where() +
                               ": UTF-16 text (byte-order mark): save it as ASCII or UTF-8");
    throw std::runtime_error(where() + ": NUL byte at column " + std::to_string(before.size() + 1) +
                             ": not a text file (UTF-16 or binary data?); samples are ASCII or "
                             "UTF-8 text");
  }

  std::istream& in_;
  std::string name_;
  std::size_t number_ = 0;
};

}  // namespace magfx::ref::detail
