// serial_model's structure: the register list (for VCD and activity), the probe's capture, and
// the resource count derived from the microcode program (every unit sized for its widest use).
#include <algorithm>
#include <bit>
#include <set>
#include <utility>

#include "coefficients.hpp"
#include "magfx/rtl_model/serial.hpp"

namespace magfx::rtl_model {

using namespace magfx::fixed;

namespace {
std::uint64_t flags_of(const cordic_atan2_state& s) noexcept {
  return static_cast<std::uint64_t>(s.swapped) | static_cast<std::uint64_t>(s.x_negative) << 1 |
         static_cast<std::uint64_t>(s.y_negative) << 2 |
         static_cast<std::uint64_t>(s.on_axis) << 3 | static_cast<std::uint64_t>(s.diagonal) << 4;
}
int rot_z_bits(const cordic_rotate& u) {
  return u.config().angle_bits + u.config().angle_guard_bits - 1;
}

// Widths of the shared units over every microcode word that uses them.
struct unit_widths {
  int cordic_xy = 0, cordic_z = 0, vec_in = 0, vec_angle = 0, rot_angle = 0, rot_round = 0;
  int mul_a = 0, mul_b = 0, acc = 0, round_out = 0;
  bool vectoring = false, rotation = false;
  std::set<std::pair<int, int>> tables;  // (iterations, entry bits)
  std::set<std::pair<int, int>> gains;   // distinct gain constants (iterations, use)
  std::set<std::int64_t> start_vectors;
};
void widen(int& w, int v) {
  w = std::max(w, v);
}
const cordic_atan2& vec_unit(const heading_pipeline& pl, int u) {
  return u == 0 ? *pl.attitude_pitch_unit() : u == 1 ? *pl.attitude_roll_unit() : pl.heading_unit();
}
const cordic_rotate& rot_unit(const heading_pipeline& pl, int u) {
  return u == 0   ? pl.tilt_sincos_unit()
         : u == 1 ? *pl.tilt_pitch_unit()
         : u == 2 ? *pl.tilt_roll_unit()
                  : *pl.deviation_unit();
}

// A vectoring word: the shared CORDIC registers, its input fold and angle, tables and gain.
void measure_vectoring(unit_widths& u, const heading_pipeline& pl, const serial_step& w) {
  const auto& c = vec_unit(pl, w.unit).config();
  u.vectoring = true;
  widen(u.cordic_xy, c.datapath_bits());
  widen(u.cordic_z, c.accumulator_bits());
  widen(u.vec_in, c.input_bits + (w.unit == 0 ? 1 : 0));
  widen(u.vec_angle, c.angle_bits);
  if (w.op == serial_op::vec_iter) u.tables.insert({c.iterations, c.accumulator_bits()});
  if (w.op == serial_op::vec_finish && c.compensate_gain) {
    widen(u.mul_a, c.datapath_bits());
    widen(u.mul_b, inverse_gain_signed_bits);
    u.gains.insert({c.iterations, 0});
  }
}

// A rotation word: the shared CORDIC registers, angle, rounding, tables, start vector and gain.
void measure_rotation(unit_widths& u, const heading_pipeline& pl, const serial_step& w) {
  const int unit = (w.op == serial_op::sincos_start || w.op == serial_op::sincos_finish)
                       ? (w.unit < 2 ? 0 : 3)
                       : w.unit;
  const cordic_rotate& r = rot_unit(pl, unit);
  u.rotation = true;
  widen(u.cordic_xy, r.config().datapath_bits());
  widen(u.cordic_z, rot_z_bits(r));
  widen(u.rot_angle, r.config().angle_bits);
  widen(u.rot_round, r.config().result_bits());
  if (w.op == serial_op::rot_iter) u.tables.insert({r.config().iterations, rot_z_bits(r) + 1});
  if (w.op == serial_op::sincos_start) u.start_vectors.insert(r.start_sincos(0).x);
  if (w.op == serial_op::rot_finish_x) {
    widen(u.mul_a, r.config().datapath_bits());
    widen(u.mul_b, inverse_gain_signed_bits);
    u.gains.insert({r.config().iterations, 1});
  }
}

// One pass over the program: the width every shared unit needs for its widest use.
unit_widths measure(const heading_pipeline& pl, const std::vector<serial_step>& program) {
  const pipeline_spec& s = pl.spec();
  unit_widths u;
  const mac_config& m = pl.calibration_mac();
  widen(u.acc, m.acc.acc_width > 0 ? m.acc.acc_width : m.full_acc_width(3 * s.sensors));
  for (const serial_step& w : program) {
    switch (w.op) {
      case serial_op::vec_pre:
      case serial_op::vec_iter:
      case serial_op::vec_finish:
        measure_vectoring(u, pl, w);
        break;
      case serial_op::sincos_start:
      case serial_op::rot_start:
      case serial_op::rot_iter:
      case serial_op::sincos_finish:
      case serial_op::rot_finish_x:
      case serial_op::rot_finish_y:
        measure_rotation(u, pl, w);
        break;
      case serial_op::mac: {
        widen(u.mul_a, pl.calibration_mac().a.width);
        widen(u.mul_b, pl.calibration_mac().b.width);
        break;
      }
      case serial_op::mac_round:
        widen(u.round_out, s.calibrated.width);
        break;
      case serial_op::tilt_products:
        widen(u.mul_a, s.trig.width);
        widen(u.mul_b, s.trig.width);
        widen(u.round_out, s.trig_product.width);
        break;
      case serial_op::tilt_level:
        widen(u.mul_a, s.calibrated.width);
        widen(u.mul_b, std::max(s.trig.width, s.trig_product.width));
        widen(u.acc, pl.elaborated().tilt_sum_bits);
        widen(u.round_out, s.level.width);
        break;
      case serial_op::tilt_level_rot:
        widen(u.round_out, s.level.width);
        break;
      case serial_op::dev_sum:
        widen(u.mul_a, s.deviation_coef.width);
        widen(u.mul_b, s.deviation_trig.width);
        widen(u.acc, pl.elaborated().deviation_sum_bits);
        widen(u.round_out, s.heading_bits);
        break;
      case serial_op::centre:
        break;
    }
  }
  return u;
}
}  // namespace

void serial_model::build_registers() {
  const pipeline_spec& s = pl_.spec();
  regs_.clear();
  srcs_.clear();
  auto reg = [&](const char* scope, std::string name, int width, const void* p, std::uint8_t type) {
    regs_.push_back({scope, std::move(name), width});
    srcs_.push_back({p, type});
  };
  const int pc_bits = std::max(1, static_cast<int>(std::bit_width(program_.size())));
  reg("control", "busy", 1, &r_.busy, 3);
  reg("control", "out_valid", 1, &r_.out_valid, 3);
  reg("control", "pc", pc_bits, &r_.pc, 4);
  for (int n = 0; n < s.sensors; ++n)
    for (std::size_t i = 0; i < 3; ++i)
      reg("input", "mag_" + std::to_string(3 * n + static_cast<int>(i)), s.mag_bits,
          &r_.in.mag[static_cast<std::size_t>(n)][i], 0);
  if (s.attitude == attitude_source::accelerometer)
    for (std::size_t i = 0; i < 3; ++i)
      reg("input", "accel_" + std::to_string(i), s.accel_bits, &r_.in.accel[i], 0);
  reg("attitude", "pitch", s.attitude_bits, &r_.st.pitch, 1);
  reg("attitude", "roll", s.attitude_bits, &r_.st.roll, 1);
  if (s.attitude == attitude_source::accelerometer)
    reg("attitude", "att_mag", pl_.elaborated().attitude_magnitude_bits, &r_.att_mag, 0);
  for (int n = 0; n < s.sensors; ++n)
    for (std::size_t i = 0; i < 3; ++i)
      reg("centre", "centred_" + std::to_string(3 * n + static_cast<int>(i)),
          pl_.centred_format().width, &r_.st.centred[static_cast<std::size_t>(n)][i], 0);
  const unit_widths uw = measure(pl_, program_);
  reg("mac", "acc", std::min(uw.acc, 64), &r_.acc, 2);
  for (std::size_t j = 0; j < 3; ++j)
    reg("matrix", "calibrated_" + std::to_string(j), s.calibrated.width, &r_.st.calibrated[j], 0);
  reg("cordic", "x", uw.cordic_xy, &r_.cordic.x, 0);
  reg("cordic", "y", uw.cordic_xy, &r_.cordic.y, 0);
  reg("cordic", "z", uw.cordic_z, &r_.cordic.z, 0);
  if (uw.vectoring) reg("cordic", "flags", 5, &r_.cordic, 5);
  const int res_w =
      std::max(pl_.elaborated().roll_rotated_bits, s.deviation ? s.deviation_trig.width : 0);
  if (s.tilt == tilt_form::eq5_sincos) {
    reg("tilt", "cos_pitch", s.trig.width, &r_.st.cos_pitch, 0);
    reg("tilt", "sin_pitch", s.trig.width, &r_.st.sin_pitch, 0);
    reg("tilt", "cos_roll", s.trig.width, &r_.st.cos_roll, 0);
    reg("tilt", "sin_roll", s.trig.width, &r_.st.sin_roll, 0);
    reg("tilt", "sin_roll_sin_pitch", s.trig_product.width, &r_.st.sin_roll_sin_pitch, 0);
    reg("tilt", "sin_roll_cos_pitch", s.trig_product.width, &r_.st.sin_roll_cos_pitch, 0);
  }
  if (s.tilt == tilt_form::cordic_rotation || s.deviation) {
    reg("results", "a_x", res_w, &r_.res_a.x, 0);
    reg("results", "a_y", res_w, &r_.res_a.y, 0);
    reg("results", "b_x", res_w, &r_.res_b.x, 0);
    if (s.deviation) reg("results", "b_y", res_w, &r_.res_b.y, 0);
  }
  reg("tilt", "level_x", s.level.width, &r_.st.level_x, 0);
  reg("tilt", "level_y", s.level.width, &r_.st.level_y, 0);
  reg("heading", "magnetic_heading", s.heading_bits, &r_.st.magnetic_heading, 1);
  if (s.deviation)
    reg("heading", "correction", pl_.elaborated().correction_bits, &r_.st.correction, 0);
  reg("heading", "heading", s.heading_bits, &r_.st.heading, 1);
  values_.assign(regs_.size(), 0);
}

void serial_model::capture() {
  for (std::size_t r = 0; r < srcs_.size(); ++r) {
    const reg_src& src = srcs_[r];
    i128 v = 0;
    bool is_signed = true;
    switch (src.type) {
      case 0:
        v = *static_cast<const std::int64_t*>(src.ptr);
        break;
      case 1:
        v = static_cast<i128>(*static_cast<const std::uint64_t*>(src.ptr));
        is_signed = false;
        break;
      case 2:
        v = *static_cast<const i128*>(src.ptr);
        break;
      case 3:
        v = *static_cast<const bool*>(src.ptr) ? 1 : 0;
        is_signed = false;
        break;
      case 4:
        v = *static_cast<const std::uint32_t*>(src.ptr);
        is_signed = false;
        break;
      default:
        v = static_cast<i128>(flags_of(*static_cast<const cordic_atan2_state*>(src.ptr)));
        is_signed = false;
        break;
    }
    const int w = regs_[r].width;
    if (w < 64 && !fits_width(v, w, is_signed)) ++probe_->width_violations;
    values_[r] = static_cast<std::uint64_t>(static_cast<u128>(v)) & width_mask(w);
  }
  record(*probe_, cycle_, values_.data(), values_.size());
}

resource_report serial_model::resources() const {
  const pipeline_spec& s = pl_.spec();
  resource_report rep;
  using K = op_kind;
  const unit_widths u = measure(pl_, program_);
  rep.add(K::add_sub, pl_.centred_format().width, 0, 3L * s.sensors, "centre");
  rep.add(K::multiplier, u.mul_a, u.mul_b, 1, "shared multiplier (matrix, tilt, gain, deviation)");
  rep.add(K::add_sub, u.acc, 0, 1, "accumulator");
  rep.add(K::add_sub, u.round_out, 0, 1, "shared rounding incrementer");
  rep.add(K::add_sub, u.cordic_xy, 0, 2, "CORDIC stage x, y");
  rep.add(K::add_sub, u.cordic_z, 0, 1, "CORDIC stage z");
  if (u.vectoring) {
    rep.add(K::add_sub, u.vec_in, 0, 4, "vectoring pre-rotation (|x|, |y|, compare, input negate)");
    rep.add(K::add_sub, u.vec_angle, 0, 5, "vectoring finish (round, unfold, negate)");
  }
  if (u.rotation) {
    rep.add(K::add_sub, u.rot_angle, 0, 2, "rotation pre-rotation (angle - k/4 turn, -pitch)");
    rep.add(K::add_sub, u.rot_round, 0, 2, "rotation output rounding");
  }
  if (s.deviation) rep.add(K::add_sub, s.heading_bits, 0, 1, "heading add");
  for (const auto& [n, bits] : u.tables) rep.rom_bits += static_cast<long>(n) * bits;
  // Microcode ROM: one word per clock, op (4 bits), unit (2), argument (bits of the largest).
  int arg_bits = 1;
  for (const serial_step& w : program_)
    arg_bits = std::max(arg_bits, static_cast<int>(std::bit_width(static_cast<unsigned>(w.arg))));
  rep.rom_bits += static_cast<long>(program_.size()) * (4 + 2 + arg_bits);
  rep.constant_bits = static_cast<long>(u.gains.size()) * inverse_gain_bits +
                      static_cast<long>(u.start_vectors.size()) * u.cordic_xy;
  for (const auto& r : regs_) rep.register_bits += r.width;
  rep.coefficient_bits = detail::coefficient_bits(s);
  return rep;
}

}  // namespace magfx::rtl_model
