// The pipeline spec: every signal's format and every architecture choice of the fixed-point
// heading pipeline. One spec configures fixed/, rtl-model/, the vectors, the error budget and
// the HDL. JSON reading and writing live in magfx::analysis (spec_json.hpp); docs/pipeline.md
// describes each field and the datapath it configures.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "magfx/fixed/matrix.hpp"
#include "magfx/fixed/qformat.hpp"
#include "magfx/fixed/rounding.hpp"
#include "magfx/fixed/status_word.hpp"

namespace magfx::fixed {

/// A pipeline spec that does not hold together; what() names the field, its value and the rule.
class spec_error : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Sizing of one CORDIC unit. Its input and output widths and its output rounding follow from
/// the stage it serves (e.g. sin/cos take the trig format's width and rounding).
struct cordic_spec {
  int iterations = 16;       ///< micro-rotations
  int guard_bits = 2;        ///< fraction bits added to the x/y registers
  int angle_guard_bits = 4;  ///< fraction bits added to the angle accumulator and table
  friend bool operator==(const cordic_spec&, const cordic_spec&) = default;
};

/// Where pitch and roll come from.
enum class attitude_source : std::uint8_t {
  angles,         ///< pitch and roll binary angles of attitude_bits (an AHRS or inclinometers)
  accelerometer,  ///< a 3-axis accelerometer; pitch and roll by CORDIC vectoring
};

/// How tilt compensation (eq. 5) is computed.
enum class tilt_form : std::uint8_t {
  eq5_sincos,       ///< eq. 5 as written: CORDIC sin/cos of pitch and roll, 5 products
  cordic_rotation,  ///< two gain-compensated CORDIC vector rotations, no multipliers
};

/// Every format of the pipeline. Magnetometer, offset and calibrated field are in raw sensor
/// counts (frac counts the bits below one count); angles are unsigned binary angles.
struct pipeline_spec {
  std::string name;
  std::string description;

  int sensors = 1;    ///< 1, or 2 for the paper's dual-sensor mode (calibrated fields averaged)
  int mag_bits = 16;  ///< raw magnetometer: signed counts

  attitude_source attitude = attitude_source::angles;
  int attitude_bits = 16;  ///< pitch and roll binary angles (inputs, or CORDIC outputs)
  int accel_bits = 16;     ///< accelerometer counts, signed (attitude_source::accelerometer)
  cordic_spec attitude_cordic{18, 4, 4};  ///< accelerometer to pitch and roll (vectoring)
  rounding attitude_rounding = rounding::half_to_even;  ///< of the pitch and roll angles

  qformat offset{17, 0, true, rounding::half_to_even, overflow::saturate};   ///< MR0
  qformat matrix{18, 16, true, rounding::half_to_even, overflow::saturate};  ///< MR coefficients
  accumulation matrix_accumulation{};  ///< default: exact products and sum, one rounding
  qformat calibrated{18, 0, true, rounding::half_to_even, overflow::saturate};  ///< M1

  tilt_form tilt = tilt_form::eq5_sincos;
  qformat trig{18, 16, true, rounding::half_to_even,
               overflow::saturate};  ///< sin, cos: Q2.(width-2)
  qformat trig_product{18, 16, true, rounding::half_to_even,
                       overflow::saturate};  ///< sin*sin, sin*cos
  cordic_spec tilt_cordic{18, 3, 4};
  qformat level{19, 0, true, rounding::half_to_even, overflow::saturate};  ///< Mx2, My2

  int heading_bits = 16;  ///< magnetic and output heading: binary angle
  cordic_spec heading_cordic{18, 4, 4};
  rounding heading_rounding = rounding::half_to_even;  ///< of the CORDIC's magnetic heading

  bool deviation = true;  ///< apply eq. 4 and declination
  qformat deviation_coef{20, 4, true, rounding::half_to_even,
                         overflow::saturate};  ///< A..E, heading LSB
  qformat deviation_trig{14, 12, true, rounding::half_to_even,
                         overflow::saturate};  ///< sin/cos of CK, 2CK
  cordic_spec deviation_cordic{14, 2, 3};
  rounding deviation_rounding =
      rounding::half_to_even;  ///< the one rounding of Delta + declination

  status_spec status{};  ///< the envelope behind status bits 4 and 5 (status_word.hpp)

