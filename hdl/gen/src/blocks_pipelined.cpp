// Fully pipelined blocks: CORDIC rotation and vectoring unrolled one micro-rotation per register
// stage, the matrix x vector, the eq. 5 tilt and the deviation stage. Each is the exact integer
// formula of docs/pipeline.md with a register after every step of fixed/'s micro-steps.
#include <algorithm>
#include <sstream>
#include <string>

#include "blocks.hpp"
#include "magfx/fixed/cordic_table.hpp"
#include "magfx/fixed/int128.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl::detail {

namespace {

std::string s(int v) {
  return std::to_string(v);
}
// "prefix<v>" built by appending (GCC 12 warns falsely on literal + temporary, -Wrestrict).
std::string cat(const char* prefix, int v) {
  std::string r(prefix);
  r += std::to_string(v);
  return r;
}

// Angle table entries atan(2^-i) in 2^-(bits) turns, as localparams T<i> of width zw.
void table(body& b, int n, int bits, int zw) {
  if (n < 1) return;
  const auto t = fixed::cordic_angle_table(n, bits);
  for (int i = 0; i < n; ++i)
    b.out << "  localparam " << sw(zw) << " T" << i << " = "
          << slit(zw, t[static_cast<std::size_t>(i)]) << ";\n";
}

// The stage i -> i + 1 register updates of a CORDIC micro-rotation by atan(2^-i):
// counter-clockwise x - (y >>> i), y + (x >>> i), z - T_i; clockwise the signs swapped. `skip`
// ('y', 'z' or 0) names a register the last stage does not need (nothing reads it).
std::string micro_step(int i, bool counter_clockwise, char skip) {
  const std::string a = s(i), nx = s(i + 1);
  const char* sub = counter_clockwise ? " - " : " + ";
  const char* add = counter_clockwise ? " + " : " - ";
  std::string r = "begin x" + nx + " <= x" + a + sub + "(y" + a + " >>> " + a + ");";
  if (skip != 'y') r += " y" + nx + " <= y" + a + add + "(x" + a + " >>> " + a + ");";
  if (skip != 'z') r += " z" + nx + " <= z" + a + sub + "T" + a + ";";
  return r + " end\n";
}

// Micro-rotation i: the direction `ccw_when_clear` while the sign bit `sign` is clear (a
// rotation tests z, a vectoring y), the other one when it is set.
std::string micro_rotation(int i, const std::string& sign, bool ccw_when_clear, char skip) {
  return "      if (!" + sign + ") " + micro_step(i, ccw_when_clear, skip) + "      else " +
         micro_step(i, !ccw_when_clear, skip);
}

// The CORDIC stage registers x0..xn, y0..yn, z0..zn (x, y of dw bits, z of zw), without the
// last stage's `skip` register; with_flags adds the octant flags f0..fn of the vectoring.
void stage_registers(body& b, int n, int dw, int zw, char skip, bool with_flags) {
  for (int i = 0; i <= n; ++i) {
    b.out << "  reg " << sw(dw) << " x" << i;
    if (i < n || skip != 'y') b.out << ", y" << i;
    b.out << ";\n";
    if (i + 1 == n && skip == 'z')  // the last micro-rotation reads only the sign of z
      b.out << "  /* verilator lint_off UNUSEDSIGNAL */\n  reg " << sw(zw) << " z" << i
            << ";\n  /* verilator lint_on UNUSEDSIGNAL */\n";
    else if (i < n || skip != 'z')
      b.out << "  reg " << sw(zw) << " z" << i << ";\n";
    if (with_flags) b.out << "  reg [4:0] f" << i << ";\n";
  }
}

}  // namespace

