// Private to analysis/src: printf-style formatting appended to a string, for the reports.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace magfx::analysis {

/// Appends printf(format, ...) to `out` (any length).
[[gnu::format(printf, 2, 3)]] inline void appendf(std::string& out, const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (n > 0) {
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(out.data() + at, static_cast<std::size_t>(n) + 1, format, again);
    out.resize(at + static_cast<std::size_t>(n));
  }
  va_end(again);
}

}  // namespace magfx::analysis
