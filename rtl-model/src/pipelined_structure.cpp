// pipelined_model's structure: what each operation reads and writes, register liveness per stage
// and the probe's register capture, all derived from the stage schedule (the resource count is in
// pipelined_resources.cpp).
#include <algorithm>
#include <cstdio>
#include <map>

#include "pipelined_detail.hpp"

namespace magfx::rtl_model {

namespace pdetail {
const char* op_name(pk k) {
  switch (k) {
    case pk::centre:
      return "centre";
    case pk::mat_mul:
      return "matrix_mul";
    case pk::mat_add:
      return "matrix_add";
    case pk::att_pitch_pre:
      return "pitch_pre";
    case pk::att_iter:
      return "attitude_iter";
    case pk::att_pitch_finish:
      return "pitch_finish";
    case pk::att_roll_pre:
      return "roll_pre";
    case pk::att_roll_finish:
      return "roll_finish";
    case pk::sc_start:
      return "tilt_sincos_start";
    case pk::rot_iter_ab:
      return "sincos_iter";
    case pk::sc_finish:
      return "tilt_sincos_finish";
    case pk::tilt_products:
      return "tilt_products";
    case pk::tilt_level:
      return "tilt_level";
    case pk::rot1_start:
      return "tilt_rot1_start";
    case pk::rot_iter_a:
      return "tilt_rot_iter";
    case pk::rot1_finish:
      return "tilt_rot1_finish";
    case pk::rot2_start:
      return "tilt_rot2_start";
    case pk::rot2_finish:
      return "tilt_rot2_finish";
    case pk::level_rot:
      return "tilt_level";
    case pk::hd_pre:
      return "heading_pre";
    case pk::hd_iter:
      return "heading_iter";
    case pk::hd_finish:
      return "heading_finish";
    case pk::dev_start:
      return "deviation_sincos_start";
    case pk::dev_finish:
      return "deviation_sincos_finish";
    case pk::dev_sum:
      return "deviation_sum";
  }
  return "?";
}
}  // namespace pdetail

namespace {
int rot_z_bits(const cordic_rotate& u) {
  return u.config().angle_bits + u.config().angle_guard_bits - 1;
}
}  // namespace

namespace pdetail {

namespace {

// Collects what each operation reads and writes, element by element, with the written widths;
// one method per section of the datapath.
class io_builder {
 public:
  explicit io_builder(const heading_pipeline& pl) : pl_(pl), s_(pl.spec()) {}

  // Centre, matrix products, matrix sums.
  void calibration(const pipelined_model::op& o) {
    const int n3 = 3 * s_.sensors;
    const mac_config& m = pl_.calibration_mac();
    const int pw = m.acc.round_products ? m.acc.product.width : m.a.width + m.b.width;
    switch (o.kind) {
      case pk::centre:
        x_.r(grp::mag, n3);
        x_.w(grp::centred, pl_.centred_format().width, n3);
        break;
      case pk::mat_mul:
        x_.r(grp::centred, n3);
        x_.w(grp::product, pw, 3 * n3);
        break;
      case pk::mat_add:
        x_.r(grp::product, 3 * n3);
        x_.w(grp::calibrated, s_.calibrated.width, 3);
        break;
      default:
        break;
    }
  }