std::string pipelined_rotation(const std::string& mod, const fixed::cordic_rotate_config& c,
                               bool sincos, bool clip_flags) {
  const int bv = c.vector_bits, w = c.angle_bits, g = c.xy_guard_bits, ga = c.angle_guard_bits;
  const int n = c.iterations, dw = c.datapath_bits(), zw = c.angle_register_bits();
  const int ow = sincos ? bv : c.result_bits();
  body b;
  b.out << "// CORDIC rotation" << (sincos ? " (sin/cos)" : "") << ": vector_bits " << bv
        << ", angle_bits " << w << ", " << n << " iterations, G " << g << ", Ga " << ga
        << ", rounding " << fixed::name(c.final_rounding) << "; latency " << n + 2 << ".\n"
        << "module " << mod << " (\n  input wire clk, input wire rst, input wire in_valid,\n"
        << "  input wire " << uw(w) << " angle,\n";
  if (!sincos) b.out << "  input wire " << sw(bv) << " x_i, input wire " << sw(bv) << " y_i,\n";
  b.out << "  output wire out_valid,\n  output reg " << sw(ow) << (sincos ? " cos_o" : " x_o")
        << ", output reg " << sw(ow) << (sincos ? " sin_o" : " y_o")
        << (clip_flags ? ",\n  output reg xc_o, output reg yc_o" : "") << "\n);\n";
  table(b, n - 1, w + ga, zw);  // the last micro-rotation leaves z alone: no T<n-1>
  // Quarter-turn pre-rotation: k = nearest multiple of 90 degrees, phi = angle - k/4 turn.
  // k: the top two bits of angle + 1/8 turn, i.e. angle[w-1:w-2] plus the carry angle[w-3].
  b.out << "  wire [1:0] k = angle[" << w - 1 << ":" << w - 2 << "] + {1'b0, angle[" << w - 3
        << "]};\n"
        << "  wire " << uw(w) << " phi = {angle[" << w - 1 << ":" << w - 2 << "] - k, angle["
        << w - 3 << ":0]};\n"
        << "  wire " << sw(w) << " phis = phi;\n"
        << "  wire " << sw(zw) << " zpre = " << sext("phis", w, zw) << " <<< " << ga << ";\n";
  if (sincos) {
    // Start vector (2^(B-2+G) / K_n, 0), from the Q0.30 inverse gain rounded half to even.
    const fixed::i128 scaled = static_cast<fixed::i128>(fixed::inverse_gain(n)) << (bv - 2 + g);
    const auto x0 = static_cast<std::int64_t>(
        fixed::shift_right(scaled, fixed::inverse_gain_bits, fixed::rounding::half_to_even));
    b.out << "  localparam " << sw(dw) << " X0 = " << slit(dw, x0) << ";\n"
          << "  wire " << sw(dw) << " px = (k == 2'd0) ? X0 : (k == 2'd2) ? -X0 : " << slit(dw, 0)
          << ";\n"
          << "  wire " << sw(dw) << " py = (k == 2'd1) ? X0 : (k == 2'd3) ? -X0 : " << slit(dw, 0)
          << ";\n";
  } else {
    b.out << "  wire " << sw(dw) << " xe = " << sext("x_i", bv, dw)
          << ", ye = " << sext("y_i", bv, dw) << ";\n"
          << "  wire " << sw(dw) << " sx = xe <<< " << g << ", sy = ye <<< " << g << ";\n"
          << "  wire " << sw(dw)
          << " px = (k == 2'd0) ? sx : (k == 2'd1) ? -sy : (k == 2'd2) ? -sx : sy;\n"
          << "  wire " << sw(dw)
          << " py = (k == 2'd0) ? sy : (k == 2'd1) ? sx : (k == 2'd2) ? -sy : -sx;\n";
  }
  stage_registers(b, n, dw, zw, 'z', false);
  const std::string xn = cat("x", n), yn = cat("y", n);
  // The output roundings' clipped flags (status word), when the spec's status watches them.
  const std::string xc = clip_flags ? "xc_w" : "", yc = clip_flags ? "yc_w" : "";
  if (sincos) {
    b.requant("cos_w", xn, dw, g, ow, c.final_rounding, fixed::overflow::wrap, xc);
    b.requant("sin_w", yn, dw, g, ow, c.final_rounding, fixed::overflow::wrap, yc);
  } else {
    // Gain compensation: one multiply by round(2^30 / K_n), rounded once.
    const int pw = fixed::gain_product_bits(dw);
    b.out << gain_localparam("IG", n) << "  wire " << sw(pw) << " gx = " << xn
          << " * IG, gy = " << yn << " * IG;\n";
    b.requant("x_w", "gx", pw, g + fixed::inverse_gain_bits, ow, c.final_rounding,
              fixed::overflow::wrap, xc);
    b.requant("y_w", "gy", pw, g + fixed::inverse_gain_bits, ow, c.final_rounding,
              fixed::overflow::wrap, yc);
  }
  b.valid_chain("vld", "in_valid", n + 2);
  // Every stage loads only when the sample entering it is valid (clock enable), as the rtl-model.
  b.out << "  always @(posedge clk) begin\n    if (in_valid) begin x0 <= px; y0 <= py; z0 <= zpre; "
           "end\n";
  // Micro-rotation i: z >= 0 rotates counter-clockwise by atan(2^-i); floor (arithmetic) shifts.
  for (int i = 0; i < n; ++i)
    b.out << "    if (vld[" << i << "]) begin\n"
          << micro_rotation(i, cat("z", i) + "[" + s(zw - 1) + "]", true, i + 1 == n ? 'z' : 0)
          << "    end\n";
  b.out << "    if (vld[" << n << "]) begin "
        << (sincos ? "cos_o <= cos_w; sin_o <= sin_w;" : "x_o <= x_w; y_o <= y_w;")
        << (clip_flags ? " xc_o <= xc_w; yc_o <= yc_w;" : "") << " end\n";
  b.out << "  end\n";
  b.out << "  assign out_valid = vld[" << n + 1 << "];\nendmodule\n\n";
  return b.out.str();
}

