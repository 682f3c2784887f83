// magfx::hdl::generate: widths from the spec, the pipelined top level, provenance headers, files.
#include "magfx/hdl/generator.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "blocks.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/output_file.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl {

architecture parse_architecture(const std::string& text) {
  if (const auto a = fixed::parse_architecture(text)) return *a;
  throw std::invalid_argument("--arch = '" + text + "': expected pipelined or serial");
}

namespace detail {

widths derive(const fixed::pipeline_spec& s) {
  s.validate();
  // Every unit configuration and width from the one derivation fixed::heading_pipeline uses.
  const fixed::elaborated_spec e(s);
  widths w;
  w.mag = s.mag_bits;
  w.centred = e.centred.width;
  w.att = s.attitude_bits;
  w.head = s.heading_bits;
  w.sensors = s.sensors;
  w.mac = e.calibration_mac;
  w.tilt_sincos = e.tilt_sincos;
  if (e.tilt_pitch_rotate) w.pitch_rot = *e.tilt_pitch_rotate;
  if (e.tilt_roll_rotate) w.roll_rot = *e.tilt_roll_rotate;
  if (e.deviation_sincos) w.dev_sincos = *e.deviation_sincos;
  w.heading = e.heading_atan2;
  if (e.attitude_pitch && e.attitude_roll) {
    w.accel = true;
    w.pitch_att = *e.attitude_pitch;
    w.roll_att = *e.attitude_roll;
  }
  w.corr = e.hdl_correction_bits;
  w.level_x_sum = e.level_x_sum_bits;
  w.level_y_sum = e.level_y_sum_bits;
  w.deviation_sum = e.deviation_sum_bits;
  w.deviation_offset_sum = e.deviation_offset_sum_bits;
  w.deviation_constant = e.deviation_constant_bits;
  w.weak_below = e.status.min_horizontal_magnitude;
  w.accel_lo = e.status.accel_lo;
  w.accel_hi = e.status.accel_hi;
  if (s.deviation && s.deviation_coef.frac + s.deviation_trig.frac >= e.deviation_sum_bits)
    throw std::invalid_argument("magfx hdl: spec '" + s.name +
                                "': deviation.coef.frac + deviation.trig.frac = " +
                                std::to_string(s.deviation_coef.frac + s.deviation_trig.frac) +
                                " leaves no integer bit of the correction sum");
  return w;
}

std::string top_ports(const fixed::pipeline_spec& s, const widths& w, bool registered) {
  const int cw = s.calibrated.width, lw = s.level.width, kw = s.deviation_coef.width;
  const char* valid = registered ? "output reg" : "output wire";
  std::ostringstream o;
  o << "module magfx_heading (\n  input wire clk, input wire rst,\n"
    << "  input wire in_valid, output wire in_ready, input wire out_ready,\n"
    << "  input wire " << sw(w.mag) << " mag_x, input wire " << sw(w.mag) << " mag_y, input wire "
    << sw(w.mag) << " mag_z,\n";
  if (w.sensors == 2)
    o << "  input wire " << sw(w.mag) << " mag2_x, input wire " << sw(w.mag)
      << " mag2_y, input wire " << sw(w.mag) << " mag2_z,\n";
  if (w.accel)
    o << "  input wire " << sw(s.accel_bits) << " accel_x, input wire " << sw(s.accel_bits)
      << " accel_y, input wire " << sw(s.accel_bits) << " accel_z,\n";
  else
    o << "  input wire " << uw(w.att) << " pitch, input wire " << uw(w.att) << " roll,\n";
  for (const char* k : {"off_x", "off_y", "off_z"})
    o << "  input wire " << sw(s.offset.width) << " " << k << ",\n";
  if (w.sensors == 2)
    for (const char* k : {"off2_x", "off2_y", "off2_z"})
      o << "  input wire " << sw(s.offset.width) << " " << k << ",\n";
  for (int i = 0; i < 9 * w.sensors; ++i)
    o << "  input wire " << sw(s.matrix.width) << " mr" << i << ",\n";
  for (const char* k : {"dev_a", "dev_b", "dev_c", "dev_d", "dev_e", "decl"})
    o << "  input wire " << sw(kw) << " " << k << ",\n";
  o << "  " << valid << " cal_valid, output wire " << sw(cw) << " cal_x, output wire " << sw(cw)
    << " cal_y, output wire " << sw(cw) << " cal_z,\n";
  if (w.accel)
    o << "  " << valid << " att_valid, output wire " << uw(w.att) << " att_pitch, output wire "
      << uw(w.att) << " att_roll,\n";
  o << "  " << valid << " lvl_valid, output wire " << sw(lw) << " lvl_x, output wire " << sw(lw)
    << " lvl_y,\n"
    << "  " << valid << " mh_valid, output wire " << uw(w.head) << " mag_heading,\n"
    << "  " << valid << " out_valid, " << valid << " " << uw(w.head) << " heading, output wire "
    << sw(w.corr) << " correction,\n  " << valid << " " << uw(fixed::status_word_bits)
    << " status\n);\n";
  return o.str();
}

std::string status_word(const status_terms& t) {
  std::string r = "{";
  for (int i = fixed::status_word_bits - 1; i >= 0; --i) {
    const std::string& x = t.bits[static_cast<std::size_t>(i)];
    r.append(x.empty() ? "1'b0" : x).append(i > 0 ? ", " : "}");
  }
  return r;
}

std::string magnitude_flag(const std::string& name, const std::string& mag, int bits,
                           bool is_signed, std::int64_t lo, std::optional<std::int64_t> hi) {
  const int vb = is_signed ? bits - 1 : bits;  // value bits of a non-negative magnitude
  const std::int64_t top = (std::int64_t{1} << vb) - 1;
  auto lit = [&](std::int64_t v) {
    return is_signed ? slit(bits, v) : ulit(bits, static_cast<std::uint64_t>(v));
  };
  std::string r;
  if (lo > top || (hi && (*hi < 0 || lo > *hi))) {
    r = "1'b1";  // every magnitude is outside
  } else {
    if (lo > 0) r = mag + " < " + lit(lo);
    if (hi && *hi < top) r += (r.empty() ? "" : " || ") + mag + " > " + lit(*hi);
  }
  return "  wire " + name + " = " + (r.empty() ? std::string("1'b0") : r) + ";\n";
}

std::string rail_compare(const widths& w) {
  // A word at a rail: every bit below the sign equals the inverted sign (max 01..1, min 10..0).
  auto at_rail = [](const std::string& x, int bits) {
    const std::string top = std::to_string(bits - 1);
    return std::string("(")
        .append(x)
        .append("[")
        .append(std::to_string(bits - 2))
        .append(":0] == {")
        .append(top)
        .append("{~")
        .append(x)
        .append("[")
        .append(top)
        .append("]}})");
  };
  std::string r;
  auto add = [&](const std::string& x, int bits) {
    r.append(r.empty() ? "" : " || ").append(at_rail(x, bits));
  };
  for (const char* a : {"in_mx", "in_my", "in_mz"}) add(a, w.mag);
  if (w.sensors == 2)
    for (const char* a : {"in_m2x", "in_m2y", "in_m2z"}) add(a, w.mag);
  if (w.accel)
    for (const char* a : {"in_ax", "in_ay", "in_az"}) add(a, w.pitch_att.input_bits - 1);
  return "  wire rail_w = " + r + ";\n";
}

std::string input_latch(const widths& w) {
  std::string r = "in_mx <= mag_x; in_my <= mag_y; in_mz <= mag_z;";
  if (w.sensors == 2) r += " in_m2x <= mag2_x; in_m2y <= mag2_y; in_m2z <= mag2_z;";
  r += w.accel ? " in_ax <= accel_x; in_ay <= accel_y; in_az <= accel_z;"
               : " in_p <= pitch; in_r <= roll;";
  return r;
}

namespace {

// Clocks from acceptance to the calibrated outputs (stage 0 register, centre, matvec).
constexpr int calibration_latency = 3;

// The status flags of a pipelined sample, each a 1-bit expression at the stage where it is
// computed; status() delays them all to the result's stage and ORs them per bit.
struct stage_flags {
  struct flag {
    fixed::status_bit bit;
    std::string expr;
    int stage;
  };
  std::vector<flag> flags;
  void add(fixed::status_bit bit, std::string expr, int stage) {
    flags.push_back({bit, std::move(expr), stage});
  }
  // Declares every delayed flag (st<i>) and returns the status word at stage `at`.
  std::string status(body& b, int at) const {
    status_terms t;
    for (std::size_t i = 0; i < flags.size(); ++i) {
      const flag& f = flags[i];
      const std::string name = numbered("st", static_cast<long long>(i));
      b.delay(name, f.expr, "", at - f.stage);
      std::string& term = t[f.bit];
      term = term.empty() ? name : term + " | " + name;
    }
    return status_word(t);
  }
};

// Pitch and roll as the tilt stage reads them: valid, the two angles, and their stage.
struct attitude_signals {
  std::string valid, pitch, roll;
  int stage = 0;
};

// `in` delayed by `depth` clocks as `name` (declared), or `in` itself when depth is 0.
std::string delayed(body& b, const std::string& name, const std::string& in,
                    const std::string& type, int depth) {
  if (depth <= 0) return in;
  b.delay(name, in, type, depth);
  return name;
}

// Accelerometer attitude: pitch = atan2(a_x, -a_z) from stage 0, then roll = atan2(-a_y, the
// pitch unit's gain-compensated magnitude); both at the roll unit's output stage.
attitude_signals emit_attitude(body& b, const widths& w, stage_flags& f) {
  const int ab = w.pitch_att.input_bits - 1, na = atan2_latency(w.pitch_att);
  const int nbp = w.pitch_att.input_bits, nbr = w.roll_att.input_bits;
  b.out << "  wire " << sw(nbp) << " ap_y = " << sext("in_ax", ab, nbp)
        << ", ap_z = " << sext("in_az", ab, nbp) << ";\n"
        << "  wire " << sw(nbp) << " ap_x = -ap_z;\n"
        << "  wire vap;\n  wire " << uw(w.att) << " ap_a;\n  wire " << uw(nbp + 1) << " ap_m;\n"
        << "  magfx_atan2_pitch u_ap (.clk(clk), .rst(rst), .in_valid(v0), .y_i(ap_y),"
           " .x_i(ap_x), .out_valid(vap), .angle_o(ap_a), .mag_o(ap_m));\n";
  // Free fall or shock: the pitch unit's gain-compensated magnitude outside the window.
  b.out << magnitude_flag("acc_out_w", "ap_m", nbp + 1, false, w.accel_lo, w.accel_hi);
  f.add(fixed::status_bit::acceleration_out_of_window, "acc_out_w", na);
  b.delay("ayd", "in_ay", sw(ab), na);
  b.delay("apd", "ap_a", uw(w.att), na);
  // The roll unit's magnitude output serves nothing here.
  b.out << "  wire " << sw(nbr) << " ar_y0 = " << sext("ayd", ab, nbr) << ";\n"
        << "  wire " << sw(nbr) << " ar_y = -ar_y0, ar_x = $signed(ap_m);\n"
        << "  /* verilator lint_off UNUSEDSIGNAL */\n  wire " << uw(nbr + 1)
        << " ar_m;\n  /* verilator lint_on UNUSEDSIGNAL */\n"
        << "  magfx_atan2_roll u_ar (.clk(clk), .rst(rst), .in_valid(vap), .y_i(ar_y),"
           " .x_i(ar_x), .out_valid(att_valid), .angle_o(att_roll), .mag_o(ar_m));\n"
        << "  assign att_pitch = apd;\n";
  return {"att_valid", "att_pitch", "att_roll", 2 * na};
}

// eq5_sincos tilt: sin/cos of pitch and roll, the calibrated field delayed to meet them, then
// eq. 5; returns the level outputs' latency.
int emit_tilt_eq5(body& b, const fixed::pipeline_spec& s, const widths& w,
                  const attitude_signals& a, stage_flags& f) {
  const int cw = s.calibrated.width, cal_t = calibration_latency;
  const int bt = s.trig.width, trig_t = a.stage + rotation_latency(w.tilt_sincos);
  b.out << "  wire vp;\n  // vr equals vp: both units start together and have the same latency.\n"
        << "  /* verilator lint_off UNUSEDSIGNAL */\n  wire vr;\n"
        << "  /* verilator lint_on UNUSEDSIGNAL */\n  wire " << sw(bt) << " cp, sp, cr, sr;\n"
        << "  magfx_sincos_tilt u_sp (.clk(clk), .rst(rst), .in_valid(" << a.valid << "), .angle("
        << a.pitch << "), .out_valid(vp), .cos_o(cp), .sin_o(sp));\n"
        << "  magfx_sincos_tilt u_sr (.clk(clk), .rst(rst), .in_valid(" << a.valid << "), .angle("
        << a.roll << "), .out_valid(vr), .cos_o(cr), .sin_o(sr));\n";
  b.delay("cxd", "cal_x", sw(cw), trig_t - cal_t);
  b.delay("cyd", "cal_y", sw(cw), trig_t - cal_t);
  b.delay("czd", "cal_z", sw(cw), trig_t - cal_t);
  b.out << "  wire tp_clip, lvl_clip;\n  magfx_tilt u_tilt (.clk(clk), .rst(rst), .in_valid(vp), "
           ".c0(cxd), .c1(cyd), .c2(czd),"
           " .cp(cp), .sp(sp), .cr(cr), .sr(sr),\n    .out_valid(lvl_valid), .lx(lvl_x), "
           ".ly(lvl_y), .tp_clip_o(tp_clip), .lvl_clip_o(lvl_clip));\n";
  f.add(fixed::status_bit::trig_clipped, "tp_clip", trig_t + 2);
  f.add(fixed::status_bit::level_clipped, "lvl_clip", trig_t + 2);
  return trig_t + 2;
}

// Two gain-compensated rotations: (Mx2, z') = R(-pitch)(x, z), (My2, .) = R(roll)(y, z'),
// starting when both the calibrated field and the attitude are ready; returns the level
// outputs' latency.
int emit_tilt_rotations(body& b, const fixed::pipeline_spec& s, const widths& w,
                        const attitude_signals& a, stage_flags& f) {
  const int cw = s.calibrated.width, lw = s.level.width, cal_t = calibration_latency;
  const int r_t = rotation_latency(w.pitch_rot), base = std::max(a.stage, cal_t);
  // Each rotation's rounded outputs, and the roll unit's inputs (z' passed on at that width).
  const int r1w = w.pitch_rot.result_bits(), r2w = w.roll_rot.result_bits();
  const int zw = w.roll_rot.vector_bits;
  const std::string pd = delayed(b, "pd", a.pitch, uw(w.att), base - a.stage);
  const std::string rd = delayed(b, "rd", a.roll, uw(w.att), base - a.stage);
  const std::string cx = delayed(b, "cxa", "cal_x", sw(cw), base - cal_t);
  const std::string cz = delayed(b, "cza", "cal_z", sw(cw), base - cal_t);
  const std::string v = base == cal_t ? "cal_valid" : a.valid;
  // Only x of the roll rotation is used, and z' = y of the pitch rotation fits the roll unit's
  // input (fixed/ passes it on at that width).
  b.out << "  wire " << uw(w.att) << " negp = -" << pd << ";\n  wire v1, v2;\n  wire " << sw(r1w)
        << " r1x;\n  wire " << sw(r2w) << " r2x;\n  /* verilator lint_off UNUSEDSIGNAL */\n"
        << "  wire " << sw(r1w) << " r1y;\n  wire " << sw(r2w) << " r2y;\n"
        << "  /* verilator lint_on UNUSEDSIGNAL */\n"
        << "  magfx_rotate_pitch u_rp (.clk(clk), .rst(rst), .in_valid(" << v
        << "), .angle(negp), .x_i(" << cx << "), .y_i(" << cz
        << "), .out_valid(v1), .x_o(r1x), .y_o(r1y));\n";
  b.delay("cyd", "cal_y", sw(cw), base - cal_t + r_t);
  b.delay("rdd", rd, uw(w.att), r_t);
  b.out << "  wire " << sw(zw) << " cye = " << sext("cyd", cw, zw) << ";\n  wire " << sw(zw)
        << " zr = r1y[" << zw - 1 << ":0];\n"
        << "  magfx_rotate_roll u_rr (.clk(clk), .rst(rst), .in_valid(v1), .angle(rdd),"
           " .x_i(cye), .y_i(zr), .out_valid(v2), .x_o(r2x), .y_o(r2y));\n";
  b.delay("r1xd", "r1x", sw(r1w), r_t);
  const int sh = s.calibrated.frac - s.level.frac;
  b.requant("lx_w", "r1xd", r1w, sh, s.level, "lx_c");
  b.requant("ly_w", "r2x", r2w, sh, s.level, "ly_c");
  b.out << "  reg " << sw(lw) << " lx_r, ly_r;\n  reg lv_r, lc_r;\n"
        << "  always @(posedge clk) if (v2) begin lx_r <= lx_w; ly_r <= ly_w; lc_r <= lx_c | ly_c;"
           " end\n"
        << "  always @(posedge clk) lv_r <= rst ? 1'b0 : v2;\n"
        << "  assign lvl_x = lx_r;\n  assign lvl_y = ly_r;\n  assign lvl_valid = lv_r;\n";
  f.add(fixed::status_bit::level_clipped, "lc_r", base + 2 * r_t + 1);
  return base + 2 * r_t + 1;
}

// Stage 0 (the input register, loaded on acceptance) and stage 1 (centre, d = m 2^offset.frac
// - MR0, exact, per sensor), then the matrix block.
void emit_input_and_calibration(body& b, const fixed::pipeline_spec& s, const widths& w,
                                stage_flags& f) {
  const int dw = w.centred, of = s.offset.frac, mw = w.mag, ow = s.offset.width;
  b.out << "  reg " << sw(w.mag) << " in_mx, in_my, in_mz;\n";
  if (w.sensors == 2) b.out << "  reg " << sw(w.mag) << " in_m2x, in_m2y, in_m2z;\n";
  if (w.accel)
    b.out << "  reg " << sw(w.pitch_att.input_bits - 1) << " in_ax, in_ay, in_az;\n";
  else
    b.out << "  reg " << uw(w.att) << " in_p, in_r;\n";
  b.out << "  reg v0;\n"
        << "  always @(posedge clk) if (accept) begin " << input_latch(w) << " end\n"
        << "  always @(posedge clk) v0 <= rst ? 1'b0 : accept;\n"
        << rail_compare(w);
  f.add(fixed::status_bit::input_at_rail, "rail_w", 0);
  // Centre, per sensor: d = m 2^offset.frac - MR0, exact.
  for (int n = 0; n < w.sensors; ++n) {
    const std::string m = n == 0 ? "m" : "m2", o = n == 0 ? "o" : "o2";
    const std::string in = n == 0 ? "in_m" : "in_m2", off = n == 0 ? "off_" : "off2_";
    b.out << "  wire " << sw(dw) << " " << m << "xe = " << sext(in + "x", mw, dw) << ", " << m
          << "ye = " << sext(in + "y", mw, dw) << ", " << m << "ze = " << sext(in + "z", mw, dw)
          << ";\n  wire " << sw(dw) << " " << o << "xe = " << sext(off + "x", ow, dw) << ", " << o
          << "ye = " << sext(off + "y", ow, dw) << ", " << o << "ze = " << sext(off + "z", ow, dw)
          << ";\n  reg " << sw(dw) << " d" << 3 * n << ", d" << 3 * n + 1 << ", d" << 3 * n + 2
          << ";\n";
    if (n == 0) b.out << "  reg dvld;\n";
    b.out << "  always @(posedge clk) if (v0) begin";
    for (int i = 0; i < 3; ++i) {
      const std::string a = std::string(1, "xyz"[i]);
      b.out << " d" << 3 * n + i << " <= (" << m << a << "e <<< " << of << ") - " << o << a << "e;";
    }
    b.out << " end\n";
  }
  b.out << "  always @(posedge clk) dvld <= rst ? 1'b0 : v0;\n  wire cal_clip;\n"
        << "  magfx_matvec u_mv (.clk(clk), .rst(rst), .in_valid(dvld), .d0(d0), .d1(d1), .d2(d2)";
  for (int i = 3; i < 3 * w.sensors; ++i) b.out << ", .d" << i << "(d" << i << ")";
  for (int i = 0; i < 9 * w.sensors; ++i) b.out << ", .m" << i << "(mr" << i << ")";
  b.out
      << ",\n    .out_valid(cal_valid), .c0(cal_x), .c1(cal_y), .c2(cal_z), .clip_o(cal_clip));\n";
  f.add(fixed::status_bit::calibrated_clipped, "cal_clip", calibration_latency);
}

std::string pipelined_top(const fixed::pipeline_spec& s, const widths& w, int& latency) {
  body b;
  b.out << "// Top level, fully pipelined: one sample per clock; results wait in an output "
           "buffer while\n"
           "// out_ready is low (in_ready drops when the buffer could not hold every sample in "
           "flight).\n"
           "// Stage numbers as the rtl-model: stage 0 is "
           "the\n"
           "// input register; a sample accepted at edge t leaves stage k at edge t + k. Data "
           "registers\n"
           "// load only under their stage's valid; only valid bits are reset. Constants are\n"
           "// quasi-static inputs.\n"
        << top_ports(s, w, false) << "  wire accept = in_valid && in_ready;\n";
  stage_flags flags;
  emit_input_and_calibration(b, s, w, flags);
  const attitude_signals att =
      w.accel ? emit_attitude(b, w, flags) : attitude_signals{"v0", "in_p", "in_r", 0};
  const int level_t = s.tilt == fixed::tilt_form::eq5_sincos
                          ? emit_tilt_eq5(b, s, w, att, flags)
                          : emit_tilt_rotations(b, s, w, att, flags);
  // Heading: CK = -atan2(My2, Mx2) modulo one turn.
  // The heading unit's magnitude output serves its block vectors only.
  b.out << "  wire " << uw(w.head) << " ha;\n  wire " << uw(w.heading.input_bits + 1)
        << " ha_mag;\n"
        << "  magfx_atan2_heading u_h (.clk(clk), .rst(rst), .in_valid(lvl_valid), .y_i(lvl_y),"
           " .x_i(lvl_x), .out_valid(mh_valid), .angle_o(ha), .mag_o(ha_mag));\n"
        << "  assign mag_heading = -ha;\n";
  const int mh_t = level_t + atan2_latency(w.heading);
  // Weak horizontal field: the unit's K_n |(level_x, level_y)| below the spec's threshold.
  b.out << magnitude_flag("weak_w", "ha_mag", w.heading.input_bits + 1, false, w.weak_below, {});
  flags.add(fixed::status_bit::weak_horizontal_field, "weak_w", mh_t);
  b.out << "  wire pipe_valid;\n  wire " << uw(w.head) << " pipe_heading;\n  wire " << sw(w.corr)
        << " pipe_corr;\n";
  if (s.deviation) {
    b.out << "  wire dev_clip;\n  magfx_deviation u_dev (.clk(clk), .rst(rst), "
             ".in_valid(mh_valid), .ck(mag_heading),"
             " .dev_a(dev_a), .dev_b(dev_b), .dev_c(dev_c), .dev_d(dev_d), .dev_e(dev_e),"
             " .decl(decl),\n    .out_valid(pipe_valid), .heading_o(pipe_heading), "
             ".corr_o(pipe_corr), .clip_o(dev_clip));\n";
    latency = mh_t + rotation_latency(w.dev_sincos) + 1;
    flags.add(fixed::status_bit::correction_clipped, "dev_clip", latency);
  } else {
    b.out << "  assign pipe_valid = mh_valid;\n  assign pipe_heading = mag_heading;\n"
          << "  assign pipe_corr = " << slit(w.corr, 0) << ";\n";
    latency = mh_t;
  }
  // The status word travels with its sample: each flag delayed from its stage to the result's.
  const std::string word = flags.status(b, latency);
  b.out << "  wire " << uw(fixed::status_word_bits) << " pipe_status = " << word << ";\n"
        << output_buffer(output_buffer_depth(latency), w.head, w.corr) << "endmodule\n";
  return b.out.str();
}

std::string header(const fixed::pipeline_spec& s, const options& o, architecture a, const widths& w,
                   int latency, int interval) {
  std::ostringstream h;
  h << "// Generated by magfx " << o.version << " (magfx::hdl::generate): do not edit.\n"
    << "// Command: " << o.command_line << "\n"
    << "// Spec: " << s.name << " (" << s.description << ")\n"
    << "// Architecture: " << name(a) << "; latency " << latency << " clocks, one sample every "
    << interval << " clock" << (interval == 1 ? "" : "s") << "\n"
    << "// Formats: mag " << w.mag << "-bit signed counts; pitch/roll " << w.att
    << "-bit binary angles; offset " << s.offset.name() << "; matrix " << s.matrix.name()
    << "; calibrated " << s.calibrated.name() << "; trig " << s.trig.name() << "; level "
    << s.level.name() << "; heading " << w.head << "-bit binary angle; deviation coef "
    << s.deviation_coef.name() << ", trig " << s.deviation_trig.name() << "\n"
    << "// Tilt form: "
    << (s.tilt == fixed::tilt_form::eq5_sincos ? "eq5_sincos" : "cordic_rotation") << "; deviation "
    << (s.deviation ? "on" : "off")
    << ". Every formula: docs/pipeline.md; interfaces and timing: docs/hdl.md.\n";
  return h.str();
}

}  // namespace
}  // namespace detail

