#include "vector_folder.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "magfx/fixed/status_word.hpp"

namespace selfcheck {

namespace {

// One stream (or constant file) of the folder: its words, written masked to `width` bits.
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

// The input and expected-output streams of every record.
void write_streams(const std::string& dir, const mf::heading_pipeline& p,
                   const std::vector<mf::pipeline_input>& inputs) {
  const mf::pipeline_spec& spec = p.spec();
  const int mb = spec.mag_bits, ab = spec.attitude_bits, gb = spec.accel_bits;
  const bool dual = spec.sensors == 2, accel = spec.attitude == mf::attitude_source::accelerometer;
  std::vector<column> in = {{"mag_x", mb, {}}, {"mag_y", mb, {}}, {"mag_z", mb, {}}};
  if (dual) in.insert(in.end(), {{"mag2_x", mb, {}}, {"mag2_y", mb, {}}, {"mag2_z", mb, {}}});
  if (accel)
    in.insert(in.end(), {{"accel_x", gb, {}}, {"accel_y", gb, {}}, {"accel_z", gb, {}}});
  else
    in.insert(in.end(), {{"pitch", ab, {}}, {"roll", ab, {}}});
  const int cw = spec.calibrated.width, lw = spec.level.width, hw = spec.heading_bits;
  std::vector<column> ex = {
      {"calibrated_x", cw, {}}, {"calibrated_y", cw, {}}, {"calibrated_z", cw, {}},
      {"level_x", lw, {}},      {"level_y", lw, {}},      {"magnetic_heading", hw, {}},
      {"correction", 64, {}},   {"heading", hw, {}},      {"status", mf::status_word_bits, {}}};
  if (accel) ex.insert(ex.end(), {{"pitch", ab, {}}, {"roll", ab, {}}});
  for (const mf::pipeline_input& x : inputs) {
    const mf::pipeline_stages st = p.run(x);
    std::size_t c = 0;
    for (int n = 0; n < spec.sensors; ++n)
      for (std::size_t i = 0; i < 3; ++i)
        in[c++].v.push_back(static_cast<std::uint64_t>(x.mag[static_cast<std::size_t>(n)][i]));
    if (accel) {
      for (std::size_t i = 0; i < 3; ++i)
        in[c++].v.push_back(static_cast<std::uint64_t>(x.accel[i]));
      ex[9].v.push_back(st.pitch);
      ex[10].v.push_back(st.roll);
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
    ex[8].v.push_back(st.status);
  }
  for (const auto& c : in) write_hex(dir, c);
  for (const auto& c : ex) write_hex(dir, c);
}

// Constants in the layout of docs/vectors.md.
void write_constants(const std::string& dir, const mf::pipeline_spec& spec,
                     const mf::pipeline_constants& k) {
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
}

}  // namespace

void write_vector_folder(const std::string& dir, const mf::heading_pipeline& p,
                         const std::vector<mf::pipeline_input>& inputs) {
  write_streams(dir, p, inputs);
  write_constants(dir, p.spec(), p.constants());
}

}  // namespace selfcheck
