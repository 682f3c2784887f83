// The generated block-level $readmemh testbench tb_magfx_blocks (pipelined blocks alone): the
// heading CORDIC atan2, the tilt sin/cos CORDIC and the calibration matrix x vector, driven by
// the block vector sets of docs/vectors.md (scenarios cordic-atan2, cordic-sincos, matvec).
// One module for the three so that Verilator builds it once: +block= selects the unit.
#include <sstream>
#include <string>
#include <vector>

#include "blocks.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl::detail {

namespace {

struct port {
  std::string stream;  // file stem
  std::string pin;     // DUT port
  int width;
};

struct unit {
  std::string kind;    // +block= value, the vectors scenario name
  std::string module;  // DUT module
  int latency;         // edges from the accepting edge to out_valid
  std::vector<port> ins, outs;
};

// The units under test: the heading atan2, the tilt sin/cos (eq. 5 only: the rotation form has
// no such module), the matvec (and the small atan2).
std::vector<unit> units_of(const fixed::pipeline_spec& s, const widths& w,
                           const fixed::cordic_atan2_config* small) {
  const int nb = w.heading.input_bits, hw = w.head, bt = s.trig.width;
  std::vector<unit> units = {
      {"cordic-atan2",
       "magfx_atan2_heading",
       atan2_latency(w.heading) - 1,
       {{"y", "y_i", nb}, {"x", "x_i", nb}},
       {{"angle", "angle_o", hw}, {"magnitude", "mag_o", w.heading.magnitude_bits()}}}};
  if (s.tilt == fixed::tilt_form::eq5_sincos)
    units.push_back({"cordic-sincos",
                     "magfx_sincos_tilt",
                     rotation_latency(w.tilt_sincos) - 1,
                     {{"angle", "angle", w.att}},
                     {{"cos", "cos_o", bt}, {"sin", "sin_o", bt}}});
  unit& matvec = units.emplace_back(unit{"matvec", "magfx_matvec", 1, {}, {}});
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      matvec.ins.push_back(
          {numbered(numbered("m", r), c), numbered("m", 3 * r + c), s.matrix.width});
  const char* xyz[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    matvec.ins.push_back({std::string("v_") + xyz[i], numbered("d", i), w.centred});
    matvec.outs.push_back({std::string("out_") + xyz[i], numbered("c", i), s.calibrated.width});
  }
  if (small != nullptr) {
    const int sb = small->input_bits;
    units.push_back({"cordic-atan2-small",
                     "magfx_atan2_small",
                     atan2_latency(*small) - 1,
                     {{"y", "y_i", sb}, {"x", "x_i", sb}},
                     {{"angle", "angle_o", hw}, {"magnitude", "mag_o", small->magnitude_bits()}}});
  }
  return units;
}

// The prefix of unit u's signals: "u<u>_".
std::string prefix_of(std::size_t u) {
  return numbered("u", static_cast<long long>(u), "_");
}

// Memories, output wires and the instance of every unit.
void emit_units(std::ostringstream& o, const std::vector<unit>& units) {
  for (std::size_t u = 0; u < units.size(); ++u) {
    const unit& x = units[u];
    const std::string p = prefix_of(u);
    for (const auto& pt : x.ins)
      o << "  reg " << uw(pt.width) << " " << p << pt.stream << " [0:MAXN-1];\n";
    for (const auto& pt : x.outs)
      o << "  reg " << uw(pt.width) << " " << p << "e_" << pt.stream << " [0:MAXN-1];\n  wire "
        << uw(pt.width) << " " << p << pt.stream << "_o;\n";
    o << "  wire " << p << "ov;\n  " << x.module << " dut" << u
      << " (.clk(clk), .rst(rst), .in_valid(go && sel == " << u << ")";
    for (const auto& pt : x.ins) o << ", ." << pt.pin << "(" << p << pt.stream << "[ii])";
    o << ", .out_valid(" << p << "ov)";
    for (const auto& pt : x.outs) o << ", ." << pt.pin << "(" << p << pt.stream << "_o)";
    o << ");\n";
  }
}

// The initial block: plusargs, then the selected unit's streams.
void emit_setup(std::ostringstream& o, const std::vector<unit>& units, const std::string& kinds) {
  o << "  initial begin : setup\n    string path;\n    errors = 0; ii = 0; oc = 0; cycle = 0; sel "
       "= -1;\n"
    << "    if (!$value$plusargs(\"n=%d\", n) || n < 1 || n > MAXN) begin $display(\"FAIL: "
       "+n=<1..MAXN> "
       "missing\"); $fatal(1); end\n"
    << "    if (!$value$plusargs(\"vectors=%s\", dir)) begin $display(\"FAIL: +vectors= "
       "missing\"); "
       "$fatal(1); end\n"
    << "    if (!$value$plusargs(\"block=%s\", blk)) blk = \"\";\n";
  for (std::size_t u = 0; u < units.size(); ++u) {
    const unit& x = units[u];
    const std::string p = prefix_of(u);
    o << "    if (blk == \"" << x.kind << "\") begin\n      sel = " << u << ";\n";
    for (const auto& pt : x.ins)
      o << "      load(\"" << pt.stream << "\", path); $readmemh(path, " << p << pt.stream
        << ", 0, n - 1);\n";
    for (const auto& pt : x.outs)
      o << "      load(\"" << pt.stream << "\", path); $readmemh(path, " << p << "e_" << pt.stream
        << ", 0, n - 1);\n";
    o << "    end\n";
  }
  o << "    if (sel < 0) begin $display(\"FAIL: +block=%0s: expected " << kinds
    << "\", blk); $fatal(1); end\n"
    << "    repeat (3) @(posedge clk);\n    rst <= 1'b0;\n  end\n";
}

// The output check of the selected unit: every stream bit-exact, every latency.
void emit_checks(std::ostringstream& o, const std::vector<unit>& units) {
  o << "  always @(posedge clk) if (!rst && ov) begin\n";
  for (std::size_t u = 0; u < units.size(); ++u) {
    const unit& x = units[u];
    const std::string p = prefix_of(u);
    o << "    if (sel == " << u << ") begin\n";
    for (const auto& pt : x.outs)
      o << "      if (" << p << pt.stream << "_o !== " << p << "e_" << pt.stream << "[oc]) begin\n"
        << "        errors = errors + 1;\n        if (errors <= 10) $display(\"FAIL: record %0d "
           "stream "
        << pt.stream << ": expected %h, got %h\", oc, " << p << "e_" << pt.stream << "[oc], " << p
        << pt.stream << "_o);\n      end\n";
    o << "      if (cycle - 1 - in_cycle[oc] != " << x.latency << ") begin errors = errors + 1;\n"
      << "        if (errors <= 10) $display(\"FAIL: record %0d: latency %0d, expected "
      << x.latency << "\", oc, cycle - 1 - in_cycle[oc]); end\n    end\n";
  }
  o << "    oc <= oc + 1;\n  end\n";
}

}  // namespace