std::string pipelined_atan2(const std::string& mod, const fixed::cordic_atan2_config& c) {
  const int nb = c.input_bits, w = c.angle_bits, g = c.xy_guard_bits, ga = c.angle_guard_bits;
  const int n = c.iterations, dw = c.datapath_bits(), zw = c.angle_register_bits();
  body b;
  b.out << "// CORDIC vectoring atan2(y, x): input_bits " << nb << ", angle_bits " << w << ", " << n
        << " iterations, G " << g << ", Ga " << ga << ", rounding " << fixed::name(c.final_rounding)
        << "; latency " << n + 2 << ".\n"
        << "module " << mod << " (\n  input wire clk, input wire rst, input wire in_valid,\n"
        << "  input wire " << sw(nb) << " y_i, input wire " << sw(nb) << " x_i,\n"
        << "  output wire out_valid, output reg " << uw(w) << " angle_o, output reg "
        << uw(c.magnitude_bits()) << " mag_o\n);\n";
  table(b, n, w + ga, zw);
  // Octant fold: x' = max(|x|, |y|) 2^G, y' = min(|x|, |y|) 2^G, flags for the exact unfold.
  b.out << "  wire " << sw(nb + 1) << " xe = " << sext("x_i", nb, nb + 1)
        << ", ye = " << sext("y_i", nb, nb + 1) << ";\n"
        << "  wire " << uw(nb + 1) << " ax = xe[" << nb << "] ? -xe : xe;\n"
        << "  wire " << uw(nb + 1) << " ay = ye[" << nb << "] ? -ye : ye;\n"
        << "  wire swp = ay > ax;\n"
        << "  wire " << uw(nb + 1) << " hi = swp ? ay : ax, lo = swp ? ax : ay;\n"
        << "  wire " << sw(dw) << " hx = " << zext("hi", nb + 1, dw) << " <<< " << g << ";\n"
        << "  wire " << sw(dw) << " ly = " << zext("lo", nb + 1, dw) << " <<< " << g << ";\n"
        << "  wire [4:0] fpre = {(lo == hi) && (lo != " << ulit(nb + 1, 0)
        << "), lo == " << ulit(nb + 1, 0) << ", y_i[" << nb - 1 << "], x_i[" << nb - 1
        << "], swp};\n";
  stage_registers(b, n, dw, zw, 'y', true);
  b.valid_chain("vld", "in_valid", n + 2);
  b.out << "  always @(posedge clk) begin\n    if (in_valid) begin x0 <= hx; y0 <= ly; z0 <= "
        << slit(zw, 0) << "; f0 <= fpre; end\n";
  // Micro-rotation i: y >= 0 rotates clockwise (drives y toward 0), accumulating the angle.
  for (int i = 0; i < n; ++i)
    b.out << "    if (vld[" << i << "]) begin\n      f" << i + 1 << " <= f" << i << ";\n"
          << micro_rotation(i, cat("y", i) + "[" + s(dw - 1) + "]", false, i + 1 == n ? 'y' : 0)
          << "    end\n";
  b.out << "  end\n";
  // Finish: round the first-octant angle once, exact axis/diagonal values, unfold modulo 2^W.
  const std::string zn = cat("z", n), fn = cat("f", n);
  // Both roundings keep the low bits they need (wrap: exactly those bits of the wider result).
  b.requant("r_w", zn, zw, ga, w, c.final_rounding, fixed::overflow::wrap);
  if (c.compensate_gain) {
    // Magnitude |(x, y)|: the x register times round(2^30 / K_n), rounded once.
    const int pw = fixed::gain_product_bits(dw);
    b.out << gain_localparam("IG", n) << "  wire " << sw(pw) << " gx = " << cat("x", n)
          << " * IG;\n";
    b.requant("m_w", "gx", pw, g + fixed::inverse_gain_bits, c.magnitude_bits(), c.final_rounding,
              fixed::overflow::wrap);
  } else {
    // Magnitude without gain compensation: K_n |(x, y)|, the x register with G removed.
    b.requant("m_w", cat("x", n), dw, g, c.magnitude_bits(), c.final_rounding,
              fixed::overflow::wrap);
  }
  b.out << "  wire " << uw(w) << " r1 = " << fn << "[3] ? " << ulit(w, 0) << " : " << fn << "[4] ? "
        << ulit(w, std::uint64_t{1} << (w - 3)) << " : r_w;\n"
        << "  wire " << uw(w) << " a1 = " << fn << "[0] ? " << ulit(w, std::uint64_t{1} << (w - 2))
        << " - r1 : r1;\n"
        << "  wire " << uw(w) << " a2 = " << fn << "[1] ? " << ulit(w, std::uint64_t{1} << (w - 1))
        << " - a1 : a1;\n"
        << "  wire " << uw(w) << " a3 = " << fn << "[2] ? -a2 : a2;\n"
        << "  always @(posedge clk) if (vld[" << n << "]) begin angle_o <= a3; mag_o <= m_w; end\n";
  b.out << "  assign out_valid = vld[" << n + 1 << "];\nendmodule\n\n";
  return b.out.str();
}

