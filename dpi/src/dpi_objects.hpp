// The objects behind the handles of libmagfx_dpi.so: a whole-pipeline model and the three block
// units, each a dpi_object so that one destroy frees any of them and a handle of the wrong kind
// is refused by name. Everything here may throw; magfx_dpi.cpp turns that into a status.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/matrix.hpp"
#include "magfx/vectors/blocks.hpp"

namespace magfx::dpi {

/// Base of every handle.
class dpi_object {
 public:
  virtual ~dpi_object() = default;
};

/// The bit-exact pipeline of one spec and its constants, with the vector sets' columns.
class model final : public dpi_object {
 public:
  model(const std::string& spec, const std::string& calib_json, const std::string& deviation_json,
        double declination_deg);
  [[nodiscard]] const vectors::block& columns() const noexcept { return *block_; }
  /// The constant driven on the magfx_heading port `port` (off_x, mr4, dev_c, decl, ...).
  [[nodiscard]] std::int64_t constant(const std::string& port) const;
  /// Checks every input against its column, then computes every output.
  void run(const std::int64_t* in, std::int64_t* out) const;

 private:
  fixed::pipeline_constants constants_;
  std::unique_ptr<vectors::block> block_;
};

/// A CORDIC vectoring unit.
class atan2_unit final : public dpi_object {
 public:
  explicit atan2_unit(const fixed::cordic_atan2_config& c) : unit(c) {}
  fixed::cordic_atan2 unit;
};

/// A CORDIC rotation unit (sin/cos and vector rotation).
class rotate_unit final : public dpi_object {
 public:
  explicit rotate_unit(const fixed::cordic_rotate_config& c) : unit(c) {}
  /// Throws std::out_of_range unless `angle` is an angle_bits binary angle.
  void check_angle(std::int64_t angle) const;
  fixed::cordic_rotate unit;
};

/// A 3x3 matrix x vector unit.
class matvec_unit final : public dpi_object {
 public:
  explicit matvec_unit(const fixed::mac_config& c);
  /// Throws std::out_of_range naming the first entry outside its format.
  void check(const std::int64_t* m, const std::int64_t* x) const;
  fixed::mac_config config;
};

/// A rounding or overflow mode by name ("half_to_even" or "half-to-even"); std::invalid_argument
/// naming the text and the valid names otherwise.
fixed::rounding rounding_named(const std::string& text);
fixed::overflow overflow_named(const std::string& text);

}  // namespace magfx::dpi
