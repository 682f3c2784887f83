// What every libFuzzer harness of tests/fuzz shares: the refusal rule and a scratch file for the
// readers that take a path.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

namespace magfx::fuzz {

/// The fuzz input as text.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `read` on one input. A refusal with a message (std::runtime_error, std::invalid_argument:
/// the readers' documented errors) is a correct outcome; an empty message is not (the user must be
/// told what is wrong). Anything else that escapes (std::logic_error from a bad index,
/// std::bad_alloc, a crash, a sanitizer report) is left to libFuzzer to report as a finding.
template <class Read>
void expect_value_or_refusal(Read&& read) {
  try {
    read();
  } catch (const std::runtime_error& e) {
    if (*e.what() == '\0') std::abort();
  } catch (const std::invalid_argument& e) {
    if (*e.what() == '\0') std::abort();
  }
}

/// A file holding the fuzz input, for readers that open a path (one per process, reused).
inline const std::string& scratch_file(std::string_view content) {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/magfx-fuzz-" +
           std::to_string(::getpid()) + ".in";
  }();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || std::fwrite(content.data(), 1, content.size(), f) != content.size() ||
      std::fclose(f) != 0)
    std::abort();  // the harness cannot run without its scratch file
  return path;
}

}  // namespace magfx::fuzz
