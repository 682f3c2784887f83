// The bit-exact heading pipeline: raw magnetometer counts (and attitude) to a binary-angle
// heading, stage by stage, as configured by a pipeline_spec. docs/pipeline.md gives the exact
// integer formula of every stage; rtl-model/ and hdl/ reproduce them bit for bit.
//
//   magfx::fixed::heading_pipeline p(spec, constants);  // constants: quantised calibration
//   magfx::fixed::pipeline_stages st = p.run(input);     // every intermediate, raw integers
//   std::uint64_t heading = st.heading;                  // spec.heading_bits binary angle
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "magfx/fixed/matrix.hpp"
#include "magfx/fixed/pipeline_spec.hpp"
#include "magfx/fixed/sincos_table.hpp"
#include "magfx/fixed/status_word.hpp"
#include "magfx/fixed/telemetry.hpp"

namespace magfx::fixed {

namespace detail {
struct lanes_block;  // heading_pipeline_lanes.hpp
}  // namespace detail

/// The per-unit constants of a pipeline, already quantised to the spec's formats.
struct pipeline_constants {
  struct sensor_constants {
    std::array<std::int64_t, 3> offset{};  ///< MR0, spec.offset format (raw counts, offset.frac)
    std::array<std::int64_t, 9> matrix{};  ///< MR row-major, spec.matrix format
  };
  std::array<sensor_constants, 2> sensor{};  ///< [1] is used only when spec.sensors == 2
  std::array<std::int64_t, 5> deviation{};   ///< A, B, C, D, E: spec.deviation_coef, heading LSBs
  std::int64_t declination = 0;              ///< spec.deviation_coef, heading LSBs (east positive)
};

/// One sample's inputs.
struct pipeline_input {
  std::array<std::array<std::int64_t, 3>, 2> mag{};  ///< raw counts, signed mag_bits; [1] dual only
  std::uint64_t pitch = 0;                           ///< attitude_bits binary angle (angles source)
  std::uint64_t roll = 0;                            ///< attitude_bits binary angle (angles source)
  std::array<std::int64_t, 3> accel{};               ///< counts, signed accel_bits (accelerometer)
};

/// Every intermediate of one sample, as raw integers in the formats named beside them.
struct pipeline_stages {
  std::array<std::array<std::int64_t, 3>, 2> centred{};  ///< mag * 2^offset.frac - offset (exact)
  std::array<std::int64_t, 3> calibrated{};  ///< M1 = MR (M - MR0) (dual: the two averaged)
  std::uint64_t pitch = 0, roll = 0;         ///< attitude_bits binary angles
  std::int64_t attitude_magnitude = 0;  ///< accelerometer: r = |(a_x, -a_z)|, accelerometer counts
  std::int64_t cos_pitch = 0, sin_pitch = 0, cos_roll = 0, sin_roll = 0;  ///< trig
  std::int64_t sin_roll_sin_pitch = 0, sin_roll_cos_pitch = 0;  ///< trig_product (eq5_sincos)
  std::int64_t rotated_x = 0;  ///< cordic_rotation: x after the pitch rotation (calibrated.frac)
  std::int64_t rotated_z = 0;  ///< cordic_rotation: z after the pitch rotation (calibrated.frac)
  std::int64_t rolled_y = 0;   ///< cordic_rotation: y after the roll rotation (calibrated.frac)
  std::int64_t level_x = 0, level_y = 0;  ///< Mx2, My2: level format
  std::uint64_t magnetic_heading = 0;     ///< CK = -atan2(My2, Mx2): heading_bits binary angle
  /// deviation: cos, sin of CK and of 2 CK, deviation_trig format
  std::int64_t cos_heading = 0, sin_heading = 0, cos_2heading = 0, sin_2heading = 0;
  std::int64_t correction = 0;  ///< round(Delta(CK) + declination): signed heading LSBs
  std::uint64_t heading = 0;    ///< CK + correction mod 2^heading_bits
  std::uint8_t status = 0;      ///< status word: OR of status_mask(status_bit) (status_word.hpp)
  friend bool operator==(const pipeline_stages&, const pipeline_stages&) = default;
};

/// How the software model computes (never what it computes: every option gives the same bits).
struct pipeline_options {
  /// Memoise the sin/cos CORDICs whose angle has <= sincos_table::max_angle_bits bits (the
  /// tables come from sincos_table::shared, so pipelines of one spec share them). Off: every
  /// sin/cos runs its micro-rotations.
  bool memoise_sincos = true;
};

/// The bit-exact pipeline of one spec. Construction validates the spec and the constants and
/// builds the CORDIC units (and their sin/cos tables); run() is const and allocation-free.
class heading_pipeline {
 public:
  heading_pipeline(const pipeline_spec& spec, const pipeline_constants& constants,
                   const pipeline_options& options = {});

