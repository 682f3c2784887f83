// The generated $readmemh testbench of magfx_heading (Icarus -g2012 and Verilator --binary):
// every stream file is named by a plusarg, inputs are offered at full rate under the valid/ready
// handshake, every stage output present is compared bit for bit, and the latency of every record
// is checked (and against an expected-cycle file when one is given).
#include <sstream>
#include <string>
#include <vector>

#include "blocks.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl::detail {

namespace {

struct stream {
  std::string name;  // plusarg and port name
  int width;
};

// Expected streams, grouped by the valid that qualifies them.
struct group {
  std::string valid;
  std::vector<stream> outs;
};

// Every stream and constant of the testbench.
struct tb_streams {
  std::vector<stream> inputs;
  std::vector<std::string> konst;
  std::vector<group> groups;
  int head = 0;     // heading bits (corrections are compared modulo 2^head)
  int sensors = 1;  // constants per file: 3 offsets and 9 coefficients per sensor
};

tb_streams streams_of(const fixed::pipeline_spec& s, const widths& w) {
  tb_streams t;
  t.inputs = {{"mag_x", w.mag}, {"mag_y", w.mag}, {"mag_z", w.mag}};
  if (w.sensors == 2)
    t.inputs.insert(t.inputs.end(), {{"mag2_x", w.mag}, {"mag2_y", w.mag}, {"mag2_z", w.mag}});
  if (w.accel)
    t.inputs.insert(
        t.inputs.end(),
        {{"accel_x", s.accel_bits}, {"accel_y", s.accel_bits}, {"accel_z", s.accel_bits}});
  else
    t.inputs.insert(t.inputs.end(), {{"pitch", w.att}, {"roll", w.att}});
  t.konst = {"off_x", "off_y", "off_z"};
  if (w.sensors == 2) t.konst.insert(t.konst.end(), {"off2_x", "off2_y", "off2_z"});
  for (int i = 0; i < 9 * w.sensors; ++i) t.konst.push_back(numbered("mr", i));
  for (const char* k : {"dev_a", "dev_b", "dev_c", "dev_d", "dev_e", "decl"}) t.konst.push_back(k);
  const int cw = s.calibrated.width, lw = s.level.width;
  t.groups = {{"cal_valid", {{"calibrated_x", cw}, {"calibrated_y", cw}, {"calibrated_z", cw}}},
              {"lvl_valid", {{"level_x", lw}, {"level_y", lw}}},
              {"mh_valid", {{"magnetic_heading", w.head}}},
              {"out_valid", {{"heading", w.head}, {"correction", w.corr}}}};
  // Accelerometer attitude: pitch and roll are outputs (group after out_valid, whose checker
  // is oc3).
  if (w.accel) t.groups.push_back({"att_valid", {{"pitch", w.att}, {"roll", w.att}}});
  t.sensors = w.sensors;
  t.head = w.head;
  return t;
}

// correction files may use any width: compared modulo 2^heading_bits (the bits that reach
// the heading); the memory is 64 bits so no word is truncated on load.
int mem_width(const stream& st) {
  return st.name == "correction" ? 64 : st.width;
}
std::string compared(const tb_streams& t, const stream& st, const std::string& a) {
  if (st.name != "correction") return a;
  std::string r = a;
  r.append("[").append(std::to_string(t.head - 1)).append(":0]");
  return r;
}
// Stream names are those of docs/vectors.md; the DUT's ports are shorter.
std::string port_of(const std::string& n) {
  if (n.rfind("calibrated_", 0) == 0) return "cal_" + n.substr(11);
  if (n.rfind("level_", 0) == 0) return "lvl_" + n.substr(6);
  if (n == "magnetic_heading") return "mag_heading";
  if (n == "pitch" || n == "roll") return "att_" + n;  // outputs only with the accelerometer
  return n;
}

void emit_header(std::ostringstream& o, const tb_streams& t, int latency, int interval) {
  o << "// Testbench: +n=<records> +vectors=<dir>: a vector folder of docs/vectors.md, each "
       "stream\n"
       "// <dir>/<stream>.hex (a plusarg +<stream>=<file> overrides one). Inputs mag_x mag_y "
       "mag_z\n"
       "// pitch roll; constants const_offset const_matrix const_deviation; expected streams, "
       "each\n"
       "// compared when present: calibrated_x/y/z level_x/y magnetic_heading correction (modulo\n"
       "// 2^heading_bits) heading (required); cycle_<arch> (or +cycles=<file>): the edge after\n"
       "// which out_valid carries each record, edge 0 = first edge after reset, records offered\n"
       "// back to back. Every record's latency is checked too. Prints PASS or FAIL; $fatal on "
       "FAIL.\n"
    << "`timescale 1ns/1ps\nmodule tb_magfx_heading;\n"
    << "  parameter integer MAXN = 65536;\n"
    << "  localparam integer LATENCY = " << latency << ", INTERVAL = " << interval << ";\n"
    << "  reg clk = 1'b0;\n  always #5 clk = ~clk;\n  reg rst = 1'b1;\n"
    << "  integer n, ii, cycle, errors, first_cycle;\n  string dir, path;\n"
    << "  reg have_cycles;\n  reg [63:0] exp_cycle [0:MAXN-1];\n  integer in_cycle [0:MAXN-1];\n"
    << "  reg [63:0] kmem [0:" << t.konst.size() - 1 << "];\n";
  for (const auto& st : t.inputs)
    o << "  reg " << uw(st.width) << " m_" << st.name << " [0:MAXN-1];\n";
  for (const auto& g : t.groups)
    for (const auto& st : g.outs)
      o << "  reg " << uw(mem_width(st)) << " e_" << st.name << " [0:MAXN-1];\n  reg h_" << st.name
        << ";\n";
}

void emit_dut(std::ostringstream& o, const fixed::pipeline_spec& s, const tb_streams& t) {
  o << "  wire in_ready;\n  wire in_valid = !rst && ii < n;\n";
  for (const auto& k : t.konst) o << "  wire [63:0] k_" << k << ";\n";
  for (const auto& g : t.groups) {
    o << "  wire " << g.valid << ";\n";
    for (const auto& st : g.outs) o << "  wire " << uw(st.width) << " " << st.name << ";\n";
  }
  o << "  magfx_heading dut (.clk(clk), .rst(rst), .in_valid(in_valid), .in_ready(in_ready)";
  for (const auto& st : t.inputs) o << ",\n    ." << st.name << "(m_" << st.name << "[ii])";
  for (const auto& k : t.konst) {
    const int kw = k[0] == 'o'   ? s.offset.width
                   : k[0] == 'm' ? s.matrix.width
                                 : s.deviation_coef.width;
    o << ",\n    ." << k << "(k_" << k << "[" << kw - 1 << ":0])";
  }
  for (const auto& g : t.groups) {
    o << ",\n    ." << g.valid << "(" << g.valid << ")";
    for (const auto& st : g.outs) o << ", ." << port_of(st.name) << "(" << st.name << ")";
  }
  o << ");\n";
  for (std::size_t i = 0; i < t.konst.size(); ++i)
    o << "  assign k_" << t.konst[i] << " = kmem[" << i << "];\n";
}

void emit_loading(std::ostringstream& o, const tb_streams& t, const std::string& arch) {
  o << "  // A stream's file: +<stream>=<file>, else <vectors dir>/<stream>.hex.\n"
    << "  function automatic string file_of(input string stream);\n"
    << "    string p;\n"
    << "    if ($value$plusargs({stream, \"=%s\"}, p)) return p;\n"
    << "    if (dir != \"\") return {dir, \"/\", stream, \".hex\"};\n"
    << "    return \"\";\n  endfunction\n"
    << "  function automatic bit exists(input string p);\n"
    << "    integer fd;\n    if (p == \"\") return 0;\n    fd = $fopen(p, \"r\");\n"
    << "    if (fd == 0) return 0;\n    $fclose(fd);\n    return 1;\n  endfunction\n"
    << "  initial begin\n    errors = 0; ii = 0; cycle = 0; first_cycle = -1;\n"
    << "    if (!$value$plusargs(\"n=%d\", n)) begin $display(\"FAIL: +n=<records> missing\"); "
       "$fatal(1); end\n"
    << "    if (n < 1 || n > MAXN) begin $display(\"FAIL: +n=%0d outside 1..%0d (raise MAXN)\", n, "
       "MAXN); $fatal(1); end\n"
    << "    if (!$value$plusargs(\"vectors=%s\", dir)) dir = \"\";\n";
  for (const auto& st : t.inputs)
    o << "    path = file_of(\"" << st.name << "\");\n"
      << "    if (!exists(path)) begin $display(\"FAIL: input stream " << st.name
      << ": no file '%0s'\", path); $fatal(1); end\n"
      << "    $readmemh(path, m_" << st.name << ", 0, n - 1);\n";
  o << "    for (integer k = 0; k < " << t.konst.size() << "; k = k + 1) kmem[k] = 64'd0;\n";
  // Constants: const_offset.hex (MR0 x y z), const_matrix.hex (MR row-major),
  // const_deviation.hex (A B C D E declination), as docs/vectors.md.
  const int no = 3 * t.sensors, nm = 9 * t.sensors;
  const struct {
    const char* file;
    int first, last;
  } kfiles[] = {{"const_offset", 0, no - 1},
                {"const_matrix", no, no + nm - 1},
                {"const_deviation", no + nm, no + nm + 5}};
  for (const auto& kf : kfiles)
    o << "    path = file_of(\"" << kf.file << "\");\n"
      << "    if (!exists(path)) begin $display(\"FAIL: constants " << kf.file
      << ": no file '%0s'\", path); $fatal(1); end\n"
      << "    $readmemh(path, kmem, " << kf.first << ", " << kf.last << ");\n";
  for (const auto& g : t.groups)
    for (const auto& st : g.outs)
      o << "    path = file_of(\"" << st.name << "\");\n    h_" << st.name << " = exists(path);\n"
        << "    if (h_" << st.name << ") $readmemh(path, e_" << st.name << ", 0, n - 1);\n";
  o << "    if (!exists(file_of(\"heading\"))) begin $display(\"FAIL: expected stream heading "
       "missing\"); $fatal(1); end\n"
    << "    if (!$value$plusargs(\"cycles=%s\", path)) path = file_of(\"cycle_" << arch << "\");\n"
    << "    have_cycles = exists(path);\n"
    << "    if (have_cycles) $readmemh(path, exp_cycle, 0, n - 1);\n"
    << "    repeat (3) @(posedge clk);\n    rst <= 1'b0;\n  end\n";
}

// The checker of one valid group, counting its records in `cnt`.
void emit_group_check(std::ostringstream& o, const tb_streams& t, const group& g,
                      const std::string& cnt) {
  o << "  integer " << cnt << " = 0;\n  always @(posedge clk) if (!rst && " << g.valid
    << ") begin\n"
    << "    if (" << cnt << " >= n) begin errors = errors + 1; $display(\"FAIL: " << g.valid
    << " beyond record %0d\", n); end\n    else begin\n";
  for (const auto& st : g.outs)
    o << "      if (h_" << st.name << " && " << compared(t, st, st.name)
      << " !== " << compared(t, st, "e_" + st.name + "[" + cnt + "]")
      << ") begin\n        errors = errors + 1;\n        if (errors <= 10) $display(\"FAIL: "
         "record %0d stream "
      << st.name << ": expected %h, got %h (bits %h differ)\", " << cnt << ", e_" << st.name << "["
      << cnt << "], " << st.name << ", e_" << st.name << "[" << cnt << "] ^ " << st.name
      << ");\n      end\n";
  if (g.valid == "out_valid") {
    // out_valid is sampled one edge after the edge that raised it: latency = edges from the
    // accepting edge to the raising edge (the rtl-model's definition).
    o << "      if (cycle - 1 - in_cycle[" << cnt << "] != LATENCY) begin errors = errors + 1;\n"
      << "        if (errors <= 10) $display(\"FAIL: record %0d: latency %0d, expected %0d\", "
      << cnt << ", cycle - 1 - in_cycle[" << cnt << "], LATENCY); end\n"
      << "      if (have_cycles && cycle - 1 - first_cycle != exp_cycle[" << cnt
      << "]) begin errors = errors + 1;\n"
      << "        if (errors <= 10) $display(\"FAIL: record %0d: out at edge %0d, expected "
         "%0d\", "
      << cnt << ", cycle - 1 - first_cycle, exp_cycle[" << cnt << "]); end\n";
  }
  o << "    end\n    " << cnt << " <= " << cnt << " + 1;\n  end\n";
}

void emit_finish(std::ostringstream& o, const tb_streams& t) {
  o << "  always @(posedge clk) begin\n"
    << "    if (!rst && oc3 == n) begin\n"
    << "      if (errors == 0 && oc0 == n && oc1 == n && oc2 == n"
    << (t.groups.size() > 4 ? " && oc4 == n" : "") << ") begin\n"
    << "        $display(\"PASS: %0d records, every present stream bit-exact, latency %0d\", n, "
       "LATENCY);\n        $finish;\n"
    << "      end else begin $display(\"FAIL: %0d errors\", errors); $fatal(1); end\n    end\n"
    << "    if (cycle > n * INTERVAL + LATENCY + 100) begin\n"
    << "      $display(\"FAIL: timeout after %0d clocks: %0d of %0d headings\", cycle, oc3, n);\n"
    << "      $fatal(1);\n    end\n  end\nendmodule\n";
}

}  // namespace

std::string testbench(const fixed::pipeline_spec& s, const widths& w, const std::string& arch,
                      int latency, int interval) {
  const tb_streams t = streams_of(s, w);
  std::ostringstream o;
  emit_header(o, t, latency, interval);
  emit_dut(o, s, t);
  emit_loading(o, t, arch);
  // Driving: one record per accepted handshake.
  o << "  always @(posedge clk) begin\n    if (!rst) cycle <= cycle + 1;\n"
    << "    if (in_valid && in_ready) begin\n"
    << "      if (first_cycle < 0) first_cycle = cycle;\n"
    << "      in_cycle[ii] <= cycle;\n      ii <= ii + 1;\n    end\n  end\n";
  // Checking, one counter per valid group.
  int gi = 0;
  for (const auto& g : t.groups) emit_group_check(o, t, g, numbered("oc", gi++));
  emit_finish(o, t);
  return o.str();
}

}  // namespace magfx::hdl::detail
