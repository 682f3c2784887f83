// The generated $readmemh testbench of magfx_heading (Icarus -g2012 and Verilator --binary):
// every stream file is named by a plusarg; inputs are offered back to back, or in a seeded stress
// run with idle gaps (junk data), out_ready stalls and mid-run resets; every stage output present
// is checked by an in-order scoreboard, bit for bit and for X; in_ready must be low in reset; a
// quiet drain fails on any extra output; latency is checked (and against an expected-cycle file).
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
              {"out_valid",
               {{"heading", w.head}, {"correction", w.corr}, {"status", fixed::status_word_bits}}}};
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
       "// 2^heading_bits) status heading (required); cycle_<arch> (or +cycles=<file>): the edge "
       "after\n"
       "// which out_valid carries each record, edge 0 = first edge after reset, records offered\n"
       "// back to back. Every record's latency is checked too. Prints PASS or FAIL; $fatal on "
       "FAIL.\n"
       "// +stress=1: seeded stress run (+seed=<n>, printed; +gap=<% idle clocks, junk data>,\n"
       "// +stall=<% clocks out_ready low, plus long stalls>, +resets=<mid-run resets of 1-3\n"
       "// clocks>, +pauses=<idle spells, out_ready high, long enough to empty the design>): the\n"
       "// source holds a record until accepted; a reset loses every record accepted\n"
       "// and not yet taken at each output (docs/hdl.md). Always: in-order scoreboard, X checks,\n"
       "// in_ready low in reset, and a drain that fails on any extra output. +trace=<file>: one\n"
       "// line per edge (rst in_valid record in_ready out_ready out_valid heading status) for\n"
       "// hdl_handshake_trace, which replays it into the rtl-model.\n"
    << "`timescale 1ns/1ps\nmodule tb_magfx_heading;\n"
    << "  parameter integer MAXN = 65536;\n"
    << "  localparam integer LATENCY = " << latency << ", INTERVAL = " << interval << ";\n"
    << "  reg clk = 1'b0;\n  always #5 clk = ~clk;\n  reg rst = 1'b1;\n"
    << "  integer n, ii, cycle, errors, first_cycle, lost, resets_done, stalls, drain;\n"
    << "  integer stress, gap, stall, resets, next_reset, rst_left, burst, tfd;\n"
    << "  integer pauses, next_pause, pause_left, pauses_done;\n"
    << "  reg [63:0] seed, rng;\n  reg started, offer;\n  string dir, path;\n"
    << "  reg have_cycles;\n  reg [63:0] exp_cycle [0:MAXN-1];\n  integer in_cycle [0:MAXN-1];\n"
    << "  reg [63:0] kmem [0:" << t.konst.size() - 1 << "];\n";
  for (const auto& st : t.inputs)
    o << "  reg " << uw(st.width) << " m_" << st.name << " [0:MAXN-1];\n  reg " << uw(st.width)
      << " d_" << st.name << ";\n";
  for (const auto& g : t.groups)
    for (const auto& st : g.outs)
      o << "  reg " << uw(mem_width(st)) << " e_" << st.name << " [0:MAXN-1];\n  reg h_" << st.name
        << ";\n";
  // xorshift64: the same sequence in every simulator.
  o << "  function automatic [63:0] next_rng(input [63:0] x);\n"
    << "    reg [63:0] y;\n    y = x ^ (x << 13);\n    y = y ^ (y >> 7);\n"
    << "    next_rng = y ^ (y << 17);\n  endfunction\n";
}

