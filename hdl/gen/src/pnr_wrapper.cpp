// The place-and-route wrapper magfx_pnr_top and its iCE40 UP5K (sg48) pin file: the core has
// hundreds of I/O bits, a package has 39 pins, so constants and samples are shifted in one bit
// per clock and the result is shifted out (docs/hdl.md, "Place and route").
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "blocks.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl::detail {

namespace {

// A port of the core fed from, or captured into, a shift register: name and width.
using field = std::pair<std::string, int>;

std::vector<field> constant_fields(const fixed::pipeline_spec& s) {
  std::vector<field> f;
  for (const char* k : {"off_x", "off_y", "off_z"}) f.emplace_back(k, s.offset.width);
  if (s.sensors == 2)
    for (const char* k : {"off2_x", "off2_y", "off2_z"}) f.emplace_back(k, s.offset.width);
  for (int i = 0; i < 9 * s.sensors; ++i) f.emplace_back(numbered("mr", i), s.matrix.width);
  for (const char* k : {"dev_a", "dev_b", "dev_c", "dev_d", "dev_e", "decl"})
    f.emplace_back(k, s.deviation_coef.width);
  return f;
}

std::vector<field> sample_fields(const fixed::pipeline_spec& s, const widths& w) {
  std::vector<field> f = {{"mag_x", w.mag}, {"mag_y", w.mag}, {"mag_z", w.mag}};
  if (w.sensors == 2) f.insert(f.end(), {{"mag2_x", w.mag}, {"mag2_y", w.mag}, {"mag2_z", w.mag}});
  if (w.accel)
    f.insert(f.end(),
             {{"accel_x", s.accel_bits}, {"accel_y", s.accel_bits}, {"accel_z", s.accel_bits}});
  else
    f.insert(f.end(), {{"pitch", w.att}, {"roll", w.att}});
  return f;
}

// "a b c" of the fields' names.
std::string names_of(const std::vector<field>& f) {
  std::string r;
  for (const auto& x : f) r += (r.empty() ? "" : " ") + x.first;
  return r;
}

int total_bits(const std::vector<field>& f) {
  int n = 0;
  for (const auto& x : f) n += x.second;
  return n;
}

// A shift register `reg` of all fields, shifted MSB first by `en`/`d`; the first field sits in
// the top bits (it is shifted in first). Connects each field to the core port of its name.
void loader(std::ostringstream& o, const std::string& reg, const std::string& en,
            const std::string& d, const std::vector<field>& f, std::string& conns) {
  const int n = total_bits(f);
  o << "  reg " << uw(n) << " " << reg << ";\n  always @(posedge clk) if (" << en << ") " << reg
    << " <= {" << reg << "[" << n - 2 << ":0], " << d << "};\n";
  int hi = n - 1;
  for (const auto& [name, width] : f) {
    conns += ", ." + name + "(" + reg + "[" + std::to_string(hi) + ":" +
             std::to_string(hi - width + 1) + "])";
    hi -= width;
  }
}

}  // namespace

std::string pnr_wrapper(const fixed::pipeline_spec& s, const widths& w) {
  const auto consts = constant_fields(s), samples = sample_fields(s, w);
  const int nr = fixed::status_word_bits + w.corr + w.head, cw = s.calibrated.width,
            lw = s.level.width;
  std::ostringstream o;
  o << "// Place-and-route wrapper of magfx_heading (12 pins, magfx_pnr_up5k.pcf):\n"
    << "//   cfg_en/cfg_d: at each clock with cfg_en, cfg_d is shifted into the constant "
       "register,\n"
    << "//     MSB first, in the order off_x off_y off_z"
    << (s.sensors == 2 ? " off2_x off2_y off2_z mr0..mr17" : " mr0..mr8") << " dev_a..dev_e decl ("
    << total_bits(consts) << " bits);\n"
    << "//     load it while no sample is in flight (the core treats constants as quasi-static).\n"
    << "//   smp_en/smp_d: the same for the sample register, " << names_of(samples) << " ("
    << total_bits(samples) << " bits);\n"
    << "//   in_valid/in_ready: the core's handshake, with the sample register as its data.\n"
    << "//   out_valid/out_ready: the core's; when both are 1, {status, correction, heading} ("
    << nr << " bits) is\n"
    << "//     captured into the result register, which res_en shifts out MSB first on res_q.\n"
    << "module magfx_pnr_top (\n  input wire clk, input wire rst,\n"
    << "  input wire cfg_en, input wire cfg_d, input wire smp_en, input wire smp_d,\n"
    << "  input wire in_valid, output wire in_ready,\n"
    << "  output wire out_valid, input wire out_ready, input wire res_en, output wire res_q\n);\n";
  std::string conns;
  loader(o, "cfg", "cfg_en", "cfg_d", consts, conns);
  loader(o, "smp", "smp_en", "smp_d", samples, conns);
  // The stage outputs are observation ports of the core; the wrapper reads the result only.
  o << "  /* verilator lint_off UNUSEDSIGNAL */\n"
    << "  wire cal_v, lvl_v, mh_v;\n  wire " << sw(cw) << " cal_x, cal_y, cal_z;\n  wire " << sw(lw)
    << " lvl_x, lvl_y;\n  wire " << uw(w.head) << " mag_heading;\n"
    << (w.accel ? "  wire att_v;\n  wire " + uw(w.att) + " att_pitch, att_roll;\n" : "")
    << "  /* verilator lint_on UNUSEDSIGNAL */\n"
    << "  wire " << uw(w.head) << " heading;\n  wire " << sw(w.corr) << " correction;\n  wire "
    << uw(fixed::status_word_bits) << " status;\n"
    << "  magfx_heading u_core (.clk(clk), .rst(rst), .in_valid(in_valid), .in_ready(in_ready),"
    << " .out_ready(out_ready)" << conns
    << ",\n    .cal_valid(cal_v), .cal_x(cal_x), .cal_y(cal_y), .cal_z(cal_z),"
    << (w.accel ? " .att_valid(att_v), .att_pitch(att_pitch), .att_roll(att_roll)," : "")
    << " .lvl_valid(lvl_v), .lvl_x(lvl_x), .lvl_y(lvl_y),\n    .mh_valid(mh_v),"
    << " .mag_heading(mag_heading), .out_valid(out_valid), .heading(heading),"
    << " .correction(correction), .status(status));\n"
    << "  reg " << uw(nr) << " res;\n"
    << "  always @(posedge clk)\n    if (out_valid && out_ready) res <= {status, correction, "
       "heading};\n"
    << "    else if (res_en) res <= {res[" << nr - 2 << ":0], 1'b0};\n"
    << "  assign res_q = res[" << nr - 1 << "];\nendmodule\n";
  return o.str();
}

std::string pnr_pins() {
  // iCE40 UP5K sg48: pin 35 is a global-buffer input (the 12 MHz clock of common boards); the
  // others are plain I/O banks 0-2, away from the RGB LED driver pins 39-41.
  return "# magfx_pnr_top on an iCE40 UP5K, package sg48 (scripts/pnr-table.sh, docs/hdl.md)\n"
         "set_io clk 35\nset_io rst 10\nset_io cfg_en 11\nset_io cfg_d 12\nset_io smp_en 13\n"
         "set_io smp_d 18\nset_io in_valid 19\nset_io in_ready 20\nset_io out_valid 21\n"
         "set_io out_ready 26\nset_io res_en 23\nset_io res_q 25\n";
}

}  // namespace magfx::hdl::detail
