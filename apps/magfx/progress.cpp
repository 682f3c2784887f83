// The one progress line of the magfx commands (progress.hpp).
#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <utility>

namespace magfx::app {

progress_line::progress_line(std::string label, std::string unit, std::chrono::milliseconds delay)
    : label_(std::move(label)), unit_(std::move(unit)), delay_(delay) {}

void progress_line::operator()(std::uint64_t done, std::uint64_t total) {
  const auto now = std::chrono::steady_clock::now();
  if (done >= total) {
    if (shown_) draw(done, total);
    finish();
    return;
  }
  if (now - start_ < delay_ || now - last_ < std::chrono::milliseconds(500)) return;
  last_ = now;
  draw(done, total);
}

void progress_line::draw(std::uint64_t done, std::uint64_t total) {
  shown_ = true;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r  %s: %llu / %llu %s (%.0f %%", label_.c_str(),
               static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
               unit_.c_str(), 100.0 * static_cast<double>(done) / static_cast<double>(total));
  if (seconds > 0)
    std::fprintf(stderr, ", %.3g %s/s", static_cast<double>(done) / seconds, unit_.c_str());
  std::fprintf(stderr, ")");
  std::fflush(stderr);
}

void progress_line::finish() {
  if (shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

std::shared_ptr<progress_line> progress_for(const std::string& label, const std::string& unit,
                                            bool asked) {
  if (asked) return std::make_shared<progress_line>(label, unit, std::chrono::milliseconds(0));
  if (isatty(fileno(stderr)) != 0) return std::make_shared<progress_line>(label, unit);
  return nullptr;
}

std::function<std::function<void(std::uint64_t, std::uint64_t)>(const std::string&)> progress_lines(
    const std::string& unit) {
  return [unit](const std::string& label) {
    auto line = std::make_shared<progress_line>(label, unit);
    return [line](std::uint64_t done, std::uint64_t total) { (*line)(done, total); };
  };
}

}  // namespace magfx::app
