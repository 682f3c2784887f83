// magfx cordic: exhaustive accuracy run of the bit-exact CORDIC atan2 (--sweep) and the generator
// of docs/cordic-accuracy.md (--table); magfx/analysis/cordic_report.hpp.
#include <algorithm>
#include <boost/json.hpp>
#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include "magfx/analysis/cordic_report.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/fixed/cordic_sizing.hpp"
#include "options.hpp"
#include "progress.hpp"

namespace mf = magfx::fixed;

namespace magfx::app {

int cmd_cordic(int argc, char** argv) {
  int input_bits = 16, angle_bits = 16, threads = default_threads(~0U);
  std::optional<int> iterations, xy_guard_bits, angle_guard_bits;
  std::string rounding_name = "half-to-even", table_path, json;
  analysis::cordic_table_options t;
  command_options o(
      "magfx cordic: accuracy of the bit-exact CORDIC atan2 (docs/cordic.md)\n"
      "usage: magfx cordic --sweep [config options] | --table FILE\noptions");
  o.add()("sweep", "run every pair of input_bits-bit inputs (input_bits <= 16), with progress")(
      "table", po::value(&table_path), "write the accuracy table (Markdown) to FILE ('-': stdout)")(
      "input-bits", whole_number("input-bits", &input_bits, 2, 16),
      "signed input width N (2^(2N) pairs: 16 is the exhaustive limit)")(
      "angle-bits",
      whole_number("angle-bits", &angle_bits, mf::cordic_min_angle_bits, mf::cordic_max_angle_bits),
      "binary-angle output width W")("iterations", whole_number("iterations", &iterations, 1, 48),
                                     "micro-rotations (default: sizing for N, W)")(
      "xy-guard-bits", whole_number("xy-guard-bits", &xy_guard_bits, 0, 60),
      "x/y guard bits G (default: sizing)")(
      "angle-guard-bits", whole_number("angle-guard-bits", &angle_guard_bits, 0, 60),
      "angle guard bits Ga (default: sizing)")(
      "rounding", po::value(&rounding_name)->default_value(rounding_name),
      "final rounding mode (rounding.hpp names, '-' for '_')")(
      "sample-rows", whole_number<std::uint64_t>("sample-rows", &t.sample_rows, 1, 1u << 20),
      "--table: rows of 4096 pairs sampled for 16, 20 and 24 bits");
  o.threads(&threads, threads).seed(&t.seed, 20261213, "--table: sample seed");
  o.json(&json, "--sweep: also write the configuration, verdict and report as JSON here");
  if (!o.parse(argc, argv)) return 0;
  t.threads = static_cast<unsigned>(threads);
  if (o.has("table") && o.has("sweep"))
    throw std::invalid_argument("--sweep and --table are two runs: give one");
  if (o.has("table")) {
    t.command_line = "magfx";
    for (int i = 0; i < argc; ++i) t.command_line += std::string(" ") + argv[i];
    t.version = MAGFX_VERSION;
    t.log = [](const std::string& line) { std::fprintf(stderr, "  %s\n", line.c_str()); };
    const std::string doc = analysis::cordic_accuracy_document(t);
    if (table_path == "-") return std::fputs(doc.c_str(), stdout) < 0 ? 1 : 0;
    analysis::write_text_file(table_path, doc);
    std::fprintf(stderr, "wrote %s\n", table_path.c_str());
    return 0;
  }
  if (!o.has("sweep")) {
    std::cout << o.help() << "\n";
    return 2;
  }
  auto cfg = mf::cordic_atan2_config::sized(input_bits, angle_bits);
  cfg.iterations = iterations.value_or(cfg.iterations);
  cfg.xy_guard_bits = xy_guard_bits.value_or(cfg.xy_guard_bits);
  cfg.angle_guard_bits = angle_guard_bits.value_or(cfg.angle_guard_bits);
  std::string fixed_name = cli_value("rounding", rounding_name);
  std::replace(fixed_name.begin(), fixed_name.end(), '-', '_');  // fixed/'s spelling
  const auto r = mf::parse_rounding(fixed_name);
  if (!r) throw std::invalid_argument("--rounding: unknown mode '" + rounding_name + "'");
  cfg.final_rounding = *r;
  try {
    cfg.validate();
  } catch (const std::invalid_argument& e) {  // name the option, not only the config field
    throw std::invalid_argument("--input-bits " + std::to_string(input_bits) + " --angle-bits " +
                                std::to_string(angle_bits) + " --iterations " +
                                std::to_string(cfg.iterations) + " --xy-guard-bits " +
                                std::to_string(cfg.xy_guard_bits) + " --angle-guard-bits " +
                                std::to_string(cfg.angle_guard_bits) + ": " + e.what());
  }
  std::printf("magfx cordic --sweep: every pair, %s, %d threads\n", analysis::describe(cfg).c_str(),
              threads);
  std::fflush(stdout);
  progress_line progress("sweep", "rows", std::chrono::milliseconds(0));
  const analysis::cordic_sweep_report rep = analysis::cordic_sweep(cfg, t.threads, progress);
  std::fputs(rep.text.c_str(), stdout);
  if (!json.empty()) {
    const boost::json::object c{{"input_bits", cfg.input_bits},
                                {"angle_bits", cfg.angle_bits},
                                {"iterations", cfg.iterations},
                                {"xy_guard_bits", cfg.xy_guard_bits},
                                {"angle_guard_bits", cfg.angle_guard_bits},
                                {"rounding", std::string(mf::name(cfg.final_rounding))}};
    const boost::json::object doc{{"config", c}, {"ok", rep.ok}, {"report", rep.text}};
    analysis::write_text_file(json, boost::json::serialize(doc) + "\n");
  }
  return rep.ok ? 0 : 1;
}

}  // namespace magfx::app
