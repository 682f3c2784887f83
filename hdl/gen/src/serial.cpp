// Word-serial architecture: one CORDIC stage (vectoring/rotation muxed, one barrel shifter, the
// tables in a ROM decoded from the program counter) and one multiplier with an accumulator, run
// by the same microcode program as magfx::rtl_model::serial_model (docs/rtl-model.md): one word per
// clock, busy while it runs, in_ready = !rst && !busy, out_valid from the last word's edge until
// out_ready takes the result (the last word waits while the previous result is not taken).
#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "blocks.hpp"
#include "magfx/fixed/cordic_table.hpp"
#include "magfx/fixed/int128.hpp"
#include "serial_program.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl::detail {

namespace {

std::string s(int v) {
  return std::to_string(v);
}

// The low `to` bits of the signed register `src` (from bits) as a signed wire `name`, when `src`
// is wider: a value known to fit `to` bits, so each rounding's carry chain and overflow test are
// only as long as its value needs. Returns the name to read.
std::string low_bits(body& b, const std::string& name, const std::string& src, int from, int to) {
  if (to >= from) return src;
  b.out << "  wire " << sw(to) << " " << name << " = " << src << "[" << to - 1 << ":0];\n";
  return name;
}

// Quarter-turn pre-rotation wires of a rotation unit, prefixed p: p_x, p_y (dwm), p_z (zwm).
// k, the nearest quarter turn, is the top two bits of angle + 1/8 turn: angle[w-1:w-2] plus the
// carry out of the bits below, angle[w-3]. x and y (rotation only) are signed of xw bits.
void rot_pre(body& b, const std::string& p, const fixed::cordic_rotate_config& c, bool sincos,
             const std::string& angle, const std::string& x, const std::string& y, int xw, int dwm,
             int zwm) {
  const int w = c.angle_bits, g = c.xy_guard_bits, ga = c.angle_guard_bits;
  b.out << "  wire " << uw(w) << " " << p << "_a = " << angle << ";\n"
        << "  wire [1:0] " << p << "_k = " << p << "_a[" << w - 1 << ":" << w - 2 << "] + {1'b0, "
        << p << "_a[" << w - 3 << "]};\n"
        << "  wire " << sw(w) << " " << p << "_phi = {" << p << "_a[" << w - 1 << ":" << w - 2
        << "] - " << p << "_k, " << p << "_a[" << w - 3 << ":0]};\n"
        << "  wire " << sw(zwm) << " " << p << "_z = " << sext(p + "_phi", w, zwm) << " <<< " << ga
        << ";\n";
  const std::string k = p + "_k";
  if (sincos) {
    const fixed::i128 scaled = static_cast<fixed::i128>(fixed::inverse_gain(c.iterations))
                               << (c.vector_bits - 2 + g);
    const auto x0 = static_cast<std::int64_t>(
        fixed::shift_right(scaled, fixed::inverse_gain_bits, fixed::rounding::half_to_even));
    const std::string lit = slit(dwm, x0), zero = slit(dwm, 0);
    b.out << "  wire " << sw(dwm) << " " << p << "_x = (" << k << " == 2'd0) ? " << lit << " : ("
          << k << " == 2'd2) ? -" << lit << " : " << zero << ";\n"
          << "  wire " << sw(dwm) << " " << p << "_y = (" << k << " == 2'd1) ? " << lit << " : ("
          << k << " == 2'd3) ? -" << lit << " : " << zero << ";\n";
  } else {
    b.out << "  wire " << sw(dwm) << " " << p << "_xe = " << sext(x, xw, dwm) << ", " << p
          << "_ye = " << sext(y, xw, dwm) << ";\n"
          << "  wire " << sw(dwm) << " " << p << "_sx = " << p << "_xe <<< " << g << ", " << p
          << "_sy = " << p << "_ye <<< " << g << ";\n"
          << "  wire " << sw(dwm) << " " << p << "_x = (" << k << " == 2'd0) ? " << p << "_sx : ("
          << k << " == 2'd1) ? -" << p << "_sy : (" << k << " == 2'd2) ? -" << p << "_sx : " << p
          << "_sy;\n"
          << "  wire " << sw(dwm) << " " << p << "_y = (" << k << " == 2'd0) ? " << p << "_sy : ("
          << k << " == 2'd1) ? " << p << "_sx : (" << k << " == 2'd2) ? -" << p << "_sy : -" << p
          << "_sx;\n";
  }
}

// The registers: input latch, stage results, accumulator, CORDIC state.
void emit_registers(body& b, const widths& w, const serial_dims& d, int pcw) {
  b.out << "  reg busy;\n  reg " << uw(pcw) << " pc;\n  assign in_ready = !rst && !busy;\n"
        << "  reg " << sw(w.mag) << " in_mx, in_my, in_mz;\n  reg " << uw(w.att)
        << " in_p, in_r;\n";
  if (w.sensors == 2)
    b.out << "  reg " << sw(w.mag) << " in_m2x, in_m2y, in_m2z;\n  reg " << sw(w.centred)
          << " d3, d4, d5;\n";
  if (w.accel)
    b.out << "  reg " << sw(w.pitch_att.input_bits - 1) << " in_ax, in_ay, in_az;\n"
          << "  assign att_pitch = in_p;\n  assign att_roll = in_r;\n";
  b.out << "  reg " << sw(w.centred) << " d0, d1, d2;\n  reg " << sw(d.cw) << " c0, c1c, c2c;\n"
        << "  assign cal_x = c0;\n  assign cal_y = c1c;\n  assign cal_z = c2c;\n"
        << "  reg " << sw(d.lw) << " lx, ly;\n  reg " << uw(w.head) << " ck;\n  reg " << sw(w.corr)
        << " corr;\n  assign lvl_x = lx;\n  assign lvl_y = ly;\n"
        << "  assign mag_heading = ck;\n  assign correction = corr;\n"
        << "  reg " << sw(d.acw) << " acc;\n  reg " << sw(d.dwm) << " X, Y;\n  reg " << sw(d.zwm)
        << " Z;\n"
        << "  reg [4:0] F;\n";
  if (d.eq5)
    b.out << "  reg " << sw(d.bt) << " cp, sp, cr, sr;\n  reg " << sw(d.pw) << " srsp, srcp;\n";
  else
    b.out << "  reg " << sw(w.pitch_rot.result_bits()) << " r1x;\n  reg "
          << sw(w.roll_rot.vector_bits) << " r1y;\n";
  b.out << "  reg " << sw(d.db) << " c1, s1, c2, s2;\n";
  // Status flags of the sample in flight, set by the words that compute them.
  b.out << "  reg st_cal, st_lvl" << (d.eq5 ? ", st_trig" : "")
        << (d.dev ? ", st_corr, st_weak" : "") << (w.accel ? ", st_acc" : "") << ";\n";
}

// The distinct operands of one multiplier side over the program, in first use order; select
// code 0 is the zero operand of idle words, operand i has code i + 1.
std::vector<std::pair<std::string, int>> operands(const std::vector<word>& prog, bool side_a) {
  std::vector<std::pair<std::string, int>> v;
  for (const word& x : prog) {
    const std::pair<std::string, int> o{side_a ? x.ma : x.mb, side_a ? x.wa : x.wb};
    if (!o.first.empty() && std::find(v.begin(), v.end(), o) == v.end()) v.push_back(o);
  }
  return v;
}
int select_code(const std::vector<std::pair<std::string, int>>& ops, const std::string& name) {
  for (std::size_t i = 0; i < ops.size(); ++i)
    if (ops[i].first == name) return static_cast<int>(i) + 1;
  return 0;
}
int bits_for(std::size_t n) {  // bits of a code 0..n
  int b = 1;
  while ((std::size_t{1} << b) <= n) ++b;
  return b;
}
// The distinct CORDIC start values (X, Y) over the program, in first use order; code 0: no
// start, start i has code i + 1.
std::vector<std::array<std::string, 2>> starts(const std::vector<word>& prog) {
  std::vector<std::array<std::string, 2>> v;
  for (const word& x : prog)
    if (!x.start[0].empty() && std::find(v.begin(), v.end(), x.start) == v.end())
      v.push_back(x.start);
  return v;
}
int start_code(const std::vector<std::array<std::string, 2>>& v, const word& x) {
  const auto at = std::find(v.begin(), v.end(), x.start);
  return at == v.end() ? 0 : static_cast<int>(at - v.begin()) + 1;
}

// One multiplier operand: a mux of the operands, sign-extended to `width`, by the select `sel`.
void emit_operand_mux(body& b, const std::string& m, const std::string& sel, int width,
                      const std::vector<std::pair<std::string, int>>& ops) {
  const int sb = bits_for(ops.size());
  b.out << "  reg " << sw(width) << " " << m << ";\n  always @* begin\n    " << m << " = "
        << slit(width, 0) << ";\n    case (" << sel << ")\n";
  for (std::size_t i = 0; i < ops.size(); ++i)
    b.out << "      " << ulit(sb, i + 1) << ": " << m << " = "
          << sext(ops[i].first, ops[i].second, width) << ";\n";
  b.out << "      default: ;\n    endcase\n  end\n";
}

// Decode of the program counter, registered: at each edge the controls of the word that runs in
// the next clock (pc_next) are loaded, so no path runs from pc through a decoder into the
// multiplier or the CORDIC shifter. Multiplier operand selects, CORDIC shift, table entry,
// mode, angle select, CORDIC start select.
void emit_decode(body& b, const widths& w, const serial_dims& d, const std::vector<word>& prog,
                 int pcw) {
  const int np = static_cast<int>(prog.size());
  const auto opa = operands(prog, true), opb = operands(prog, false);
  const int sa = bits_for(opa.size()), sbw = bits_for(opb.size());
  const auto st = starts(prog);
  const int ssw = bits_for(st.size());
  if (!d.eq5)
    b.out << "  localparam signed [31:0] IG1 = 32'sd" << fixed::inverse_gain(w.pitch_rot.iterations)
          << ", IG2 = 32'sd" << fixed::inverse_gain(w.roll_rot.iterations) << ";\n";
  if (w.accel)
    b.out << "  localparam signed [31:0] IGA = 32'sd" << fixed::inverse_gain(w.pitch_att.iterations)
          << ";\n";
  const std::string last = ulit(pcw, static_cast<std::uint64_t>(np - 1));
  // stall: the last word waits for out_ready (emit_sequencer); pc, and so its decode, holds.
  b.out << "  wire stall = busy && pc == " << last << " && out_valid && !out_ready;\n  wire "
        << uw(pcw) << " pc_next = (rst || !busy) ? " << ulit(pcw, 0)
        << " : stall ? pc : (pc == " << last << ") ? " << ulit(pcw, 0) << " : pc + " << ulit(pcw, 1)
        << ";\n  reg " << uw(sa) << " sel_a;\n  reg " << uw(sbw) << " sel_b;\n  reg " << uw(ssw)
        << " sel_s;\n  reg [5:0] sh;\n  reg " << sw(d.zwm) << " T;\n  reg vec, asel, it;\n"
        << "  always @(posedge clk) begin\n    sel_a <= " << ulit(sa, 0)
        << "; sel_b <= " << ulit(sbw, 0) << "; sel_s <= " << ulit(ssw, 0)
        << "; sh <= 6'd0; T <= " << slit(d.zwm, 0)
        << "; vec <= 1'b0; asel <= 1'b0; it <= 1'b0;\n    case (pc_next)\n";
  for (int a = 0; a < np; ++a) {
    const word& x = prog[static_cast<std::size_t>(a)];
    if (x.ma.empty() && x.shift < 0 && x.asel == 0 && x.start[0].empty()) continue;
    b.out << "      " << ulit(pcw, static_cast<std::uint64_t>(a)) << ": begin";
    if (!x.ma.empty())
      b.out << " sel_a <= " << ulit(sa, static_cast<std::uint64_t>(select_code(opa, x.ma)))
            << "; sel_b <= " << ulit(sbw, static_cast<std::uint64_t>(select_code(opb, x.mb)))
            << ";";
    if (x.shift >= 0)
      b.out << " sh <= 6'd" << x.shift << "; T <= " << slit(d.zwm, x.table) << "; it <= 1'b1;"
            << (x.vectoring ? " vec <= 1'b1;" : "");
    if (x.asel) b.out << " asel <= 1'b1;";
    if (!x.start[0].empty())
      b.out << " sel_s <= " << ulit(ssw, static_cast<std::uint64_t>(start_code(st, x))) << ";";
    b.out << " end\n";
  }
  b.out << "      default: ;\n    endcase\n  end\n";
  emit_operand_mux(b, "mA", "sel_a", d.aw, opa);
  emit_operand_mux(b, "mB", "sel_b", d.bwd, opb);
}

// The multiply-accumulate step of fixed/ when products are rounded or the accumulator is
// narrow: the registered product rounded to its format (mp_w), then each addition, the first
// from zero, fitted to the accumulator by its overflow mode (mac0_w, mac1_w).
void emit_mac(body& b, const widths& w, const serial_dims& d) {
  const auto& acc = w.mac.acc;
  if (!acc.round_products && acc.acc_width == 0) return;
  const int xw = w.mac.a.width + w.mac.b.width;  // the exact product, whole in Pr
  std::string prod = low_bits(b, "Pr_mac", "Pr", d.prr, xw);
  int pw = xw;
  if (acc.round_products) {
    b.requant("mp_w", prod, xw, mac_product_shift(w), acc.product, "mp_c");
    prod = "mp_w";
    pw = acc.product.width;
  }
  if (acc.acc_width == 0) {  // rounded products, exact sum
    b.out << "  wire " << sw(d.acw) << " mac0_w = " << sext(prod, pw, d.acw) << ", mac1_w = acc + "
          << sext(prod, pw, d.acw) << ";\n  wire mac0_c = mp_c, mac1_c = mp_c;\n";
    return;
  }
  const int aw = acc.acc_width, tw = std::max(aw, pw) + 1;
  b.requant("mac0_n", prod, pw, 0, aw, fixed::rounding::trunc_to_neg_inf, acc.acc_ovf, "mac0_nc");
  const std::string acc_n = low_bits(b, "acc_n", "acc", d.acw, aw);  // declared before use
  b.out << "  wire " << sw(tw) << " mac_t = " << sext(acc_n, aw, tw) << " + " << sext(prod, pw, tw)
        << ";\n";
  b.requant("mac1_n", "mac_t", tw, 0, aw, fixed::rounding::trunc_to_neg_inf, acc.acc_ovf,
            "mac1_nc");
  // The status flags of each MAC word (bit 0): the product's rounding and the accumulator's fit.
  const std::string pc = acc.round_products ? "mp_c | " : "";
  b.out << "  wire " << sw(d.acw) << " mac0_w = " << sext("mac0_n", aw, d.acw)
        << ", mac1_w = " << sext("mac1_n", aw, d.acw) << ";\n  wire mac0_c = " << pc
        << "mac0_nc, mac1_c = " << pc << "mac1_nc;\n";
}

// The one multiplier, the one CORDIC stage, and the centre and calibration rounding.
void emit_shared_units(body& b, const fixed::pipeline_spec& sp, const widths& w,
                       const serial_dims& d) {
  // P: the low prr bits of the product (all any product that is read has); Pr: P registered;
  // Pe: Pr at the accumulator's width (every accumulated product fits the accumulator).
  b.out << "  wire " << sw(d.prr) << " P = mA * mB;\n  reg " << sw(d.prr)
        << " Pr;\n  always @(posedge clk) if (!stall) Pr <= P;\n  wire " << sw(d.acw) << " Pe = "
        << (d.acw < d.prr ? "$signed(Pr[" + s(d.acw - 1) + ":0])" : sext("Pr", d.prr, d.acw))
        << ";\n"
        << "  wire " << sw(d.dwm) << " xs = X >>> sh, ys = Y >>> sh;\n"
        << "  wire ccw = vec ? Y[" << d.dwm - 1 << "] : !Z[" << d.zwm - 1
        << "];\n"
        // X - ys = ~(~X + ys): the add or subtract is chosen on X and on the sum (where it joins
        // the start mux of emit_cordic_start), not behind the barrel shifter (docs/hdl.md).
        << "  wire " << uw(d.dwm) << " cm = {" << d.dwm << "{ccw}};\n"
        << "  wire " << sw(d.dwm) << " xsum = (X ^ cm) + ys, ysum = (Y ^ ~cm) + xs;\n"
        << "  wire " << sw(d.dwm) << " xn = xsum ^ cm, yn = ysum ^ ~cm;\n"
        << "  wire " << sw(d.zwm) << " zn = ccw ? Z - T : Z + T;\n";
  const int cw = w.centred, mw = w.mag, ow = sp.offset.width;
  for (int n = 0; n < w.sensors; ++n) {
    const std::string m = n == 0 ? "m" : "m2", o = n == 0 ? "o" : "o2";
    const std::string in = n == 0 ? "in_m" : "in_m2", off = n == 0 ? "off_" : "off2_";
    b.out << "  wire " << sw(cw) << " " << m << "xe = " << sext(in + "x", mw, cw) << ", " << m
          << "ye = " << sext(in + "y", mw, cw) << ", " << m << "ze = " << sext(in + "z", mw, cw)
          << ";\n  wire " << sw(cw) << " " << o << "xe = " << sext(off + "x", ow, cw) << ", " << o
          << "ye = " << sext(off + "y", ow, cw) << ", " << o << "ze = " << sext(off + "z", ow, cw)
          << ";\n";
  }
  emit_mac(b, w, d);
  const int cs = std::min(d.cal_sum, d.acw);
  b.requant("cal_w", low_bits(b, "acc_cal", "acc", d.acw, cs), cs, mac_output_shift(w),
            sp.calibrated, "cal_c");
}

// Tilt wires: the sin/cos start and eq. 5 sums, or the two rotations' starts and finishes.
void emit_tilt(body& b, const fixed::pipeline_spec& sp, const widths& w, const serial_dims& d) {
  if (d.eq5) {
    const auto& ts = w.tilt_sincos;
    rot_pre(b, "ts", ts, true, "asel ? in_r : in_p", "", "", 0, d.dwm, d.zwm);
    b.requant("tcx_w", "X", d.dwm, ts.xy_guard_bits, d.bt, ts.final_rounding,
              fixed::overflow::wrap);
    b.requant("tcy_w", "Y", d.dwm, ts.xy_guard_bits, d.bt, ts.final_rounding,
              fixed::overflow::wrap);
    const int tw = std::min(2 * d.bt, d.prr), xs = std::min(d.lx_sum, d.acw);
    b.requant("tp_w", low_bits(b, "Pr_tp", "Pr", d.prr, tw), tw, 2 * d.tf - d.pf, sp.trig_product,
              "tp_c");
    b.requant("lx_w", low_bits(b, "acc_lx", "acc", d.acw, xs), xs, d.cf + d.tf - d.lf, sp.level,
              "lx_c");
    b.requant("ly_w", "acc", d.acw, d.cf + d.f - d.lf, sp.level, "ly_c");
    return;
  }
  const auto& r1 = w.pitch_rot;
  const auto& r2 = w.roll_rot;
  const int cw = d.cw, zw = r2.vector_bits, r1w = r1.result_bits(), r2w = r2.result_bits();
  b.out << "  wire " << uw(w.att) << " negp = -in_p;\n  wire " << sw(zw)
        << " c1e = " << sext("c1c", cw, zw) << ";\n";
  rot_pre(b, "r1", r1, false, "negp", "c0", "c2c", cw, d.dwm, d.zwm);
  // The gain roundings of the registered product: the pitch rotation's y and x (y, registered
  // as r1y, starts the roll rotation: zw bits, as fixed/ passes it on), and
  // the roll rotation's x, rounded on to level_y at once.
  const int gw = std::min(fixed::gain_product_bits(d.dwm), d.prr);
  const std::string pg = low_bits(b, "Pr_g", "Pr", d.prr, gw);
  b.requant("rf1_w", pg, gw, r1.xy_guard_bits + fixed::inverse_gain_bits, r1w, r1.final_rounding,
            fixed::overflow::wrap);
  rot_pre(b, "r2", r2, false, "in_r", "c1e", "r1y", zw, d.dwm, d.zwm);
  b.requant("rf2_w", pg, gw, r2.xy_guard_bits + fixed::inverse_gain_bits, r2w, r2.final_rounding,
            fixed::overflow::wrap);
  b.requant("lxr_w", "r1x", r1w, d.cf - d.lf, sp.level, "lxr_c");
  b.requant("lyr_w", "rf2_w", r2w, d.cf - d.lf, sp.level, "lyr_c");
}

// Heading vectoring: octant fold of (lx, ly), finish and unfold, CK = -atan2.
void emit_heading(body& b, const widths& w, const serial_dims& d) {
  const auto& hc = w.heading;
  const int nb = hc.input_bits, g = hc.xy_guard_bits, hw = w.head;
  b.out << "  wire " << sw(nb + 1) << " hxe = " << sext("lx", nb, nb + 1)
        << ", hye = " << sext("ly", nb, nb + 1) << ";\n"
        << "  wire " << uw(nb + 1) << " hax = hxe[" << nb << "] ? -hxe : hxe, hay = hye[" << nb
        << "] ? -hye : hye;\n"
        // The swap |ly| > |lx| compares lx and ly themselves (~v = -v - 1), one carry chain in
        // parallel with the absolute values, not after them (place and route, docs/hdl.md).
        // Exact in three sign cases; with lx < 0 <= ly it swaps on |ly| >= |lx|, which changes
        // nothing: on a tie hhi = hlo and the fold flags say 45 degrees (fpre[4], 1/8 turn on
        // either side of the unfold).
        << "  wire " << sw(nb + 1) << " hnx = ~hxe, hny = ~hye;\n"
        << "  wire hswp = lx[" << nb - 1 << "] ? (ly[" << nb - 1
        << "] ? (hxe > hye) : (hye > hnx)) : (ly[" << nb - 1 << "] ? !(hxe > hny) : (hye > hxe));\n"
        << "  wire " << uw(nb + 1) << " hhi = hswp ? hay : hax, hlo = hswp ? hax : hay;\n"
        << "  wire " << sw(d.dwm) << " hx = " << zext("hhi", nb + 1, d.dwm) << " <<< " << g
        << ", hy = " << zext("hlo", nb + 1, d.dwm) << " <<< " << g << ";\n"
        << "  wire [4:0] fpre = {(hax == hay) && (lx != " << slit(nb, 0)
        << "), (lx == " << slit(nb, 0) << ") || (ly == " << slit(nb, 0) << "), ly[" << nb - 1
        << "], lx[" << nb - 1 << "], hswp};\n";
  // The first-octant angle modulo one turn: its low hw bits (wrap keeps exactly those).
  b.requant("hr_w", "Z", d.zwm, hc.angle_guard_bits, hw, hc.final_rounding, fixed::overflow::wrap);
  b.out << "  wire " << uw(hw) << " hr1 = F[3] ? " << ulit(hw, 0) << " : F[4] ? "
        << ulit(hw, std::uint64_t{1} << (hw - 3)) << " : hr_w;\n"
        << "  wire " << uw(hw) << " ha1 = F[0] ? " << ulit(hw, std::uint64_t{1} << (hw - 2))
        << " - hr1 : hr1;\n  wire " << uw(hw) << " ha2 = F[1] ? "
        << ulit(hw, std::uint64_t{1} << (hw - 1)) << " - ha1 : ha1;\n"
        << "  wire " << uw(hw) << " ck_w = F[2] ? ha2 : -ha2;\n";
}

// The octant fold of a vectoring unit's inputs y, x (signed nb + 1 bits, declared here as
// <p>_ye, <p>_xe from the expressions): <p>_x, <p>_y (dwm bits) and the flags <p>_f.
void vec_fold(body& b, const std::string& p, const std::string& y, const std::string& x,
              const fixed::cordic_atan2_config& c, int dwm) {
  const int nb = c.input_bits, g = c.xy_guard_bits;
  const std::string ye = p + "_ye", xe = p + "_xe", ax = p + "_ax", ay = p + "_ay";
  const std::string hi = p + "_hi", lo = p + "_lo", swp = p + "_swp";
  b.out << "  wire " << sw(nb + 1) << " " << ye << " = " << y << ", " << xe << " = " << x
        << ";\n  wire " << uw(nb + 1) << " " << ax << " = " << xe << "[" << nb << "] ? -" << xe
        << " : " << xe << ", " << ay << " = " << ye << "[" << nb << "] ? -" << ye << " : " << ye
        << ";\n  wire " << swp << " = " << ay << " > " << ax << ";\n  wire " << uw(nb + 1) << " "
        << hi << " = " << swp << " ? " << ay << " : " << ax << ", " << lo << " = " << swp << " ? "
        << ax << " : " << ay << ";\n  wire " << sw(dwm) << " " << p
        << "_x = " << zext(hi, nb + 1, dwm) << " <<< " << g << ", " << p
        << "_y = " << zext(lo, nb + 1, dwm) << " <<< " << g << ";\n  wire [4:0] " << p << "_f = {("
        << lo << " == " << hi << ") && (" << lo << " != " << ulit(nb + 1, 0) << "), " << lo
        << " == " << ulit(nb + 1, 0) << ", " << ye << "[" << nb << "], " << xe << "[" << nb << "], "
        << swp << "};\n";
}

// The finish of a vectoring unit from Z and F: the angle rounded once, the exact axis and
// diagonal values, the octant unfolded; declares <p>a_w (angle_bits).
void vec_finish(body& b, const std::string& p, const fixed::cordic_atan2_config& c,
                const serial_dims& d) {
  const int w = c.angle_bits;
  const std::string r = p + "r_w", r1 = p + "r1", a1 = p + "a1", a2 = p + "a2";
  b.requant(r, "Z", d.zwm, c.angle_guard_bits, w, c.final_rounding, fixed::overflow::wrap);
  b.out << "  wire " << uw(w) << " " << r1 << " = F[3] ? " << ulit(w, 0) << " : F[4] ? "
        << ulit(w, std::uint64_t{1} << (w - 3)) << " : " << r << ";\n  wire " << uw(w) << " " << a1
        << " = F[0] ? " << ulit(w, std::uint64_t{1} << (w - 2)) << " - " << r1 << " : " << r1
        << ";\n  wire " << uw(w) << " " << a2 << " = F[1] ? "
        << ulit(w, std::uint64_t{1} << (w - 1)) << " - " << a1 << " : " << a1 << ";\n  wire "
        << uw(w) << " " << p << "a_w = F[2] ? -" << a2 << " : " << a2 << ";\n";
}

// Accelerometer attitude wires: the pitch unit's fold of (a_x, -a_z) and finish; its
// gain-compensated magnitude from the registered product (x times 2^30 / K_n, issued by the
// finish word) in the roll unit's fold word, with -a_y; the roll unit's finish.
void emit_attitude(body& b, const widths& w, const serial_dims& d) {
  const auto& pc = w.pitch_att;
  const auto& rc = w.roll_att;
  const int ab = pc.input_bits - 1, am = pc.magnitude_bits(), ar = rc.input_bits + 1;
  const int gw = std::min(fixed::gain_product_bits(d.dwm), d.prr);  // x times 2^30 / K_n
  b.requant("apm_w", low_bits(b, "Pr_ga", "Pr", d.prr, gw), gw,
            pc.xy_guard_bits + fixed::inverse_gain_bits, am, pc.final_rounding,
            fixed::overflow::wrap);
  b.out << "  wire " << sw(am) << " ap_z = " << sext("in_az", ab, am) << ";\n  wire " << sw(ar)
        << " ar_y0 = " << sext("in_ay", ab, ar) << ";\n";
  vec_fold(b, "ap", sext("in_ax", ab, am), "-ap_z", pc, d.dwm);
  vec_fold(b, "ar", "-ar_y0", sext("apm_w", am, ar), rc, d.dwm);
  vec_finish(b, "ap", pc, d);
  vec_finish(b, "ar", rc, d);
  // Free fall or shock: the gain-compensated magnitude outside the window (status word).
  b.out << magnitude_flag("acc_out_w", "apm_w", am, true, w.accel_lo, w.accel_hi);
}

// Deviation wires: the sin/cos start of CK and 2 CK, and the correction sum's rounding.
void emit_deviation(body& b, const fixed::pipeline_spec& sp, const widths& w,
                    const serial_dims& d) {
  const auto& dv = w.dev_sincos;
  const int qw = w.deviation_constant;
  b.out << "  wire " << uw(w.head) << " ck2 = {ck[" << w.head - 2 << ":0], 1'b0};\n";
  rot_pre(b, "dv", dv, true, "asel ? ck2 : ck", "", "", 0, d.dwm, d.zwm);
  b.requant("dcx_w", "X", d.dwm, dv.xy_guard_bits, d.db, dv.final_rounding, fixed::overflow::wrap,
            "dcx_c");
  b.requant("dcy_w", "Y", d.dwm, dv.xy_guard_bits, d.db, dv.final_rounding, fixed::overflow::wrap,
            "dcy_c");
  b.out << "  wire " << sw(w.deviation_offset_sum)
        << " ae = " << sext("dev_a", d.kw, w.deviation_offset_sum)
        << ", de = " << sext("decl", d.kw, w.deviation_offset_sum) << ", ade = ae + de;\n"
        << "  wire " << sw(qw)
        << " q0 = " << (d.dtf > 0 ? "{ade, " + ulit(d.dtf, 0) + "}" : std::string("ade")) << ";\n";
  const int ds = std::min(d.dev_sum, d.acw);
  b.requant("corr_w", low_bits(b, "acc_dev", "acc", d.acw, ds), ds, sp.deviation_coef.frac + d.dtf,
            w.corr, sp.deviation_rounding, fixed::overflow::wrap, "corr_c");
}

// The status word the last word loads: the flags the words set, the weak-field test of the
// heading unit's final x (in the finish word, X holds it), the deviation flags of the last word,
// the rail test of the input register (it holds the sample until the next one is accepted).
void emit_status(body& b, const widths& w, const serial_dims& d) {
  // K_n |(level_x, level_y)|: the final x with the guard bits rounded off, as the pipelined
  // unit's magnitude (one bit wider: no wrap).
  const auto& hc = w.heading;
  b.requant("hm_w", "X", d.dwm, hc.xy_guard_bits, hc.input_bits + 2, hc.final_rounding,
            fixed::overflow::wrap);
  b.out << magnitude_flag("weak_w", "hm_w", hc.input_bits + 2, true, w.weak_below, {})
        << rail_compare(w);
  status_terms t;
  t[fixed::status_bit::calibrated_clipped] = "st_cal";
  if (d.eq5) t[fixed::status_bit::trig_clipped] = "st_trig";  // no rotation output clips
  t[fixed::status_bit::level_clipped] = "st_lvl";
  if (d.dev) t[fixed::status_bit::correction_clipped] = "st_corr | corr_c";
  t[fixed::status_bit::weak_horizontal_field] = d.dev ? "st_weak" : "weak_w";
  if (w.accel) t[fixed::status_bit::acceleration_out_of_window] = "st_acc";
  t[fixed::status_bit::input_at_rail] = "rail_w";
  b.out << "  wire " << uw(fixed::status_word_bits) << " status_w = " << status_word(t) << ";\n";
}

// X and Y: the micro-rotation or a run's start value, one mux after the adders (the start values
// through the registered select sel_s, kept whole so that synthesis does not fold them into the
// adder side). Written only by words that iterate or start, which run only while busy and never
// in the waiting last word; like the sequencer, not while rst is high.
void emit_cordic_start(body& b, const serial_dims& d, const std::vector<word>& prog) {
  const auto st = starts(prog);
  const int ssw = bits_for(st.size());
  b.out << "  (* keep *) reg " << sw(d.dwm)
        << " xl, yl;\n  always @* begin\n    xl = " << slit(d.dwm, 0) << "; yl = " << slit(d.dwm, 0)
        << ";\n    case (sel_s)\n";
  for (std::size_t i = 0; i < st.size(); ++i)
    b.out << "      " << ulit(ssw, i + 1) << ": begin xl = " << st[i][0] << "; yl = " << st[i][1]
          << "; end\n";
  b.out << "      default: ;\n    endcase\n  end\n"
        << "  always @(posedge clk) if (!rst && (it || sel_s != " << ulit(ssw, 0)
        << ")) begin X <= it ? xn : xl; Y <= it ? yn : yl; end\n";
}

// Sequencer: one word per clock while busy.
void emit_sequencer(body& b, const widths& w, const std::vector<word>& prog, int pcw) {
  const int np = static_cast<int>(prog.size());
  const char* att = w.accel ? " att_valid <= 1'b0;" : "";
  b.out << "  always @(posedge clk) begin\n"
        << "    if (rst) begin\n      busy <= 1'b0; pc <= " << ulit(pcw, 0)
        << "; out_valid <= 1'b0; cal_valid <= 1'b0; lvl_valid <= 1'b0; mh_valid <= 1'b0;" << att
        << "\n    end else begin\n      if (out_ready) out_valid <= 1'b0;\n"
        << "      cal_valid <= 1'b0; lvl_valid <= 1'b0; mh_valid <= 1'b0;" << att << "\n"
        << "      if (!busy) begin\n        if (in_valid) begin\n          busy <= 1'b1; pc <= "
        << ulit(pcw, 0) << ";\n          " << input_latch(w)
        << "\n        end\n"
        // Back-pressure: the last word (which loads the output) waits while the previous result
        // is still held (out_valid && !out_ready); every other register holds meanwhile.
        << "      end else if (!(pc == " << ulit(pcw, static_cast<std::uint64_t>(np - 1))
        << " && out_valid && !out_ready)) begin\n        case (pc)\n";
  // Consecutive words with the same action share one case item.
  for (int a = 0; a < np;) {
    int e = a;
    const std::string& act = prog[static_cast<std::size_t>(a)].action;
    while (e + 1 < np && prog[static_cast<std::size_t>(e) + 1].action == act) ++e;
    b.out << "          ";
    for (int i = a; i <= e; ++i)
      b.out << (i > a ? ", " : "") << ulit(pcw, static_cast<std::uint64_t>(i));
    b.out << ": begin " << act << " end\n";
    a = e + 1;
  }
  // The micro-rotation last, so that zn passes one mux into Z (`it` is decoded one clock ahead;
  // no word that iterates loads Z otherwise); X and Y: emit_cordic_start.
  b.out << "          default: ;\n        endcase\n"
        << "        if (it) Z <= zn;\n"
        << "        if (pc == " << ulit(pcw, static_cast<std::uint64_t>(np - 1))
        << ") begin busy <= 1'b0; pc <= " << ulit(pcw, 0) << "; out_valid <= 1'b1; end\n"
        << "        else pc <= pc + " << ulit(pcw, 1)
        << ";\n      end\n    end\n  end\nendmodule\n";
}

}  // namespace

