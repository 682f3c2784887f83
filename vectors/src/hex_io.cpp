// $readmemh writer and reader.
#include "magfx/vectors/hex_io.hpp"

#include <cstring>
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

std::string word_text(std::uint64_t w, int digits) {
  std::string s(static_cast<std::size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i, w >>= 4)
    s[static_cast<std::size_t>(i)] = "0123456789abcdef"[w & 15U];
  return "0x" + s;
}

hex_writer::hex_writer(const std::string& path, const column& col)
    : path_(path),
      file_(path, ref::link_rule::refuse),
      buf_(buffer_bytes),
      mask_(col.mask()),
      digits_(col.hex_digits()) {
  pos_ = buf_.data();
  end_ = buf_.data() + buf_.size();
}

hex_writer::~hex_writer() = default;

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
  file_.write(std::string_view(buf_.data(), n));
  pos_ = buf_.data();
}

std::string hex_writer::close() {
  flush_buffer();
  file_.close();
  return hash_.hex_digest();
}

std::string hex_writer::finish() {
  std::string h = close();
  commit();
  return h;
}

hex_reader::hex_reader(const std::string& path, int max_digits)
    : path_(path), max_digits_(max_digits) {
  f_ = std::fopen(path.c_str(), "rb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot open for reading");
}

hex_reader::~hex_reader() {
  if (f_ != nullptr) std::fclose(f_);
}

bool hex_reader::refill() {
  if (eof_) return false;
  text_.erase(0, pos_);
  pos_ = 0;
  const std::size_t old = text_.size();
  text_.resize(old + buffer_bytes);
  const std::size_t got = std::fread(text_.data() + old, 1, buffer_bytes, f_);
  text_.resize(old + got);
  if (got < buffer_bytes) {
    if (std::ferror(f_) != 0) throw std::runtime_error(path_ + ": read error");
    eof_ = true;
  }
  return got > 0;
}

void hex_reader::fail(const std::string& what) const {
  throw std::runtime_error(path_ + ":" + std::to_string(line_) + ": " + what);
}

// The text up to the end of the current line is in text_ (or the file ends), so a word or a
// `//` comment is never cut by the block boundary; a /* comment reads on until its end.
bool hex_reader::line_in_buffer() {
  while (text_.find('\n', pos_) == std::string::npos)
    if (!refill()) return pos_ < text_.size();
  return true;
}

bool hex_reader::next(std::uint64_t& word, std::uint32_t& line) {
  const std::string& text = text_;
  for (;;) {
    if (pos_ >= text.size() && !refill()) return false;
    if (!line_in_buffer()) return false;
    std::size_t& i = pos_;
    const std::size_t n = text.size();
    const char c = text[i];
    if (c == '\n') {
      ++line_;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f') {
      ++i;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      std::size_t e = text.find('\n', i);
      if (e == std::string::npos) e = n;
      std::size_t b = i + 2;
      if (b < e && text[b] == ' ') ++b;
      if (keep_comments_) comments_.emplace_back(text.substr(b, e - b));
      i = e;
    } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      std::size_t e = std::string::npos;
      while ((e = text_.find("*/", i + 2)) == std::string::npos)
        if (!refill()) fail("unterminated /* comment");
      for (std::size_t k = i; k < e; ++k) line_ += text[k] == '\n' ? 1U : 0U;
      i = e + 2;
    } else {
      const bool addr = c == '@';
      const std::uint64_t v = parse_word(addr);
      if (addr) {
        if (v != words_)
          fail("address @" + last_token_ + " is not the next word (" + std::to_string(words_) +
               "): holes and overwrites are not supported");
        continue;
      }
      ++words_;
      word = v;
      line = line_;
      return true;
    }
  }
}

std::uint64_t hex_reader::parse_word(bool addr) {
  const std::string& text = text_;
  std::size_t& i = pos_;
  const std::size_t n = text.size();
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
      if (++digits > max_digits_)
        fail(std::string("'")
                 .append(text, start, static_cast<std::size_t>(digits))
                 .append("...' has more than ")
                 .append(std::to_string(max_digits_))
                 .append(" hex digits"));
      v = (v << 4) | static_cast<std::uint64_t>(h);
    }
    ++i;
  }
  if (digits == 0) fail(addr ? "'@' without an address" : "empty word");
  last_token_ = text.substr(start, i - start);
  return v;
}

hex_file read_hex_file(const std::string& path, int max_digits) {
  hex_reader r(path, max_digits);
  r.keep_comments(true);
  hex_file out;
  out.path = path;
  std::uint64_t w = 0;
  std::uint32_t line = 0;
  while (r.next(w, line)) {
    out.words.push_back(w);
    out.lines.push_back(line);
  }
  out.comments = r.comments();
  return out;
}

}  // namespace magfx::vectors