design generate(const fixed::pipeline_spec& spec, architecture arch, const options& opts) {
  using namespace detail;
  const widths w = derive(spec);
  design d;
  d.top = "magfx_heading";
  d.arch = arch;
  // One module per file, named after it (Verilator's DECLFILENAME): the blocks, then the top.
  std::vector<std::pair<std::string, std::string>> modules;
  if (arch == architecture::pipelined) {
    auto block = [&](const std::string& mod, std::string text) {
      modules.emplace_back(mod, std::move(text));
    };
    if (w.accel) {
      block("magfx_atan2_pitch", pipelined_atan2("magfx_atan2_pitch", w.pitch_att));
      block("magfx_atan2_roll", pipelined_atan2("magfx_atan2_roll", w.roll_att));
    }
    // The tilt sin/cos unit only where eq. 5 instantiates it (the rotation form has none).
    if (spec.tilt == fixed::tilt_form::eq5_sincos)
      block("magfx_sincos_tilt", pipelined_rotation("magfx_sincos_tilt", w.tilt_sincos, true));
    if (spec.tilt == fixed::tilt_form::cordic_rotation) {
      block("magfx_rotate_pitch", pipelined_rotation("magfx_rotate_pitch", w.pitch_rot, false));
      block("magfx_rotate_roll", pipelined_rotation("magfx_rotate_roll", w.roll_rot, false));
    }
    block("magfx_atan2_heading", pipelined_atan2("magfx_atan2_heading", w.heading));
    block("magfx_matvec", pipelined_matvec("magfx_matvec", spec, w));
    if (spec.tilt == fixed::tilt_form::eq5_sincos)
      block("magfx_tilt", pipelined_tilt_eq5("magfx_tilt", spec, w));
    if (spec.deviation) {
      block("magfx_sincos_dev", pipelined_rotation("magfx_sincos_dev", w.dev_sincos, true, true));
      block("magfx_deviation", pipelined_deviation("magfx_deviation", "magfx_sincos_dev", spec, w));
    }
    modules.emplace_back("magfx_heading", pipelined_top(spec, w, d.latency));
    d.interval = 1;
  } else {
    modules.emplace_back("magfx_heading", serial_top(spec, w, d.interval));
    d.latency = d.interval - 1;  // the microcode length P: out_valid after edge t + P
  }
  const std::string head = header(spec, opts, arch, w, d.latency, d.interval);
  d.files.push_back({"magfx_requant.v", primitives_source()});
  d.sources = {"magfx_requant.v"};
  for (const auto& [mod, text] : modules) {
    d.files.push_back(
        {mod + ".v", head + "`default_nettype none\n\n" + text + "`default_nettype wire\n"});
    d.sources.push_back(mod + ".v");
  }
  d.files.push_back(
      {"tb_magfx_heading.sv", head + testbench(spec, w, name(arch), d.latency, d.interval)});
  if (arch == architecture::pipelined) {
    std::string extra;
    fixed::cordic_atan2_config small = w.heading;
    if (opts.small_atan2_bits > 0) {
      if (opts.small_atan2_bits < 2 || opts.small_atan2_bits > w.heading.input_bits)
        throw std::invalid_argument("small atan2 bits = " + std::to_string(opts.small_atan2_bits) +
                                    " outside 2.." + std::to_string(w.heading.input_bits) +
                                    " (the heading unit's input width)");
      small.input_bits = opts.small_atan2_bits;
      extra = "`default_nettype none\n\n" + pipelined_atan2("magfx_atan2_small", small) +
              "`default_nettype wire\n\n";
    }
    d.files.push_back({"tb_magfx_blocks.sv",
                       head + extra + block_testbench(spec, w, extra.empty() ? nullptr : &small)});
  } else if (opts.small_atan2_bits > 0) {
    throw std::invalid_argument("small atan2 unit: only with the pipelined architecture");
  }
  d.files.push_back({"magfx_pnr_top.v", head + "`default_nettype none\n\n" + pnr_wrapper(spec, w) +
                                            "`default_nettype wire\n"});
  d.files.push_back({"magfx_pnr_up5k.pcf", pnr_pins()});
  std::string list;  // the synthesizable sources in order, for every tool's file list
  for (const auto& s : d.sources) list += s + "\n";
  d.files.push_back({"magfx_sources.f", list});
  return d;
}

void write_design(const design& d, const std::string& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& f : d.files)
    ref::write_file((std::filesystem::path(dir) / f.name).string(), f.text, ref::link_rule::refuse);
}

std::vector<std::string> design_files_listed_in(const std::string& sources_list) {
  std::ifstream in(sources_list, std::ios::binary);
  if (!in) throw std::runtime_error(sources_list + ": cannot open");
  std::vector<std::string> names{"magfx_sources.f", "tb_magfx_heading.sv", "tb_magfx_blocks.sv",
                                 "magfx_pnr_top.v", "magfx_pnr_up5k.pcf"};
  std::string line;
  std::size_t bytes = 0;
  while (std::getline(in, line)) {
    bytes += line.size() + 1;
    if (bytes > (std::size_t{1} << 20))
      throw std::runtime_error(sources_list + ": over 1 MiB, not a list of design files");
    if (!line.empty()) names.push_back(line);
  }
  return names;
}

}  // namespace magfx::hdl