namespace {

// Row j's sum of the products p<j><k>, k < n: exact, or through the narrow accumulator (each
// addition fitted to its width by its overflow mode, in operand order as fixed/ adds them).
// Declares and returns the name of the sum wire; ORs the fits' clipped flags into `clips`.
std::string matvec_row_sum(body& b, const widths& w, int j, int n, std::string& clips) {
  const int pw = mac_product_bits(w), aw = w.mac.acc.acc_width;
  const std::string js = s(j), prod = "p" + js;
  if (aw == 0) {
    const int sum_w = mac_sum_bits(w);
    b.out << "  wire " << sw(sum_w) << " s" << js << " = " << sext(prod + "0", pw, sum_w);
    for (int k = 1; k < n; ++k) b.out << " + " << sext(prod + s(k), pw, sum_w);
    b.out << ";\n";
    return "s" + js;
  }
  const fixed::overflow o = w.mac.acc.acc_ovf;
  std::string acc = "a" + js + "_0";
  b.requant(acc, prod + "0", pw, 0, aw, fixed::rounding::trunc_to_neg_inf, o, acc + "_c");
  clips += (clips.empty() ? "" : " | ") + acc + "_c";
  for (int k = 1; k < n; ++k) {
    const int tw = std::max(aw, pw) + 1;
    const std::string t = "t" + js + "_" + s(k), next = "a" + js + "_" + s(k);
    b.out << "  wire " << sw(tw) << " " << t << " = " << sext(acc, aw, tw) << " + "
          << sext(prod + s(k), pw, tw) << ";\n";
    b.requant(next, t, tw, 0, aw, fixed::rounding::trunc_to_neg_inf, o, next + "_c");
    clips += " | " + next + "_c";  // after a0_0_c
    acc = next;
  }
  return acc;
}

}  // namespace