void emit_dut(std::ostringstream& o, const fixed::pipeline_spec& s, const tb_streams& t) {
  o << "  wire in_ready;\n  reg in_valid = 1'b0, out_ready = 1'b1;\n";
  for (const auto& k : t.konst) o << "  wire [63:0] k_" << k << ";\n";
  for (const auto& g : t.groups) {
    o << "  wire " << g.valid << ";\n";
    for (const auto& st : g.outs) o << "  wire " << uw(st.width) << " " << st.name << ";\n";
  }
  o << "  magfx_heading dut (.clk(clk), .rst(rst), .in_valid(in_valid), .in_ready(in_ready),"
       " .out_ready(out_ready)";
  for (const auto& st : t.inputs) o << ",\n    ." << st.name << "(d_" << st.name << ")";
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

// Plusargs of the stress run, the seed printed.
void emit_stress_args(std::ostringstream& o) {
  o << "    if (!$value$plusargs(\"stress=%d\", stress)) stress = 0;\n"
    << "    if (!$value$plusargs(\"seed=%d\", seed)) seed = 1;\n"
    << "    if (!$value$plusargs(\"gap=%d\", gap)) gap = stress ? 30 : 0;\n"
    << "    if (!$value$plusargs(\"stall=%d\", stall)) stall = stress ? 30 : 0;\n"
    << "    if (!$value$plusargs(\"resets=%d\", resets)) resets = stress ? 6 : 0;\n"
    << "    if (!$value$plusargs(\"pauses=%d\", pauses)) pauses = stress ? 3 : 0;\n"
    << "    rng = seed ^ 64'h9e3779b97f4a7c15;\n    if (rng == 64'd0) rng = 64'd1;\n"
    << "    next_reset = -1; rst_left = 3; burst = 0; lost = 0; resets_done = 0; stalls = 0;\n"
    << "    next_pause = -1; pause_left = 0; pauses_done = 0;\n"
    << "    drain = -1; started = 1'b0; offer = 1'b0;\n"
    << "    if (stress) $display(\"stress run: seed %0d, %0d%% idle, %0d%% stalls, %0d resets, "
       "%0d pauses\", seed, gap, stall, resets, pauses);\n"
    << "    tfd = 0;\n    if ($value$plusargs(\"trace=%s\", path)) tfd = $fopen(path, \"w\");\n";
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
  emit_stress_args(o);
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
    << "    have_cycles = exists(path) && !stress;\n"
    << "    if (have_cycles) $readmemh(path, exp_cycle, 0, n - 1);\n"
    << "    in_valid <= 1'b1;\n"  // the source offers record 0 through the first reset
    << "    offer = 1'b1;\n";
  for (const auto& st : t.inputs) o << "    d_" << st.name << " <= m_" << st.name << "[0];\n";
  o << "  end\n";
}

// The checker of one valid group at an edge (counter `cnt`: records seen or lost there). A valid
// with no accepted record pending is an error whether or not it is taken; a result is compared
// and counted at the edge that takes it (out_valid && out_ready).
void emit_group_check(std::ostringstream& o, const tb_streams& t, const group& g,
                      const std::string& cnt) {
  const bool out = g.valid == "out_valid";
  o << "    if (" << g.valid << ") begin\n";
  for (const auto& st : g.outs)
    o << "      if (^" << st.name << " === 1'bx) begin errors = errors + 1; $display(\"FAIL: "
      << "edge %0d: " << st.name << " is X while " << g.valid << "\", cycle); end\n";
  o << "      if (" << cnt << " >= ii) begin errors = errors + 1;\n"
    << "        if (errors <= 10) $display(\"FAIL: edge %0d: extra " << g.valid
    << " (%0d records accepted, %0d seen)\", cycle, ii, " << cnt << "); end\n"
    << "      else if (" << (out ? "out_ready" : "1'b1") << ") begin\n";
  for (const auto& st : g.outs)
    o << "        if (h_" << st.name << " && " << compared(t, st, st.name)
      << " !== " << compared(t, st, "e_" + st.name + "[" + cnt + "]")
      << ") begin\n          errors = errors + 1;\n          if (errors <= 10) $display(\"FAIL: "
         "record %0d stream "
      << st.name << ": expected %h, got %h (bits %h differ)\", " << cnt << ", e_" << st.name << "["
      << cnt << "], " << st.name << ", e_" << st.name << "[" << cnt << "] ^ " << st.name
      << ");\n        end\n";
  if (out) {
    // The edge that takes out_valid is one after the edge that raised it at the earliest:
    // latency = edges from the accepting edge to the raising edge (the rtl-model's definition).
    // Exact back to back with out_ready high, at least LATENCY under stalls.
    o << "        if (stress ? cycle - 1 - in_cycle[" << cnt
      << "] < LATENCY : cycle - 1 - in_cycle[" << cnt
      << "] != LATENCY) begin errors = errors + 1;\n"
      << "          if (errors <= 10) $display(\"FAIL: record %0d: latency %0d, expected %0d\", "
      << cnt << ", cycle - 1 - in_cycle[" << cnt << "], LATENCY); end\n"
      << "        if (have_cycles && cycle - 1 - first_cycle != exp_cycle[" << cnt
      << "]) begin errors = errors + 1;\n"
      << "          if (errors <= 10) $display(\"FAIL: record %0d: out at edge %0d, expected "
         "%0d\", "
      << cnt << ", cycle - 1 - first_cycle, exp_cycle[" << cnt << "]); end\n";
  }
  o << "      end\n      if (" << (out ? "out_ready" : "1'b1") << ") " << cnt << " = " << cnt
    << " + 1;\n    end\n";
}

// Protocol checks at every edge: in_ready low in reset, no X on a control output. (X tests use
// `^v === 1'bx`: Icarus 11 takes `if ($isunknown(v))` as true for known v.)
void emit_protocol(std::ostringstream& o, const tb_streams& t) {
  std::string ctl = "in_ready";
  for (const auto& g : t.groups) ctl += ", " + g.valid;
  o << "    if (rst && in_ready !== 1'b0) begin errors = errors + 1;\n"
    << "      if (errors <= 10) $display(\"FAIL: edge %0d: in_ready is %b during reset\", cycle,"
       " in_ready); end\n"
    << "    if (!rst && ^{" << ctl << "} === 1'bx) begin errors = errors + 1;\n"
    << "      if (errors <= 10) $display(\"FAIL: edge %0d: a control output is X (in_ready "
       "valids: %b)\", cycle, {"
    << ctl << "}); end\n";
}

// The next clock's stimulus: reset points, idle gaps with junk data, out_ready stalls.
void emit_stimulus(std::ostringstream& o, const tb_streams& t) {
  o << "    // Mid-run resets of 1-3 clocks at seeded points while records remain.\n"
    << "    if (rst_left > 0) rst_left = rst_left - 1;\n"
    << "    else if (stress && next_reset < 0 && resets_done < resets) begin\n"
    << "      rng = next_rng(rng);\n"
    << "      next_reset = cycle + 1 + (rng[40:9] % (2 * n * INTERVAL / (resets + 1) + 1));\n"
    << "    // (Not in a pause, so records are in flight, nor in a long stall, which must fill "
       "the\n"
    << "    // output; lengths 1, 2, 3, 1, ... clocks: a 1-clock reset is where a valid bit that\n"
    << "    // misses its reset leaks a record.)\n"
    << "    end else if (next_reset >= 0 && cycle >= next_reset && ii < n && pause_left == 0 &&\n"
    << "                 burst == 0) begin\n"
    << "      rst_left = 1 + (resets_done % 3); next_reset = -1;\n"
    << "      resets_done = resets_done + 1;\n    end\n"
    << "    rst <= rst_left > 0;\n"
    << "    // Pauses at seeded points: the source idles and out_ready is high for longer than "
       "the\n"
    << "    // design needs to empty (pipeline and output buffer), so an extra output shows "
       "mid-run.\n"
    << "    if (pause_left > 0) pause_left = pause_left - 1;\n"
    << "    else if (stress && next_pause < 0 && pauses_done < pauses) begin\n"
    << "      rng = next_rng(rng);\n"
    << "      next_pause = cycle + 1 + (rng[40:9] % (2 * n * INTERVAL / (pauses + 1) + 1));\n"
    << "    end else if (next_pause >= 0 && cycle >= next_pause && !offer && ii < n && burst == 0) "
       "begin\n"
    << "      rng = next_rng(rng); pause_left = 3 * LATENCY + 2 * INTERVAL + 8 + "
       "(rng[40:9] % (LATENCY + 1));\n"
    << "      next_pause = -1; pauses_done = pauses_done + 1;\n    end\n"
    << "    // The source: holds its record until accepted; else idles (junk data) or offers the "
       "next.\n"
    << "    if (!offer && ii < n && pause_left == 0) begin\n      rng = next_rng(rng);\n"
    << "      if (rng[40:9] % 100 >= gap) offer = 1'b1;\n    end\n"
    << "    in_valid <= offer;\n    rng = next_rng(rng);\n";
  int bit = 0;
  for (const auto& st : t.inputs) {
    o << "    d_" << st.name << " <= offer ? m_" << st.name << "[ii] : rng[" << bit + st.width - 1
      << ":" << bit << "];\n";
    bit = (bit + st.width) % 32;
  }
  o << "    // out_ready: random stalls, and now and then a long one that fills the output; every\n"
    << "    // other long one (the first by a quarter of the records) outlasts the design's "
       "credits,\n"
    << "    // so in_ready drops while in_valid is high.\n"
    << "    rng = next_rng(rng);\n"
    << "    // (A long stall waits for a pause to end.)\n"
    << "    if (burst > 0 && pause_left == 0) burst = burst - 1;\n"
    << "    else if (burst == 0 && pause_left == 0 && stall > 0 && (rng[40:9] % (4 * LATENCY + 4) "
       "== 0 || (stalls == 0 && 4 * ii >= n))) begin\n"
    << "      burst = (stalls % 2 == 0 ? 2 * LATENCY + 4 : 1) + (rng[60:41] % (2 * LATENCY + 2));\n"
    << "      stalls = stalls + 1;\n    end\n"
    << "    // (high in a pause and in the final drain, so the design empties and any extra "
       "shows)\n"
    << "    out_ready <= pause_left > 0 || drain >= 0 || !(burst > 0 || rng[8:2] % 100 < stall);\n";
}

// "oc0 <sep> oc1 ..." over every group's counter (oc3 is the result's, docs/hdl.md).
std::string counters(const tb_streams& t, const std::string& each, const std::string& sep) {
  std::string r;
  for (std::size_t g = 0; g < t.groups.size(); ++g)
    r.append(g ? sep : "").append(numbered("oc", static_cast<long long>(g))).append(each);
  return r;
}

void emit_edge(std::ostringstream& o, const tb_streams& t) {
  o << "  integer " << counters(t, " = 0", ", ") << ";\n"
    << "  always @(posedge clk) begin\n";
  emit_protocol(o, t);
  o << "    if (tfd != 0) $fdisplay(tfd, \"%0d %0d %0d %0d %0d %0d %0d %0d\", rst, in_valid,"
       " offer ? ii : -1, in_ready, out_ready, out_valid, out_valid ? heading : 0,"
       " out_valid ? status : 0);\n"
    << "    if (rst) begin\n"
    << "      // Reset: every record accepted and not yet seen at an output is lost there.\n"
    << "      if (started) lost = lost + (ii - oc3);\n"
    << "      " << counters(t, " = ii;", " ") << "\n"
    << "    end else begin\n      started = 1'b1;\n";
  int gi = 0;
  for (const auto& g : t.groups) emit_group_check(o, t, g, numbered("oc", gi++));
  o << "      if (in_valid && in_ready) begin\n"
    << "        if (first_cycle < 0) first_cycle = cycle;\n"
    << "        in_cycle[ii] = cycle; ii = ii + 1; offer = 1'b0;\n      end\n"
    << "      cycle = cycle + 1;\n    end\n";
  emit_stimulus(o, t);
}

void emit_finish(std::ostringstream& o, const tb_streams& t) {
  o << "    // Drain: after the last record, a quiet period in which any output is an error.\n"
    << "    if (drain < 0 && ii == n && oc3 >= n) drain = 2 * (LATENCY + INTERVAL) + 20;\n"
    << "    else if (drain > 0) drain = drain - 1;\n"
    << "    if (drain == 0) begin\n"
    << "      if (tfd != 0) $fclose(tfd);\n"
    << "      if (errors == 0 && " << counters(t, " == n", " && ") << ") begin\n"
    << "        $display(\"PASS: %0d records (%0d lost to %0d mid-run resets), every present "
       "stream bit-exact, latency %0d, seed %0d, %0d long stalls, %0d pauses, quiet drain\", n, "
       "lost, "
       "resets_done, LATENCY, seed, stalls, pauses_done);\n        $finish;\n"
    << "      end else begin $display(\"FAIL: %0d errors (records seen at each output: "
    << counters(t, " %0d", "") << " of %0d)\", errors, " << counters(t, "", ", ")
    << ", n); $fatal(1); end\n    end\n"
    << "    if (errors > 50) begin $display(\"FAIL: %0d errors, stopping\", errors); $fatal(1); "
       "end\n"
    << "    if (cycle > 8 * (n * (INTERVAL + 2) + LATENCY) + 10000) begin\n"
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
  emit_edge(o, t);
  emit_finish(o, t);
  return o.str();
}

}  // namespace magfx::hdl::detail
