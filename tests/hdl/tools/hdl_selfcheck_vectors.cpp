// hdl_selfcheck_vectors: writes a $readmemh vector folder (stream names and constant files of
// docs/vectors.md) straight from fixed::heading_pipeline: 343 corner records (every combination
// of 0, +-1, extremes and halves on the three axes), then random raw inputs over the full widths
// with pseudo-random constants (both sensors of a dual spec; accelerometer counts instead of
// angles when the spec levels with one). The HDL tests run it next to the committed golden sets of
// vectors/golden (it exercises saturation everywhere), and scripts/bench-verilator.sh uses it
// for its inputs.
//   hdl_selfcheck_vectors SPEC COUNT SEED OUTDIR
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"

namespace mf = magfx::fixed;

namespace {

struct column {
  std::string name;
  int width;
  std::vector<std::uint64_t> v;
};

void write_hex(const std::string& dir, const column& c) {
  const std::string path = dir + "/" + c.name + ".hex";
  std::ofstream out(path);
  out << "// " << c.name << ": " << c.width << "-bit words, two's complement masked\n";
  const int digits = (c.width + 3) / 4;
  const std::uint64_t mask = c.width >= 64 ? ~0ULL : (1ULL << c.width) - 1;
  char buf[32];
  for (const std::uint64_t x : c.v) {
    std::snprintf(buf, sizeof buf, "%0*llx\n", digits, static_cast<unsigned long long>(x & mask));
    out << buf;
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::int64_t uniform(std::mt19937_64& g, std::int64_t lo, std::int64_t hi) {
  return std::uniform_int_distribution<std::int64_t>(lo, hi)(g);
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 5) {
    std::fprintf(stderr, "usage: hdl_selfcheck_vectors SPEC COUNT SEED OUTDIR\n");
    return 2;
  }
  const mf::pipeline_spec spec = magfx::analysis::load_spec(argv[1]);
  const long count = std::stol(argv[2]);
  const std::uint64_t seed = std::stoull(argv[3]);
  const std::string dir = argv[4];
  std::filesystem::create_directories(dir);
  std::mt19937_64 g(seed);

  // Constants: a matrix near the identity, offsets and deviation coefficients well inside range.
  mf::pipeline_constants k;
  const std::int64_t one = std::int64_t{1} << spec.matrix.frac;
  const std::int64_t omax = std::int64_t{1} << (spec.offset.width - 4);
  for (int n = 0; n < spec.sensors; ++n) {
    auto& sc = k.sensor[static_cast<std::size_t>(n)];
    for (int i = 0; i < 9; ++i) {
      const std::int64_t base = (i % 4 == 0) ? one : 0;
      sc.matrix[static_cast<std::size_t>(i)] = base + uniform(g, -one / 16, one / 16);
    }
    for (auto& o : sc.offset) o = uniform(g, -omax, omax);
  }
  const std::int64_t dmax = std::int64_t{1} << (spec.deviation_coef.width - 5);
  for (auto& d : k.deviation) d = uniform(g, -dmax, dmax);
  k.declination = uniform(g, -dmax, dmax);
  const mf::heading_pipeline p(spec, k);

  const int mb = spec.mag_bits, ab = spec.attitude_bits, gb = spec.accel_bits;
  const bool dual = spec.sensors == 2, accel = spec.attitude == mf::attitude_source::accelerometer;
  const std::int64_t mlo = -(std::int64_t{1} << (mb - 1)), mhi = (std::int64_t{1} << (mb - 1)) - 1;
  const std::int64_t amax = (std::int64_t{1} << ab) - 1;
  const std::int64_t glo = -(std::int64_t{1} << (gb - 1)), ghi = (std::int64_t{1} << (gb - 1)) - 1;
  std::vector<column> in = {{"mag_x", mb, {}}, {"mag_y", mb, {}}, {"mag_z", mb, {}}};
  if (dual) in.insert(in.end(), {{"mag2_x", mb, {}}, {"mag2_y", mb, {}}, {"mag2_z", mb, {}}});
  if (accel)
    in.insert(in.end(), {{"accel_x", gb, {}}, {"accel_y", gb, {}}, {"accel_z", gb, {}}});
  else
    in.insert(in.end(), {{"pitch", ab, {}}, {"roll", ab, {}}});
  const int cw = spec.calibrated.width, lw = spec.level.width, hw = spec.heading_bits;
  std::vector<column> ex = {{"calibrated_x", cw, {}}, {"calibrated_y", cw, {}},
                            {"calibrated_z", cw, {}}, {"level_x", lw, {}},
                            {"level_y", lw, {}},      {"magnetic_heading", hw, {}},
                            {"correction", 64, {}},   {"heading", hw, {}}};
  if (accel) ex.insert(ex.end(), {{"pitch", ab, {}}, {"roll", ab, {}}});
  const std::int64_t corners[] = {0, 1, -1, mlo, mhi, mhi / 2, mlo / 2};
  for (long r = 0; r < count; ++r) {
    mf::pipeline_input x;
    if (r < 343) {  // every combination of corner values on the three axes, level
      x.mag[0] = {corners[r % 7], corners[(r / 7) % 7], corners[(r / 49) % 7]};
      x.mag[1] = {corners[(r / 49) % 7], corners[r % 7], corners[(r / 7) % 7]};
      x.accel = {0, 0, glo / 2};  // level, at rest
    } else {
      x.mag[0] = {uniform(g, mlo, mhi), uniform(g, mlo, mhi), uniform(g, mlo, mhi)};
      x.mag[1] = {uniform(g, mlo, mhi), uniform(g, mlo, mhi), uniform(g, mlo, mhi)};
      x.pitch = static_cast<std::uint64_t>(uniform(g, 0, amax));
      x.roll = static_cast<std::uint64_t>(uniform(g, 0, amax));
      x.accel = {uniform(g, glo, ghi), uniform(g, glo, ghi), uniform(g, glo, ghi)};
    }
    const mf::pipeline_stages st = p.run(x);
    std::size_t c = 0;
    for (int n = 0; n < spec.sensors; ++n)
      for (std::size_t i = 0; i < 3; ++i)
        in[c++].v.push_back(static_cast<std::uint64_t>(x.mag[static_cast<std::size_t>(n)][i]));
    if (accel) {
      for (std::size_t i = 0; i < 3; ++i)
        in[c++].v.push_back(static_cast<std::uint64_t>(x.accel[i]));
      ex[8].v.push_back(st.pitch);
      ex[9].v.push_back(st.roll);
    } else {
      in[c++].v.push_back(x.pitch);
      in[c++].v.push_back(x.roll);
    }
    for (std::size_t i = 0; i < 3; ++i)
      ex[i].v.push_back(static_cast<std::uint64_t>(st.calibrated[i]));
    ex[3].v.push_back(static_cast<std::uint64_t>(st.level_x));
    ex[4].v.push_back(static_cast<std::uint64_t>(st.level_y));
    ex[5].v.push_back(st.magnetic_heading);
    ex[6].v.push_back(static_cast<std::uint64_t>(st.correction));
    ex[7].v.push_back(st.heading);
  }
  for (const auto& c : in) write_hex(dir, c);
  for (const auto& c : ex) write_hex(dir, c);
  // Constants in the layout of docs/vectors.md.
  column ko{"const_offset", spec.offset.width, {}}, km{"const_matrix", spec.matrix.width, {}};
  column kd{"const_deviation", spec.deviation_coef.width, {}};
  for (int n = 0; n < spec.sensors; ++n) {
    for (const auto o : k.sensor[static_cast<std::size_t>(n)].offset)
      ko.v.push_back(static_cast<std::uint64_t>(o));
    for (const auto m : k.sensor[static_cast<std::size_t>(n)].matrix)
      km.v.push_back(static_cast<std::uint64_t>(m));
  }
  for (const auto d : k.deviation) kd.v.push_back(static_cast<std::uint64_t>(d));
  kd.v.push_back(static_cast<std::uint64_t>(k.declination));
  for (const auto* c : {&ko, &km, &kd}) write_hex(dir, *c);
  std::printf("%ld records of %s (seed %llu) in %s\n", count, spec.name.c_str(),
              static_cast<unsigned long long>(seed), dir.c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "hdl_selfcheck_vectors: error: %s\n", e.what());
  return 1;
}