  /// Throws spec_error naming the first field that is out of range or inconsistent.
  void validate() const;
};

namespace detail {
inline void check_range(const char* field, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw spec_error(std::string(field) + " = " + std::to_string(v) + " is outside " +
                     std::to_string(lo) + ".." + std::to_string(hi));
}
inline void check_format(const char* field, const qformat& f, bool must_be_signed = true) {
  if (const std::string e = f.validate(); !e.empty())
    throw spec_error(std::string(field) + ": " + e);
  check_range((std::string(field) + ".width").c_str(), f.width, 2, 40);
  // Fraction bits beyond the word, or negative ones, describe no register of the datapath.
  check_range((std::string(field) + ".frac").c_str(), f.frac, 0, f.width);
  if (must_be_signed && !f.is_signed) throw spec_error(std::string(field) + " must be signed");
}
/// `text` with bytes outside printable ASCII written as \xNN, cut after 60 characters, for
/// messages.
inline std::string escaped(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F && c != '\\') {
      out += ch;
    } else {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (out.size() > 60) out = out.substr(0, 60) + "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}
/// The name and description go verbatim into Verilog comments, hex headers and VCD files: only
/// printable ASCII, and nothing that ends a comment ("*/") or starts a VCD keyword ('$').
inline void check_text(const char* field, const std::string& text) {
  auto fail = [&](const std::string& why) {
    throw spec_error(std::string(field) + " '" + escaped(text) + "': " + why);
  };
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c >= 0x7F) fail("only printable ASCII characters are allowed");
    if (ch == '$') fail("'$' is not allowed (it starts VCD keywords)");
  }
  if (text.find("*/") != std::string::npos || text.find("/*") != std::string::npos)
    fail("'/*' and '*/' are not allowed (they open and close Verilog comments)");
  if (text.size() > 1000) fail("longer than 1000 characters");
}
inline void check_cordic(const char* field, const cordic_spec& c) {
  const std::string f = field;
  check_range((f + ".iterations").c_str(), c.iterations, 1, 40);
  check_range((f + ".guard_bits").c_str(), c.guard_bits, 0, 16);
  check_range((f + ".angle_guard_bits").c_str(), c.angle_guard_bits, 0, 16);
}
}  // namespace detail

inline void pipeline_spec::validate() const {
  using detail::check_cordic;
  using detail::check_format;
  using detail::check_range;
  detail::check_text("name", name);
  detail::check_text("description", description);
  check_range("sensors", sensors, 1, 2);
  check_range("magnetometer.bits", mag_bits, 4, 28);
  check_range("attitude.bits", attitude_bits, 6, 30);
  if (attitude == attitude_source::accelerometer) {
    check_range("attitude.accelerometer_bits", accel_bits, 4, 28);
    check_cordic("attitude.cordic", attitude_cordic);
  }
  check_format("offset", offset);
  check_format("matrix", matrix);
  check_format("calibrated", calibrated);
  check_range("offset.frac", offset.frac, 0, 24);
  check_range("magnetometer.bits + offset.frac", mag_bits + offset.frac, 4, 40);
  if (matrix_accumulation.round_products) {
    check_format("matrix.accumulation.product", matrix_accumulation.product);
    if (matrix_accumulation.product.frac > matrix.frac + offset.frac)
      throw spec_error(
          "matrix.accumulation.product.frac = " + std::to_string(matrix_accumulation.product.frac) +
          " exceeds the exact product's " + std::to_string(matrix.frac + offset.frac));
  }
  if (matrix_accumulation.acc_width != 0)
    check_range("matrix.accumulation.accumulator_bits", matrix_accumulation.acc_width, 8, 62);
  check_format("tilt.trig", trig);
  if (trig.int_bits() != 2)
    throw spec_error("tilt.trig = " + trig.name() + ": CORDIC sin/cos are Q2.(width-2)");
  if (tilt == tilt_form::eq5_sincos) check_format("tilt.trig_product", trig_product);
  check_cordic("tilt.cordic", tilt_cordic);
  check_format("level", level);
  check_range("heading.bits", heading_bits, 6, 30);
  check_cordic("heading.cordic", heading_cordic);
  if (level.width + heading_cordic.guard_bits + 2 > 62)
    throw spec_error("heading.cordic.guard_bits = " + std::to_string(heading_cordic.guard_bits) +
                     ": level.width + guard_bits + 2 exceeds 62");
  if (deviation) {
    check_format("deviation.coef", deviation_coef);
    check_range("deviation.coef.frac", deviation_coef.frac, 0, 24);
    check_format("deviation.trig", deviation_trig);
    if (deviation_trig.int_bits() != 2)
      throw spec_error("deviation.trig = " + deviation_trig.name() +
                       ": CORDIC sin/cos are Q2.(width-2)");
    check_cordic("deviation.cordic", deviation_cordic);
  }
  // Finite, and small enough that the raw thresholds stay far inside 64 bits.
  if (!(status.min_horizontal >= 0 && status.min_horizontal <= std::ldexp(1.0, 40)))
    throw spec_error("status.min_horizontal = " + std::to_string(status.min_horizontal) +
                     " is outside 0..2^40 counts");
  if (!(status.accel_window_lo >= 0 && status.accel_window_lo <= status.accel_window_hi &&
        status.accel_window_hi <= 4))
    throw spec_error("status.accel_window = [" + std::to_string(status.accel_window_lo) + ", " +
                     std::to_string(status.accel_window_hi) + "] is not 0 <= lo <= hi <= 4 g");
}

}  // namespace magfx::fixed
