// pipelined_model's resource count: the operators, registers and constants of the stage schedule,
// counted per kind of hardware (docs/rtl-model.md, Resources).
#include <algorithm>

#include "coefficients.hpp"
#include "pipelined_detail.hpp"

namespace magfx::rtl_model {

using namespace pdetail;

namespace {

// Adds up the operators and constants of the stage list, one method per kind of hardware.
class cost_counter {
 public:
  explicit cost_counter(const heading_pipeline& pl) : pl_(pl), s_(pl.spec()) {}

  void add(const pipelined_model::op& o) {
    const std::string where = op_name(o.kind);
    switch (o.kind) {
      case pk::centre:
      case pk::mat_mul:
      case pk::mat_add:
        calibration(o, where);
        break;
      case pk::att_pitch_pre:
      case pk::att_roll_pre:
      case pk::hd_pre:
      case pk::att_iter:
      case pk::hd_iter:
      case pk::att_pitch_finish:
      case pk::att_roll_finish:
      case pk::hd_finish:
        vectoring(o);
        break;
      case pk::sc_start:
      case pk::dev_start:
      case pk::rot1_start:
      case pk::rot2_start:
      case pk::rot_iter_ab:
      case pk::rot_iter_a:
      case pk::sc_finish:
      case pk::dev_finish:
      case pk::rot1_finish:
      case pk::rot2_finish:
        rotation(o);
        break;
      case pk::tilt_products:
      case pk::tilt_level:
      case pk::level_rot:
      case pk::dev_sum:
        products(o, where);
        break;
    }
  }
  resource_report& report() noexcept { return rep_; }

 private:
  using K = op_kind;
  static int rz(const cordic_rotate& u) {
    return u.config().angle_bits + u.config().angle_guard_bits;
  }

  // Centre, matrix products and their sums.
  void calibration(const pipelined_model::op& o, const std::string& where) {
    const mac_config& m = pl_.calibration_mac();
    const int n3 = 3 * s_.sensors;
    switch (o.kind) {
      case pk::centre:
        rep_.add(K::add_sub, pl_.centred_format().width, 0, n3, where);
        break;
      case pk::mat_mul:
        rep_.add(K::multiplier, m.a.width, m.b.width, 3L * n3, where);
        if (m.acc.round_products) rep_.add(K::add_sub, m.acc.product.width, 0, 3L * n3, where);
        break;
      case pk::mat_add: {
        const int aw = m.acc.acc_width > 0 ? m.acc.acc_width : m.full_acc_width(n3);
        rep_.add(K::add_sub, aw, 0, 3L * (n3 - 1), where);
        rep_.add(K::add_sub, s_.calibrated.width, 0, 3, where + " rounding");
        break;
      }
      default:
        break;
    }
  }

  // The vectoring CORDICs (attitude pitch and roll, heading): pre-rotation, iterations, finish.
  void vectoring(const pipelined_model::op& o) {
    switch (o.kind) {
      case pk::att_pitch_pre:
      case pk::att_roll_pre:
      case pk::hd_pre: {
        const cordic_atan2& u = o.kind == pk::hd_pre          ? pl_.heading_unit()
                                : o.kind == pk::att_pitch_pre ? *pl_.attitude_pitch_unit()
                                                              : *pl_.attitude_roll_unit();
        rep_.add(K::add_sub, u.config().input_bits, 0, 3,
                 "vectoring pre-rotation (|x|, |y|, compare)");
        if (o.kind == pk::att_pitch_pre)
          rep_.add(K::add_sub, pl_.elaborated().attitude_pitch->input_bits, 0, 1, "-a_z");
        if (o.kind == pk::att_roll_pre) rep_.add(K::add_sub, s_.accel_bits, 0, 1, "-a_y");
        break;
      }
      case pk::att_iter:
      case pk::hd_iter: {
        const cordic_atan2& u = o.kind == pk::hd_iter ? pl_.heading_unit()
                                : o.unit == 0         ? *pl_.attitude_pitch_unit()
                                                      : *pl_.attitude_roll_unit();
        rep_.add(K::add_sub, u.config().datapath_bits(), 0, 2, "vectoring iteration x, y");
        rep_.add(K::add_sub, u.config().accumulator_bits(), 0, 1, "vectoring iteration z");
        rep_.constant_bits += u.config().accumulator_bits();
        break;
      }
      case pk::att_pitch_finish:
      case pk::att_roll_finish:
      case pk::hd_finish: {
        const cordic_atan2& u = o.kind == pk::hd_finish          ? pl_.heading_unit()
                                : o.kind == pk::att_pitch_finish ? *pl_.attitude_pitch_unit()
                                                                 : *pl_.attitude_roll_unit();
        rep_.add(K::add_sub, u.config().angle_bits, 0, o.kind == pk::hd_finish ? 5 : 4,
                 "vectoring finish (round, unfold octant)");
        if (o.kind == pk::att_pitch_finish) {
          rep_.add(K::const_mult, u.config().datapath_bits(), inverse_gain_signed_bits, 1,
                   "magnitude gain");
          rep_.add(K::add_sub, u.config().magnitude_bits(), 0, 1, "magnitude rounding");
          rep_.constant_bits += inverse_gain_bits;
        }
        break;
      }
      default:
        break;
    }
  }