  // The accelerometer attitude CORDICs.
  void attitude(const pipelined_model::op& o) {
    switch (o.kind) {
      case pk::att_pitch_pre:
        x_.r1(grp::accel, 0);
        x_.r1(grp::accel, 2);
        vec_w(grp::att_x, grp::att_y, grp::att_z, grp::att_flags, atan2_unit(0));
        break;
      case pk::att_iter:
        vec_r(grp::att_x, grp::att_y, grp::att_z, grp::att_flags);
        vec_w(grp::att_x, grp::att_y, grp::att_z, grp::att_flags, atan2_unit(o.unit));
        break;
      case pk::att_pitch_finish:
        vec_r(grp::att_x, grp::att_y, grp::att_z, grp::att_flags);
        x_.w(grp::pitch, s_.attitude_bits);
        x_.w(grp::att_mag, pl_.elaborated().attitude_magnitude_bits);
        break;
      case pk::att_roll_pre:
        x_.r1(grp::accel, 1);
        x_.r(grp::att_mag);
        vec_w(grp::att_x, grp::att_y, grp::att_z, grp::att_flags, atan2_unit(1));
        break;
      case pk::att_roll_finish:
        vec_r(grp::att_x, grp::att_y, grp::att_z, grp::att_flags);
        x_.w(grp::roll, s_.attitude_bits);
        break;
      default:
        break;
    }
  }

  // Tilt compensation (eq. 5 or two rotations).
  void tilt(const pipelined_model::op& o) {
    switch (o.kind) {
      case pk::sc_start:
        x_.r(grp::pitch);
        x_.r(grp::roll);
        rot_w(false, rotate_unit(0));
        rot_w(true, rotate_unit(0));
        break;
      case pk::rot_iter_ab:
        rot_r(false);
        rot_r(true);
        rot_w(false, rotate_unit(o.unit));
        rot_w(true, rotate_unit(o.unit));
        break;
      case pk::sc_finish:
        rot_r(false);
        rot_r(true);
        for (grp g : {grp::cos_pitch, grp::sin_pitch, grp::cos_roll, grp::sin_roll})
          x_.w(g, s_.trig.width);
        break;
      case pk::tilt_products:
        x_.r(grp::cos_pitch);
        x_.r(grp::sin_pitch);
        x_.r(grp::sin_roll);
        x_.w(grp::srsp, s_.trig_product.width);
        x_.w(grp::srcp, s_.trig_product.width);
        break;
      case pk::tilt_level:
        x_.r(grp::calibrated, 3);
        x_.r(grp::cos_pitch);
        x_.r(grp::sin_pitch);
        x_.r(grp::cos_roll);
        x_.r(grp::srsp);
        x_.r(grp::srcp);
        x_.w(grp::level_x, s_.level.width);
        x_.w(grp::level_y, s_.level.width);
        break;
      case pk::rot1_start:
        x_.r1(grp::calibrated, 0);
        x_.r1(grp::calibrated, 2);
        x_.r(grp::pitch);
        rot_w(false, rotate_unit(1));
        break;
      case pk::rot_iter_a:
        rot_r(false);
        rot_w(false, rotate_unit(o.unit));
        break;
      case pk::rot1_finish:
        rot_r(false);
        x_.w(grp::r1_x, pl_.elaborated().pitch_rotated_bits);
        x_.w(grp::r1_y, pl_.elaborated().pitch_rotated_bits);
        break;
      case pk::rot2_start:
        x_.r1(grp::calibrated, 1);
        x_.r(grp::r1_y);
        x_.r(grp::roll);
        rot_w(false, rotate_unit(2));
        break;
      case pk::rot2_finish:
        rot_r(false);
        x_.w(grp::r2_x, pl_.elaborated().roll_rotated_bits);
        break;
      case pk::level_rot:
        x_.r(grp::r1_x);
        x_.r(grp::r2_x);
        x_.w(grp::level_x, s_.level.width);
        x_.w(grp::level_y, s_.level.width);
        break;
      default:
        break;
    }
  }

