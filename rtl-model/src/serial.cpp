// serial_model: the microcode program built from the spec, one word executed per clock (each a
// call into fixed/'s stage functions, MAC steps and CORDIC micro-steps), registers and cost.
#include "magfx/rtl_model/serial.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <utility>

#include "coefficients.hpp"

namespace magfx::rtl_model {

using namespace magfx::fixed;

namespace {
constexpr cordic_rotate_state rot_of(const cordic_atan2_state& c) noexcept {
  return {c.x, c.y, c.z};
}
void set_rot(cordic_atan2_state& c, const cordic_rotate_state& r) noexcept {
  c.x = r.x;
  c.y = r.y;
  c.z = r.z;
}
const char* op_name(serial_op op) noexcept {
  switch (op) {
    case serial_op::centre:
      return "centre";
    case serial_op::mac:
      return "mac";
    case serial_op::mac_round:
      return "mac_round";
    case serial_op::vec_pre:
      return "vec_pre";
    case serial_op::vec_iter:
      return "vec_iter";
    case serial_op::vec_finish:
      return "vec_finish";
    case serial_op::sincos_start:
      return "sincos_start";
    case serial_op::rot_start:
      return "rot_start";
    case serial_op::rot_iter:
      return "rot_iter";
    case serial_op::sincos_finish:
      return "sincos_finish";
    case serial_op::rot_finish_x:
      return "rot_finish_x";
    case serial_op::rot_finish_y:
      return "rot_finish_y";
    case serial_op::tilt_products:
      return "tilt_products";
    case serial_op::tilt_level:
      return "tilt_level";
    case serial_op::tilt_level_rot:
      return "tilt_level_rot";
    case serial_op::dev_sum:
      return "dev_sum";
  }
  return "?";
}
}  // namespace

serial_model::serial_model(const pipeline_spec& spec, const pipeline_constants& constants)
    : pl_(spec, constants) {
  coef_ = detail::matrix_operands(spec, constants);
  build_program();
  build_registers();
  reset();
}

const char* serial_model::unit_name(serial_op op, int unit) noexcept {
  switch (op) {
    case serial_op::vec_pre:
    case serial_op::vec_iter:
    case serial_op::vec_finish:
      return unit == 0 ? "pitch" : unit == 1 ? "roll" : "heading";
    case serial_op::sincos_start:
    case serial_op::sincos_finish:
      return unit == 0   ? "tilt_pitch"
             : unit == 1 ? "tilt_roll"
             : unit == 2 ? "deviation_ck"
                         : "deviation_2ck";
    case serial_op::rot_iter:
      return unit == 0   ? "tilt_sincos"
             : unit == 1 ? "tilt_rot1"
             : unit == 2 ? "tilt_rot2"
                         : "deviation";
    case serial_op::rot_start:
    case serial_op::rot_finish_x:
    case serial_op::rot_finish_y:
      return unit == 1 ? "tilt_rot1" : "tilt_rot2";
    default:
      return "-";
  }
}

const cordic_atan2& serial_model::vec_unit(int u) const noexcept {
  return u == 0   ? *pl_.attitude_pitch_unit()
         : u == 1 ? *pl_.attitude_roll_unit()
                  : pl_.heading_unit();
}
const cordic_rotate& serial_model::rot_unit(int u) const noexcept {
  return u == 0   ? pl_.tilt_sincos_unit()
         : u == 1 ? *pl_.tilt_pitch_unit()
         : u == 2 ? *pl_.tilt_roll_unit()
                  : *pl_.deviation_unit();
}

void serial_model::build_program() {
  const pipeline_spec& s = pl_.spec();
  auto add = [&](serial_op op, int unit, int arg) {
    program_.push_back({op, static_cast<std::uint8_t>(unit), static_cast<std::int16_t>(arg)});
  };
  auto repeat = [&](serial_op op, int unit, int n) {
    for (int i = 0; i < n; ++i) add(op, unit, i);
  };
  add(serial_op::centre, 0, 0);
  const int n3 = 3 * s.sensors;
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < n3; ++k) add(serial_op::mac, 0, j * 8 + k);
    add(serial_op::mac_round, 0, j);
  }
  if (s.attitude == attitude_source::accelerometer) {
    for (int u = 0; u < 2; ++u) {
      add(serial_op::vec_pre, u, 0);
      repeat(serial_op::vec_iter, u, s.attitude_cordic.iterations);
      add(serial_op::vec_finish, u, 0);
    }
  }
  const int nt = s.tilt_cordic.iterations;
  if (s.tilt == tilt_form::eq5_sincos) {
    for (int u = 0; u < 2; ++u) {
      add(serial_op::sincos_start, u, 0);
      repeat(serial_op::rot_iter, 0, nt);
      add(serial_op::sincos_finish, u, 0);
    }
    repeat(serial_op::tilt_products, 0, 2);
    repeat(serial_op::tilt_level, 0, 5);
  } else {
    add(serial_op::rot_start, 1, 0);
    repeat(serial_op::rot_iter, 1, nt);
    add(serial_op::rot_finish_x, 1, 0);
    add(serial_op::rot_finish_y, 1, 0);
    add(serial_op::rot_start, 2, 0);
    repeat(serial_op::rot_iter, 2, nt);
    add(serial_op::rot_finish_x, 2, 0);  // only x of the second rotation is used
    add(serial_op::tilt_level_rot, 0, 0);
  }
  add(serial_op::vec_pre, 2, 0);
  repeat(serial_op::vec_iter, 2, s.heading_cordic.iterations);
  add(serial_op::vec_finish, 2, 0);
  if (s.deviation) {
    for (int u = 2; u < 4; ++u) {
      add(serial_op::sincos_start, u, 0);
      repeat(serial_op::rot_iter, 3, s.deviation_cordic.iterations);
      add(serial_op::sincos_finish, u, 0);
    }
    repeat(serial_op::dev_sum, 0, 4);
  }
}

