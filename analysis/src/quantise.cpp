// Quantisation of reference constants into a pipeline spec's formats.
#include "magfx/analysis/quantise.hpp"

#include <cmath>
#include <sstream>

namespace magfx::analysis {
namespace {

using fixed::qformat;

/// Quantises x to f, refusing (not saturating) a value outside the format.
std::int64_t quantise_one(double x, const qformat& f, const std::string& what, double& max_err,
                          double unit = 1.0) {
  if (!std::isfinite(x))
    throw fixed::spec_error(what + " = " + std::to_string(x) + " is not finite");
  const double scaled = x / unit;
  const double lo = std::ldexp(static_cast<double>(f.min_raw()), -f.frac);
  const double hi = std::ldexp(static_cast<double>(f.max_raw()), -f.frac);
  if (scaled < lo || scaled > hi) {
    std::ostringstream os;
    os << what << " = " << x << " does not fit " << f.name() << " (range " << lo * unit << " .. "
       << hi * unit << "): give the format more integer bits";
    throw fixed::spec_error(os.str());
  }
  const std::int64_t raw = fixed::from_double(scaled, f);
  max_err = std::max(max_err, std::abs(fixed::to_double(raw, f) - scaled));
  return raw;
}

double lsb_per_degree(int bits) {
  return std::ldexp(1.0, bits) / 360.0;
}

}  // namespace

std::string quantisation_report::text() const {
  std::ostringstream os;
  os << "  offset     max error " << offset_counts << " counts\n"
     << "  matrix     max error " << matrix_abs << "\n"
     << "  deviation  max error " << deviation_lsb << " heading LSB\n";
  return os.str();
}

fixed::pipeline_constants quantise(const fixed::pipeline_spec& spec, const reference_constants& r,
                                   quantisation_report* report) {
  spec.validate();
  quantisation_report rep;
  fixed::pipeline_constants k;
  for (int n = 0; n < spec.sensors; ++n) {
    const auto s = static_cast<std::size_t>(n);
    const ref::sensor_calibration& c = r.calibration[s];
    const std::string p = "sensor[" + std::to_string(n) + "].";
    for (int i = 0; i < 3; ++i)
      k.sensor[s].offset[static_cast<std::size_t>(i)] = quantise_one(
          c.offset[i], spec.offset, p + "offset[" + std::to_string(i) + "]", rep.offset_counts);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        k.sensor[s].matrix[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(j)] =
            quantise_one(c.matrix(i, j), spec.matrix,
                         p + "matrix[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                         rep.matrix_abs);
  }
  if (spec.deviation) {
    const double unit = 1.0 / lsb_per_degree(spec.heading_bits);  // degrees per heading LSB
    const std::array<double, 5> coef{r.deviation.A, r.deviation.B, r.deviation.C, r.deviation.D,
                                     r.deviation.E};
    for (std::size_t i = 0; i < 5; ++i)
      k.deviation[i] =
          quantise_one(coef[i], spec.deviation_coef, std::string("deviation.") + "ABCDE"[i],
                       rep.deviation_lsb, unit);
    k.declination = quantise_one(r.declination_deg, spec.deviation_coef, "declination",
                                 rep.deviation_lsb, unit);
  } else if (r.deviation.A != 0 || r.deviation.B != 0 || r.deviation.C != 0 || r.deviation.D != 0 ||
             r.deviation.E != 0 || r.declination_deg != 0) {
    throw fixed::spec_error(
        "spec " + spec.name +
        " has deviation disabled, but a deviation model or declination was given");
  }
  if (report != nullptr) *report = rep;
  return k;
}

reference_constants dequantise(const fixed::pipeline_spec& spec,
                               const fixed::pipeline_constants& k) {
  reference_constants r;
  for (int n = 0; n < spec.sensors; ++n) {
    const auto s = static_cast<std::size_t>(n);
    for (int i = 0; i < 3; ++i) {
      r.calibration[s].offset[i] =
          fixed::to_double(k.sensor[s].offset[static_cast<std::size_t>(i)], spec.offset);
      for (int j = 0; j < 3; ++j)
        r.calibration[s].matrix(i, j) = fixed::to_double(
            k.sensor[s].matrix[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(j)],
            spec.matrix);
    }
  }
  if (spec.deviation) {
    const double unit = 1.0 / lsb_per_degree(spec.heading_bits);
    auto deg = [&](std::int64_t raw) { return fixed::to_double(raw, spec.deviation_coef) * unit; };
    r.deviation = {deg(k.deviation[0]), deg(k.deviation[1]), deg(k.deviation[2]),
                   deg(k.deviation[3]), deg(k.deviation[4])};
    r.declination_deg = deg(k.declination);
  }
  return r;
}

}  // namespace magfx::analysis