  // The rotation CORDICs (tilt sin/cos or rotations, deviation sin/cos).
  void rotation(const pipelined_model::op& o) {
    switch (o.kind) {
      case pk::sc_start:
      case pk::dev_start: {
        const cordic_rotate& u =
            o.kind == pk::sc_start ? pl_.tilt_sincos_unit() : *pl_.deviation_unit();
        rep_.add(K::add_sub, u.config().angle_bits, 0, 2,
                 "rotation pre-rotation (angle - k/4 turn)");
        rep_.constant_bits += u.config().datapath_bits();  // the start vector 2^(B-2+G)/K
        break;
      }
      case pk::rot1_start:
      case pk::rot2_start: {
        const cordic_rotate& u =
            o.kind == pk::rot1_start ? *pl_.tilt_pitch_unit() : *pl_.tilt_roll_unit();
        rep_.add(K::add_sub, u.config().angle_bits, 0, o.kind == pk::rot1_start ? 2 : 1,
                 "rotation pre-rotation (angle - k/4 turn)");
        rep_.add(K::add_sub, u.config().datapath_bits(), 0, 2, "rotation pre-rotation (negate)");
        break;
      }
      case pk::rot_iter_ab:
      case pk::rot_iter_a: {
        const cordic_rotate& u = o.unit == 0   ? pl_.tilt_sincos_unit()
                                 : o.unit == 1 ? *pl_.tilt_pitch_unit()
                                 : o.unit == 2 ? *pl_.tilt_roll_unit()
                                               : *pl_.deviation_unit();
        const long lanes = o.kind == pk::rot_iter_ab ? 2 : 1;
        rep_.add(K::add_sub, u.config().datapath_bits(), 0, 2 * lanes, "rotation iteration x, y");
        rep_.add(K::add_sub, rz(u), 0, lanes, "rotation iteration z");
        rep_.constant_bits += rz(u);
        break;
      }
      case pk::sc_finish:
        rep_.add(K::add_sub, s_.trig.width, 0, 4, "sin/cos rounding");
        break;
      case pk::dev_finish:
        rep_.add(K::add_sub, s_.deviation_trig.width, 0, 4, "sin/cos rounding");
        break;
      case pk::rot1_finish:
      case pk::rot2_finish: {
        const cordic_rotate& u =
            o.kind == pk::rot1_finish ? *pl_.tilt_pitch_unit() : *pl_.tilt_roll_unit();
        rep_.add(K::const_mult, u.config().datapath_bits(), inverse_gain_signed_bits, 2,
                 "rotation gain");
        rep_.add(K::add_sub, cordic_rotate_config::rotated_bits(u.config().vector_bits), 0, 2,
                 "rotation rounding");
        rep_.constant_bits += inverse_gain_bits;
        break;
      }
      default:
        break;
    }
  }

  // The multiplier stages: tilt products and level, rotated level rounding, deviation sum.
  void products(const pipelined_model::op& o, const std::string& where) {
    switch (o.kind) {
      case pk::tilt_products:
        rep_.add(K::multiplier, s_.trig.width, s_.trig.width, 2, where);
        rep_.add(K::add_sub, s_.trig_product.width, 0, 2, where + " rounding");
        break;
      case pk::tilt_level: {
        rep_.add(K::multiplier, s_.calibrated.width, s_.trig.width, 3, where);
        rep_.add(K::multiplier, s_.calibrated.width, s_.trig_product.width, 2, where);
        rep_.add(K::add_sub, pl_.elaborated().tilt_sum_bits, 0, 3, where + " sums");
        rep_.add(K::add_sub, s_.level.width, 0, 2, where + " rounding");
        break;
      }
      case pk::level_rot:
        rep_.add(K::add_sub, s_.level.width, 0, 2, "tilt_level rounding");
        break;
      case pk::dev_sum: {
        rep_.add(K::multiplier, s_.deviation_coef.width, s_.deviation_trig.width, 4, where);
        rep_.add(K::add_sub, pl_.elaborated().deviation_sum_bits, 0, 5, where + " sums");
        rep_.add(K::add_sub, s_.heading_bits, 0, 2, where + " rounding, heading add");
        break;
      }
      default:
        break;
    }
  }

  const heading_pipeline& pl_;
  const pipeline_spec& s_;
  resource_report rep_;
};

}  // namespace

resource_report pipelined_model::resources() const {
  const pipeline_spec& s = pl_.spec();
  cost_counter c(pl_);
  for (const op& o : ops_) c.add(o);
  resource_report rep = c.report();
  for (const auto& st : stages_) rep.register_bits += st.register_bits;
  rep.coefficient_bits = detail::coefficient_bits(s);
  return rep;
}

}  // namespace magfx::rtl_model
