// Internal to magfx::rtl_model: the pipelined model's signals, operations and token (shared by
// pipelined.cpp, which steps them, and pipelined_structure.cpp, which derives registers and cost).
#pragma once

#include <cstdint>
#include <iterator>
#include <vector>

#include "magfx/rtl_model/pipelined.hpp"

namespace magfx::rtl_model {

using namespace magfx::fixed;

/// The datapath's signals; a register is (stage, signal, element).
enum class grp : std::uint8_t {
  mag,
  accel,
  pitch,
  roll,
  centred,
  product,
  calibrated,
  att_x,
  att_y,
  att_z,
  att_flags,
  att_mag,
  ra_x,
  ra_y,
  ra_z,
  rb_x,
  rb_y,
  rb_z,
  cos_pitch,
  sin_pitch,
  cos_roll,
  sin_roll,
  srsp,
  srcp,
  r1_x,
  r1_y,
  r2_x,
  level_x,
  level_y,
  hd_x,
  hd_y,
  hd_z,
  hd_flags,
  ck,
  t1_x,
  t1_y,
  t2_x,
  t2_y,
  correction,
  heading,
  count_
};

namespace pdetail {
inline constexpr const char* grp_names[] = {"mag",
                                            "accel",
                                            "pitch",
                                            "roll",
                                            "centred",
                                            "product",
                                            "calibrated",
                                            "att_x",
                                            "att_y",
                                            "att_z",
                                            "att_flags",
                                            "att_mag",
                                            "a_x",
                                            "a_y",
                                            "a_z",
                                            "b_x",
                                            "b_y",
                                            "b_z",
                                            "cos_pitch",
                                            "sin_pitch",
                                            "cos_roll",
                                            "sin_roll",
                                            "sin_roll_sin_pitch",
                                            "sin_roll_cos_pitch",
                                            "r1_x",
                                            "r1_y",
                                            "r2_x",
                                            "level_x",
                                            "level_y",
                                            "hd_x",
                                            "hd_y",
                                            "hd_z",
                                            "hd_flags",
                                            "magnetic_heading",
                                            "t1_cos",
                                            "t1_sin",
                                            "t2_cos",
                                            "t2_sin",
                                            "correction",
                                            "heading"};
static_assert(std::size(grp_names) == static_cast<std::size_t>(grp::count_));

// Unsigned signals (binary angles and flags); every other one is two's complement.
inline constexpr bool is_unsigned(grp g) {
  return g == grp::pitch || g == grp::roll || g == grp::ck || g == grp::heading ||
         g == grp::att_flags || g == grp::hd_flags;
}

struct elem {
  grp g;
  int index;
  int width;  // writes only
};
struct io {
  std::vector<elem> reads, writes;
  void r(grp g, int n = 1) {
    for (int i = 0; i < n; ++i) reads.push_back({g, i, 0});
  }
  void r1(grp g, int i) { reads.push_back({g, i, 0}); }
  void w(grp g, int width, int n = 1) {
    for (int i = 0; i < n; ++i) writes.push_back({g, i, width});
  }
};

/// The octant fold of a vectoring CORDIC (pre_rotate's flags, read by finish); its x, y, z are
/// lanes of the model (lane_reg).
struct fold_flags {
  bool swapped = false, x_negative = false, y_negative = false, on_axis = false, diagonal = false;
};

inline fold_flags fold_of(const cordic_atan2_state& s) {
  return {s.swapped, s.x_negative, s.y_negative, s.on_axis, s.diagonal};
}

inline std::uint64_t flags_of(const fold_flags& s) {
  return static_cast<std::uint64_t>(s.swapped) | static_cast<std::uint64_t>(s.x_negative) << 1 |
         static_cast<std::uint64_t>(s.y_negative) << 2 |
         static_cast<std::uint64_t>(s.on_axis) << 3 | static_cast<std::uint64_t>(s.diagonal) << 4;
}
}  // namespace pdetail

/// Operation kinds of the pipelined datapath (docs/rtl-model.md, "Pipelined"), in datapath order:
/// calibration and attitude, tilt from sc_start, heading and deviation from hd_pre (exec
/// dispatches on these ranges).
enum class pk : std::uint8_t {
  centre,
  mat_mul,
  mat_add,
  att_pitch_pre,
  att_iter,
  att_pitch_finish,
  att_roll_pre,
  att_roll_finish,
  sc_start,
  rot_iter_ab,
  sc_finish,
  tilt_products,
  tilt_level,
  rot1_start,
  rot_iter_a,
  rot1_finish,
  rot2_start,
  rot2_finish,
  level_rot,
  hd_pre,
  hd_iter,
  hd_finish,
  dev_start,
  dev_finish,
  dev_sum,
};

struct pipelined_model::op {
  pk kind;
  int unit;   // CORDIC unit: atan2 0 pitch 1 roll 2 heading; rotate 0 tilt sincos 1 pitch 2 roll 3
              // deviation
  int iter;   // micro-rotation index
  int stage;  // the stage whose register this operation loads
  // step()'s plan only: micro-rotations iter .. iter+count-1 of one unit, loading stages
  // stage .. stage+count-1 (the schedule ops_ has count 1 throughout).
  int count = 1;
};

/// The CORDIC working registers x, y, z of the rotation lanes a and b and of the attitude and
/// heading vectoring units, kept out of the token as lanes (one array per register, one element
/// per ring slot) so that a unit's micro-rotations run as vector lanes
/// (cordic_iterate_staggered): each unit's x, followed by its y and z; `enable` holds each slot's
/// valid bit as -1 / 0.
enum class lane_reg : std::uint8_t { att_x = 0, ra_x = 3, rb_x = 6, hd_x = 9, enable = 12, count_ };

// The valid bit first; the CORDIC x, y, z are lanes of the model (lane_reg).
struct pipelined_model::token {
  bool valid = false;
  pdetail::fold_flags att, hd;  // octant folds of the attitude and heading vectoring CORDICs
  pipeline_input in{};
  pipeline_stages st{};
  std::array<i128, 18> prod{};         // matrix products, row j operand k at [j * 3 sensors + k]
  std::int64_t att_mag = 0;            // |(a_x, -a_z)| from the pitch CORDIC
  cordic_vec2 r1{}, r2{}, t1{}, t2{};  // tilt rotations' and deviation sin/cos results
};

/// One unit's consecutive micro-rotations (a plan entry of count stages) as one call of
/// cordic_iterate_staggered: stage `stage` + k takes table[k] and shift[k] (its iteration), both
/// padded with cordic_staggered_pad zeros.
struct pipelined_model::iteration_run {
  lane_reg x;  // the unit's x lane (y, z follow)
  bool pair;   // and the same micro-rotations on the b lanes (x = ra_x: rb_x)
  bool vectoring;
  int stage, count;
  std::vector<std::int64_t> table, shift;
};

/// One slot's x, y, z lanes of one unit: p[0], p[stride], p[2 stride].
struct pipelined_model::unit_lanes {
  std::int64_t* p;
  std::size_t stride;
  void store(const cordic_rotate_state& s) const {
    p[0] = s.x;
    p[stride] = s.y;
    p[2 * stride] = s.z;
  }
  /// Stores x, y, z; the fold flags go to the token.
  [[nodiscard]] pdetail::fold_flags store(const cordic_atan2_state& s) const {
    store(cordic_rotate_state{s.x, s.y, s.z});
    return pdetail::fold_of(s);
  }
  [[nodiscard]] cordic_rotate_state rotation() const { return {p[0], p[stride], p[2 * stride]}; }
  [[nodiscard]] cordic_atan2_state vectoring(const pdetail::fold_flags& f) const {
    return {p[0],         p[stride],    p[2 * stride], f.swapped,
            f.x_negative, f.y_negative, f.on_axis,     f.diagonal};
  }
};

inline pipelined_model::unit_lanes pipelined_model::at(lane_reg x, std::size_t lane) noexcept {
  return {lanes(x) + lane, lane_stride_};
}

struct pipelined_model::reg_ref {
  int stage;
  grp g;
  int index;
};

namespace pdetail {
const char* op_name(pk k);
io op_io(const pipelined_model::op& o, const heading_pipeline& pl);
/// One slot's lanes: register r of it is base[r * stride].
struct lane_view {
  const std::int64_t* base;
  std::size_t stride;
  /// Register k (0 x, 1 y, 2 z) of the unit whose x is r.
  [[nodiscard]] std::int64_t at(lane_reg r, int k) const {
    return base[(static_cast<std::size_t>(r) + static_cast<std::size_t>(k)) * stride];
  }
};
i128 read_signal(const pipelined_model::token& t, lane_view lanes, grp g, int i);
}  // namespace pdetail

}  // namespace magfx::rtl_model