std::string pipelined_matvec(const std::string& mod, const fixed::pipeline_spec& sp,
                             const widths& w) {
  const int dw = w.centred, cw = sp.matrix.width, xw = cw + dw, ow = sp.calibrated.width;
  const int n = 3 * w.sensors, pw = mac_product_bits(w);
  const bool rounded = w.mac.acc.round_products;
  body b;
  b.out << "// Calibration matrix x centred field (eq. 7): "
        << (rounded ? "products rounded to " + w.mac.acc.product.name()
                    : std::string("exact products"))
        << ", "
        << (w.mac.acc.acc_width > 0 ? numbered("a ", w.mac.acc.acc_width, "-bit accumulator")
                                    : std::string("exact sum"))
        << (w.sensors == 2 ? " of both sensors" : "")
        << ", one "
           "rounding "
           "to "
        << sp.calibrated.name() << "; latency 2.\n"
        << "module " << mod << " (\n  input wire clk, input wire rst, input wire in_valid,\n"
        << "  input wire " << sw(dw) << " d0, input wire " << sw(dw) << " d1, input wire " << sw(dw)
        << " d2,\n";
  if (w.sensors == 2)
    b.out << "  input wire " << sw(dw) << " d3, input wire " << sw(dw) << " d4, input wire "
          << sw(dw) << " d5,\n";
  for (int i = 0; i < 3 * n; ++i) b.out << "  input wire " << sw(cw) << " m" << i << ",\n";
  b.out << "  output wire out_valid,\n  output reg " << sw(ow) << " c0, output reg " << sw(ow)
        << " c1, output reg " << sw(ow) << " c2, output reg clip_o\n);\n";
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < n; ++k) b.out << "  reg " << sw(pw) << " p" << j << k << ";\n";
  // Operand k of row j: sensor k / 3, column k % 3 of that sensor's matrix.
  auto coef = [](int j, int k) { return 9 * (k / 3) + 3 * j + k % 3; };
  if (rounded)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < n; ++k) {
        const std::string x = numbered(numbered("x", j), k);
        b.out << "  wire " << sw(xw) << " " << x << " = m" << coef(j, k) << " * d" << k << ";\n";
        b.requant(x + "_w", x, xw, mac_product_shift(w), w.mac.acc.product, x + "_c");
      }
  // Status: the calibrated roundings, and with matrix.accumulation each product's rounding
  // (registered with the products) and each fit to the accumulator (docs/status.md, bit 0).
  std::string product_clips;
  if (rounded)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < n; ++k)
        product_clips += (product_clips.empty() ? "" : " | ") + numbered(numbered("x", j), k, "_c");
  if (rounded) b.out << "  reg pclip;\n";
  b.valid_chain("vld", "in_valid", 2);
  b.out << "  always @(posedge clk) if (in_valid) begin\n";
  if (rounded) b.out << "    pclip <= " << product_clips << ";\n";
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < n; ++k) {
      b.out << "    p" << j << k << " <= ";
      if (rounded)
        b.out << "x" << j << k << "_w;\n";
      else
        b.out << "m" << coef(j, k) << " * d" << k << ";\n";
    }
  b.out << "  end\n";
  std::string clips = rounded ? "pclip" : "";
  for (int j = 0; j < 3; ++j) {
    const std::string sum = matvec_row_sum(b, w, j, n, clips);
    const int sum_w = w.mac.acc.acc_width > 0 ? w.mac.acc.acc_width : mac_sum_bits(w);
    b.requant("c" + s(j) + "_w", sum, sum_w, mac_output_shift(w), sp.calibrated, "c" + s(j) + "_c");
    clips += (clips.empty() ? "" : " | ") + ("c" + s(j) + "_c");
  }
  b.out << "  always @(posedge clk) if (vld[0]) begin c0 <= c0_w; c1 <= c1_w; c2 <= c2_w;"
           " clip_o <= "
        << clips << "; end\n";
  b.out << "  assign out_valid = vld[1];\nendmodule\n\n";
  return b.out.str();
}

