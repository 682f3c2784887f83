// Word-serial architecture: one CORDIC stage (vectoring/rotation muxed, one barrel shifter, the
// tables in a ROM decoded from the program counter) and one multiplier with an accumulator, run
// by the same microcode program as magfx::rtl_model::serial_model (docs/rtl-model.md): one word per
// clock, busy while it runs, in_ready = !rst && !busy, out_valid from the last word's edge until
// out_ready takes the result (the last word waits while the previous result is not taken).
#include <algorithm>
#include <array>
#include <sstream>
#include <string>
#include <vector>

#include "blocks.hpp"
#include "magfx/fixed/cordic_table.hpp"
#include "magfx/fixed/int128.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl::detail {

namespace {

std::string s(int v) {
  return std::to_string(v);
}

// One microcode word: the action at its clock, and what it asks of the shared multiplier and
// CORDIC stage (decoded combinationally from the program counter).
struct word {
  std::string action;  // statements executed at this word's edge
  std::string ma, mb;  // multiplier operands (empty: multiplier idle)
  int shift = -1;      // CORDIC iteration: shift amount and table entry
  std::int64_t table = 0;
  bool vectoring = false;
  int asel = 0;  // angle select of the sin/cos start (0: first angle, 1: second)
};

// Quarter-turn pre-rotation wires of a rotation unit, prefixed p: p_x, p_y (dwm), p_z (zwm).
void rot_pre(body& b, const std::string& p, const fixed::cordic_rotate_config& c, bool sincos,
             const std::string& angle, const std::string& x, const std::string& y, int dwm,
             int zwm) {
  const int w = c.angle_bits, g = c.xy_guard_bits, ga = c.angle_guard_bits;
  b.out << "  wire " << uw(w) << " " << p << "_a = " << angle << ";\n"
        << "  wire " << uw(w) << " " << p << "_as = " << p << "_a + "
        << ulit(w, std::uint64_t{1} << (w - 3)) << ";\n  wire [1:0] " << p << "_k = " << p << "_as["
        << w - 1 << ":" << w - 2 << "];\n"
        << "  wire " << sw(w) << " " << p << "_phi = {" << p << "_a[" << w - 1 << ":" << w - 2
        << "] - " << p << "_k, " << p << "_a[" << w - 3 << ":0]};\n"
        << "  wire " << sw(zwm) << " " << p << "_z = " << p << "_phi <<< " << ga << ";\n";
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
    b.out << "  wire " << sw(dwm) << " " << p << "_xe = " << x << ", " << p << "_ye = " << y
          << ";\n"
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

// The widths of the shared hardware, derived once from the spec.
struct serial_dims {
  bool eq5 = false;
  int cw = 0, lw = 0, kw = 0, bt = 0, pw = 0, db = 0;  // calibrated, level, coef, trig widths
  int tf = 0, pf = 0, cf = 0, f = 0, lf = 0, dtf = 0;  // fraction bits (f: max(trig, product))
  int dwm = 0, zwm = 0;                                // shared CORDIC x/y and z registers
  int aw = 0, bwd = 0, prw = 0, acw = 0;               // multiplier operands, product, accumulator
};

serial_dims derive_dims(const fixed::pipeline_spec& sp, const widths& w) {
  serial_dims d;
  d.eq5 = sp.tilt == fixed::tilt_form::eq5_sincos;
  d.cw = sp.calibrated.width, d.lw = sp.level.width, d.kw = sp.deviation_coef.width;
  d.bt = sp.trig.width, d.pw = sp.trig_product.width, d.db = sp.deviation_trig.width;
  d.tf = sp.trig.frac, d.pf = sp.trig_product.frac, d.cf = sp.calibrated.frac;
  d.f = std::max(d.tf, d.pf), d.lf = sp.level.frac, d.dtf = sp.deviation_trig.frac;
  const auto& hc = w.heading;
  // Shared CORDIC register widths: the widest unit (narrower units' values fit unchanged).
  d.dwm = hc.datapath_bits(), d.zwm = hc.angle_bits + hc.angle_guard_bits + 1;
  std::vector<const fixed::cordic_rotate_config*> rots;
  if (d.eq5)
    rots.push_back(&w.tilt_sincos);
  else {
    rots.push_back(&w.pitch_rot);
    rots.push_back(&w.roll_rot);
  }
  if (sp.deviation) rots.push_back(&w.dev_sincos);
  for (const auto* c : rots) {
    d.dwm = std::max(d.dwm, c->datapath_bits());
    d.zwm = std::max(d.zwm, c->angle_bits + c->angle_guard_bits + 1);
  }
  // Multiplier operand widths: the widest operand of each side over the program.
  d.aw = std::max({sp.matrix.width, d.bt, d.cw, d.kw}), d.bwd = std::max({w.centred, d.bt, d.db});
  if (d.eq5) d.bwd = std::max(d.bwd, d.pw);
  if (!d.eq5) {
    d.aw = std::max(d.aw, d.dwm);
    d.bwd = std::max(d.bwd, 32);
  }
  d.prw = d.aw + d.bwd, d.acw = d.prw + std::max(d.f, d.dtf) + 4;
  return d;
}

// The microcode program, built word by word.
struct program {
  std::vector<word> words;
  void add(word x) { words.push_back(std::move(x)); }
  // One word per CORDIC iteration of unit c (table entries of `bits` bits).
  void iterate(const fixed::cordic_rotate_config& c, bool vec, int bits) {
    const auto t = fixed::cordic_angle_table(c.iterations, bits);
    for (int i = 0; i < c.iterations; ++i) {
      word x{"X <= xn; Y <= yn; Z <= zn;", "", ""};
      x.shift = i;
      x.table = t[static_cast<std::size_t>(i)];
      x.vectoring = vec;
      add(x);
    }
  }
};

// Centre the three axes, then the matrix product row by row.
void add_calibration(program& p, const fixed::pipeline_spec& sp) {
  {
    std::string centre;
    for (const char* a : {"x", "y", "z"}) {
      const std::string i = std::string(a) == "x" ? "0" : std::string(a) == "y" ? "1" : "2";
      centre += "d" + i + " <= (m" + a + "e <<< " + s(sp.offset.frac) + ") - o" + a + "e; ";
    }
    p.add({centre, "", ""});
  }
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 3; ++k)
      p.add(
          {k == 0 ? "acc <= P;" : "acc <= acc + P;", numbered("mr", 3 * j + k), numbered("d", k)});
    const std::string reg = j == 0 ? "c0" : j == 1 ? "c1c" : "c2c";  // c1, c2: deviation cosines
    p.add({reg + " <= cal_w;" + (j == 2 ? " cal_valid <= 1'b1;" : ""), "", ""});
  }
}

