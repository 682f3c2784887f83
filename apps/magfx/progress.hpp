// The one progress line of the magfx commands, on stderr:
// "\r  LABEL: done / total UNIT (p %, r UNIT/s)", redrawn at most twice a second, shown only once
// a run has lasted `delay`.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace magfx::app {

class progress_line {
 public:
  progress_line(std::string label, std::string unit,
                std::chrono::milliseconds delay = std::chrono::seconds(2));

  /// Redraws the line when due; done == total ends it (newline if it was ever shown).
  void operator()(std::uint64_t done, std::uint64_t total);
  /// Ends the line (newline if it was ever shown); idempotent.
  void finish();

 private:
  void draw(std::uint64_t done, std::uint64_t total);

  std::string label_, unit_;
  std::chrono::milliseconds delay_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
  bool shown_ = false;
};

/// The progress line of a streaming command: when stderr is a terminal (after the usual delay),
/// or at once when `asked` (--progress); else none.
std::shared_ptr<progress_line> progress_for(const std::string& label, const std::string& unit,
                                            bool asked);

/// A progress_line per labelled run, for the libraries' progress factories
/// (analysis::progress_factory): label -> the run's (done, total) callback.
std::function<std::function<void(std::uint64_t, std::uint64_t)>(const std::string&)> progress_lines(
    const std::string& unit);

}  // namespace magfx::app