std::string pipelined_tilt_eq5(const std::string& mod, const fixed::pipeline_spec& sp,
                               const widths& w) {
  const int cw = sp.calibrated.width, bt = sp.trig.width, pw = sp.trig_product.width;
  const int tf = sp.trig.frac, pf = sp.trig_product.frac, cf = sp.calibrated.frac;
  const int f = std::max(tf, pf), lf = sp.level.frac;
  const int xw = w.level_x_sum, yw = w.level_y_sum;
  body b;
  b.out << "// Tilt compensation, eq. 5 with sin/cos: trig products, products, sums rounded to "
        << sp.level.name() << "; latency 2.\n"
        << "module " << mod << " (\n  input wire clk, input wire rst, input wire in_valid,\n"
        << "  input wire " << sw(cw) << " c0, input wire " << sw(cw) << " c1, input wire " << sw(cw)
        << " c2,\n  input wire " << sw(bt) << " cp, input wire " << sw(bt) << " sp, input wire "
        << sw(bt) << " cr, input wire " << sw(bt) << " sr,\n"
        << "  output wire out_valid, output reg " << sw(sp.level.width) << " lx, output reg "
        << sw(sp.level.width) << " ly,\n  output reg tp_clip_o, output reg lvl_clip_o\n);\n";
  b.valid_chain("vld", "in_valid", 2);
  // Stage 1: sin(roll) sin(pitch), sin(roll) cos(pitch) rounded to trig_product.
  b.out << "  wire " << sw(2 * bt) << " ss = sr * sp, sc = sr * cp;\n";
  b.requant("ss_w", "ss", 2 * bt, 2 * tf - pf, sp.trig_product, "ss_c");
  b.requant("sc_w", "sc", 2 * bt, 2 * tf - pf, sp.trig_product, "sc_c");
  b.out << "  reg " << sw(pw) << " srsp, srcp;\n  reg " << sw(cw) << " a0, a1, a2;\n  reg "
        << sw(bt) << " acp, asp, acr;\n  reg tpc;\n"
        << "  always @(posedge clk) if (in_valid) begin srsp <= ss_w; srcp <= sc_w; tpc <= ss_c | "
           "sc_c;"
        << " a0 <= c0;"
        << " a1 <= c1; a2 <= c2; acp <= cp; asp <= sp; acr <= cr; end\n";
  // Stage 2: Mx2 = cx cp + cz sp; My2 = cx srsp - cz srcp + cy cr: exact products, aligned
  // exactly, one rounding each.
  b.out << "  wire " << sw(cw + bt) << " px1 = a0 * acp, px2 = a2 * asp, py3 = a1 * acr;\n"
        << "  wire " << sw(cw + pw) << " py1 = a0 * srsp, py2 = a2 * srcp;\n"
        << "  wire " << sw(xw) << " sx = " << sext("px1", cw + bt, xw) << " + "
        << sext("px2", cw + bt, xw) << ";\n"
        << "  wire " << sw(yw) << " sy = ((" << sext("py1", cw + pw, yw) << " - "
        << sext("py2", cw + pw, yw) << ") <<< " << f - pf << ") + (" << sext("py3", cw + bt, yw)
        << " <<< " << f - tf << ");\n";
  b.requant("lx_w", "sx", xw, cf + tf - lf, sp.level, "lx_c");
  b.requant("ly_w", "sy", yw, cf + f - lf, sp.level, "ly_c");
  b.out << "  always @(posedge clk) if (vld[0]) begin lx <= lx_w; ly <= ly_w; tp_clip_o <= tpc;"
           " lvl_clip_o <= lx_c | ly_c; end\n";
  b.out << "  assign out_valid = vld[1];\nendmodule\n\n";
  return b.out.str();
}