// One rotation on the shared CORDIC unit: the word loading its start vector (`load`, angle
// `asel`), then one word per iteration.
void add_rotation(program& p, const fixed::cordic_rotate_config& c, const std::string& load,
                  int asel) {
  word st{load, "", ""};
  st.asel = asel;
  p.add(st);
  p.iterate(c, false, c.angle_bits + c.angle_guard_bits);
}

// cos and sin of both angles of a sin/cos unit: a rotation per angle, its result stored by
// stores[angle].
void add_sincos_pair(program& p, const fixed::cordic_rotate_config& c, const std::string& load,
                     const std::array<std::string, 2>& stores) {
  for (int u = 0; u < 2; ++u) {
    add_rotation(p, c, load, u);
    p.add({stores[static_cast<std::size_t>(u)], "", ""});
  }
}

// Tilt compensation: eq. 5 with the sin/cos of pitch and roll, or two vector rotations.
void add_tilt(program& p, const widths& w, const serial_dims& d) {
  if (d.eq5) {
    add_sincos_pair(p, w.tilt_sincos, "X <= ts_x; Y <= ts_y; Z <= ts_z;",
                    {"cp <= tcx_w; sp <= tcy_w;", "cr <= tcx_w; sr <= tcy_w;"});
    p.add({"srsp <= tp_w;", "sr", "sp"});
    p.add({"srcp <= tp_w;", "sr", "cp"});
    p.add({"acc <= P;", "c0", "cp"});
    p.add({"lx <= lx_w;", "c2c", "sp"});
    const std::string al = s(d.f - d.pf);
    p.add({std::string("acc <= P <<< ").append(al).append(";"), "c0", "srsp"});
    p.add({std::string("acc <= acc - (P <<< ").append(al).append(");"), "c2c", "srcp"});
    p.add({"ly <= ly_w; lvl_valid <= 1'b1;", "c1c", "cr"});
  } else {
    add_rotation(p, w.pitch_rot, "X <= r1_x; Y <= r1_y; Z <= r1_z;", 0);
    p.add({"r1x <= rf1_w;", "X", "IG1"});
    p.add({"r1y <= rf1_w;", "Y", "IG1"});
    add_rotation(p, w.roll_rot, "X <= r2_x; Y <= r2_y; Z <= r2_z;", 0);
    p.add({"r2x <= rf2_w;", "X", "IG2"});
    p.add({"lx <= lxr_w; ly <= lyr_w; lvl_valid <= 1'b1;", "", ""});
  }
}

