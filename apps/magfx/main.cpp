// magfx: command-line entry point; dispatches to the subcommands.
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "commands.hpp"

namespace magfx::app {
// Subcommand entry points, one file each (cmd_<name>.cpp).
int cmd_version(int argc, char** argv);
int cmd_calibrate(int argc, char** argv);
int cmd_heading(int argc, char** argv);
int cmd_cordic(int argc, char** argv);
int cmd_hdl(int argc, char** argv);
int cmd_budget(int argc, char** argv);
int cmd_rtl(int argc, char** argv);
int cmd_vectors(int argc, char** argv);
int cmd_replay(int argc, char** argv);
int cmd_swing(int argc, char** argv);
int cmd_wmm(int argc, char** argv);

std::span<const command> all_commands() {
  static constexpr command table[] = {
      {"version", "print the magfx version", cmd_version},
      {"calibrate", "fit a magnetometer calibration (eq. 7) to raw samples", cmd_calibrate},
      {"heading", "heading per sample through the reference pipeline", cmd_heading},
      {"cordic", "CORDIC atan2 accuracy: 16-bit exhaustive sweep, docs table", cmd_cordic},
      {"hdl", "Verilog of a pipeline spec (pipelined or serial) and its testbench", cmd_hdl},
      {"budget", "error budget of a spec: analytic vs measured, search, shards", cmd_budget},
      {"rtl", "cycle-accurate rtl-model: latency, resources, activity, VCD", cmd_rtl},
      {"vectors", "golden test vectors ($readmemh + manifest) for RTL testbenches", cmd_vectors},
      {"replay", "check a vector folder (hashes, models) and RTL results", cmd_replay},
      {"swing", "fit the deviation (eq. 4) to a compass swing, residual table", cmd_swing},
      {"wmm", "World Magnetic Model field, declination and compass zone at a site", cmd_wmm},
  };
  return table;
}
}  // namespace magfx::app

namespace {
void print_usage() {
  std::puts(
      "usage: magfx <command> [options]   (magfx <command> --help for its options)\n"
      "       magfx --version\n");
  std::puts("commands:");
  for (const auto& c : magfx::app::all_commands())
    std::printf("  %-12.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                static_cast<int>(c.summary.size()), c.summary.data());
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage();
    return argc < 2 ? 2 : 0;
  }
  // `magfx --version` is the version command.
  const std::string_view name = std::strcmp(argv[1], "--version") == 0 ? "version" : argv[1];
  for (const auto& c : magfx::app::all_commands()) {
    if (c.name == name) {
      try {
        const int rc = c.run(argc - 1, argv + 1);
        // A report lost to a full disk or a closed pipe is a failure, not a success.
        std::cout.flush();
        if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout) {
          std::fprintf(stderr, "magfx %s: error: standard output: write failed\n", argv[1]);
          return rc == 0 ? 1 : rc;
        }
        return rc;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "magfx %s: error: %s\n", argv[1], e.what());
        return 1;
      }
    }
  }
  std::fprintf(stderr, "magfx: unknown command '%s'\n\n", argv[1]);
  print_usage();
  return 2;
}
