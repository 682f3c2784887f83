// The objects behind the handles: the model's construction from a spec and calibration files,
// its constants by port name, and the input checks of every unit.
#include "dpi_objects.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/dpi/magfx_dpi.h"
#include "magfx/vectors/inputs_io.hpp"
#include "magfx/vectors/reading_synthesis.hpp"

namespace magfx::dpi {

model::model(const std::string& spec, const std::string& calib_json,
             const std::string& deviation_json, double declination_deg) {
  vectors::block_params p;
  p.spec = analysis::load_spec(spec);
  if (calib_json.empty()) {
    if (!deviation_json.empty() || declination_deg != 0.0)
      throw std::invalid_argument(
          "a deviation JSON or declination needs a calibration JSON (the default constants have "
          "their own, docs/vectors.md)");
    p.constants = vectors::default_constants(p.spec);
  } else {
    p.constants =
        vectors::constants_from_files(p.spec, calib_json, deviation_json, declination_deg);
  }
  constants_ = p.constants;
  block_ = vectors::make_block("pipeline", p);
  if (block_->inputs().size() > MAGFX_DPI_MAX_COLUMNS ||
      block_->outputs().size() > MAGFX_DPI_MAX_COLUMNS)
    throw std::length_error("spec " + p.spec.name + " has more columns than MAGFX_DPI_MAX_COLUMNS");
}

std::int64_t model::constant(const std::string& port) const {
  const int sensors = block_->input_index("mag2_x") >= 0 ? 2 : 1;
  for (int n = 0; n < sensors; ++n) {
    const auto& k = constants_.sensor[static_cast<std::size_t>(n)];
    const std::string off = n == 0 ? "off_" : "off2_", mr = n == 0 ? "mr" : "mr2_";
    for (std::size_t i = 0; i < 3; ++i)
      if (port == off + "xyz"[i]) return k.offset[i];
    for (std::size_t i = 0; i < 9; ++i)
      if (port == mr + std::to_string(i)) return k.matrix[i];
  }
  static constexpr std::array<const char*, 5> dev = {"dev_a", "dev_b", "dev_c", "dev_d", "dev_e"};
  for (std::size_t i = 0; i < dev.size(); ++i)
    if (port == dev[i]) return constants_.deviation[i];
  if (port == "decl") return constants_.declination;
  throw std::invalid_argument(
      "no constant port '" + port +
      "' (off_x/y/z, mr0..mr8, dev_a..dev_e, decl; dual: off2_x.., mr2_0..)");
}

void model::run(const std::int64_t* in, std::int64_t* out) const {
  const auto& cols = block_->inputs();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (!cols[i].contains(in[i]))
      throw std::out_of_range("input " + std::to_string(i) + " (" + cols[i].name +
                              ") = " + std::to_string(in[i]) + " outside its column, " +
                              cols[i].format_text());
  block_->compute(in, out);
}

void rotate_unit::check_angle(std::int64_t angle) const {
  const int w = unit.config().angle_bits;
  if (angle < 0 || angle >= (std::int64_t{1} << w))
    throw std::out_of_range("angle = " + std::to_string(angle) + " is not a " + std::to_string(w) +
                            "-bit binary angle");
}

matvec_unit::matvec_unit(const fixed::mac_config& c) : config(c) {
  if (const std::string e = config.validate(3); !e.empty())
    throw std::invalid_argument("matvec config: " + e);
}

void matvec_unit::check(const std::int64_t* m, const std::int64_t* x) const {
  for (int i = 0; i < 9; ++i)
    if (!config.a.contains(m[i]))
      throw std::out_of_range("m[" + std::to_string(i) + "] = " + std::to_string(m[i]) +
                              " outside " + config.a.name());
  for (int i = 0; i < 3; ++i)
    if (!config.b.contains(x[i]))
      throw std::out_of_range("x[" + std::to_string(i) + "] = " + std::to_string(x[i]) +
                              " outside " + config.b.name());
}

namespace {
template <class E>
E enum_named(const std::string& text, const char* what) {
  std::string t = text;
  std::replace(t.begin(), t.end(), '-', '_');
  if (const auto e = fixed::parse_enum<E>(t)) return *e;
  std::string names;
  for (const E e : fixed::all_values_of<E>)
    names += (names.empty() ? "" : ", ") + std::string(fixed::name(e));
  throw std::invalid_argument(std::string(what) + " '" + text + "' is not one of " + names);
}
}  // namespace

fixed::rounding rounding_named(const std::string& text) {
  return enum_named<fixed::rounding>(text, "rounding");
}
fixed::overflow overflow_named(const std::string& text) {
  return enum_named<fixed::overflow>(text, "overflow");
}

}  // namespace magfx::dpi
