// Speed harness for the Verilator model of magfx_heading (scripts/bench-verilator.sh builds it
// with verilator --cc -O3 --exe): drives every record of a vector folder through the valid/ready
// handshake, clocks until every heading is out, prints samples per second and a checksum of the
// headings (equal to hdl_rtl_speed's on the same folder).
//   verilator_speed DIR
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "Vmagfx_heading.h"
#include "verilated.h"

namespace {

std::vector<std::uint64_t> read_hex(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::uint64_t> v;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line.rfind("//", 0) == 0) continue;
    v.push_back(std::stoull(line, nullptr, 16));
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::fprintf(stderr, "usage: verilator_speed DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const auto mx = read_hex(dir + "/mag_x.hex"), my = read_hex(dir + "/mag_y.hex");
  const auto mz = read_hex(dir + "/mag_z.hex"), pitch = read_hex(dir + "/pitch.hex");
  const auto roll = read_hex(dir + "/roll.hex"), off = read_hex(dir + "/const_offset.hex");
  const auto mat = read_hex(dir + "/const_matrix.hex"),
             dev = read_hex(dir + "/const_deviation.hex");
  const std::size_t n = mx.size();
  auto ctx = std::make_unique<VerilatedContext>();
  auto m = std::make_unique<Vmagfx_heading>(ctx.get());
  m->off_x = static_cast<std::uint32_t>(off[0]);
  m->off_y = static_cast<std::uint32_t>(off[1]);
  m->off_z = static_cast<std::uint32_t>(off[2]);
  m->mr0 = static_cast<std::uint32_t>(mat[0]);
  m->mr1 = static_cast<std::uint32_t>(mat[1]);
  m->mr2 = static_cast<std::uint32_t>(mat[2]);
  m->mr3 = static_cast<std::uint32_t>(mat[3]);
  m->mr4 = static_cast<std::uint32_t>(mat[4]);
  m->mr5 = static_cast<std::uint32_t>(mat[5]);
  m->mr6 = static_cast<std::uint32_t>(mat[6]);
  m->mr7 = static_cast<std::uint32_t>(mat[7]);
  m->mr8 = static_cast<std::uint32_t>(mat[8]);
  m->dev_a = static_cast<std::uint32_t>(dev[0]);
  m->dev_b = static_cast<std::uint32_t>(dev[1]);
  m->dev_c = static_cast<std::uint32_t>(dev[2]);
  m->dev_d = static_cast<std::uint32_t>(dev[3]);
  m->dev_e = static_cast<std::uint32_t>(dev[4]);
  m->decl = static_cast<std::uint32_t>(dev[5]);
  auto tick = [&] {
    m->clk = 0;
    m->eval();
    m->clk = 1;
    m->eval();
  };
  m->rst = 1;
  m->in_valid = 0;
  m->out_ready = 1;  // the consumer always takes the result
  for (int i = 0; i < 3; ++i) tick();
  m->rst = 0;
  std::size_t next = 0, done = 0;
  std::uint64_t sum = 0, cycles = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (done < n) {
    m->in_valid = next < n;
    if (next < n) {
      m->mag_x = static_cast<std::uint32_t>(mx[next]);
      m->mag_y = static_cast<std::uint32_t>(my[next]);
      m->mag_z = static_cast<std::uint32_t>(mz[next]);
      m->pitch = static_cast<std::uint32_t>(pitch[next]);
      m->roll = static_cast<std::uint32_t>(roll[next]);
    }
    m->clk = 0;
    m->eval();
    const bool accept = m->in_valid && m->in_ready;
    m->clk = 1;
    m->eval();
    ++cycles;
    if (accept) ++next;
    if (m->out_valid) {
      sum = sum * 1000003U + m->heading;
      ++done;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("verilator: %zu samples, %llu clocks, %.3f s, %.0f samples/s, checksum %016llx\n", n,
              static_cast<unsigned long long>(cycles), s, static_cast<double>(n) / s,
              static_cast<unsigned long long>(sum));
  m->final();
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "verilator_speed: error: %s\n", e.what());
  return 1;
}
