// Private to analysis/src: running gnuplot on a script written next to its data.
#pragma once

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace magfx::analysis {

/// Runs `gnuplot 'script'`; throws std::runtime_error naming the script when gnuplot fails.
inline void run_gnuplot(const std::string& script) {
  const std::string cmd = "gnuplot '" + script + "'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on " + script);
}

}  // namespace magfx::analysis