  // Heading vectoring, deviation sin/cos and sum.
  void heading_deviation(const pipelined_model::op& o) {
    switch (o.kind) {
      case pk::hd_pre:
        x_.r(grp::level_x);
        x_.r(grp::level_y);
        vec_w(grp::hd_x, grp::hd_y, grp::hd_z, grp::hd_flags, pl_.heading_unit());
        break;
      case pk::hd_iter:
        vec_r(grp::hd_x, grp::hd_y, grp::hd_z, grp::hd_flags);
        vec_w(grp::hd_x, grp::hd_y, grp::hd_z, grp::hd_flags, pl_.heading_unit());
        break;
      case pk::hd_finish:
        vec_r(grp::hd_x, grp::hd_y, grp::hd_z, grp::hd_flags);
        x_.w(grp::ck, s_.heading_bits);
        if (!s_.deviation) x_.w(grp::heading, s_.heading_bits);
        break;
      case pk::dev_start:
        x_.r(grp::ck);
        rot_w(false, rotate_unit(3));
        rot_w(true, rotate_unit(3));
        break;
      case pk::dev_finish:
        rot_r(false);
        rot_r(true);
        for (grp g : {grp::t1_x, grp::t1_y, grp::t2_x, grp::t2_y}) x_.w(g, s_.deviation_trig.width);
        break;
      case pk::dev_sum:
        x_.r(grp::ck);
        x_.r(grp::t1_x);
        x_.r(grp::t1_y);
        x_.r(grp::t2_x);
        x_.r(grp::t2_y);
        x_.w(grp::correction, pl_.elaborated().correction_bits);
        x_.w(grp::heading, s_.heading_bits);
        break;
      default:
        break;
    }
  }

  [[nodiscard]] const io& result() const noexcept { return x_; }

 private:
  const cordic_atan2& atan2_unit(int u) const {
    return u == 0   ? *pl_.attitude_pitch_unit()
           : u == 1 ? *pl_.attitude_roll_unit()
                    : pl_.heading_unit();
  }
  const cordic_rotate& rotate_unit(int u) const {
    return u == 0   ? pl_.tilt_sincos_unit()
           : u == 1 ? *pl_.tilt_pitch_unit()
           : u == 2 ? *pl_.tilt_roll_unit()
                    : *pl_.deviation_unit();
  }
  // Writes / reads of a vectoring CORDIC's registers (x, y, z, octant flags).
  void vec_w(grp gx, grp gy, grp gz, grp gf, const cordic_atan2& u) {
    x_.w(gx, u.config().datapath_bits());
    x_.w(gy, u.config().datapath_bits());
    x_.w(gz, u.config().accumulator_bits());
    x_.w(gf, 5);
  }
  void vec_r(grp gx, grp gy, grp gz, grp gf) {
    x_.r(gx);
    x_.r(gy);
    x_.r(gz);
    x_.r(gf);
  }
  // Writes / reads of rotation lane a or b (b).
  void rot_w(bool b, const cordic_rotate& u) {
    x_.w(b ? grp::rb_x : grp::ra_x, u.config().datapath_bits());
    x_.w(b ? grp::rb_y : grp::ra_y, u.config().datapath_bits());
    x_.w(b ? grp::rb_z : grp::ra_z, rot_z_bits(u));
  }
  void rot_r(bool b) {
    x_.r(b ? grp::rb_x : grp::ra_x);
    x_.r(b ? grp::rb_y : grp::ra_y);
    x_.r(b ? grp::rb_z : grp::ra_z);
  }

