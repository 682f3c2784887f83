// Calibration, recording and error-bound inputs of `magfx vectors` (through magfx::ref and
// magfx::analysis).
#include "magfx/vectors/inputs_io.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "magfx/analysis/error_budget.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/ref/calibration_json.hpp"
#include "magfx/ref/deviation_json.hpp"
#include "magfx/ref/samples_io.hpp"

#ifndef MAGFX_VECTORS_DATA_DIR
#define MAGFX_VECTORS_DATA_DIR "data"
#endif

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

/// t, x, y, z rows of a "t_s,x,y,z" CSV.
std::vector<std::array<double, 4>> read_txyz(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::vector<std::array<double, 4>> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1 || line.empty()) continue;  // header t_s,x,y,z
    std::array<double, 4> r{};
    std::stringstream ss(line);
    std::string field;
    for (std::size_t i = 0; i < 4; ++i) {
      if (!std::getline(ss, field, ','))
        throw std::runtime_error(path + ":" + std::to_string(n) + ": expected 4 fields, found " +
                                 std::to_string(i));
      char* end = nullptr;
      r[i] = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || !std::isfinite(r[i]))
        throw std::runtime_error(path + ":" + std::to_string(n) + ": field " +
                                 std::to_string(i + 1) + ": '" + field +
                                 "' is not a finite number");
    }
    rows.push_back(r);
  }
  if (rows.empty()) throw std::runtime_error(path + ": no samples");
  return rows;
}

std::int64_t whole_count(double v, double scale, const std::string& where) {
  const double c = v * scale;
  const double r = std::nearbyint(c);
  if (std::abs(c - r) > 1e-3)
    throw std::runtime_error(where + ": " + std::to_string(v) + " is not a whole count (" +
                             std::to_string(c) + ")");
  return static_cast<std::int64_t>(r);
}

}  // namespace

recording load_recording(const fixed::pipeline_spec& spec, const std::string& in,
                         const std::string& accel) {
  recording rec;
  rec.accel_counts_bits = 16;
  if (in.empty()) {
    const std::string dir = std::string(MAGFX_VECTORS_DATA_DIR) + "/sunsided-fullsphere/";
    const std::string mp = dir + "hmc5883l_compass.csv", ap = dir + "mpu6050_accelerometer.csv";
    const auto mag = read_txyz(mp), acc = read_txyz(ap);
    std::size_t j = 0;
    for (std::size_t i = 0; i < mag.size(); ++i) {
      while (j + 1 < acc.size() &&
             std::abs(acc[j + 1][0] - mag[i][0]) <= std::abs(acc[j][0] - mag[i][0]))
        ++j;
      recorded_sample s;
      for (std::size_t a = 0; a < 3; ++a) {
        const std::string where =
            mp + ":" + std::to_string(i + 2) + ": field " + std::to_string(a + 2);
        const std::int64_t c = whole_count(mag[i][a + 1], 1090.0, where);
        s.mag[a] = spec.mag_bits >= 12 ? c * (std::int64_t{1} << (spec.mag_bits - 12))
                                       : c >> (12 - spec.mag_bits);
        s.accel[a] =
            whole_count(acc[j][a + 1], 16384.0,
                        ap + ":" + std::to_string(j + 2) + ": field " + std::to_string(a + 2));
      }
      s.has_accel = true;
      rec.samples.push_back(s);
    }
    rec.source = "data/sunsided-fullsphere/hmc5883l_compass.csv (x 1090 counts/G, x 2^" +
                 std::to_string(spec.mag_bits - 12) +
                 ") with mpu6050_accelerometer.csv "
                 "(x 16384 counts/g, nearest in time)";
    return rec;
  }
  const std::vector<ref::Vec3> mag = ref::read_samples(in);
  std::vector<ref::Vec3> acc;
  if (!accel.empty()) {
    acc = ref::read_samples(accel);
    if (acc.size() != mag.size())
      throw std::runtime_error(accel + " has " + std::to_string(acc.size()) + " samples but " + in +
                               " has " + std::to_string(mag.size()) +
                               ": they must match line for line");
  }
  for (std::size_t i = 0; i < mag.size(); ++i) {
    recorded_sample s;
    for (int a = 0; a < 3; ++a) {
      const auto k = static_cast<std::size_t>(a);
      s.mag[k] = whole_count(
          mag[i][a], 1.0,
          in + ": sample " + std::to_string(i + 1) + ": field " + std::to_string(a + 1));
      if (!acc.empty())
        s.accel[k] = whole_count(
            acc[i][a], 1.0,
            accel + ": sample " + std::to_string(i + 1) + ": field " + std::to_string(a + 1));
    }
    s.has_accel = !acc.empty();
    rec.samples.push_back(s);
  }
  rec.source = in + (accel.empty() ? " (level attitude)" : " with " + accel);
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
    const ref::Mat3& m = rc.calibration[static_cast<std::size_t>(n)].matrix;
    // Singular values are the square roots of the eigenvalues of M^T M (ascending).
    const Eigen::SelfAdjointEigenSolver<ref::Mat3> eig(m.transpose() * m, Eigen::EigenvaluesOnly);
    const ref::Vec3 ev = eig.eigenvalues();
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
      "inclination <= 75 degrees (H >= " +
      std::to_string(c.h_min_counts) +
      " counts); corner records outside it (zero or tiny fields, clipped readings) are "
      "bit-exact checks only";
  return e;
}

}  // namespace magfx::vectors
