// pipelined_model: the stage schedule and the operations of each stage, each a call into fixed/'s
// stage functions and CORDIC micro-steps (no arithmetic of its own).
#include "magfx/rtl_model/pipelined.hpp"

#include <algorithm>

#include "coefficients.hpp"
#include "magfx/fixed/cordic_lanes.hpp"
#include "pipelined_detail.hpp"

namespace magfx::rtl_model {

using pdetail::op_name;

pipelined_model::pipelined_model(const pipeline_spec& spec, const pipeline_constants& constants)
    : pl_(spec, constants), path_(active_simd_path()) {
  coef_ = detail::matrix_operands(spec, constants);
  // The start vector's x of each sin/cos unit: start_sincos(0) leaves it unrotated.
  sincos_x0_[0] = pl_.tilt_sincos_unit().start_sincos(0).x;
  if (pl_.deviation_unit() != nullptr) sincos_x0_[1] = pl_.deviation_unit()->start_sincos(0).x;
  build_schedule();
  build_plan();
  std::size_t cap = 1;
  while (cap < static_cast<std::size_t>(last_) + 1) cap <<= 1;
  slots_.assign(cap, token{});
  mask_ = cap - 1;
  lane_stride_ = cap + static_cast<std::size_t>(fixed::detail::cordic_staggered_pad);
  lanes_.assign(static_cast<std::size_t>(lane_reg::count_) * lane_stride_, 0);
  buffer_.assign(static_cast<std::size_t>(output_buffer_depth()), fixed::pipeline_stages{});
  build_registers();
  reset();
}

pipelined_model::~pipelined_model() = default;

void pipelined_model::reset() noexcept {
  for (auto& t : slots_) t.valid = false;
  std::fill_n(lanes(lane_reg::enable), lane_stride_, 0);
  buf_head_ = held_ = flight_ = 0;
  out_ = {false, &slots_[(head_ - static_cast<std::size_t>(last_)) & mask_].st};
}

void pipelined_model::build_schedule() {
  const pipeline_spec& s = pl_.spec();
  ops_.clear();
  auto add = [&](pk k, int stage, int unit = 0, int iter = 0) {
    ops_.push_back({k, unit, iter, stage});
  };
  add(pk::centre, 1);
  add(pk::mat_mul, 2);
  add(pk::mat_add, 3);
  const int cal = 3;
  int att = 0;
  if (s.attitude == attitude_source::accelerometer) {
    const int n = s.attitude_cordic.iterations;
    add(pk::att_pitch_pre, 1);
    for (int i = 0; i < n; ++i) add(pk::att_iter, 2 + i, 0, i);
    add(pk::att_pitch_finish, n + 2);
    add(pk::att_roll_pre, n + 3);
    for (int i = 0; i < n; ++i) add(pk::att_iter, n + 4 + i, 1, i);
    add(pk::att_roll_finish, 2 * n + 4);
    att = 2 * n + 4;
  }
  int lvl = 0;
  const int nt = s.tilt_cordic.iterations;
  if (s.tilt == tilt_form::eq5_sincos) {
    add(pk::sc_start, att + 1);
    for (int i = 0; i < nt; ++i) add(pk::rot_iter_ab, att + 2 + i, 0, i);
    add(pk::sc_finish, att + nt + 2);
    add(pk::tilt_products, att + nt + 3);
    lvl = std::max(att + nt + 3, cal) + 1;
    add(pk::tilt_level, lvl);
  } else {
    const int b = std::max(att, cal);
    add(pk::rot1_start, b + 1);
    for (int i = 0; i < nt; ++i) add(pk::rot_iter_a, b + 2 + i, 1, i);
    add(pk::rot1_finish, b + nt + 2);
    add(pk::rot2_start, b + nt + 3);
    for (int i = 0; i < nt; ++i) add(pk::rot_iter_a, b + nt + 4 + i, 2, i);
    add(pk::rot2_finish, b + 2 * nt + 4);
    lvl = b + 2 * nt + 5;
    add(pk::level_rot, lvl);
  }
  const int nh = s.heading_cordic.iterations;
  add(pk::hd_pre, lvl + 1);
  for (int i = 0; i < nh; ++i) add(pk::hd_iter, lvl + 2 + i, 2, i);
  const int h = lvl + nh + 2;
  add(pk::hd_finish, h);
  last_ = h;
  if (s.deviation) {
    const int nd = s.deviation_cordic.iterations;
    add(pk::dev_start, h + 1);
    for (int i = 0; i < nd; ++i) add(pk::rot_iter_ab, h + 2 + i, 3, i);
    add(pk::dev_finish, h + nd + 2);
    add(pk::dev_sum, h + nd + 3);
    last_ = h + nd + 3;
  }
  std::stable_sort(ops_.begin(), ops_.end(),
                   [](const op& a, const op& b) { return a.stage < b.stage; });
}

namespace {
bool is_micro_rotation(pk k) {
  return k == pk::att_iter || k == pk::rot_iter_ab || k == pk::rot_iter_a || k == pk::hd_iter;
}
}  // namespace

// A micro-rotation reads and writes only its unit's CORDIC registers, which no other operation of
// its stage touches, and every operation reads and writes only the sample of its own stage, so
// the run of one unit's micro-rotations can execute as one loop over the samples in those stages
// (each loop pass is a different sample), after the other operations, without changing any
// register.
void pipelined_model::build_plan() {
  std::vector<op> merged;
  plan_.clear();
  for (const op& o : ops_) {
    if (!is_micro_rotation(o.kind)) {
      plan_.push_back(o);
      continue;
    }
    auto run = std::find_if(merged.begin(), merged.end(), [&](const op& r) {
      return r.kind == o.kind && r.unit == o.unit && r.stage + r.count == o.stage &&
             r.iter + r.count == o.iter;
    });
    if (run != merged.end())
      ++run->count;
    else
      merged.push_back(o);
  }
  runs_.clear();
  for (const op& o : merged) {
    auto add = [&](lane_reg x, bool pair, bool vectoring, std::span<const std::int64_t> table) {
      iteration_run r{x, pair, vectoring, o.stage, o.count, {}, {}};
      const auto count = static_cast<std::size_t>(o.count);
      const auto iter = static_cast<std::size_t>(o.iter);
      const auto pad = static_cast<std::size_t>(fixed::detail::cordic_staggered_pad);
      r.table.assign(count + pad, 0);
      r.shift.assign(count + pad, 0);
      for (std::size_t k = 0; k < count; ++k) {
        r.table[k] = table[iter + k];
        r.shift[k] = static_cast<std::int64_t>(iter + k);
      }
      runs_.push_back(std::move(r));
    };
    switch (o.kind) {
      case pk::att_iter:
        add(lane_reg::att_x, false, true,
            (o.unit == 0 ? pl_.attitude_pitch_unit() : pl_.attitude_roll_unit())->angle_table());
        break;
      case pk::rot_iter_ab: {
        const cordic_rotate& u = o.unit == 0 ? pl_.tilt_sincos_unit() : *pl_.deviation_unit();
        add(lane_reg::ra_x, true, false, u.angle_table());
        break;
      }
      case pk::rot_iter_a:
        add(lane_reg::ra_x, false, false,
            (o.unit == 1 ? pl_.tilt_pitch_unit() : pl_.tilt_roll_unit())->angle_table());
        break;
      default:  // pk::hd_iter
        add(lane_reg::hd_x, false, true, pl_.heading_unit().angle_table());
        break;
    }
  }
}

bool pipelined_model::step(const input_port& in) {
  const bool accept = in.valid && in_ready();
  if (accept) pl_.check_input(in.data);
  ++cycle_;
  // Output buffer, before the ring moves: the result leaving the pipeline goes straight out when
  // the buffer is empty and out_ready is high, else it is held; the buffer's head is taken.
  const token& leaving = slots_[(head_ - static_cast<std::size_t>(last_)) & mask_];
  const std::size_t depth = buffer_.size();
  const bool pop = held_ > 0 && in.out_ready;
  if (leaving.valid && !(held_ == 0 && in.out_ready)) {
    buffer_[(buf_head_ + held_) % depth] = leaving.st;
    ++held_;
  }
  if (pop) {
    buf_head_ = (buf_head_ + 1) % depth;
    --held_;
  }
  flight_ = flight_ + (accept ? 1U : 0U) - (leaving.valid ? 1U : 0U);
  head_ = (head_ + 1) & mask_;
  token& t0 = slots_[head_];
  t0.valid = accept;
  lanes(lane_reg::enable)[mask_ - head_] = accept ? -1 : 0;
  if (accept) {
    t0.in = in.data;
    t0.st.status = 0;  // the status register starts clear with each sample; stages OR into it
    if (pl_.spec().attitude == attitude_source::angles)
      pl_.attitude(t0.in, t0.st);  // a register copy
  }
  for (const op& o : plan_) {
    const std::size_t slot = (head_ - static_cast<std::size_t>(o.stage)) & mask_;
    token& t = slots_[slot];
    if (t.valid) exec(o, t, mask_ - slot);
  }
  iterate_runs();
  const token& out = slots_[(head_ - static_cast<std::size_t>(last_)) & mask_];
  out_.valid = out.valid || held_ > 0;
  out_.stages = held_ > 0 ? &buffer_[buf_head_] : &out.st;
  if (probe_ != nullptr) capture();
  return accept;
}

// Every run of micro-rotations, on the vector instruction set chosen at construction.
void pipelined_model::iterate_runs() {
  auto all = [&]<simd_path P>() {
    for (const iteration_run& r : runs_) {
      // Stage r.stage + k is lane first + k: up to the last slot's lane, then on from lane 0.
      const std::size_t first = (static_cast<std::size_t>(r.stage) - head_ - 1) & mask_;
      const auto count = static_cast<std::size_t>(r.count);
      const std::size_t upper = std::min(count, slots_.size() - first);
      iterate_run<P>(r, first, 0, upper);
      if (upper < count) iterate_run<P>(r, 0, upper, count - upper);
    }
  };
  switch (path_) {
    case simd_path::avx512:
      return fixed::detail::run_simd_avx512<simd_path::avx512>(all);
    case simd_path::avx2:
      return fixed::detail::run_simd_avx2<simd_path::avx2>(all);
    case simd_path::sse2:
      break;
  }
  fixed::detail::run_simd_sse2<simd_path::sse2>(all);
}

// Lanes lane .. lane + n - 1 of run r, taking its table and shift entries from `from` on.
template <simd_path P>
void pipelined_model::iterate_run(const iteration_run& r, std::size_t lane, std::size_t from,
                                  std::size_t n) {
  namespace fd = fixed::detail;
  std::int64_t* a = lanes(r.x) + lane;
  const std::int64_t* enable = lanes(lane_reg::enable) + lane;
  const std::int64_t* table = r.table.data() + from;
  const std::int64_t* shift = r.shift.data() + from;
  const auto m = static_cast<int>(n);
  if (r.pair)  // a sin/cos pair: rotation, lanes a and b
    fd::cordic_iterate_staggered<false, P, 2>({a, lanes(lane_reg::rb_x) + lane}, lane_stride_,
                                              enable, table, shift, m);
  else if (r.vectoring)
    fd::cordic_iterate_staggered<true, P, 1>({a}, lane_stride_, enable, table, shift, m);
  else
    fd::cordic_iterate_staggered<false, P, 1>({a}, lane_stride_, enable, table, shift, m);
}

// Centre, matrix product and sum; the accelerometer attitude CORDICs.
void pipelined_model::exec_calibration_attitude(const op& o, token& t, std::size_t lane) {
  const pipeline_spec& s = pl_.spec();
  switch (o.kind) {
    case pk::centre:
      pl_.centre(t.in, t.st);
      return;
    case pk::mat_mul: {
      // In int64 where the elaborated spec's plan proves the sums exact (as fixed/ does).
      const mac_config& m = pl_.calibration_mac();
      const std::size_t n3 = 3 * static_cast<std::size_t>(s.sensors);
      bool clipped = false;
      fixed::detail::with_accumulator(pl_.elaborated().plan.calibrate, [&]<class Acc> {
        for (std::size_t j = 0; j < 3; ++j)
          for (std::size_t k = 0; k < n3; ++k)
            t.prod[j * n3 + k] =
                mac_product<Acc>(coef_[j][k], t.st.centred[k / 3][k % 3], m, &clipped);
      });
      t.st.status |= status_if(clipped, status_bit::calibrated_clipped);
      return;
    }
    case pk::mat_add: {
      const mac_config& m = pl_.calibration_mac();
      const std::size_t n3 = 3 * static_cast<std::size_t>(s.sensors);
      bool clipped = false;
      fixed::detail::with_accumulator(pl_.elaborated().plan.calibrate, [&]<class Acc> {
        for (std::size_t j = 0; j < 3; ++j) {
          Acc acc = 0;
          for (std::size_t k = 0; k < n3; ++k)
            acc = mac_accumulate<Acc>(acc, static_cast<Acc>(t.prod[j * n3 + k]), m, &clipped);
          t.st.calibrated[j] =
              fixed::detail::requantize_acc(acc, m.acc_frac(), m.out, nullptr, &clipped);
        }
      });
      t.st.status |= status_if(clipped, status_bit::calibrated_clipped);
      return;
    }
    case pk::att_pitch_pre:
      t.att = at(lane_reg::att_x, lane)
                  .store(pl_.attitude_pitch_unit()->pre_rotate(t.in.accel[0], -t.in.accel[2]));
      return;
    case pk::att_pitch_finish: {
      const cordic_atan2_result r =
          pl_.attitude_pitch_unit()->finish(at(lane_reg::att_x, lane).vectoring(t.att));
      pl_.attitude_pitch_result(t.st, r);
      t.att_mag = r.magnitude;
      return;
    }
    case pk::att_roll_pre:
      t.att = at(lane_reg::att_x, lane)
                  .store(pl_.attitude_roll_unit()->pre_rotate(-t.in.accel[1], t.att_mag));
      return;
    case pk::att_roll_finish:
      t.st.roll =
          pl_.attitude_roll_unit()->finish(at(lane_reg::att_x, lane).vectoring(t.att)).angle;
      return;
    default:
      return;
  }
}

// Tilt compensation: eq. 5 with CORDIC sin/cos, or the two vector rotations.
void pipelined_model::exec_tilt(const op& o, token& t, std::size_t lane) {
  const pipeline_spec& s = pl_.spec();
  switch (o.kind) {
    case pk::sc_start:
      // start_sincos(angle) is pre_rotate of the unit's constant start vector, taken once.
      at(lane_reg::ra_x, lane)
          .store(pl_.tilt_sincos_unit().pre_rotate(sincos_x0_[0], 0, t.st.pitch));
      at(lane_reg::rb_x, lane)
          .store(pl_.tilt_sincos_unit().pre_rotate(sincos_x0_[0], 0, t.st.roll));
      return;
    case pk::sc_finish: {
      const cordic_vec2 p =
          pl_.tilt_sincos_unit().finish_sincos(at(lane_reg::ra_x, lane).rotation());
      const cordic_vec2 r =
          pl_.tilt_sincos_unit().finish_sincos(at(lane_reg::rb_x, lane).rotation());
      t.st.cos_pitch = p.x;
      t.st.sin_pitch = p.y;
      t.st.cos_roll = r.x;
      t.st.sin_roll = r.y;
      return;
    }
    case pk::tilt_products:
      pl_.tilt_products(t.st);
      return;
    case pk::tilt_level:
      pl_.tilt_level(t.st);
      return;
    case pk::rot1_start:
      at(lane_reg::ra_x, lane)
          .store(pl_.tilt_pitch_unit()->start_rotate(t.st.calibrated[0], t.st.calibrated[2],
                                                     negate_angle(t.st.pitch, s.attitude_bits)));
      return;
    case pk::rot1_finish:
      t.r1 = pl_.tilt_pitch_unit()->finish_rotate(at(lane_reg::ra_x, lane).rotation());
      return;
    case pk::rot2_start:
      at(lane_reg::ra_x, lane)
          .store(pl_.tilt_roll_unit()->start_rotate(t.st.calibrated[1], t.r1.y, t.st.roll));
      return;
    case pk::rot2_finish:
      t.r2 = pl_.tilt_roll_unit()->finish_rotate(at(lane_reg::ra_x, lane).rotation());
      return;
    case pk::level_rot:
      pl_.tilt_level_rotated(t.st, t.r1, t.r2);
      return;
    default:
      return;
  }
}

// Heading vectoring, then the deviation sin/cos and correction sum.
void pipelined_model::exec_heading_deviation(const op& o, token& t, std::size_t lane) {
  const pipeline_spec& s = pl_.spec();
  switch (o.kind) {
    case pk::hd_pre:
      t.hd =
          at(lane_reg::hd_x, lane).store(pl_.heading_unit().pre_rotate(t.st.level_y, t.st.level_x));
      return;
    case pk::hd_finish:
      pl_.heading_result(t.st, pl_.heading_unit().finish(at(lane_reg::hd_x, lane).vectoring(t.hd)));
      if (!s.deviation) pl_.correct(t.st);  // heading = magnetic heading (wiring)
      return;
    case pk::dev_start:
      at(lane_reg::ra_x, lane)
          .store(pl_.deviation_unit()->pre_rotate(sincos_x0_[1], 0, t.st.magnetic_heading));
      at(lane_reg::rb_x, lane)
          .store(pl_.deviation_unit()->pre_rotate(
              sincos_x0_[1], 0,
              wrap_angle(static_cast<std::int64_t>(t.st.magnetic_heading << 1), s.heading_bits)));
      return;
    case pk::dev_finish:
      t.t1 = pl_.deviation_unit()->finish_sincos(at(lane_reg::ra_x, lane).rotation());
      t.t2 = pl_.deviation_unit()->finish_sincos(at(lane_reg::rb_x, lane).rotation());
      return;
    case pk::dev_sum:
      pl_.correct_sum(t.st, t.t1, t.t2);
      return;
    default:
      return;
  }
}

void pipelined_model::exec(const op& o, token& t, std::size_t lane) {
  // The op kinds are declared in datapath order (pipelined_detail.hpp).
  if (o.kind < pk::sc_start)
    exec_calibration_attitude(o, t, lane);
  else if (o.kind < pk::hd_pre)
    exec_tilt(o, t, lane);
  else
    exec_heading_deviation(o, t, lane);
}

}  // namespace magfx::rtl_model
