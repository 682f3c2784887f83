// The generator's building blocks: each returns the Verilog text of one module (internal).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/cordic_table.hpp"
#include "magfx/fixed/matrix.hpp"
#include "magfx/fixed/pipeline_spec.hpp"
#include "magfx/fixed/status_word.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl::detail {

/// Widths every architecture shares, copied from fixed::elaborated_spec (the one derivation).
struct widths {
  int mag = 0;      ///< magnetometer input
  int centred = 0;  ///< elaborated_spec::centred
  int att = 0;      ///< pitch, roll binary angles
  int head = 0;     ///< heading binary angle
  int corr = 0;     ///< correction output (signed heading LSBs, full width)
  /// eq5_sincos: the exact level_x and level_y sums (elaborated_spec::level_x_sum_bits, ...).
  int level_x_sum = 0, level_y_sum = 0;
  /// Deviation: the exact sum, A + declination and the sum's first term (A + declination) 2^tf
  /// (elaborated_spec).
  int deviation_sum = 0, deviation_offset_sum = 0, deviation_constant = 0;
  int sensors = 1;  ///< 1, or 2 (dual: the six products of a row summed, coefficients halved)
  fixed::cordic_rotate_config tilt_sincos, pitch_rot, roll_rot, dev_sincos;
  fixed::cordic_atan2_config heading;
  /// Accelerometer attitude: pitch = atan2(a_x, -a_z) (gain-compensated magnitude), roll =
  /// atan2(-a_y, magnitude); unused for angles.
  fixed::cordic_atan2_config pitch_att, roll_att;
  bool accel = false;     ///< attitude from the accelerometer
  fixed::mac_config mac;  ///< the calibration matrix's multiply-accumulate (as fixed/ builds it)
  /// Status word limits (fixed::elaborated_spec::status): weak horizontal field when the
  /// heading unit's magnitude K_n |(level_x, level_y)| (level LSBs) is below weak_below;
  /// accelerometer out of window when the pitch unit's magnitude is outside [accel_lo, accel_hi].
  std::int64_t weak_below = 0, accel_lo = 0, accel_hi = 0;
};

/// The expressions of the status word's bits (fixed::status_bit, docs/status.md), by bit
/// number; an empty one is a constant 0.
struct status_terms {
  std::array<std::string, fixed::status_word_bits> bits;
  std::string& operator[](fixed::status_bit b) { return bits.at(static_cast<std::size_t>(b)); }
};

/// "{b7, ..., b0}" of the terms (each a 1-bit expression or empty for 1'b0).
std::string status_word(const status_terms& t);

/// Declares `wire name`: the non-negative magnitude `mag` (`bits` wide, signed or not) below
/// lo or above hi (status bits weak_horizontal_field and acceleration_out_of_window); a bound
/// the magnitude cannot pass is left out (no constant comparison).
std::string magnitude_flag(const std::string& name, const std::string& mag, int bits,
                           bool is_signed, std::int64_t lo, std::optional<std::int64_t> hi);

/// Declares `wire rail_w`: any raw input word of the input register (in_mx .., in_ax ..) at the
/// minimum or maximum of its format (status bit input_at_rail).
std::string rail_compare(const widths& w);

/// Bits of one matrix product as the accumulator receives it (rounded or exact).
inline int mac_product_bits(const widths& w) {
  return w.mac.acc.round_products ? w.mac.acc.product.width : w.mac.a.width + w.mac.b.width;
}
/// Right shift of the exact product into the rounded product format.
inline int mac_product_shift(const widths& w) {
  return w.mac.a.frac + w.mac.b.frac - w.mac.acc.product.frac;
}
/// Right shift of the accumulated sum into the calibrated format.
inline int mac_output_shift(const widths& w) {
  return w.mac.acc_frac() - w.mac.out.frac;
}
/// Bits of the accumulator: the narrow hardware width, else the exact sum of 3 * sensors
/// products.
inline int mac_sum_bits(const widths& w) {
  return w.mac.acc.acc_width > 0 ? w.mac.acc.acc_width : w.mac.full_acc_width(3 * w.sensors);
}

/// Widths and CORDIC configurations of a spec (validates it; refuses unsupported features).
widths derive(const fixed::pipeline_spec& s);