std::string block_testbench(const fixed::pipeline_spec& s, const widths& w,
                            const fixed::cordic_atan2_config* small) {
  const std::vector<unit> units = units_of(s, w, small);
  std::string kinds;  // "a, b or c"
  for (std::size_t u = 0; u < units.size(); ++u)
    kinds.append(u == 0 ? "" : u + 1 == units.size() ? " or " : ", ").append(units[u].kind);
  std::string ov = "1'b0";  // sel picks the unit's out_valid
  for (std::size_t u = units.size(); u-- > 0;) {
    const auto n = static_cast<long long>(u);
    ov = numbered("sel == ", n, " ? ").append(numbered("u", n, "_ov : ")).append(ov);
  }
  std::ostringstream o;
  o << "// Block testbench: +block=<" << kinds
    << "> +n=<records> +vectors=<dir>\n"
       "// (a block vector folder of docs/vectors.md). One record per clock; every output "
       "compared\n"
       "// bit for bit in order, every record's latency checked. Prints PASS or FAIL; $fatal on "
       "FAIL.\n"
    << "`timescale 1ns/1ps\nmodule tb_magfx_blocks;\n  parameter integer MAXN = 65536;\n"
    << "  reg clk = 1'b0;\n  always #5 clk = ~clk;\n  reg rst = 1'b1;\n"
    << "  integer n, ii, oc, cycle, errors, sel;\n  string dir, blk;\n  integer in_cycle "
       "[0:MAXN-1];\n"
    << "  wire go = !rst && ii < n;\n";
  emit_units(o, units);
  o << "  wire ov = " << ov << ";\n"
    << "  function automatic bit exists(input string p);\n    integer fd;\n"
    << "    fd = $fopen(p, \"r\");\n    if (fd == 0) return 0;\n    $fclose(fd);\n    return 1;\n"
    << "  endfunction\n"
    << "  task automatic load(input string stream, output string path);\n"
    << "    path = {dir, \"/\", stream, \".hex\"};\n"
    << "    if (!exists(path)) begin $display(\"FAIL: stream %0s: no file '%0s'\", stream, path); "
       "$fatal(1); end\n  endtask\n";
  emit_setup(o, units, kinds);
  o << "  always @(posedge clk) begin\n    if (!rst) cycle <= cycle + 1;\n"
    << "    if (go) begin in_cycle[ii] <= cycle; ii <= ii + 1; end\n  end\n";
  emit_checks(o, units);
  o << "  always @(posedge clk) begin\n    if (!rst && oc == n) begin\n"
    << "      if (errors == 0) begin $display(\"PASS: %0d records of block %0s, bit-exact\", n, "
       "blk); "
       "$finish; end\n"
    << "      else begin $display(\"FAIL: %0d errors\", errors); $fatal(1); end\n    end\n"
    << "    if (cycle > n + 200) begin $display(\"FAIL: timeout, %0d of %0d outputs\", oc, n); "
       "$fatal(1); end\n  end\nendmodule\n";
  return o.str();
}

}  // namespace magfx::hdl::detail
