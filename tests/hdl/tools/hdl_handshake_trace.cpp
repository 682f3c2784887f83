// hdl_handshake_trace: replays the per-edge trace of a stress run of tb_magfx_heading (+trace=)
// into the rtl-model of the same spec and architecture, and checks that both agree on every
// handshake signal at every edge: in_ready (low while rst is high), out_valid, and the heading
// while out_valid is high. The model sees the same rst, in_valid, record and out_ready.
//   hdl_handshake_trace SPEC pipelined|serial VECTOR_DIR TRACE
// Trace lines: rst in_valid record(-1: junk) in_ready out_ready out_valid heading status
// (decimal).
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"

namespace {

// One stream of a vector folder: masked two's-complement hex words, `//` header lines skipped.
std::vector<std::int64_t> read_hex(const std::string& path, int width, bool is_signed) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::int64_t> v;
  std::string line;
  const std::uint64_t sign = std::uint64_t{1} << (width - 1);
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line.rfind("//", 0) == 0) continue;
    try {
      const std::uint64_t w = std::stoull(line, nullptr, 16);
      v.push_back(is_signed ? static_cast<std::int64_t>((w ^ sign) - sign)
                            : static_cast<std::int64_t>(w));
    } catch (const std::exception&) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": '" + line +
                               "' is not a hex word");
    }
  }
  return v;
}

struct folder {
  magfx::fixed::pipeline_constants k;
  std::vector<magfx::fixed::pipeline_input> in;
};

folder read_folder(const magfx::fixed::pipeline_spec& spec, const std::string& dir) {
  const bool accel = spec.attitude == magfx::fixed::attitude_source::accelerometer;
  const auto sensors = static_cast<std::size_t>(spec.sensors);
  std::vector<std::vector<std::int64_t>> mag;
  for (std::size_t n = 0; n < sensors; ++n)
    for (const char* a : {"x", "y", "z"})
      mag.push_back(
          read_hex(dir + (n == 0 ? "/mag_" : "/mag2_") + a + ".hex", spec.mag_bits, true));
  std::vector<std::vector<std::int64_t>> att;  // pitch, roll or accel x, y, z
  if (accel)
    for (const char* a : {"x", "y", "z"})
      att.push_back(read_hex(dir + "/accel_" + a + ".hex", spec.accel_bits, true));
  else
    for (const char* a : {"pitch", "roll"})
      att.push_back(read_hex(dir + "/" + a + ".hex", spec.attitude_bits, false));
  const auto off = read_hex(dir + "/const_offset.hex", spec.offset.width, true);
  const auto mat = read_hex(dir + "/const_matrix.hex", spec.matrix.width, true);
  const auto dev = read_hex(dir + "/const_deviation.hex", spec.deviation_coef.width, true);
  if (off.size() < 3 * sensors || mat.size() < 9 * sensors || dev.size() < 6)
    throw std::runtime_error(dir + ": constant files too short");
  folder f;
  for (std::size_t n = 0; n < sensors; ++n) {
    for (std::size_t i = 0; i < 3; ++i) f.k.sensor[n].offset[i] = off[3 * n + i];
    for (std::size_t i = 0; i < 9; ++i) f.k.sensor[n].matrix[i] = mat[9 * n + i];
  }
  for (std::size_t i = 0; i < 5; ++i) f.k.deviation[i] = dev[i];
  f.k.declination = dev[5];
  f.in.resize(mag[0].size());
  for (std::size_t r = 0; r < f.in.size(); ++r) {
    for (std::size_t n = 0; n < sensors; ++n)
      f.in[r].mag[n] = {mag[3 * n][r], mag[3 * n + 1][r], mag[3 * n + 2][r]};
    if (accel) {
      f.in[r].accel = {att[0][r], att[1][r], att[2][r]};
    } else {
      f.in[r].pitch = static_cast<std::uint64_t>(att[0][r]);
      f.in[r].roll = static_cast<std::uint64_t>(att[1][r]);
    }
  }
  return f;
}