void serial_model::reset() noexcept {
  r_.busy = false;
  r_.out_valid = false;
  r_.pc = 0;
  out_ = {false, &r_.st};
}

bool serial_model::step(const input_port& in) {
  const bool accept = in.valid && !r_.busy;
  if (accept) pl_.check_input(in.data);
  ++cycle_;
  if (in.out_ready) r_.out_valid = false;  // taken (or nothing held)
  if (accept) {
    r_.in = in.data;
    r_.status_flags = 0;  // the flags start clear with each sample; steps OR into them
    if (pl_.spec().attitude == attitude_source::angles)
      pl_.attitude(r_.in, r_.st);  // register load
    r_.busy = true;
    r_.pc = 0;
  } else if (r_.busy && !(r_.pc + 1 == program_.size() && r_.out_valid)) {
    // (the last word waits while the previous result is held)
    // The steps OR into st.status: they see the flags of this sample, and st.status keeps the
    // held result's word until the last word loads the new one.
    const std::uint8_t held = r_.st.status;
    r_.st.status = r_.status_flags;
    exec(program_[r_.pc]);
    r_.status_flags = r_.st.status;
    if (r_.pc + 1 != program_.size()) r_.st.status = held;
    if (++r_.pc == program_.size()) {
      r_.busy = false;
      r_.out_valid = true;
      r_.pc = 0;
    }
  }
  out_.valid = r_.out_valid;
  if (probe_ != nullptr) capture();
  return accept;
}

// The end of a vectoring run: pitch (and the accelerometer magnitude), roll, or the heading.
void serial_model::finish_vectoring(const serial_step& w) {
  const pipeline_spec& s = pl_.spec();
  auto& st = r_.st;
  const cordic_atan2_result r = vec_unit(w.unit).finish(r_.cordic);
  if (w.unit == 0) {
    pl_.attitude_pitch_result(st, r);
    r_.att_mag = r.magnitude;
  } else if (w.unit == 1) {
    st.roll = r.angle;
  } else {
    pl_.heading_result(st, r);
    if (!s.deviation) pl_.correct(st);  // heading = magnetic heading (wiring)
  }
}

// The start of a sin/cos run: pitch, roll, the magnetic heading or twice it.
void serial_model::start_sincos(const serial_step& w) {
  const pipeline_spec& s = pl_.spec();
  const auto& st = r_.st;
  const std::uint64_t a =
      w.unit == 0   ? st.pitch
      : w.unit == 1 ? st.roll
      : w.unit == 2
          ? st.magnetic_heading
          : wrap_angle(static_cast<std::int64_t>(st.magnetic_heading << 1), s.heading_bits);
  set_rot(r_.cordic, rot_unit(w.unit < 2 ? 0 : 3).start_sincos(a));
}

