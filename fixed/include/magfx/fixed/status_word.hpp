// The per-sample status word: an unsigned 8-bit flag word computed in the datapath beside every
// heading, so that a heading outside the operating envelope never reaches a user silently
// (docs/status.md gives each bit's meaning, its sites, how it is computed and what to do).
// fixed::heading_pipeline, both rtl-models and the generated Verilog produce the same bits.
//
//   const std::uint8_t s = pipeline.run(input).status;
//   if (s & status_mask(status_bit::weak_horizontal_field)) { /* the error bound does not hold */ }
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace magfx::fixed {

/// The bits of the status word, by bit number (the contract with hdl/: keep the numbers).
enum class status_bit : std::uint8_t {
  calibrated_clipped = 0,          ///< the calibration stage saturated or wrapped
  trig_clipped = 1,                ///< a trig product (eq5_sincos) saturated or wrapped
  level_clipped = 2,               ///< level_x or level_y saturated or wrapped
  correction_clipped = 3,          ///< the deviation trig or correction sum clipped
  weak_horizontal_field = 4,       ///< the heading CORDIC's magnitude is below the threshold
  acceleration_out_of_window = 5,  ///< accelerometer source: attitude_magnitude outside the window
  input_at_rail = 6,               ///< a raw input word equals the minimum or maximum of its format
};

/// Width of the status word in bits (bit 7 is reserved and always 0).
inline constexpr int status_word_bits = 8;

/// Number of defined bits (0..6).
inline constexpr int status_defined_bits = 7;

/// The bits' names in bit order (docs, --help, the magfx heading report).
inline constexpr std::array<std::string_view, status_defined_bits> status_bit_names = {
    "calibrated_clipped", "trig_clipped",          "level_clipped",
    "correction_clipped", "weak_horizontal_field", "acceleration_out_of_window",
    "input_at_rail"};

/// The word with only bit b set.
constexpr std::uint8_t status_mask(status_bit b) noexcept {
  return static_cast<std::uint8_t>(1U << static_cast<unsigned>(b));
}

/// `mask` if `set`, else 0: how every stage ORs its flag in without a branch.
constexpr std::uint8_t status_if(bool set, status_bit b) noexcept {
  return static_cast<std::uint8_t>(static_cast<unsigned>(set) << static_cast<unsigned>(b));
}

/// The names of the set bits joined by '|', or "ok" for 0.
inline std::string status_text(std::uint8_t word) {
  std::string out;
  for (unsigned b = 0; b < static_cast<unsigned>(status_defined_bits); ++b)
    if (((static_cast<unsigned>(word) >> b) & 1U) != 0U) {
      if (!out.empty()) out += '|';
      out += status_bit_names[b];
    }
  return out.empty() ? "ok" : out;
}

/// The spec's envelope values behind bits 4 and 5 (JSON object `status`, docs/pipeline.md).
struct status_spec {
  /// Bit 4 threshold: the weakest horizontal field the error bound covers, in counts of the
  /// calibrated field. Default 300 cos 75 counts, the error budget's H_min.
  double min_horizontal = 300.0 * 0.2588190451;
  /// Bit 5 window on attitude_magnitude, in g with 1 g = 2^(accelerometer_bits - 2) counts
  /// (full scale +-2 g, the vectors' convention).
  double accel_window_lo = 0.25;
  double accel_window_hi = 1.5;
  friend bool operator==(const status_spec&, const status_spec&) = default;
};

/// The raw thresholds the datapath compares with, derived once from a status_spec
/// (elaborated_spec::status).
struct status_thresholds {
  /// Bit 4 is set when the heading CORDIC's final x (K_n |(level_x, level_y)|, level LSBs, no
  /// gain compensation) is below this: ceil(min_horizontal 2^level.frac 2^30 / inverse_gain).
  std::int64_t min_horizontal_magnitude = 0;
  /// Bit 5 is set when attitude_magnitude < accel_lo or > accel_hi (accelerometer counts):
  /// ceil(lo 2^(accelerometer_bits-2)) and floor(hi 2^(accelerometer_bits-2)).
  std::int64_t accel_lo = 0;
  std::int64_t accel_hi = 0;
  friend bool operator==(const status_thresholds&, const status_thresholds&) = default;
};

}  // namespace magfx::fixed
