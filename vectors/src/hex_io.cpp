// $readmemh writer and reader.
#include "magfx/vectors/hex_io.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace magfx::vectors {

namespace {
constexpr std::size_t buffer_bytes = std::size_t{1} << 18;

// Value of a hex digit, -1 for any other character.
int hexval(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

hex_writer::hex_writer(const std::string& path, const column& col)
    : path_(path), buf_(buffer_bytes), mask_(col.mask()), digits_(col.hex_digits()) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot open for writing");
  pos_ = buf_.data();
  end_ = buf_.data() + buf_.size();
}

hex_writer::~hex_writer() {
  if (f_ != nullptr) std::fclose(f_);
}

void hex_writer::comment(const std::string& text) {
  const std::string line = "// " + text + "\n";
  if (static_cast<std::size_t>(end_ - pos_) < line.size()) flush_buffer();
  if (line.size() > buf_.size()) throw std::runtime_error(path_ + ": header line too long");
  std::memcpy(pos_, line.data(), line.size());
  pos_ += line.size();
}

void hex_writer::flush_buffer() {
  const auto n = static_cast<std::size_t>(pos_ - buf_.data());
  if (n == 0) return;
  hash_.update(buf_.data(), n);
  if (std::fwrite(buf_.data(), 1, n, f_) != n) throw std::runtime_error(path_ + ": write failed");
  pos_ = buf_.data();
}

std::string hex_writer::finish() {
  flush_buffer();
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (rc != 0) throw std::runtime_error(path_ + ": write failed on close");
  return hash_.hex_digest();
}

hex_file read_hex_file(const std::string& path, int max_digits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  hex_file out;
  out.path = path;
  std::uint32_t line = 1;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
  };
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f') {
      ++i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      std::size_t e = text.find('\n', i);
      if (e == std::string::npos) e = n;
      std::size_t b = i + 2;
      if (b < e && text[b] == ' ') ++b;
      out.comments.emplace_back(text.substr(b, e - b));
      i = e;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      const std::size_t e = text.find("*/", i + 2);
      if (e == std::string::npos) fail("unterminated /* comment");
      for (std::size_t k = i; k < e; ++k) line += text[k] == '\n' ? 1U : 0U;
      i = e + 2;
    } else {
      const bool addr = c == '@';
      if (addr) ++i;
      std::uint64_t v = 0;
      int digits = 0;
      const std::size_t start = i;
      while (i < n && text[i] != '\n' && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' &&
             !(text[i] == '/' && i + 1 < n && (text[i + 1] == '/' || text[i + 1] == '*'))) {
        const char d = text[i];
        if (d != '_') {
          const int h = hexval(d);
          if (h < 0) {
            std::size_t e = start;
            while (e < n && text[e] != '\n' && text[e] != ' ' && text[e] != '\t') ++e;
            fail(std::string("'")
                     .append(text, start, e - start)
                     .append("' is not a hex word (digit '")
                     .append(1, d)
                     .append("')"));
          }
          if (++digits > max_digits)
            fail(std::string("'")
                     .append(text, start, static_cast<std::size_t>(digits))
                     .append("...' has more than ")
                     .append(std::to_string(max_digits))
                     .append(" hex digits"));
          v = (v << 4) | static_cast<std::uint64_t>(h);
        }
        ++i;
      }
      if (digits == 0) fail(addr ? "'@' without an address" : "empty word");
      if (addr) {
        if (v != out.words.size())
          fail("address @" + text.substr(start, i - start) + " is not the next word (" +
               std::to_string(out.words.size()) + "): holes and overwrites are not supported");
        continue;
      }
      out.words.push_back(v);
      out.lines.push_back(line);
    }
  }
  return out;
}

}  // namespace magfx::vectors