// The end of a sin/cos run: the tilt trig registers, or the deviation sin/cos results.
void serial_model::finish_sincos(const serial_step& w) {
  auto& st = r_.st;
  const cordic_vec2 v = rot_unit(w.unit < 2 ? 0 : 3).finish_sincos(rot_of(r_.cordic));
  if (w.unit == 0) {
    st.cos_pitch = v.x;
    st.sin_pitch = v.y;
  } else if (w.unit == 1) {
    st.cos_roll = v.x;
    st.sin_roll = v.y;
  } else if (w.unit == 2)
    r_.res_a = v;
  else
    r_.res_b = v;
}

void serial_model::exec(const serial_step& w) {
  const pipeline_spec& s = pl_.spec();
  auto& st = r_.st;
  switch (w.op) {
    case serial_op::centre:
      st.status = 0;  // the status register starts clear with each sample; later steps OR into it
      pl_.centre(r_.in, st);
      return;
    case serial_op::mac: {
      const auto j = static_cast<std::size_t>(w.arg / 8), k = static_cast<std::size_t>(w.arg % 8);
      const mac_config& m = pl_.calibration_mac();
      bool clipped = false;
      r_.acc = mac_accumulate(k == 0 ? i128{0} : r_.acc,
                              mac_product(coef_[j][k], st.centred[k / 3][k % 3], m, &clipped), m,
                              &clipped);
      st.status |= status_if(clipped, status_bit::calibrated_clipped);
      return;
    }
    case serial_op::mac_round: {
      bool clipped = false;
      st.calibrated[static_cast<std::size_t>(w.arg)] =
          mac_result(r_.acc, pl_.calibration_mac(), nullptr, &clipped);
      st.status |= status_if(clipped, status_bit::calibrated_clipped);
      return;
    }
    case serial_op::vec_pre:
      if (w.unit == 0)
        r_.cordic = vec_unit(0).pre_rotate(r_.in.accel[0], -r_.in.accel[2]);
      else if (w.unit == 1)
        r_.cordic = vec_unit(1).pre_rotate(-r_.in.accel[1], r_.att_mag);
      else
        r_.cordic = vec_unit(2).pre_rotate(st.level_y, st.level_x);
      return;
    case serial_op::vec_iter:
      r_.cordic = vec_unit(w.unit).iterate(r_.cordic, w.arg);
      return;
    case serial_op::vec_finish:
      finish_vectoring(w);
      return;
    case serial_op::sincos_start:
      start_sincos(w);
      return;
    case serial_op::rot_start:
      if (w.unit == 1)
        set_rot(r_.cordic, rot_unit(1).start_rotate(st.calibrated[0], st.calibrated[2],
                                                    negate_angle(st.pitch, s.attitude_bits)));
      else
        set_rot(r_.cordic, rot_unit(2).start_rotate(st.calibrated[1], r_.res_a.y, st.roll));
      return;
    case serial_op::rot_iter:
      set_rot(r_.cordic, rot_unit(w.unit).iterate(rot_of(r_.cordic), w.arg));
      return;
    case serial_op::sincos_finish:
      finish_sincos(w);
      return;
    case serial_op::rot_finish_x:
      (w.unit == 1 ? r_.res_a : r_.res_b).x = rot_unit(w.unit).finish_rotate(rot_of(r_.cordic)).x;
      return;
    case serial_op::rot_finish_y:
      (w.unit == 1 ? r_.res_a : r_.res_b).y = rot_unit(w.unit).finish_rotate(rot_of(r_.cordic)).y;
      return;
    case serial_op::tilt_products:
      if (w.arg == 1) pl_.tilt_products(st);
      return;
    case serial_op::tilt_level:
      if (w.arg == 4) pl_.tilt_level(st);
      return;
    case serial_op::tilt_level_rot:
      pl_.tilt_level_rotated(st, r_.res_a, r_.res_b);
      return;
    case serial_op::dev_sum:
      if (w.arg == 3) pl_.correct_sum(st, r_.res_a, r_.res_b);
      return;
  }
}

std::string serial_model::program_listing() const {
  std::string out;
  char buf[96];
  for (std::size_t a = 0; a < program_.size(); ++a) {
    const serial_step& w = program_[a];
    std::snprintf(buf, sizeof buf, "%4zu  %-15s %-14s %d\n", a, op_name(w.op),
                  unit_name(w.op, w.unit), w.arg);
    out += buf;
  }
  return out;
}

}  // namespace magfx::rtl_model
