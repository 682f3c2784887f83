// Speed of the rtl-model on a vector folder, the counterpart of verilator_speed_main.cpp (same
// records, same handshake loop, same heading checksum): scripts/bench-verilator.sh runs both.
//   hdl_rtl_speed SPEC pipelined|serial DIR
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"

namespace {

std::vector<std::int64_t> read_hex(const std::string& path, int width, bool is_signed) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::int64_t> v;
  std::string line;
  const std::uint64_t sign = std::uint64_t{1} << (width - 1);
  while (std::getline(in, line)) {
    if (line.empty() || line.rfind("//", 0) == 0) continue;
    const std::uint64_t w = std::stoull(line, nullptr, 16);
    // Sign-extend through unsigned arithmetic: (w ^ sign) - sign.
    v.push_back(is_signed ? static_cast<std::int64_t>((w ^ sign) - sign)
                          : static_cast<std::int64_t>(w));
  }
  return v;
}

template <class Model>
int run(Model& m, const std::vector<magfx::fixed::pipeline_input>& in) {
  m.reset();
  std::size_t next = 0, done = 0;
  std::uint64_t sum = 0, cycles = 0;
  magfx::rtl_model::input_port port;
  const auto t0 = std::chrono::steady_clock::now();
  while (done < in.size()) {
    port.valid = next < in.size();
    if (port.valid) port.data = in[next];
    if (m.step(port) && port.valid) ++next;
    ++cycles;
    if (m.output().valid) {
      sum = sum * 1000003U + m.output().stages->heading;
      ++done;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("rtl-model: %zu samples, %llu clocks, %.3f s, %.0f samples/s, checksum %016llx\n",
              in.size(), static_cast<unsigned long long>(cycles), s,
              static_cast<double>(in.size()) / s, static_cast<unsigned long long>(sum));
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 4) {
    std::fprintf(stderr, "usage: hdl_rtl_speed SPEC pipelined|serial DIR\n");
    return 2;
  }
  const auto spec = magfx::analysis::load_spec(argv[1]);
  const std::string arch = argv[2], dir = argv[3];
  const auto mx = read_hex(dir + "/mag_x.hex", spec.mag_bits, true);
  const auto my = read_hex(dir + "/mag_y.hex", spec.mag_bits, true);
  const auto mz = read_hex(dir + "/mag_z.hex", spec.mag_bits, true);
  const auto pitch = read_hex(dir + "/pitch.hex", spec.attitude_bits, false);
  const auto roll = read_hex(dir + "/roll.hex", spec.attitude_bits, false);
  const auto off = read_hex(dir + "/const_offset.hex", spec.offset.width, true);
  const auto mat = read_hex(dir + "/const_matrix.hex", spec.matrix.width, true);
  const auto dev = read_hex(dir + "/const_deviation.hex", spec.deviation_coef.width, true);
  if (off.size() < 3 || mat.size() < 9 || dev.size() < 6)
    throw std::runtime_error(dir + ": constant files too short");
  magfx::fixed::pipeline_constants k;
  for (std::size_t i = 0; i < 3; ++i) k.sensor[0].offset[i] = off[i];
  for (std::size_t i = 0; i < 9; ++i) k.sensor[0].matrix[i] = mat[i];
  for (std::size_t i = 0; i < 5; ++i) k.deviation[i] = dev[i];
  k.declination = dev[5];
  std::vector<magfx::fixed::pipeline_input> in(mx.size());
  for (std::size_t r = 0; r < in.size(); ++r) {
    in[r].mag[0] = {mx[r], my[r], mz[r]};
    in[r].pitch = static_cast<std::uint64_t>(pitch[r]);
    in[r].roll = static_cast<std::uint64_t>(roll[r]);
  }
  if (arch == "pipelined") {
    magfx::rtl_model::pipelined_model m(spec, k);
    return run(m, in);
  }
  if (arch == "serial") {
    magfx::rtl_model::serial_model m(spec, k);
    return run(m, in);
  }
  throw std::invalid_argument("architecture '" + arch + "': expected pipelined or serial");
} catch (const std::exception& e) {
  std::fprintf(stderr, "hdl_rtl_speed: error: %s\n", e.what());
  return 1;
}
