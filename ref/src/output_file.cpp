// Atomic, checked file output (output_file.hpp).
#include "magfx/ref/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <streambuf>
#include <vector>

namespace magfx::ref {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(err));
}

/// A stream buffer over a file descriptor that keeps the first write error (errno).
class fd_buffer : public std::streambuf {
 public:
  fd_buffer() : buf_(std::size_t{1} << 16) { setp(buf_.data(), buf_.data() + buf_.size()); }
  void attach(int fd) { fd_ = fd; }
  [[nodiscard]] int error() const noexcept { return error_; }
  /// Writes out the buffer; false after any error.
  bool drain() {
    const bool ok = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buf_.data(), buf_.data() + buf_.size());
    return ok;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const auto room = epptr() - pptr();
    if (n <= room) {
      std::memcpy(pptr(), s, static_cast<std::size_t>(n));
      pbump(static_cast<int>(n));
      return n;
    }
    // Large writes go straight through, after what is buffered.
    if (!drain() || !write_all(s, static_cast<std::size_t>(n))) return 0;
    return n;
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool write_all(const char* p, std::size_t n) {
    if (error_ != 0) return false;
    while (n > 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        error_ = w < 0 ? errno : EIO;
        return false;
      }
      p += w;
      n -= static_cast<std::size_t>(w);
    }
    return true;
  }
  std::vector<char> buf_;
  int fd_ = -1;
  int error_ = 0;
};

std::atomic<unsigned> temp_counter{0};

}  // namespace

struct output_file::impl {
  fd_buffer buf;
  std::ostream os{&buf};
  int fd = -1;
  std::string target;  ///< the file renamed over (a link's target with link_rule::follow)
  std::string temp;    ///< empty: written in place
  bool committed = false;
  bool failed = false;  ///< a write error was reported: never renamed
};

output_file::output_file(std::string path, link_rule links)
    : path_(std::move(path)), p_(std::make_unique<impl>()) {
  std::error_code ec;
  p_->target = path_;
  const bool is_link = fs::is_symlink(fs::symlink_status(path_, ec));
  if (is_link && links == link_rule::refuse)
    throw std::runtime_error(path_ + ": is a symbolic link; refusing to write through it");
  const fs::file_status st = fs::status(path_, ec);
  if (fs::is_directory(st)) throw std::runtime_error(path_ + ": is a folder, not a file");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    // A device or pipe (/dev/full, /dev/stdout): written in place.
    p_->fd = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (p_->fd < 0) fail(path_, "cannot open for writing", errno);
  } else {
    if (is_link) {  // the file the link names is replaced, the link stays
      p_->target = fs::weakly_canonical(path_, ec).string();
      if (ec) throw std::runtime_error(path_ + ": cannot resolve the link: " + ec.message());
    }
    const fs::path t(p_->target);
    p_->temp =
        (t.parent_path() / ("." + t.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                            "-" + std::to_string(temp_counter++)))
            .string();
    p_->fd = ::open(p_->temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (p_->fd < 0) {
      p_->temp.clear();
      fail(path_, "cannot open for writing", errno);
    }
  }
  p_->buf.attach(p_->fd);
}

output_file::~output_file() {
  if (p_->fd >= 0) ::close(p_->fd);
  if (!p_->committed && !p_->temp.empty()) ::unlink(p_->temp.c_str());
}

std::ostream& output_file::stream() {
  return p_->os;
}

void output_file::write(std::string_view bytes) {
  p_->os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void output_file::close() {
  if (p_->fd < 0) return;
  p_->buf.drain();
  const int fd = p_->fd;
  p_->fd = -1;
  const int rc = ::close(fd);
  const int close_err = errno;
  p_->failed = p_->buf.error() != 0 || rc != 0 || !p_->os;
  if (p_->buf.error() != 0) fail(path_, "write failed", p_->buf.error());
  if (rc != 0) fail(path_, "write failed on close", close_err);
  if (!p_->os) throw std::runtime_error(path_ + ": write failed");
}

void output_file::commit() {
  close();
  if (p_->failed) throw std::runtime_error(path_ + ": write failed");
  if (p_->committed || p_->temp.empty()) {
    p_->committed = true;
    return;
  }
  if (std::rename(p_->temp.c_str(), p_->target.c_str()) != 0)
    fail(path_, "cannot replace with " + p_->temp, errno);
  p_->committed = true;
}

void refuse_output_over_input(const std::string& out_option, const std::string& out,
                              const std::vector<named_input>& inputs) {
  if (out.empty() || out == "-") return;
  for (const named_input& in : inputs) {
    if (in.path.empty() || in.path == "-") continue;
    std::error_code ec;
    if (in.path == out || fs::equivalent(out, in.path, ec))
      throw std::invalid_argument("--" + out_option + " " + out + " is the same file as --" +
                                  in.option + " " + in.path +
                                  ": writing it would replace the input; choose another file");
  }
}

void write_file(const std::string& path, std::string_view text, link_rule links) {
  output_file f(path, links);
  f.write(text);
  f.commit();
}

}  // namespace magfx::ref