  [[nodiscard]] const pipeline_spec& spec() const noexcept { return spec_; }
  /// Every unit configuration and internal width of the spec, derived once.
  [[nodiscard]] const elaborated_spec& elaborated() const noexcept { return elab_; }
  [[nodiscard]] const pipeline_constants& constants() const noexcept { return k_; }

  /// Records every requantisation into `t` (sites named after the stages); nullptr turns it off.
  void attach_telemetry(overflow_telemetry* t);

  /// Throws std::out_of_range naming the field and value if an input exceeds its width.
  void check_input(const pipeline_input& in) const;

  /// The whole pipeline; inputs are checked first.
  [[nodiscard]] pipeline_stages run(const pipeline_input& in) const {
    check_input(in);
    pipeline_stages st;
    clear(st);
    attitude(in, st);  // first, so the sin/cos table entries load while the field is calibrated
    if (tilt_table_) {
      tilt_table_->prefetch(st.pitch);
      tilt_table_->prefetch(st.roll);
    }
    centre(in, st);
    calibrate(st);
    tilt(st);
    heading(st);
    correct(st);
    return st;
  }

  /// out[k] = run(in[k]) for every k, bit for bit, in blocks whose CORDIC stages run in
  /// vectorised lanes (heading_pipeline_batch.hpp). Inputs are checked block by block with
  /// run()'s errors; when one throws, the blocks before it are written. std::invalid_argument if
  /// the sizes differ.
  void run_batch(std::span<const pipeline_input> in, std::span<pipeline_stages> out) const;
  /// heading[k] = run(in[k]).heading for every k (the same blocks, only the headings kept).
  void run_batch(std::span<const pipeline_input> in, std::span<std::uint64_t> heading) const;

  // The stages, in order, each filling its fields of `st` from earlier ones (public so that the
  // cycle-accurate rtl-model reuses the same arithmetic).
  void centre(const pipeline_input& in, pipeline_stages& st) const noexcept;
  void calibrate(pipeline_stages& st) const noexcept;
  void attitude(const pipeline_input& in, pipeline_stages& st) const;
  void tilt(pipeline_stages& st) const;
  void heading(pipeline_stages& st) const;
  void correct(pipeline_stages& st) const noexcept;

  // Finer steps of tilt() and correct(), in the order those call them (for the rtl-model, whose
  // stages register the CORDIC outputs in between).
  /// eq5_sincos: sin_roll_sin_pitch, sin_roll_cos_pitch from the trig fields.
  void tilt_products(pipeline_stages& st) const noexcept;
  /// eq5_sincos: level_x, level_y from calibrated, the trig fields and the trig products.
  void tilt_level(pipeline_stages& st) const noexcept;
  /// cordic_rotation: rotated_z, level_x, level_y from r1 = R(-pitch)(x, z), r2 = R(roll)(y, z').
  void tilt_level_rotated(pipeline_stages& st, const cordic_vec2& r1,
                          const cordic_vec2& r2) const noexcept;
  /// accelerometer: pitch, attitude_magnitude and status bit 5 from the pitch atan2's result.
  void attitude_pitch_result(pipeline_stages& st, const cordic_atan2_result& r) const noexcept;
  /// magnetic_heading and status bit 4 from the heading atan2's result (its magnitude is
  /// K_n |(level_x, level_y)|).
  void heading_result(pipeline_stages& st, const cordic_atan2_result& r) const noexcept;
  /// deviation: correction and heading from t1 = (cos, sin) CK and t2 = (cos, sin) 2CK.
  void correct_sum(pipeline_stages& st, const cordic_vec2& t1,
                   const cordic_vec2& t2) const noexcept;

  /// Format of the centred field: exact, offset.frac fraction bits.
  [[nodiscard]] const qformat& centred_format() const noexcept { return elab_.centred; }
  /// The calibration matrix's multiply-accumulate formats (dual: coefficients weigh one half).
  [[nodiscard]] const mac_config& calibration_mac() const noexcept { return elab_.calibration_mac; }
  /// The CORDIC units, for the rtl-model's micro-steps. The optional ones are null when the spec
  /// does not use them (attitude: accelerometer source; tilt rotation: cordic_rotation;
  /// deviation: deviation enabled).
  [[nodiscard]] const cordic_rotate& tilt_sincos_unit() const noexcept { return *tilt_sincos_; }
  [[nodiscard]] const cordic_atan2& heading_unit() const noexcept { return heading_atan2_; }
  [[nodiscard]] const cordic_atan2* attitude_pitch_unit() const noexcept {
    return opt(pitch_atan2_);
  }
  [[nodiscard]] const cordic_atan2* attitude_roll_unit() const noexcept { return opt(roll_atan2_); }
  [[nodiscard]] const cordic_rotate* tilt_pitch_unit() const noexcept { return opt(pitch_rotate_); }
  [[nodiscard]] const cordic_rotate* tilt_roll_unit() const noexcept { return opt(roll_rotate_); }
  [[nodiscard]] const cordic_rotate* deviation_unit() const noexcept {
    return opt(deviation_sincos_);
  }
  /// The sin/cos tables in use (null when not memoised).
  [[nodiscard]] const sincos_table* tilt_sincos_table() const noexcept { return tilt_table_.get(); }
  [[nodiscard]] const sincos_table* deviation_sincos_table() const noexcept {
    return deviation_table_.get();
  }

