// Running the magfx command from a test: its exit status and everything it printed.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace magfx::test_support {

struct cli_result {
  int status = -1;     ///< exit status (-1: did not exit normally)
  std::string output;  ///< stdout and stderr
};

/// Runs `MAGFX_CLI args` through the shell (args quoted by the caller).
inline cli_result run_magfx(const std::string& args) {
  const std::string cmd = std::string(MAGFX_CLI) + " " + args + " 2>&1";
  cli_result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
  const int w = pclose(p);
  if (WIFEXITED(w)) r.status = WEXITSTATUS(w);
  return r;
}

}  // namespace magfx::test_support