std::string serial_top(const fixed::pipeline_spec& sp, const widths& w, int& cycles) {
  const serial_dims d = derive_dims(sp, w);
  const std::vector<word> prog = serial_program(sp, w, d);
  const int np = static_cast<int>(prog.size());
  cycles = np + 1;
  int pcw = 1;
  while ((1 << pcw) < np) ++pcw;

  body b;
  b.out << "// Top level, word-serial: microcode of " << np
        << " words, one per clock; in_ready = !rst && !busy;\n"
        << "// a sample accepted at edge t gives out_valid after edge t + " << np
        << " (held until out_ready; the last\n// word waits while a result is not taken), the "
           "next\n"
        << "// sample is accepted at edge t + " << np + 1 << " at the earliest. One multiplier ("
        << d.aw << " x " << d.bwd << " bits), one CORDIC stage (x/y " << d.dwm << " bits, z "
        << d.zwm << " bits).\n"
        << top_ports(sp, w, true);
  emit_registers(b, w, d, pcw);
  emit_decode(b, w, d, prog, pcw);
  emit_shared_units(b, sp, w, d);
  if (w.accel) emit_attitude(b, w, d);
  emit_tilt(b, sp, w, d);
  emit_heading(b, w, d);
  if (sp.deviation) emit_deviation(b, sp, w, d);
  emit_status(b, w, d);
  emit_cordic_start(b, d, prog);
  emit_sequencer(b, w, prog, pcw);
  return b.out.str();
}

}  // namespace magfx::hdl::detail
