// `magfx vectors` option parsing (vectors_options.hpp).
#include "vectors_options.hpp"

#include <stdexcept>

#include "site_options.hpp"

namespace magfx::app {

std::optional<vectors::vectors_args> parse_vectors_args(const std::vector<std::string>& args) {
  vectors::vectors_args a;
  command_options opts(
      "magfx vectors: golden test vectors for RTL testbenches ($readmemh hex + manifest.json)\n"
      "Scenarios: random, sweep, corners, replay, cordic-atan2, cordic-sincos, matvec, exhaustive\n"
      "(docs/vectors.md describes every file). Options");
  opts.spec(&a.spec, "pipeline spec: shipped name (default-16) or JSON file");
  opts.add()("scenario", po::value(&a.scenario)->required(), "which inputs (see above)");
  opts.count(&a.count,
             "records (required for random, sweep, cordic-*, matvec; "
             "others default to their own size)");
  opts.seed(&a.seed, 1, "seed of the random records")
      .out(&a.out, "output folder: new or empty (created), or an earlier set's with --force");
  opts.shard("i/n: write only part i (0-based) of n; parts concatenate to the set");
  opts.add()("bits", whole_number("bits", &a.bits, 2, 12),
             "exhaustive: input width of the atan2 unit (2..12)")(
      "calib", po::value(&a.calib), "calibration JSON (magfx calibrate); default: docs/vectors.md")(
      "deviation", po::value(&a.deviation), "deviation JSON, A..E in degrees (with --calib)")(
      "declination", po::value<double>(), "declination, degrees east (with --calib)")(
      "in", po::value(&a.in),
      "replay: magnetometer counts x y z per line (default: the shipped "
      "sunsided full-sphere recording)")(
      "accel", po::value(&a.accel), "replay: accelerometer counts x y z per line, one per sample")(
      "no-rtl", "do not write the rtl-model cycle files")(
      "force",
      "--out may hold an earlier set: its files (those its manifest.json lists) are replaced;\n"
      "also lifts the 64 GiB cap on a set's size (a set larger than the free space is\n"
      "always refused)")(
      "progress", "show progress on stderr (percentage, records/s) even when it is not a terminal");
  opts.threads(&a.threads, 2);
  add_site_options(opts, "whose WMM declination replaces --declination (with --calib)");
  std::vector<std::string> argv{"vectors"};
  argv.insert(argv.end(), args.begin(), args.end());
  if (!opts.parse(argv)) return std::nullopt;
  a.scenario = cli_value("scenario", a.scenario);
  a.no_rtl = opts.has("no-rtl");
  a.force = opts.has("force");
  if (const auto d = declination_of(opts)) a.declination = *d;
  const shard s = opts.get_shard();
  a.shard_index = s.index;
  a.shard_count = s.count;
  a.command_line = "magfx vectors";
  for (std::size_t i = 0; i < args.size(); ++i) {  // how to run is not what is made
    if (args[i] == "--progress" || args[i] == "--force" || args[i].starts_with("--threads="))
      continue;
    if (args[i] == "--threads") {
      ++i;
      continue;
    }
    a.command_line += " " + args[i];
  }
  return a;
}

}  // namespace magfx::app
