// `magfx vectors` option parsing (Boost.Program_options).
#include "magfx/vectors/cli.hpp"

#include <boost/program_options.hpp>
#include <charconv>
#include <sstream>
#include <stdexcept>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/vectors/reading_synthesis.hpp"

namespace magfx::vectors {

namespace po = boost::program_options;

vectors_args parse_vectors_args(const std::vector<std::string>& args) {
  vectors_args a;
  std::string shard, count;
  double declination = 0.0;
  po::options_description opts(
      "magfx vectors: golden test vectors for RTL testbenches ($readmemh hex + manifest.json)\n"
      "Scenarios: random, sweep, corners, replay, cordic-atan2, cordic-sincos, matvec, exhaustive\n"
      "(docs/vectors.md describes every file). Options");
  opts.add_options()("help,h", "show this help")(
      "spec", po::value(&a.spec)->required(),
      "pipeline spec: shipped name (default-16) or JSON file")(
      "scenario", po::value(&a.scenario)->required(), "which inputs (see above)")(
      "count", po::value(&count),
      "records (required for random, sweep, cordic-*, matvec; "
      "others default to their own size)")("seed", po::value(&a.seed)->default_value(1),
                                           "seed of the random records")(
      "out", po::value(&a.out)->required(), "output folder (created)")(
      "shard", po::value(&shard),
      "i/n: write only part i (0-based) of n; parts concatenate to the set")(
      "bits", po::value(&a.bits)->default_value(8),
      "exhaustive: input width of the atan2 unit (2..12)")(
      "calib", po::value(&a.calib), "calibration JSON (magfx calibrate); default: docs/vectors.md")(
      "deviation", po::value(&a.deviation), "deviation JSON, A..E in degrees (with --calib)")(
      "declination", po::value(&declination), "declination, degrees east (with --calib)")(
      "in", po::value(&a.in),
      "replay: magnetometer counts x y z per line (default: the shipped "
      "sunsided full-sphere recording)")(
      "accel", po::value(&a.accel), "replay: accelerometer counts x y z per line, one per sample")(
      "no-rtl", "do not write the rtl-model cycle files");
  std::vector<const char*> argv{"vectors"};
  for (const auto& s : args) argv.push_back(s.c_str());
  po::variables_map vm;
  po::store(po::parse_command_line(static_cast<int>(argv.size()), argv.data(), opts), vm);
  std::ostringstream help;
  help << opts;
  a.help_text = help.str();
  if (vm.count("help")) {
    a.help = true;
    return a;
  }
  po::notify(vm);
  a.no_rtl = vm.count("no-rtl") != 0;
  if (vm.count("declination")) a.declination = declination;
  if (!count.empty()) {
    std::uint64_t n = 0;
    const auto r = std::from_chars(count.data(), count.data() + count.size(), n);
    if (r.ec != std::errc{} || r.ptr != count.data() + count.size())
      throw std::invalid_argument("--count '" + count + "': not a whole number");
    a.count = n;
  }
  if (!shard.empty()) {
    const auto slash = shard.find('/');
    int i = -1, n = -1;
    const char* b = shard.data();
    const auto r1 = std::from_chars(b, b + (slash == std::string::npos ? shard.size() : slash), i);
    const auto r2 =
        slash == std::string::npos ? r1 : std::from_chars(b + slash + 1, b + shard.size(), n);
    if (slash == std::string::npos || r1.ec != std::errc{} || r2.ec != std::errc{} ||
        r1.ptr != b + slash || r2.ptr != b + shard.size())
      throw std::invalid_argument("--shard '" + shard + "': expected i/n, e.g. 0/4");
    if (n < 1 || i < 0 || i >= n)
      throw std::invalid_argument("--shard " + shard + ": need 0 <= i < n");
    a.shard_index = i;
    a.shard_count = n;
  }
  a.command_line = "magfx vectors";
  for (const auto& s : args) a.command_line += " " + s;
  return a;
}

generate_options options_with_defaults(const vectors_args& a) {
  generate_options o;
  o.spec_arg = a.spec;
  o.spec = analysis::load_spec(a.spec);
  o.constants = default_constants(o.spec);
  o.constants_source = "default (docs/vectors.md, Default constants)";
  o.scenario = a.scenario;
  o.count = a.count;
  o.seed = a.seed;
  o.shard_index = a.shard_index;
  o.shard_count = a.shard_count;
  o.exhaustive_bits = a.bits;
  o.out_dir = a.out;
  o.command_line = a.command_line;
  return o;
}

}  // namespace magfx::vectors