// Heading vectoring, then the deviation correction (eq. 4) when the spec has one.
void add_heading_and_deviation(program& p, const fixed::pipeline_spec& sp, const widths& w,
                               const serial_dims& d) {
  const auto& hc = w.heading;
  p.add({"X <= hx; Y <= hy; Z <= " + slit(d.zwm, 0) + "; F <= fpre;", "", ""});
  {
    fixed::cordic_rotate_config hcfg;  // only iterations and table width matter for iterate()
    hcfg.iterations = hc.iterations;
    p.iterate(hcfg, true, hc.angle_bits + hc.angle_guard_bits);
  }
  p.add({std::string("ck <= ck_w; mh_valid <= 1'b1;") +
             (sp.deviation ? "" : " heading <= ck_w; corr <= " + slit(w.corr, 0) + ";"),
         "", ""});
  if (!sp.deviation) return;
  add_sincos_pair(p, w.dev_sincos, "X <= dv_x; Y <= dv_y; Z <= dv_z;",
                  {"c1 <= dcx_w; s1 <= dcy_w;", "c2 <= dcx_w; s2 <= dcy_w;"});
  p.add({"acc <= q0 + P;", "dev_b", "s1"});
  p.add({"acc <= acc + P;", "dev_c", "c1"});
  p.add({"acc <= acc + P;", "dev_d", "s2"});
  p.add(
      {std::string("corr <= corr_w; heading <= ck + corr_w[").append(s(w.head - 1)).append(":0];"),
       "dev_e", "c2"});
}

std::vector<word> serial_program(const fixed::pipeline_spec& sp, const widths& w,
                                 const serial_dims& d) {
  program p;
  add_calibration(p, sp);
  add_tilt(p, w, d);
  add_heading_and_deviation(p, sp, w, d);
  return std::move(p.words);
}

// The registers: input latch, stage results, accumulator, CORDIC state.
void emit_registers(body& b, const widths& w, const serial_dims& d, int pcw) {
  b.out << "  reg busy;\n  reg " << uw(pcw) << " pc;\n  assign in_ready = !rst && !busy;\n"
        << "  reg " << sw(w.mag) << " in_mx, in_my, in_mz;\n  reg " << uw(w.att) << " in_p, in_r;\n"
        << "  reg " << sw(w.centred) << " d0, d1, d2;\n  reg " << sw(d.cw) << " c0, c1c, c2c;\n"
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
    b.out << "  reg " << sw(d.cw + 2) << " r1x, r1y;\n  reg " << sw(d.cw + 3) << " r2x;\n";
  b.out << "  reg " << sw(d.db) << " c1, s1, c2, s2;\n";
}

// Decode of the program counter: multiplier operands, CORDIC shift, table entry, mode, angle.
void emit_decode(body& b, const widths& w, const serial_dims& d, const std::vector<word>& prog,
                 int pcw) {
  const int np = static_cast<int>(prog.size());
  b.out << "  reg " << sw(d.aw) << " mA;\n  reg " << sw(d.bwd) << " mB;\n  reg [5:0] sh;\n  reg "
        << sw(d.zwm) << " T;\n  reg vec, asel;\n"
        << "  localparam signed [31:0] IG1 = 32'sd"
        << fixed::inverse_gain(d.eq5 ? w.tilt_sincos.iterations : w.pitch_rot.iterations)
        << ", IG2 = 32'sd"
        << fixed::inverse_gain(d.eq5 ? w.tilt_sincos.iterations : w.roll_rot.iterations) << ";\n"
        << "  always @* begin\n    mA = " << slit(d.aw, 0) << "; mB = " << slit(d.bwd, 0)
        << "; sh = 6'd0; T = " << slit(d.zwm, 0) << "; vec = 1'b0; asel = 1'b0;\n    case (pc)\n";
  for (int a = 0; a < np; ++a) {
    const word& x = prog[static_cast<std::size_t>(a)];
    if (x.ma.empty() && x.shift < 0 && x.asel == 0) continue;
    b.out << "      " << ulit(pcw, static_cast<std::uint64_t>(a)) << ": begin";
    if (!x.ma.empty()) b.out << " mA = " << x.ma << "; mB = " << x.mb << ";";
    if (x.shift >= 0)
      b.out << " sh = 6'd" << x.shift << "; T = " << slit(d.zwm, x.table) << ";"
            << (x.vectoring ? " vec = 1'b1;" : "");
    if (x.asel) b.out << " asel = 1'b1;";
    b.out << " end\n";
  }
  b.out << "      default: ;\n    endcase\n  end\n";
}