// One trace line; fields that are X in the simulator read as -2.
struct edge_line {
  long rst = 0, in_valid = 0, record = -1, in_ready = 0, out_ready = 0, out_valid = 0, heading = 0,
       status = 0;
};

long field(std::istringstream& s, const std::string& where) {
  std::string t;
  if (!(s >> t)) throw std::runtime_error(where + ": too few fields");
  if (t.find_first_of("xXzZ") != std::string::npos) return -2;
  return std::stol(t);
}

template <class Model>
int replay(Model& m, const folder& f, int heading_bits, const std::string& trace) {
  std::ifstream in(trace);
  if (!in) throw std::runtime_error("cannot read " + trace);
  m.reset();
  const std::uint64_t mask = (std::uint64_t{1} << heading_bits) - 1U;
  std::string line;
  long edge = 0, errors = 0, outputs = 0, stalled = 0;
  bool started = false;  // after the first reset edge: the design's outputs are defined
  auto fail = [&](const char* what, long got, long want) {
    if (++errors <= 10)
      std::printf("%s:%ld: %s: Verilog %ld, rtl-model %ld\n", trace.c_str(), edge + 1, what, got,
                  want);
  };
  for (; std::getline(in, line); ++edge) {
    std::istringstream s(line);
    const std::string where = trace + ":" + std::to_string(edge + 1);
    edge_line e;
    for (long* p : {&e.rst, &e.in_valid, &e.record, &e.in_ready, &e.out_ready, &e.out_valid,
                    &e.heading, &e.status})
      *p = field(s, where);
    const bool ready = e.rst == 0 && m.in_ready();
    if (e.in_ready != (ready ? 1 : 0)) fail("in_ready", e.in_ready, ready ? 1 : 0);
    if (started) {
      const bool valid = m.output().valid;
      if (e.out_valid != (valid ? 1 : 0)) fail("out_valid", e.out_valid, valid ? 1 : 0);
      if (valid && e.out_valid == 1) {
        ++outputs;
        const auto want = static_cast<long>(m.output().stages->heading & mask);
        if (e.heading != want) fail("heading", e.heading, want);
        const auto want_status = static_cast<long>(m.output().stages->status);
        if (e.status != want_status) fail("status", e.status, want_status);
        if (e.out_ready == 0) ++stalled;
      }
    }
    if (e.rst == 1) {
      m.reset();
      started = true;
      continue;
    }
    if (e.in_valid == 1 && (e.record < 0 || static_cast<std::size_t>(e.record) >= f.in.size()))
      throw std::runtime_error(where + ": record " + std::to_string(e.record) + " outside 0.." +
                               std::to_string(f.in.size() - 1));
    magfx::rtl_model::input_port port;
    port.valid = e.in_valid == 1;
    if (port.valid) port.data = f.in[static_cast<std::size_t>(e.record)];
    port.out_ready = e.out_ready == 1;
    m.step(port);
  }
  std::printf("handshake trace %s: %ld edges, %ld output clocks (%ld stalled): %s\n", trace.c_str(),
              edge, outputs, stalled,
              errors == 0 ? "rtl-model and Verilog agree on in_ready, out_valid, heading, status"
                          : "MISMATCH");
  return errors == 0 && outputs > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 5) {
    std::fprintf(stderr, "usage: hdl_handshake_trace SPEC pipelined|serial VECTOR_DIR TRACE\n");
    return 2;
  }
  const auto spec = magfx::analysis::load_spec(argv[1]);
  const std::string arch = argv[2];
  const folder f = read_folder(spec, argv[3]);
  if (arch == "pipelined") {
    magfx::rtl_model::pipelined_model m(spec, f.k);
    return replay(m, f, spec.heading_bits, argv[4]);
  }
  if (arch == "serial") {
    magfx::rtl_model::serial_model m(spec, f.k);
    return replay(m, f, spec.heading_bits, argv[4]);
  }
  throw std::invalid_argument("architecture '" + arch + "': expected pipelined or serial");
} catch (const std::exception& e) {
  std::fprintf(stderr, "hdl_handshake_trace: error: %s\n", e.what());
  return 1;
}