/// Fully pipelined CORDIC rotation, one micro-rotation per stage, latency iterations + 2.
/// sincos: input angle, outputs cos_o, sin_o (vector_bits); else inputs x_i, y_i (vector_bits)
/// and outputs x_o, y_o (c.result_bits()), gain compensated.
/// clip_flags adds xc_o, yc_o: the clipped flags of the two output roundings (status word).
std::string pipelined_rotation(const std::string& mod, const fixed::cordic_rotate_config& c,
                               bool sincos, bool clip_flags = false);

/// Fully pipelined CORDIC vectoring atan2(y_i, x_i) -> angle_o, latency iterations + 2.
std::string pipelined_atan2(const std::string& mod, const fixed::cordic_atan2_config& c);

/// Centred field d (3 x centred bits) times the matrix: products stage, sum + round stage.
std::string pipelined_matvec(const std::string& mod, const fixed::pipeline_spec& s,
                             const widths& w);

/// eq5_sincos tilt: trig products stage, then products + sums + rounding stage (latency 2).
std::string pipelined_tilt_eq5(const std::string& mod, const fixed::pipeline_spec& s,
                               const widths& w);

/// Deviation + declination (eq. 4): two sin/cos units, then one products + sum + rounding +
/// heading-add stage (latency dev iterations + 3); `sincos_mod` names the deviation sin/cos module.
std::string pipelined_deviation(const std::string& mod, const std::string& sincos_mod,
                                const fixed::pipeline_spec& s, const widths& w);

/// Latency in clocks of a block emitted above.
inline int rotation_latency(const fixed::cordic_rotate_config& c) {
  return c.iterations + 2;
}
inline int atan2_latency(const fixed::cordic_atan2_config& c) {
  return c.iterations + 2;
}

/// Declares the gain constant round(2^30 / K_n) of an `iterations`-step unit as a signed
/// localparam `name` of fixed::inverse_gain_operand_bits.
inline std::string gain_localparam(const std::string& name, int iterations) {
  const int w = fixed::inverse_gain_operand_bits;
  return std::string("  localparam ")
      .append(sw(w))
      .append(" ")
      .append(name)
      .append(" = ")
      .append(slit(w, fixed::inverse_gain(iterations)))
      .append(";\n");
}

/// The port list of the top-level module magfx_heading, "module magfx_heading (" to ");". The
/// architectures differ only in how the outputs are driven: `registered` declares the valids and
/// the heading as `output reg` (word-serial), else all outputs are wires (pipelined).
std::string top_ports(const fixed::pipeline_spec& s, const widths& w, bool registered);

/// The input register's loads on acceptance ("in_mx <= mag_x; ..."), both architectures: the
/// magnetometer(s), then pitch and roll or the accelerometer.
std::string input_latch(const widths& w);

/// Entries of the pipelined design's output buffer: every sample that can be in flight when the
/// consumer stops (latency + 1) plus the one taken at the edge in_ready looks at.
inline int output_buffer_depth(int latency) {
  return latency + 2;
}

/// The pipelined top's output buffer (hdl/gen/src/output_buffer.cpp): takes pipe_valid,
/// pipe_heading, pipe_corr, drives out_valid, heading, correction under out_ready and in_ready
/// (low in reset and while `depth` samples are accepted but not taken).
/// The status word (pipe_status, status) travels with its heading.
std::string output_buffer(int depth, int heading_bits, int corr_bits);

/// The word-serial top-level module magfx_heading (hdl/gen/src/serial.cpp); sets `cycles` to
/// the clocks per sample.
std::string serial_top(const fixed::pipeline_spec& s, const widths& w, int& cycles);

/// The block-level testbench tb_magfx_blocks of the pipelined atan2, sin/cos and matvec blocks,
/// and of magfx_atan2_small (configuration *small) when small is not null.
std::string block_testbench(const fixed::pipeline_spec& s, const widths& w,
                            const fixed::cordic_atan2_config* small);

/// magfx_pnr_top: magfx_heading behind shift-register loaders of the constants and the sample and
/// a shift-out of the result, for place and route on a small package (hdl/gen/src/pnr_wrapper.cpp).
std::string pnr_wrapper(const fixed::pipeline_spec& s, const widths& w);

/// The pin file of magfx_pnr_top on an iCE40 UP5K in the sg48 package.
std::string pnr_pins();

/// The $readmemh testbench of magfx_heading for either architecture.
std::string testbench(const fixed::pipeline_spec& s, const widths& w, const std::string& arch,
                      int latency, int interval);

}  // namespace magfx::hdl::detail