// The one multiplier, the one CORDIC stage, and the centre and calibration rounding.
void emit_shared_units(body& b, const fixed::pipeline_spec& sp, const widths& w,
                       const serial_dims& d) {
  b.out << "  wire " << sw(d.prw) << " P = mA * mB;\n"
        << "  wire " << sw(d.dwm) << " xs = X >>> sh, ys = Y >>> sh;\n"
        << "  wire ccw = vec ? Y[" << d.dwm - 1 << "] : !Z[" << d.zwm - 1 << "];\n"
        << "  wire " << sw(d.dwm) << " xn = ccw ? X - ys : X + ys, yn = ccw ? Y + xs : Y - xs;\n"
        << "  wire " << sw(d.zwm) << " zn = ccw ? Z - T : Z + T;\n";
  b.out << "  wire " << sw(w.centred) << " mxe = in_mx, mye = in_my, mze = in_mz, oxe = off_x,"
        << " oye = off_y, oze = off_z;\n";
  b.requant("cal_w", "acc", d.acw, sp.matrix.frac + sp.offset.frac - d.cf, sp.calibrated);
}

// Tilt wires: the sin/cos start and eq. 5 sums, or the two rotations' starts and finishes.
void emit_tilt(body& b, const fixed::pipeline_spec& sp, const widths& w, const serial_dims& d) {
  if (d.eq5) {
    const auto& ts = w.tilt_sincos;
    rot_pre(b, "ts", ts, true, "asel ? in_r : in_p", "", "", d.dwm, d.zwm);
    b.requant("tcx_w", "X", d.dwm, ts.xy_guard_bits, d.bt, ts.final_rounding,
              fixed::overflow::wrap);
    b.requant("tcy_w", "Y", d.dwm, ts.xy_guard_bits, d.bt, ts.final_rounding,
              fixed::overflow::wrap);
    b.requant("tp_w", "P", d.prw, 2 * d.tf - d.pf, sp.trig_product);
    b.out << "  wire " << sw(d.acw) << " acc_p = acc + P, acc_py = acc + (P <<< " << d.f - d.tf
          << ");\n";
    b.requant("lx_w", "acc_p", d.acw, d.cf + d.tf - d.lf, sp.level);
    b.requant("ly_w", "acc_py", d.acw, d.cf + d.f - d.lf, sp.level);
    return;
  }
  const auto& r1 = w.pitch_rot;
  const auto& r2 = w.roll_rot;
  const int cw = d.cw;
  b.out << "  wire " << uw(w.att) << " negp = -in_p;\n  wire " << sw(cw + 1) << " r1y_n = r1y["
        << cw << ":0];\n";
  rot_pre(b, "r1", r1, false, "negp", "c0", "c2c", d.dwm, d.zwm);
  rot_pre(b, "r2", r2, false, "in_r", "c1c", "r1y_n", d.dwm, d.zwm);
  b.requant("rf1_w", "P", d.prw, r1.xy_guard_bits + fixed::inverse_gain_bits, cw + 2,
            r1.final_rounding, fixed::overflow::wrap);
  b.requant("rf2_w", "P", d.prw, r2.xy_guard_bits + fixed::inverse_gain_bits, cw + 3,
            r2.final_rounding, fixed::overflow::wrap);
  b.requant("lxr_w", "r1x", cw + 2, d.cf - d.lf, sp.level);
  b.requant("lyr_w", "r2x", cw + 3, d.cf - d.lf, sp.level);
}

