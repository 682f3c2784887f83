// magfx cordic: exhaustive/sampled accuracy runs of the bit-exact CORDIC atan2 (--sweep) and the
// generator of docs/cordic-accuracy.md (--table).
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "magfx/analysis/cordic_accuracy.hpp"
#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_sizing.hpp"

namespace po = boost::program_options;
namespace mf = magfx::fixed;

namespace magfx::app {

namespace {

std::string describe(const mf::cordic_atan2_config& c) {
  std::ostringstream os;
  os << "input_bits=" << c.input_bits << " angle_bits=" << c.angle_bits
     << " iterations=" << c.iterations << " xy_guard_bits=" << c.xy_guard_bits
     << " angle_guard_bits=" << c.angle_guard_bits << " final_rounding=" << name(c.final_rounding)
     << " (datapath " << c.datapath_bits() << " bits, accumulator " << c.accumulator_bits()
     << " bits)";
  return os.str();
}

// Exhaustive when input_bits <= 16, else a seeded sample of `rows` x 4096 pairs.
magfx::analysis::cordic_sweep_result run(const mf::cordic_atan2& atan2, unsigned threads,
                                         bool exhaustive, std::uint64_t rows, std::uint64_t seed,
                                         bool progress) {
  if (!exhaustive) return magfx::analysis::cordic_sweep_sample(atan2, rows, seed, threads);
  const std::uint64_t total = std::uint64_t{1} << atan2.config().input_bits;
  std::uint64_t shown = 0;
  return magfx::analysis::cordic_sweep_exhaustive(atan2, threads, [&](std::uint64_t done) {
    if (!progress || done * 100 / total == shown) return;
    shown = done * 100 / total;
    std::fprintf(stderr, "\r  %3llu %% (%llu / %llu rows)", static_cast<unsigned long long>(shown),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
    std::fflush(stderr);
  });
}

int sweep(const mf::cordic_atan2_config& cfg, unsigned threads) {
  const mf::cordic_atan2 atan2{cfg};
  std::printf("magfx cordic --sweep: every pair, %s, %u threads\n", describe(cfg).c_str(), threads);
  const auto r = run(atan2, threads, true, 0, 0, true);
  std::fprintf(stderr, "\n");
  const int n = cfg.input_bits;
  std::printf("%llu pairs in %.1f s\n\n%s\n", static_cast<unsigned long long>(r.pairs), r.seconds,
              magfx::analysis::format_octave_table(r, cfg.angle_bits).c_str());
  const auto all = r.merged_from(0);
  std::printf("all nonzero inputs: max %.4f LSB, RMS %.4f LSB\n", all.max_abs_lsb, all.rms_lsb());
  std::printf("max error for |v| >= 2^%d: %.4f LSB; for |v| >= 2^%d: %.4f LSB\n", n - 2,
              r.max_error_from(n - 2), n - 6, r.max_error_from(n - 6));
  std::printf("batch != scalar: %llu; error above the budget: %llu\n",
              static_cast<unsigned long long>(r.batch_mismatches),
              static_cast<unsigned long long>(r.budget_violations));
  const bool ok = r.batch_mismatches == 0 && r.budget_violations == 0;
  if (!ok)
    std::printf("first offending pair: y=%lld x=%lld\n", static_cast<long long>(r.first_bad_y),
                static_cast<long long>(r.first_bad_x));
  return ok ? 0 : 1;
}

void table_rows(std::ostream& os, int bits, unsigned threads, std::uint64_t rows,
                std::uint64_t seed) {
  const auto def = mf::cordic_atan2_config::sized(bits, bits);
  const bool exhaustive = bits <= 12;
  os << "\n## " << bits << "-bit inputs, " << bits << "-bit binary angle\n\n";
  if (exhaustive)
    os << "Exhaustive: all " << (std::uint64_t{1} << (2 * bits)) << " pairs.\n\n";
  else
    os << "Seeded sample: " << rows << " rows x 4096 = " << rows * 4096
       << " pairs (even rows uniform over the full range, odd rows octave-stratified over "
          "|v| in [2^"
       << (bits - 8) << ", 2^" << bits << ")), plus 49 corner pairs; seed " << seed << ".\n\n";
  os << "| n | G | Ga | max err, \\|v\\| >= 2^" << bits - 2
     << " (LSB) | (deg) | max err, \\|v\\| >= 2^" << bits - 6
     << " (LSB) | (deg) | RMS, \\|v\\| >= 2^" << bits - 6 << " (LSB) | budget at 2^" << bits - 2
     << " (LSB) | above budget |\n"
     << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<mf::cordic_atan2_config> cfgs;
  for (int dn : {-4, -2, 0, 2}) {
    auto c = def;
    c.iterations += dn;
    cfgs.push_back(c);
  }
  for (int dg : {-6, -3, 2}) {
    auto c = def;
    c.xy_guard_bits = std::max(c.xy_guard_bits + dg, 0);
    cfgs.push_back(c);
  }
  for (int da : {-6, -3}) {
    auto c = def;
    c.angle_guard_bits = std::max(c.angle_guard_bits + da, 0);
    cfgs.push_back(c);
  }
  const double deg = 360.0 / std::ldexp(1.0, bits);
  for (const auto& c : cfgs) {
    const mf::cordic_atan2 atan2{c};
    const auto r = run(atan2, threads, exhaustive, rows, seed, false);
    const double big = r.max_error_from(bits - 2), small = r.max_error_from(bits - 6);
    const double bound = mf::cordic_atan2_error_bound_lsb(
        c.angle_bits, c.iterations, c.xy_guard_bits, c.angle_guard_bits, c.final_rounding,
        std::ldexp(1.0, bits - 2));
    char line[400];
    const bool is_def = c.iterations == def.iterations && c.xy_guard_bits == def.xy_guard_bits &&
                        c.angle_guard_bits == def.angle_guard_bits;
    std::snprintf(line, sizeof line,
                  "| %d%s | %d | %d | %.4f | %.6f | %.4f | %.6f | %.4f | %.4f | %llu |\n",
                  c.iterations, is_def ? " (default)" : "", c.xy_guard_bits, c.angle_guard_bits,
                  big, big * deg, small, small * deg, r.merged_from(bits - 6).rms_lsb(), bound,
                  static_cast<unsigned long long>(r.budget_violations));
    os << line;
    std::fprintf(stderr, "  %d-bit n=%d G=%d Ga=%d done (%.1f s)\n", bits, c.iterations,
                 c.xy_guard_bits, c.angle_guard_bits, r.seconds);
  }
}

int table(const std::string& path, const std::string& command_line, unsigned threads,
          std::uint64_t rows, std::uint64_t seed) {
  std::ostringstream os;
  os << "# CORDIC atan2 accuracy (generated)\n\n"
     << "Generated by `" << command_line << "` (magfx " << MAGFX_VERSION
     << "); do not edit by hand. Method and error budget: docs/cordic.md.\n\n"
     << "Max |error| of the bit-exact `magfx::fixed::cordic_atan2` against the exact atan2 "
        "(double atan2, decided with 50-digit Boost.Multiprecision within 2^(W-48) LSB of a "
        "threshold), in output LSB and degrees, by iterations n, x/y guard bits G and angle "
        "guard bits Ga; final rounding half_to_even. The default row is "
        "`cordic_atan2_config::sized(N, N)` (targets <= 0.6 LSB for |v| >= 2^(N-2), <= 0.95 "
        "LSB for |v| >= 2^(N-6)); the other rows change one parameter. \"budget\" is "
        "`cordic_atan2_error_bound_lsb` at |v| = 2^(N-2); \"above budget\" counts pairs (any "
        "|v|) whose error exceeds the budget at their own length.\n";
  for (int bits : {12, 16, 20, 24}) table_rows(os, bits, threads, rows, seed);
  if (path == "-") {
    std::cout << os.str();
    return 0;
  }
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  f << os.str();
  if (!f) throw std::runtime_error("write to '" + path + "' failed");
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return 0;
}

}  // namespace

int cmd_cordic(int argc, char** argv) {
  po::options_description opts(
      "magfx cordic: accuracy of the bit-exact CORDIC atan2 (docs/cordic.md)\n"
      "usage: magfx cordic --sweep [config options] | --table FILE\noptions");
  int input_bits = 16, angle_bits = 16;
  std::string rounding_name = "half_to_even", table_path;
  unsigned threads = std::max(std::thread::hardware_concurrency(), 1U);
  std::uint64_t rows = 1024, seed = 20261213;
  opts.add_options()("help,h", "show this help")(
      "sweep", "run every pair of input_bits-bit inputs (input_bits <= 16), with progress")(
      "table", po::value(&table_path), "write the accuracy table (Markdown) to FILE ('-': stdout)")(
      "input-bits", po::value(&input_bits)->default_value(16), "signed input width N")(
      "angle-bits", po::value(&angle_bits)->default_value(16), "binary-angle output width W")(
      "iterations", po::value<int>(), "micro-rotations (default: sizing for N, W)")(
      "xy-guard-bits", po::value<int>(), "x/y guard bits G (default: sizing)")(
      "angle-guard-bits", po::value<int>(), "angle guard bits Ga (default: sizing)")(
      "rounding", po::value(&rounding_name)->default_value("half_to_even"),
      "final rounding mode (rounding.hpp names)")(
      "threads", po::value(&threads)->default_value(threads), "worker threads")(
      "sample-rows", po::value(&rows)->default_value(1024),
      "--table: rows of 4096 pairs sampled for 16, 20 and 24 bits")(
      "seed", po::value(&seed)->default_value(20261213), "--table: sample seed");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, opts), vm);
  po::notify(vm);
  if (vm.count("help") || (!vm.count("sweep") && !vm.count("table"))) {
    std::cout << opts << "\n";
    return vm.count("help") ? 0 : 2;
  }
  if (vm.count("table")) {
    std::string cmdline = "magfx";
    for (int i = 0; i < argc; ++i) cmdline += std::string(" ") + argv[i];
    return table(table_path, cmdline, threads, rows, seed);
  }
  auto cfg = mf::cordic_atan2_config::sized(input_bits, angle_bits);
  if (vm.count("iterations")) cfg.iterations = vm["iterations"].as<int>();
  if (vm.count("xy-guard-bits")) cfg.xy_guard_bits = vm["xy-guard-bits"].as<int>();
  if (vm.count("angle-guard-bits")) cfg.angle_guard_bits = vm["angle-guard-bits"].as<int>();
  const auto r = mf::parse_rounding(rounding_name);
  if (!r) throw std::invalid_argument("--rounding: unknown mode '" + rounding_name + "'");
  cfg.final_rounding = *r;
  if (input_bits > 16)
    throw std::invalid_argument("--sweep: input_bits = " + std::to_string(input_bits) +
                                " above 16 (2^32 pairs is the exhaustive limit)");
  return sweep(cfg, threads);
}

}  // namespace magfx::app
