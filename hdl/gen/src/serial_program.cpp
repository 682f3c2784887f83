// The serial architecture's microcode program (serial_program.hpp).
#include "serial_program.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "magfx/fixed/cordic_table.hpp"

namespace magfx::hdl::detail {

serial_dims derive_dims(const fixed::pipeline_spec& sp, const widths& w) {
  serial_dims d;
  d.eq5 = sp.tilt == fixed::tilt_form::eq5_sincos;
  d.dev = sp.deviation;
  d.cw = sp.calibrated.width, d.lw = sp.level.width, d.kw = sp.deviation_coef.width;
  d.bt = sp.trig.width, d.pw = sp.trig_product.width, d.db = sp.deviation_trig.width;
  d.tf = sp.trig.frac, d.pf = sp.trig_product.frac, d.cf = sp.calibrated.frac;
  d.f = std::max(d.tf, d.pf), d.lf = sp.level.frac, d.dtf = sp.deviation_trig.frac;
  const auto& hc = w.heading;
  // Shared CORDIC register widths: the widest unit (narrower units' values fit unchanged).
  d.dwm = hc.datapath_bits(), d.zwm = hc.angle_register_bits();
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
    d.zwm = std::max(d.zwm, c->angle_register_bits());
  }
  if (w.accel)
    for (const auto* c : {&w.pitch_att, &w.roll_att}) {
      d.dwm = std::max(d.dwm, c->datapath_bits());
      d.zwm = std::max(d.zwm, c->angle_register_bits());
    }
  // Multiplier operand widths: the widest operand of each side over the program.
  d.aw = std::max({sp.matrix.width, d.bt, d.cw, d.kw}), d.bwd = std::max({w.centred, d.bt, d.db});
  if (d.eq5) d.bwd = std::max(d.bwd, d.pw);
  if (!d.eq5 || w.accel) {  // gain-compensation multiplies: a CORDIC register times 2^30 / K_n
    d.aw = std::max(d.aw, d.dwm);
    d.bwd = std::max(d.bwd, fixed::inverse_gain_operand_bits);
  }
  d.prw = d.aw + d.bwd;
  // The accumulator holds exact sums only, each as wide as its operands prove it needs: three
  // matrix x centred products (exact, rounded or in the narrow accumulator: 3 x sensors of
  // them), the eq. 5 sums (as the pipelined magfx_tilt), the deviation sum.
  d.cal_sum = mac_sum_bits(w);
  d.lx_sum = w.level_x_sum, d.ly_sum = w.level_y_sum, d.dev_sum = w.deviation_sum;
  d.acw = d.cal_sum;
  if (d.eq5) d.acw = std::max({d.acw, d.lx_sum, d.ly_sum});
  if (sp.deviation) d.acw = std::max(d.acw, d.dev_sum);
  // Products read: accumulated ones (they fit acw), the trig products (2 trig widths), the
  // gain multiplies (a CORDIC register times 2^30 / K_n: gain_product_bits), the exact matrix
  // products a rounding reads whole.
  int read = d.eq5 ? 2 * d.bt : fixed::gain_product_bits(d.dwm);
  if (w.accel) read = std::max(read, fixed::gain_product_bits(d.dwm));
  if (w.mac.acc.round_products || w.mac.acc.acc_width > 0)
    read = std::max(read, w.mac.a.width + w.mac.b.width);
  d.prr = std::min(d.prw, std::max(d.acw, read));
  return d;
}

