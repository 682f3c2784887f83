// `magfx rtl` as a library call: an architecture against fixed/ on random inputs
// (random_check.hpp).
#include "magfx/rtl_model/random_check.hpp"

#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <deque>
#include <fstream>
#include <memory>
#include <span>
#include <stdexcept>

#include "magfx/rtl_model/activity.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"
#include "magfx/rtl_model/vcd_writer.hpp"

namespace magfx::rtl_model {

namespace {

using ull = unsigned long long;

/// printf into `out`.
[[gnu::format(printf, 2, 3)]] void appendf(std::string& out, const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string buf(static_cast<std::size_t>(n) + 1, '\0');
  std::vsnprintf(buf.data(), buf.size(), format, again);
  va_end(again);
  buf.pop_back();
  out += buf;
}

// Every register grouped by scope: "scope: name[width] ...".
std::string register_listing(std::span<const register_info> regs) {
  std::string out, scope;
  for (const auto& r : regs) {
    if (r.scope != scope) {
      scope = r.scope;
      if (!out.empty()) out += '\n';
      out.append("  ").append(scope).append(":");
    }
    out.append(" ").append(r.name).append("[").append(std::to_string(r.width)).append("]");
  }
  return out + "\n";
}

std::string listing(const pipelined_model& m) {
  std::string out = "stages (operations loading each stage register):\n";
  for (const auto& st : m.stages()) {
    std::string ops;
    for (const auto& o : st.ops) ops.append(ops.empty() ? "" : " + ").append(o);
    appendf(out, "  %3d %-28s %5ld bits  %s\n", st.index, st.name.c_str(), st.register_bits,
            ops.c_str());
  }
  return out + "\nregisters (scope: name[width]):\n" + register_listing(m.registers()) + "\n";
}

std::string listing(const serial_model& m) {
  return "microcode (address, operation, unit, argument):\n" + m.program_listing() +
         "\nregisters (scope: name[width]):\n" + register_listing(m.registers()) + "\n";
}

template <class Model>
std::string header(const fixed::pipeline_spec& spec, const Model& m, bool with_listing) {
  std::string out;
  appendf(out, "magfx rtl: spec %s, architecture %s\n\n", spec.name.c_str(),
          m.cycles_per_sample() == 1 ? "pipelined" : "serial");
  appendf(out, "latency: %d clocks (sample accepted at edge t, out_valid after edge t + %d)\n",
          m.latency(), m.latency());
  appendf(out, "throughput: %.6g samples/clock (cycles per sample %d)\n\n",
          1.0 / m.cycles_per_sample(), m.cycles_per_sample());
  out += "resources:\n" + m.resources().table() + "\n";
  if (with_listing) out += listing(m);
  return out;
}

/// The VCD writer of `o.vcd` on `file` (null without --vcd).
template <class Model>
std::unique_ptr<vcd_writer> open_vcd(const fixed::pipeline_spec& spec, const Model& m,
                                     const random_check_options& o, std::ofstream& file) {
  if (o.vcd.empty()) return nullptr;
  file.open(o.vcd);
  if (!file) throw std::runtime_error("cannot write --vcd file " + o.vcd);
  std::string module = "rtl_" + spec.name;
  for (char& c : module)
    if (c == '-' || c == '.' || c == '/') c = '_';  // a plain identifier for every viewer
  return std::make_unique<vcd_writer>(
      file, m.registers(), module,
      "magfx rtl --spec " + spec.name + " --seed " + std::to_string(o.seed));
}

/// Closes the VCD file; a write error (a full disk) is an error naming it.
void close_vcd(std::ofstream& file, const std::string& path) {
  file.flush();
  file.close();
  if (!file) throw std::runtime_error("--vcd " + path + ": write failed (disk full or I/O error)");
}

template <class Model>
random_check_report run(const fixed::pipeline_spec& spec, const fixed::pipeline_constants& k,
                        const random_check_options& o) {
  Model m(spec, k);
  const fixed::heading_pipeline ref(spec, k);
  random_check_report rep;
  rep.text = header(spec, m, o.listing);
  activity_counter act(m.registers());
  probe pr;
  pr.activity = &act;
  std::ofstream vcd_file;
  const std::unique_ptr<vcd_writer> vcd = open_vcd(spec, m, o, vcd_file);
  pr.vcd = vcd.get();
  m.attach_probe(&pr);
  std::mt19937_64 g(o.seed);
  std::deque<std::uint64_t> expect;
  std::uint64_t offered = 0, received = 0;
  fixed::pipeline_input next = random_input(spec, g);
  const auto t0 = std::chrono::steady_clock::now();
  while (received < o.samples) {
    if (m.step({offered < o.samples, next})) {
      expect.push_back(ref.run(next).heading);
      ++offered;
      next = random_input(spec, g);
    }
    if (!m.output().valid) continue;
    if ((expect.empty() || m.output().stages->heading != expect.front()) && ++rep.mismatches <= 5)
      appendf(rep.problems, "mismatch at output %llu, cycle %llu\n", static_cast<ull>(received),
              static_cast<ull>(m.cycle()));
    if (!expect.empty()) expect.pop_front();
    if (++received == o.vcd_samples && vcd) {
      pr.vcd = nullptr;  // waveforms of the first samples only; activity continues
      close_vcd(vcd_file, o.vcd);
    }
  }
  if (vcd_file.is_open()) close_vcd(vcd_file, o.vcd);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.width_violations = pr.width_violations;
  appendf(rep.text, "activity (seed %llu, %llu random samples):\n%s\n", static_cast<ull>(o.seed),
          static_cast<ull>(o.samples), act.summary(o.samples, o.top).c_str());
  if (!o.vcd.empty())
    appendf(rep.text, "VCD: %s (first %llu samples, %zu registers)\n", o.vcd.c_str(),
            static_cast<ull>(o.vcd_samples), m.registers().size());
  appendf(rep.text, "simulated %llu samples in %llu clocks, %.3f s (with activity counting)\n",
          static_cast<ull>(o.samples), static_cast<ull>(m.cycle()), sec);
  appendf(rep.text, "register widths: %llu values outside their declared width\n",
          static_cast<ull>(pr.width_violations));
  appendf(rep.text, "equivalence with fixed/: %llu samples, %llu mismatches (%s)\n",
          static_cast<ull>(o.samples), static_cast<ull>(rep.mismatches),
          rep.mismatches == 0 ? "bit-exact" : "FAILED");
  return rep;
}

}  // namespace

fixed::pipeline_input random_input(const fixed::pipeline_spec& s, std::mt19937_64& g) {
  auto sv = [&](int bits) {
    const std::int64_t lim = std::int64_t{1} << (bits - 1);
    return std::uniform_int_distribution<std::int64_t>(-lim, lim - 1)(g);
  };
  fixed::pipeline_input in;
  for (int n = 0; n < s.sensors; ++n)
    for (auto& v : in.mag[static_cast<std::size_t>(n)]) v = sv(s.mag_bits);
  in.pitch = g() & ((std::uint64_t{1} << s.attitude_bits) - 1U);
  in.roll = g() & ((std::uint64_t{1} << s.attitude_bits) - 1U);
  if (s.attitude == fixed::attitude_source::accelerometer)
    for (auto& v : in.accel) v = sv(s.accel_bits);
  return in;
}

random_check_report random_check(const fixed::pipeline_spec& spec,
                                 const fixed::pipeline_constants& constants, architecture arch,
                                 const random_check_options& o) {
  if (o.samples == 0) throw std::invalid_argument("random_check: samples must be at least 1");
  return arch == architecture::pipelined ? run<pipelined_model>(spec, constants, o)
                                         : run<serial_model>(spec, constants, o);
}

}  // namespace magfx::rtl_model