// Heading vectoring: octant fold of (lx, ly), finish and unfold, CK = -atan2.
void emit_heading(body& b, const widths& w, const serial_dims& d) {
  const auto& hc = w.heading;
  const int nb = hc.input_bits, g = hc.xy_guard_bits, hw = w.head;
  b.out << "  wire " << sw(nb + 1) << " hxe = lx, hye = ly;\n"
        << "  wire " << uw(nb + 1) << " hax = hxe[" << nb << "] ? -hxe : hxe, hay = hye[" << nb
        << "] ? -hye : hye;\n  wire hswp = hay > hax;\n"
        << "  wire " << uw(nb + 1) << " hhi = hswp ? hay : hax, hlo = hswp ? hax : hay;\n"
        << "  wire " << sw(d.dwm) << " hx = $signed({1'b0, hhi}) <<< " << g
        << ", hy = $signed({1'b0, hlo}) <<< " << g << ";\n"
        << "  wire [4:0] fpre = {(hlo == hhi) && (hlo != " << ulit(nb + 1, 0)
        << "), hlo == " << ulit(nb + 1, 0) << ", ly[" << nb - 1 << "], lx[" << nb - 1
        << "], hswp};\n";
  b.requant("hr_w", "Z", d.zwm, hc.angle_guard_bits, hw + 2, hc.final_rounding,
            fixed::overflow::wrap);
  b.out << "  wire " << uw(hw) << " hr1 = F[3] ? " << ulit(hw, 0) << " : F[4] ? "
        << ulit(hw, std::uint64_t{1} << (hw - 3)) << " : hr_w[" << hw - 1 << ":0];\n"
        << "  wire " << uw(hw) << " ha1 = F[0] ? " << ulit(hw, std::uint64_t{1} << (hw - 2))
        << " - hr1 : hr1;\n  wire " << uw(hw) << " ha2 = F[1] ? "
        << ulit(hw, std::uint64_t{1} << (hw - 1)) << " - ha1 : ha1;\n"
        << "  wire " << uw(hw) << " ck_w = F[2] ? ha2 : -ha2;\n";
}

// Deviation wires: the sin/cos start of CK and 2 CK, and the correction sum's rounding.
void emit_deviation(body& b, const fixed::pipeline_spec& sp, const widths& w,
                    const serial_dims& d) {
  const auto& dv = w.dev_sincos;
  const int qw = d.kw + 1 + d.dtf;
  b.out << "  wire " << uw(w.head) << " ck2 = {ck[" << w.head - 2 << ":0], 1'b0};\n";
  rot_pre(b, "dv", dv, true, "asel ? ck2 : ck", "", "", d.dwm, d.zwm);
  b.requant("dcx_w", "X", d.dwm, dv.xy_guard_bits, d.db, dv.final_rounding, fixed::overflow::wrap);
  b.requant("dcy_w", "Y", d.dwm, dv.xy_guard_bits, d.db, dv.final_rounding, fixed::overflow::wrap);
  b.out << "  wire " << sw(d.kw + 1) << " ae = dev_a, de = decl;\n"
        << "  wire " << sw(qw) << " q0 = (ae + de) <<< " << d.dtf << ";\n"
        << "  wire " << sw(d.acw) << " acc_e = acc + P;\n";
  b.requant("corr_w", "acc_e", d.acw, sp.deviation_coef.frac + d.dtf, w.corr, sp.deviation_rounding,
            fixed::overflow::wrap);
}

// Sequencer: one word per clock while busy.
void emit_sequencer(body& b, const std::vector<word>& prog, int pcw) {
  const int np = static_cast<int>(prog.size());
  b.out << "  always @(posedge clk) begin\n"
        << "    if (rst) begin\n      busy <= 1'b0; pc <= " << ulit(pcw, 0)
        << "; out_valid <= 1'b0; cal_valid <= 1'b0; lvl_valid <= 1'b0; mh_valid <= 1'b0;\n"
        << "    end else begin\n      if (out_ready) out_valid <= 1'b0;\n"
        << "      cal_valid <= 1'b0; lvl_valid <= 1'b0; mh_valid <= 1'b0;\n"
        << "      if (!busy) begin\n        if (in_valid) begin\n          busy <= 1'b1; pc <= "
        << ulit(pcw, 0) << ";\n          in_mx <= mag_x; in_my <= mag_y; in_mz <= mag_z;"
        << " in_p <= pitch; in_r <= roll;\n        end\n"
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
  b.out << "          default: ;\n        endcase\n"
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
  emit_tilt(b, sp, w, d);
  emit_heading(b, w, d);
  if (sp.deviation) emit_deviation(b, sp, w, d);
  emit_sequencer(b, prog, pcw);
  return b.out.str();
}

}  // namespace magfx::hdl::detail
