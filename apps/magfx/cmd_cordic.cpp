// magfx cordic: exhaustive accuracy run of the bit-exact CORDIC atan2 (--sweep) and the generator
// of docs/cordic-accuracy.md (--table); magfx/analysis/cordic_command.hpp.
#include <iostream>
#include <stdexcept>
#include <string>

#include "magfx/analysis/cordic_command.hpp"
#include "magfx/fixed/cordic_sizing.hpp"
#include "options.hpp"
#include "progress.hpp"

namespace mf = magfx::fixed;

namespace magfx::app {

int cmd_cordic(int argc, char** argv) {
  int threads = default_threads(~0U);
  std::string table_path;
  analysis::cordic_sweep_request q;
  analysis::cordic_table_options t;
  command_options o(
      "magfx cordic: accuracy of the bit-exact CORDIC atan2 (docs/cordic.md)\n"
      "usage: magfx cordic --sweep [config options] | --table FILE\noptions");
  o.add()("sweep", "run every pair of input_bits-bit inputs (input_bits <= 16), with progress")(
      "table", po::value(&table_path), "write the accuracy table (Markdown) to FILE ('-': stdout)")(
      "input-bits", whole_number("input-bits", &q.input_bits, 2, 16),
      "signed input width N (2^(2N) pairs: 16 is the exhaustive limit)")(
      "angle-bits",
      whole_number("angle-bits", &q.angle_bits, mf::cordic_min_angle_bits,
                   mf::cordic_max_angle_bits),
      "binary-angle output width W")("iterations", whole_number("iterations", &q.iterations, 1, 48),
                                     "micro-rotations (default: sizing for N, W)")(
      "xy-guard-bits", whole_number("xy-guard-bits", &q.xy_guard_bits, 0, 60),
      "x/y guard bits G (default: sizing)")(
      "angle-guard-bits", whole_number("angle-guard-bits", &q.angle_guard_bits, 0, 60),
      "angle guard bits Ga (default: sizing)")(
      "rounding", po::value(&q.rounding)->default_value(q.rounding),
      "final rounding mode (rounding.hpp names, '-' for '_')")(
      "sample-rows", whole_number<std::uint64_t>("sample-rows", &t.sample_rows, 1, 1u << 20),
      "--table: rows of 4096 pairs sampled for 16, 20 and 24 bits");
  o.threads(&threads, threads).seed(&t.seed, 20261213, "--table: sample seed");
  o.json(&q.json, "--sweep: also write the configuration, verdict and report as JSON here");
  if (!o.parse(argc, argv)) return 0;
  q.threads = t.threads = static_cast<unsigned>(threads);
  if (o.has("table") && o.has("sweep"))
    throw std::invalid_argument("--sweep and --table are two runs: give one");
  if (o.has("table")) {
    t.command_line = "magfx";
    for (int i = 0; i < argc; ++i) t.command_line += std::string(" ") + argv[i];
    t.version = MAGFX_VERSION;
    return analysis::write_cordic_accuracy(table_path, t) ? 0 : 1;
  }
  if (!o.has("sweep")) {
    std::cout << o.help() << "\n";
    return 2;
  }
  cli_value("rounding", q.rounding);  // its deprecation warning for the '_' spelling
  progress_line progress("sweep", "rows", std::chrono::milliseconds(0));
  return analysis::run_cordic_sweep(q, progress) ? 0 : 1;
}

}  // namespace magfx::app
