// hdl_selfcheck_vectors: writes a $readmemh vector folder (stream names and constant files of
// docs/vectors.md) straight from fixed::heading_pipeline: 343 corner records (every combination
// of 0, +-1, extremes and halves on the three axes), then random raw inputs over the full widths
// with pseudo-random constants (both sensors of a dual spec; accelerometer counts instead of
// angles when the spec levels with one). The HDL tests run it next to the committed golden sets of
// vectors/golden (it exercises saturation everywhere), and scripts/bench-verilator.sh uses it
// for its inputs. With `directed` (COUNT ignored): records aimed at every rounding and overflow
// site and every constant of the generated Verilog (docs/hdl.md, "Directed records"): pitch and
// roll at every multiple of 45 degrees and one LSB either side; for each rounding site, records
// where the spec's mode and a mode differing only on ties give different outputs (exact ties)
// with mag_x one LSB either side; the same for each saturating overflow site; and, with
// `directed-octant` (matrix rows x and y equal), level fields on the axes and diagonals; with
// `directed-saturate` (gains near 2, offsets near full scale), records that saturate every axis.
//   hdl_selfcheck_vectors SPEC COUNT SEED OUTDIR [directed|directed-octant|directed-saturate]
// Each record family is in its own file of selfcheck/ (directed_records.cpp lists the directed
// ones); one generator seeded with SEED draws the constants, then the records, in a fixed order.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "selfcheck/random_constants.hpp"
#include "selfcheck/record_families.hpp"
#include "selfcheck/vector_folder.hpp"

namespace mf = magfx::fixed;

int main(int argc, char** argv) try {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr,
                 "usage: hdl_selfcheck_vectors SPEC COUNT SEED OUTDIR "
                 "[directed|directed-octant|directed-saturate]\n");
    return 2;
  }
  const std::string mode = argc == 6 ? argv[5] : "";
  if (!mode.empty() && mode != "directed" && mode != "directed-octant" &&
      mode != "directed-saturate")
    throw std::invalid_argument("mode '" + mode +
                                "': expected directed, directed-octant or directed-saturate");
  const mf::pipeline_spec spec = magfx::analysis::load_spec(argv[1]);
  const long count = std::stol(argv[2]);
  const std::uint64_t seed = std::stoull(argv[3]);
  const std::string dir = argv[4];
  std::filesystem::create_directories(dir);
  std::mt19937_64 g(seed);

  const mf::pipeline_constants k = selfcheck::random_constants(spec, mode, g);
  const mf::heading_pipeline p(spec, k);
  const bool dual = spec.sensors == 2, accel = spec.attitude == mf::attitude_source::accelerometer;
  if (!mode.empty() && (dual || accel))
    throw std::invalid_argument("spec '" + spec.name + "': the " + mode +
                                " records are for one sensor and angle attitude");
  std::vector<mf::pipeline_input> inputs;
  if (mode.empty()) inputs = selfcheck::corner_and_random_inputs(spec, count, g);
  if (mode == "directed") inputs = selfcheck::directed_inputs(spec, k, g);
  if (mode == "directed-octant") inputs = selfcheck::octant_inputs(spec, k, g);
  if (mode == "directed-saturate") inputs = selfcheck::saturating_inputs(spec, k, g);
  selfcheck::write_vector_folder(dir, p, inputs);
  std::printf("%zu records of %s (seed %llu) in %s\n", inputs.size(), spec.name.c_str(),
              static_cast<unsigned long long>(seed), dir.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "hdl_selfcheck_vectors: error: %s\n", e.what());
  return 1;
}