namespace {

std::string s(int v) {
  return std::to_string(v);
}

// The microcode program, built word by word. The multiplier's product is registered (Pr): a
// word that issues operands has their product one word later, so products are issued ahead of
// the word that accumulates or rounds them, and the multiplier, the accumulator and each
// rounding sit in different clocks (place and route, docs/hdl.md).
struct program {
  std::vector<word> words;
  std::size_t size() const { return words.size(); }
  std::size_t add(word x) {
    words.push_back(std::move(x));
    return words.size() - 1;
  }
  std::size_t add(std::string action) { return add(word{std::move(action), "", ""}); }
  // Word `at` also issues the product a * b (operands of wa and wb bits), Pr in word at + 1.
  void issue(std::size_t at, std::string a, int wa, std::string b, int wb) {
    word& x = words.at(at);
    x.ma = std::move(a);
    x.mb = std::move(b);
    x.wa = wa;
    x.wb = wb;
  }
  // Word `at` also executes `statement`.
  void also(std::size_t at, const std::string& statement) {
    std::string& a = words.at(at).action;
    a += a.empty() ? statement : " " + statement;
  }
  // One word per CORDIC iteration of unit c (table entries of `bits` bits).
  void iterate(const fixed::cordic_rotate_config& c, bool vec, int bits) {
    const auto t = fixed::cordic_angle_table(c.iterations, bits);
    for (int i = 0; i < c.iterations; ++i) {
      word x{"", "", ""};  // the micro-rotation itself: the decoded `it` (emit_sequencer)
      x.shift = i;
      x.table = t[static_cast<std::size_t>(i)];
      x.vectoring = vec;
      add(x);
    }
  }
};

// Centre the three axes (of each sensor), then the matrix product: product t of the 9 x
// sensors is issued at word 1 + t and accumulated at word 2 + t (rounded to the product format
// and fitted to the narrow accumulator when the spec says so, sensor-major as fixed/ adds
// them); row j is rounded at the word after its last product (while the next row accumulates),
// cal_valid at the last of the rtl-model's 1 + 3 x (3 x sensors + 1) words.
void add_calibration(program& p, const fixed::pipeline_spec& sp, const widths& w) {
  std::string centre;
  for (int n = 0; n < w.sensors; ++n)
    for (int i = 0; i < 3; ++i) {
      const std::string a(1, "xyz"[i]), sn = n == 0 ? "" : "2";
      centre += "d" + s(3 * n + i) + " <= (m" + sn + a + "e <<< " + s(sp.offset.frac) + ") - o" +
                sn + a + "e;";
    }
  const int n3 = 3 * w.sensors, words = 3 * (n3 + 1);
  const std::size_t b0 = p.add(centre);
  for (int i = 0; i < words; ++i) p.add("");
  const bool plain = !w.mac.acc.round_products && w.mac.acc.acc_width == 0;
  // Status bit 0 terms per word: each MAC word's clipped flag (matrix.accumulation) and each
  // row's calibrated rounding; a row is rounded in the word where the next row starts.
  std::map<std::size_t, std::string> flags;
  auto flag = [&](std::size_t at, const std::string& term) {
    std::string& f = flags[at];
    f += (f.empty() ? "" : " | ") + term;
  };
  for (int t = 0; t < 3 * n3; ++t) {
    const auto at = b0 + static_cast<std::size_t>(t);
    const int j = t / n3, k = t % n3;  // row j, operand k: sensor k / 3, column k % 3
    p.issue(at + 1, numbered("mr", 9 * (k / 3) + 3 * j + k % 3), sp.matrix.width, numbered("d", k),
            w.centred);
    if (plain) {
      p.also(at + 2, k == 0 ? "acc <= Pe;" : "acc <= acc + Pe;");
    } else {
      p.also(at + 2, k == 0 ? "acc <= mac0_w;" : "acc <= mac1_w;");
      flag(at + 2, k == 0 ? "mac0_c" : "mac1_c");
    }
  }
  const char* regs[] = {"c0", "c1c", "c2c"};  // c1, c2: the deviation cosines
  for (std::size_t j = 0; j < 3; ++j) {
    p.also(b0 + 2 + static_cast<std::size_t>(n3) * (j + 1), std::string(regs[j]) + " <= cal_w;");
    flag(b0 + 2 + static_cast<std::size_t>(n3) * (j + 1), "cal_c");
  }
  for (const auto& [at, terms] : flags)  // the first word sets st_cal, the others OR into it
    p.also(at, "st_cal <= " + (at == flags.begin()->first ? terms : "st_cal | " + terms) + ";");
  p.also(b0 + static_cast<std::size_t>(words), "cal_valid <= 1'b1;");
}

// One vectoring run on the shared CORDIC unit: the fold word (X, Y from the fold `unit`_x,
// `unit`_y, the rest by `load`), one word per iteration, the finish word; returns the index of
// the finish word.
std::size_t add_vectoring(program& p, const fixed::cordic_atan2_config& c, const std::string& unit,
                          const std::string& load, const std::string& finish) {
  word fold{load, "", ""};
  fold.start = {unit + "_x", unit + "_y"};
  p.add(fold);
  fixed::cordic_rotate_config it;  // only iterations and table width matter for iterate()
  it.iterations = c.iterations;
  p.iterate(it, true, c.angle_bits + c.angle_guard_bits);
  return p.add(finish);
}

// Accelerometer attitude: pitch (its finish word issues x times 2^30 / K_n, so the magnitude
// leaves the gain rounding in the next word), then roll, folded from -a_y and that magnitude.
void add_attitude(program& p, const widths& w, const serial_dims& d) {
  const std::string z0 = "Z <= " + slit(d.zwm, 0) + "; ";
  const std::size_t f = add_vectoring(p, w.pitch_att, "ap", z0 + "F <= ap_f;", "in_p <= apa_w;");
  p.issue(f, "X", d.dwm, "IGA", fixed::inverse_gain_operand_bits);
  // The roll fold word reads the pitch magnitude (apm_w): the accelerometer window test too.
  add_vectoring(p, w.roll_att, "ar", z0 + "F <= ar_f; st_acc <= acc_out_w;",
                "in_r <= ara_w; att_valid <= 1'b1;");
}

// One rotation on the shared CORDIC unit: the word loading its start vector (the pre-rotation
// wires `unit`_x, _y, _z of rot_pre, angle `asel`), then one word per iteration; returns the
// index of the start word.
std::size_t add_rotation(program& p, const fixed::cordic_rotate_config& c, const std::string& unit,
                         int asel) {
  word st{"Z <= " + unit + "_z;", "", ""};
  st.start = {unit + "_x", unit + "_y"};
  st.asel = asel;
  const std::size_t at = p.add(st);
  p.iterate(c, false, c.angle_bits + c.angle_guard_bits);
  return at;
}

// cos and sin of both angles of a sin/cos unit: a rotation per angle, its result stored by
// stores[angle]; returns the start word of the second rotation.
std::size_t add_sincos_pair(program& p, const fixed::cordic_rotate_config& c,
                            const std::string& unit, const std::array<std::string, 2>& stores) {
  std::size_t second = 0;
  for (int u = 0; u < 2; ++u) {
    second = add_rotation(p, c, unit, u);
    p.add(stores[static_cast<std::size_t>(u)]);
  }
  return second;
}

// The schedule below overlaps products with CORDIC iterations: it needs a few of them.
void require_iterations(const fixed::cordic_rotate_config& c, int n, const char* unit) {
  if (c.iterations < n)
    throw std::invalid_argument(std::string("magfx hdl (serial): the ") + unit + " CORDIC has " +
                                std::to_string(c.iterations) + " iterations, at least " +
                                std::to_string(n) + " needed");
}

// eq. 5: level_x (pitch terms only) during the roll rotation, where the multiplier is idle; then
// the trig products and level_y in the rtl-model's 2 + 5 words.
void add_tilt_eq5(program& p, const widths& w, const serial_dims& d) {
  require_iterations(w.tilt_sincos, 2, "tilt");
  const std::size_t rs = add_sincos_pair(
      p, w.tilt_sincos, "ts", {"cp <= tcx_w; sp <= tcy_w;", "cr <= tcx_w; sr <= tcy_w;"});
  p.issue(rs, "c0", d.cw, "cp", d.bt);
  p.also(rs + 1, "acc <= Pe;");
  p.issue(rs + 1, "c2c", d.cw, "sp", d.bt);
  p.also(rs + 2, "acc <= acc + Pe;");
  p.also(rs + 3, "lx <= lx_w; st_lvl <= lx_c;");
  const std::string al = s(d.f - d.pf);
  const std::size_t t0 = p.add("");
  p.issue(t0, "sr", d.bt, "sp", d.bt);
  p.issue(p.add("srsp <= tp_w; st_trig <= tp_c;"), "sr", d.bt, "cp", d.bt);
  p.issue(p.add("srcp <= tp_w; st_trig <= st_trig | tp_c;"), "c1c", d.cw, "cr", d.bt);
  p.issue(p.add("acc <= Pe <<< " + s(d.f - d.tf) + ";"), "c0", d.cw, "srsp", d.pw);
  p.issue(p.add("acc <= acc + (Pe <<< " + al + ");"), "c2c", d.cw, "srcp", d.pw);
  p.add("acc <= acc - (Pe <<< " + al + ");");
  p.add("ly <= ly_w; lvl_valid <= 1'b1; st_lvl <= st_lvl | ly_c;");
}

// Two gain-compensated vector rotations; the roll rotation starts from the pitch rotation's y
// as it leaves the gain rounding (rf1_w), the levels are rounded from the finishes.
void add_tilt_rotations(program& p, const widths& w, const serial_dims& d) {
  add_rotation(p, w.pitch_rot, "r1", 0);
  // y first: the roll rotation starts from it, so it is rounded into a register (r1y) a word
  // before that start, and x in the start word (place and route, docs/hdl.md).
  p.issue(p.add(""), "Y", d.dwm, "IG1", fixed::inverse_gain_operand_bits);
  p.issue(p.add("r1y <= rf1_w[" + s(w.roll_rot.vector_bits - 1) + ":0];"), "X", d.dwm, "IG1",
          fixed::inverse_gain_operand_bits);
  p.also(add_rotation(p, w.roll_rot, "r2", 0), "r1x <= rf1_w;");
  p.issue(p.add(""), "X", d.dwm, "IG2", fixed::inverse_gain_operand_bits);
  p.add(
      "lx <= lxr_w; ly <= lyr_w; lvl_valid <= 1'b1;"
      " st_lvl <= lxr_c | lyr_c;");
}

// Heading vectoring, then the deviation correction (eq. 4) when the spec has one: the B and C
// products during the sin/cos of 2 CK, D and E after it, in the rtl-model's 4 words.
void add_heading_and_deviation(program& p, const fixed::pipeline_spec& sp, const widths& w,
                               const serial_dims& d) {
  const auto& hc = w.heading;
  word fold{"Z <= " + slit(d.zwm, 0) + "; F <= fpre;", "", ""};
  fold.start = {"hx", "hy"};
  p.add(fold);
  {
    fixed::cordic_rotate_config hcfg;  // only iterations and table width matter for iterate()
    hcfg.iterations = hc.iterations;
    p.iterate(hcfg, true, hc.angle_bits + hc.angle_guard_bits);
  }
  // The last word loads the result and its status word (status_w: the flags of this sample).
  p.add(std::string("ck <= ck_w; mh_valid <= 1'b1;") +
        (sp.deviation ? " st_weak <= weak_w;"
                      : " heading <= ck_w; corr <= " + slit(w.corr, 0) + "; status <= status_w;"));
  if (!sp.deviation) return;
  require_iterations(w.dev_sincos, 1, "deviation");
  const std::size_t ds =
      add_sincos_pair(p, w.dev_sincos, "dv",
                      {"c1 <= dcx_w; s1 <= dcy_w; st_corr <= dcx_c | dcy_c;",
                       "c2 <= dcx_w; s2 <= dcy_w; st_corr <= st_corr | dcx_c | dcy_c;"});
  const int qw = w.deviation_constant;
  p.issue(ds, "dev_b", d.kw, "s1", d.db);
  p.also(ds + 1, "acc <= " + sext("q0", qw, d.acw) + " + Pe;");
  p.issue(ds + 1, "dev_c", d.kw, "c1", d.db);
  p.also(ds + 2, "acc <= acc + Pe;");
  p.issue(p.add(""), "dev_d", d.kw, "s2", d.db);
  p.issue(p.add("acc <= acc + Pe;"), "dev_e", d.kw, "c2", d.db);
  p.add("acc <= acc + Pe;");
  p.add("corr <= corr_w; heading <= ck + corr_w[" + s(w.head - 1) + ":0]; status <= status_w;");
}

}  // namespace

std::vector<word> serial_program(const fixed::pipeline_spec& sp, const widths& w,
                                 const serial_dims& d) {
  program p;
  add_calibration(p, sp, w);
  if (w.accel) add_attitude(p, w, d);
  if (d.eq5)
    add_tilt_eq5(p, w, d);
  else
    add_tilt_rotations(p, w, d);
  add_heading_and_deviation(p, sp, w, d);
  return std::move(p.words);
}

}  // namespace magfx::hdl::detail