  const heading_pipeline& pl_;
  const pipeline_spec& s_;
  io x_;
};

}  // namespace

io op_io(const pipelined_model::op& o, const heading_pipeline& pl) {
  io_builder b(pl);
  // The op kinds are declared in datapath order (pipelined_detail.hpp).
  if (o.kind < pk::att_pitch_pre)
    b.calibration(o);
  else if (o.kind < pk::sc_start)
    b.attitude(o);
  else if (o.kind < pk::hd_pre)
    b.tilt(o);
  else
    b.heading_deviation(o);
  return b.result();
}

namespace {

// The CORDIC working registers and rotation results of a token (no element index).
i128 read_cordic_register(const pipelined_model::token& t, lane_view l, grp g) {
  switch (g) {
    case grp::att_x:
      return l.at(lane_reg::att_x, 0);
    case grp::att_y:
      return l.at(lane_reg::att_x, 1);
    case grp::att_z:
      return l.at(lane_reg::att_x, 2);
    case grp::att_flags:
      return static_cast<i128>(flags_of(t.att));
    case grp::att_mag:
      return t.att_mag;
    case grp::ra_x:
      return l.at(lane_reg::ra_x, 0);
    case grp::ra_y:
      return l.at(lane_reg::ra_x, 1);
    case grp::ra_z:
      return l.at(lane_reg::ra_x, 2);
    case grp::rb_x:
      return l.at(lane_reg::rb_x, 0);
    case grp::rb_y:
      return l.at(lane_reg::rb_x, 1);
    case grp::rb_z:
      return l.at(lane_reg::rb_x, 2);
    case grp::r1_x:
      return t.r1.x;
    case grp::r1_y:
      return t.r1.y;
    case grp::r2_x:
      return t.r2.x;
    case grp::hd_x:
      return l.at(lane_reg::hd_x, 0);
    case grp::hd_y:
      return l.at(lane_reg::hd_x, 1);
    case grp::hd_z:
      return l.at(lane_reg::hd_x, 2);
    case grp::hd_flags:
      return static_cast<i128>(flags_of(t.hd));
    case grp::t1_x:
      return t.t1.x;
    case grp::t1_y:
      return t.t1.y;
    case grp::t2_x:
      return t.t2.x;
    case grp::t2_y:
      return t.t2.y;
    default:
      break;
  }
  return 0;
}

}  // namespace

i128 read_signal(const pipelined_model::token& t, lane_view lanes, grp g, int i) {
  const auto u = static_cast<std::size_t>(i);
  switch (g) {
    case grp::mag:
      return t.in.mag[u / 3][u % 3];
    case grp::accel:
      return t.in.accel[u];
    case grp::pitch:
      return static_cast<i128>(t.st.pitch);
    case grp::roll:
      return static_cast<i128>(t.st.roll);
    case grp::centred:
      return t.st.centred[u / 3][u % 3];
    case grp::product:
      return t.prod[u];
    case grp::calibrated:
      return t.st.calibrated[u];
    case grp::cos_pitch:
      return t.st.cos_pitch;
    case grp::sin_pitch:
      return t.st.sin_pitch;
    case grp::cos_roll:
      return t.st.cos_roll;
    case grp::sin_roll:
      return t.st.sin_roll;
    case grp::srsp:
      return t.st.sin_roll_sin_pitch;
    case grp::srcp:
      return t.st.sin_roll_cos_pitch;
    case grp::level_x:
      return t.st.level_x;
    case grp::level_y:
      return t.st.level_y;
    case grp::ck:
      return static_cast<i128>(t.st.magnetic_heading);
    case grp::correction:
      return t.st.correction;
    case grp::heading:
      return static_cast<i128>(t.st.heading);
    default:
      return read_cordic_register(t, lanes, g);
  }
}

}  // namespace pdetail

using namespace pdetail;

void pipelined_model::build_registers() {
  const pipeline_spec& s = pl_.spec();
  // Per element: stages that write it (with width) and stages that read it.
  struct uses {
    std::map<int, int> writes;  // stage -> width
    std::vector<int> reads;
  };
  std::map<std::pair<grp, int>, uses> u;
  const int n3 = 3 * s.sensors;
  for (int i = 0; i < n3; ++i) u[{grp::mag, i}].writes[0] = s.mag_bits;
  if (s.attitude == attitude_source::angles) {
    u[{grp::pitch, 0}].writes[0] = s.attitude_bits;
    u[{grp::roll, 0}].writes[0] = s.attitude_bits;
  } else {
    for (int i = 0; i < 3; ++i) u[{grp::accel, i}].writes[0] = s.accel_bits;
  }
  for (const op& o : ops_) {
    const io x = op_io(o, pl_);
    for (const elem& e : x.reads) u[{e.g, e.index}].reads.push_back(o.stage);
    for (const elem& e : x.writes) u[{e.g, e.index}].writes[o.stage] = e.width;
  }
  // Outputs are read by the environment after the last stage.
  for (grp g : {grp::ck, grp::heading}) u[{g, 0}].reads.push_back(last_ + 1);
  if (s.deviation) u[{grp::correction, 0}].reads.push_back(last_ + 1);

  stages_.assign(static_cast<std::size_t>(last_) + 1, stage_info{});
  for (int k = 0; k <= last_; ++k) stages_[static_cast<std::size_t>(k)].index = k;
  stages_[0].ops.push_back("input_register");
  for (const op& o : ops_) {
    auto& st = stages_[static_cast<std::size_t>(o.stage)];
    std::string nm = op_name(o.kind);
    if (o.kind == pk::att_iter || o.kind == pk::rot_iter_ab || o.kind == pk::rot_iter_a ||
        o.kind == pk::hd_iter)
      nm += std::to_string(o.iter);
    if (o.kind == pk::rot_iter_ab && o.unit == 3)
      nm = std::string("deviation_iter").append(std::to_string(o.iter));
    if (o.kind == pk::att_iter)
      nm = std::string(o.unit == 0 ? "pitch_iter" : "roll_iter").append(std::to_string(o.iter));
    st.ops.push_back(nm);
  }
  for (auto& st : stages_) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "s%02d_", st.index);
    st.name = buf + st.ops.front();
    if (st.ops.size() > 1) st.name += "_etc";
  }
  regs_.clear();
  reg_refs_.clear();
  for (int k = 0; k <= last_; ++k) {
    auto& st = stages_[static_cast<std::size_t>(k)];
    regs_.push_back({st.name, "valid", 1});
    reg_refs_.push_back({k, grp::count_, 0});
    st.register_bits = 1;
    for (const auto& [key, us] : u) {
      // Live at k: written at some w <= k and read at some r > k with no write in (k, r).
      auto wit = us.writes.upper_bound(k);
      if (wit == us.writes.begin()) continue;
      const int width = std::prev(wit)->second;
      const int next_write = wit == us.writes.end() ? 1 << 30 : wit->first;
      const bool live = std::any_of(us.reads.begin(), us.reads.end(),
                                    [&](int r) { return r > k && r <= next_write; });
      if (!live) continue;
      std::string nm = grp_names[static_cast<std::size_t>(key.first)];
      const bool array = key.first == grp::mag || key.first == grp::accel ||
                         key.first == grp::centred || key.first == grp::product ||
                         key.first == grp::calibrated;
      if (array) nm.append("_").append(std::to_string(key.second));
      regs_.push_back({st.name, nm, width});
      reg_refs_.push_back({k, key.first, key.second});
      st.register_bits += width;
    }
  }
  values_.assign(regs_.size(), 0);
}

void pipelined_model::attach_probe(probe* p) {
  probe_ = p;
}

void pipelined_model::capture() {
  for (std::size_t r = 0; r < reg_refs_.size(); ++r) {
    const reg_ref& rr = reg_refs_[r];
    const std::size_t slot = (head_ - static_cast<std::size_t>(rr.stage)) & mask_;
    const token& t = slots_[slot];
    if (rr.g == grp::count_) {
      values_[r] = t.valid ? 1U : 0U;
      continue;
    }
    if (!t.valid) continue;  // clock enable off: the register holds its value
    const i128 v = read_signal(t, {lanes_.data() + (mask_ - slot), lane_stride_}, rr.g, rr.index);
    const int w = regs_[r].width;
    if (!fits_width(v, w, !is_unsigned(rr.g))) ++probe_->width_violations;
    values_[r] = static_cast<std::uint64_t>(static_cast<u128>(v)) & width_mask(w);
  }
  record(*probe_, cycle_, values_.data(), values_.size());
}

}  // namespace magfx::rtl_model