 private:
  pipeline_spec spec_;
  elaborated_spec elab_;  // before the units: they are built from its configurations
  pipeline_constants k_;
  cordic_atan2 heading_atan2_;
  std::optional<cordic_atan2> pitch_atan2_, roll_atan2_;     // accelerometer source
  std::optional<cordic_rotate> tilt_sincos_;                 // eq5_sincos (always built)
  std::optional<cordic_rotate> pitch_rotate_, roll_rotate_;  // cordic_rotation
  std::optional<cordic_rotate> deviation_sincos_;
  std::shared_ptr<const sincos_table> tilt_table_, deviation_table_;
  // Construction steps, in order.
  void check_constants() const;
  void build_cordic_units(const pipeline_options& options);
  // The multiply-accumulate stages in accumulator type Acc (std::int64_t or i128, as
  // elab_.plan chose).
  template <class Acc>
  void calibrate_in(pipeline_stages& st) const noexcept;
  template <class Acc>
  void tilt_products_in(pipeline_stages& st) const noexcept;
  template <class Acc>
  void tilt_level_in(pipeline_stages& st) const noexcept;
  template <class Acc>
  void correct_sum_in(pipeline_stages& st, const cordic_vec2& t1,
                      const cordic_vec2& t2) const noexcept;
  [[nodiscard]] cordic_vec2 tilt_trig(std::uint64_t angle) const noexcept {
    return tilt_table_ ? (*tilt_table_)(angle) : tilt_sincos_->sincos(angle);
  }
  [[nodiscard]] cordic_vec2 deviation_trig(std::uint64_t angle) const noexcept {
    return deviation_table_ ? (*deviation_table_)(angle) : deviation_sincos_->sincos(angle);
  }
  // run_batch's steps over one block of n <= detail::pipeline_batch_block samples.
  void run_block(const pipeline_input* in, pipeline_stages* out, std::size_t n) const;
  void check_block(const pipeline_input* in, std::size_t n) const;
  void tilt_block(pipeline_stages* out, std::size_t n) const;
  void heading_block(pipeline_stages* out, std::size_t n) const;
  void correct_block(pipeline_stages* out, std::size_t n) const;
  // run_batch's lanes path (heading_pipeline_lanes.hpp): whole blocks in int64 vectors of path P.
  [[nodiscard]] bool takes_lanes_path() const noexcept;
  template <class Write>
  void lanes_run(std::span<const pipeline_input> in, Write write) const;
  template <simd_path P>
  void lanes_run_block(const pipeline_input* in, std::size_t n, detail::lanes_block& b) const;
  void lanes_inputs(const pipeline_input* in, std::size_t n, detail::lanes_block& b) const;
  template <simd_path P>
  void lanes_calibrate(detail::lanes_block& b) const noexcept;
  template <simd_path P>
  void lanes_tilt(detail::lanes_block& b) const noexcept;
  template <simd_path P>
  void lanes_heading(detail::lanes_block& b) const noexcept;
  template <simd_path P>
  void lanes_heading_finish(detail::lanes_block& b) const noexcept;
  template <simd_path P>
  void lanes_correct(detail::lanes_block& b) const;
  static void lanes_write(const detail::lanes_block& b, std::size_t k,
                          pipeline_stages& st) noexcept;
  /// st = {} as a copy of a zero constant: GCC turns the value-initialisation of this 192-byte
  /// struct into `rep stos`, which cost a tenth of the whole pipeline; the copy is plain stores.
  static void clear(pipeline_stages& st) noexcept {
    static constexpr pipeline_stages zero{};
    std::memcpy(&st, &zero, sizeof st);
  }
  template <class T>
  static const T* opt(const std::optional<T>& o) noexcept {
    return o ? &*o : nullptr;
  }
  struct sites {
    overflow_site *calibrated = nullptr, *trig_product = nullptr, *level = nullptr;
  } sites_;
};

}  // namespace magfx::fixed

#include "magfx/fixed/heading_pipeline_batch.hpp"
#include "magfx/fixed/heading_pipeline_impl.hpp"
#include "magfx/fixed/heading_pipeline_lanes.hpp"
