// Calibration, recording and error-bound inputs of `magfx vectors` (through magfx::ref and
// magfx::analysis).
#include "magfx/vectors/inputs_io.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "magfx/analysis/error_budget.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/ref/calibration_json.hpp"
#include "magfx/ref/datasets.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "magfx/ref/share_dir.hpp"

namespace magfx::vectors {

fixed::pipeline_constants constants_from_files(const fixed::pipeline_spec& spec,
                                               const std::string& calib_path,
                                               const std::string& deviation_path,
                                               double declination_deg) {
  analysis::reference_constants rc;
  rc.calibration[0] = rc.calibration[1] = ref::read_calibration_json(calib_path);
  if (!deviation_path.empty()) rc.deviation = ref::read_deviation_json(deviation_path);
  rc.declination_deg = declination_deg;
  try {
    return analysis::quantise(spec, rc);
  } catch (const std::exception& e) {
    throw std::runtime_error(calib_path + ": " + e.what());
  }
}

namespace {

/// The recording's magnetometer counts rescaled to `bits` (times 2^(bits - rec.mag_bits), or
/// shifted right, rounding down, when narrower).
void rescale_mag(ref::recording& rec, int bits) {
  const int shift = bits - rec.mag_bits;
  for (ref::recorded_sample& s : rec.samples)
    for (std::int64_t& c : s.mag) c = shift >= 0 ? c * (std::int64_t{1} << shift) : c >> -shift;
  if (shift != 0) rec.source += " (x 2^" + std::to_string(shift) + ")";
  rec.mag_bits = bits;
}

}  // namespace

recording load_recording(const fixed::pipeline_spec& spec, const std::string& in,
                         const std::string& accel) {
  if (!in.empty()) return ref::load_count_files(in, accel, spec.mag_bits, 16);
  recording rec = ref::load_sunsided(ref::shipped_path("data/sunsided-fullsphere").string());
  rescale_mag(rec, spec.mag_bits);
  return rec;
}

error_bound pipeline_error_bound(const fixed::pipeline_spec& spec,
                                 const fixed::pipeline_constants& constants, std::string* text) {
  const analysis::reference_constants rc = analysis::dequantise(spec, constants);
  analysis::budget_conditions c;
  const double scale = std::ldexp(1.0, spec.mag_bits - 16);
  c.max_inclination_deg = 75.0;
  c.h_min_counts = 300.0 * scale * std::cos(75.0 * 3.14159265358979323846 / 180.0);
  c.max_field_counts = 30000.0 * scale;
  double norm = 0, inv_norm = 0;
  for (int n = 0; n < spec.sensors; ++n) {
    const ref::mat3& m = rc.calibration[static_cast<std::size_t>(n)].matrix;
    // Singular values are the square roots of the eigenvalues of M^T M (ascending).
    const Eigen::SelfAdjointEigenSolver<ref::mat3> eig(m.transpose() * m, Eigen::EigenvaluesOnly);
    const ref::vec3 ev = eig.eigenvalues();
    norm = std::max(norm, std::sqrt(ev(2)));
    inv_norm = std::max(inv_norm, 1.0 / std::sqrt(ev(0)));
  }
  c.matrix_norm = norm;
  c.matrix_inv_norm = inv_norm;
  c.deviation = rc.deviation;
  c.declination_deg = rc.declination_deg;
  const analysis::error_budget b = analysis::analyse(spec, c);
  if (text != nullptr) *text = analysis::budget_text(b);
  error_bound e;
  e.known = true;
  e.lsb = b.datapath.heading_lsb;
  e.degrees = b.datapath.heading_lsb * b.lsb_deg;
  e.output = "heading";
  // The text is part of the committed golden manifests (format magfx-vectors/1), so it keeps the
  // name analysis::analyse had when they were made.
  e.source =
      "pipeline::analyse (docs/error-budget.md), datapath scope: fixed vs the reference "
      "on the same inputs and constants";
  e.note =
      "worst case over the envelope: |field| 300..30000 counts x 2^(mag_bits-16), "
      "inclination <= 75 degrees, status bit 4 clear (threshold H_min = " +
      std::to_string(c.h_min_counts) +
      " counts; the bound is taken at H = " + std::to_string(b.clear_h_datapath) +
      " counts, the weakest a sample with the bit clear can have); records with a status bit set "
      "(zero or tiny fields, clipped readings) are bit-exact checks only";
  return e;
}

}  // namespace magfx::vectors