std::string pipelined_deviation(const std::string& mod, const std::string& sincos_mod,
                                const fixed::pipeline_spec& sp, const widths& w) {
  const int hw = w.head, kw = sp.deviation_coef.width, db = sp.deviation_trig.width;
  const int dtf = sp.deviation_trig.frac, kf = sp.deviation_coef.frac;
  const int qw = w.deviation_constant, sum_w = w.deviation_sum, sh = kf + dtf;
  const int lat = rotation_latency(w.dev_sincos);
  body b;
  b.out << "// Deviation (eq. 4) + declination: sin/cos of CK and 2 CK, products, one rounding to "
           "heading LSBs, heading = CK + correction; latency "
        << lat + 1 << ".\n"
        << "module " << mod << " (\n  input wire clk, input wire rst, input wire in_valid,\n"
        << "  input wire " << uw(hw) << " ck,\n";
  for (const char* k : {"dev_a", "dev_b", "dev_c", "dev_d", "dev_e", "decl"})
    b.out << "  input wire " << sw(kw) << " " << k << ",\n";
  b.out << "  output wire out_valid, output reg " << uw(hw) << " heading_o, output reg "
        << sw(w.corr) << " corr_o, output reg clip_o\n);\n"
        << "  wire " << uw(hw) << " ck2 = {ck[" << hw - 2 << ":0], 1'b0};\n"
        << "  wire v1;\n  // v2 equals v1: both units start together and have the same latency.\n"
        << "  /* verilator lint_off UNUSEDSIGNAL */\n  wire v2;\n"
        << "  /* verilator lint_on UNUSEDSIGNAL */\n  wire " << sw(db) << " c1, s1, c2, s2;\n"
        << "  wire c1c, s1c, c2c, s2c;\n"
        << "  " << sincos_mod << " u_t1 (.clk(clk), .rst(rst), .in_valid(in_valid), .angle(ck),"
        << " .out_valid(v1), .cos_o(c1), .sin_o(s1), .xc_o(c1c), .yc_o(s1c));\n"
        << "  " << sincos_mod << " u_t2 (.clk(clk), .rst(rst), .in_valid(in_valid), .angle(ck2),"
        << " .out_valid(v2), .cos_o(c2), .sin_o(s2), .xc_o(c2c), .yc_o(s2c));\n";
  b.delay("ckd", "ck", uw(hw), lat);
  const int aw = w.deviation_offset_sum;  // A + declination
  b.out << "  wire " << sw(aw) << " ae = " << sext("dev_a", kw, aw)
        << ", de = " << sext("decl", kw, aw) << ", ade = ae + de;\n"
        << "  wire " << sw(qw)
        << " q0 = " << (dtf > 0 ? "{ade, " + ulit(dtf, 0) + "}" : std::string("ade")) << ";\n"
        << "  wire " << sw(kw + db) << " q1 = dev_b * s1, q2 = dev_c * c1, q3 = dev_d * s2,"
        << " q4 = dev_e * c2;\n"
        << "  wire " << sw(sum_w) << " sum = " << sext("q0", qw, sum_w);
  for (const char* q : {"q1", "q2", "q3", "q4"}) b.out << " + " << sext(q, kw + db, sum_w);
  b.out << ";\n";
  b.requant("corr_w", "sum", sum_w, sh, w.corr, sp.deviation_rounding, fixed::overflow::wrap,
            "corr_c");
  b.out << "  always @(posedge clk) if (v1) begin heading_o <= ckd + corr_w[" << hw - 1
        << ":0]; corr_o <= corr_w; clip_o <= corr_c | c1c | s1c | c2c | s2c; end\n";
  b.valid_chain("vld", "v1", 1);
  b.out << "  assign out_valid = vld;\nendmodule\n\n";
  return b.out.str();
}

}  // namespace magfx::hdl::detail
