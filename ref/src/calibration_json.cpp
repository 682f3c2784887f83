// Calibration JSON files: writing (hand-formatted, round-trip exact numbers) and validated
// reading.
#include "magfx/ref/calibration_json.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <boost/json.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "magfx/ref/json_reader.hpp"
#include "magfx/ref/number_text.hpp"
#include "magfx/ref/output_file.hpp"

namespace magfx::ref {

namespace {
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

constexpr std::string_view calibration_keys[] = {
    "method",        "offset",           "matrix",  "field_radius", "residual_spread_pct",
    "fit_error_pct", "condition_number", "samples", "iterations",   "coverage"};

/// MR must be invertible and of the fits' scale (det(MR) = 1, so near the identity): a singular,
/// ill-conditioned or absurdly scaled matrix gives headings of 0 or NaN, never an error.
void check_matrix(const json_reader& rd, const mat3& m) {
  const Eigen::JacobiSVD<mat3> svd(m);
  const vec3 sigma = svd.singularValues();  // descending
  int rank = 0;
  for (int i = 0; i < 3; ++i) rank += sigma(i) > 1e-12 * sigma(0) && sigma(i) > 0 ? 1 : 0;
  if (rank < 3)
    rd.fail("matrix",
            "singular (rank " + std::to_string(rank) + " of 3): no calibration inverts it");
  const double condition = sigma(0) / sigma(2);
  if (condition > max_calibration_condition)
    rd.fail("matrix", "ill-conditioned (condition number " + shown_number(condition) + ", above " +
                          shown_number(max_calibration_condition) + ")");
  if (sigma(0) > max_calibration_gain || sigma(2) < 1 / max_calibration_gain)
    rd.fail("matrix",
            "singular values " + shown_number(sigma(2)) + " .. " + shown_number(sigma(0)) +
                " outside " + shown_number(1 / max_calibration_gain) + " .. " +
                shown_number(max_calibration_gain) + " (a fit gives det = 1, near the identity)");
}

}  // namespace

std::string calibration_to_json(const fit_result& r) {
  const sensor_calibration& c = r.calibration;
  std::ostringstream s;
  s << "{\n";
  s << "  \"method\": \"" << to_string(r.method) << "\",\n";
  s << "  \"offset\": [" << num(c.offset(0)) << ", " << num(c.offset(1)) << ", " << num(c.offset(2))
    << "],\n";
  s << "  \"matrix\": [\n";
  for (int i = 0; i < 3; ++i)
    s << "    [" << num(c.matrix(i, 0)) << ", " << num(c.matrix(i, 1)) << ", "
      << num(c.matrix(i, 2)) << "]" << (i < 2 ? "," : "") << "\n";
  s << "  ],\n";
  s << "  \"field_radius\": " << num(c.field_radius) << ",\n";
  s << "  \"residual_spread_pct\": " << num(r.quality.residual_spread_pct) << ",\n";
  s << "  \"fit_error_pct\": " << num(r.quality.fit_error_pct) << ",\n";
  s << "  \"coverage\": " << num(r.quality.coverage) << ",\n";
  s << "  \"condition_number\": " << num(r.quality.condition_number) << ",\n";
  s << "  \"samples\": " << r.quality.samples << ",\n";
  s << "  \"iterations\": " << r.iterations << "\n";
  s << "}\n";
  return s.str();
}

void write_calibration_json(const fit_result& result, const std::string& path) {
  write_file(path, calibration_to_json(result));
}

sensor_calibration parse_calibration_json(const std::string& text, const std::string& name) {
  const boost::json::value doc = parse_json(text, name);
  if (!doc.is_object()) throw std::runtime_error(name + ": expected a JSON object");
  const auto& o = doc.as_object();
  const json_reader rd(name);
  // A misspelt key ("matrx") would otherwise leave its value unread and the file half-taken.
  for (const auto& kv : o)
    if (std::find(std::begin(calibration_keys), std::end(calibration_keys), kv.key()) ==
        std::end(calibration_keys))
      rd.fail(std::string(kv.key()),
              "unknown key (a calibration has method, offset, matrix, "
              "field_radius and the fit's quality figures)");

  const auto& method = rd.at(o, "method");
  if (!method.is_string() || !parse_fit_method(std::string(method.as_string())))
    rd.fail("method", "expected \"six\", \"ellipsoid\" or \"ellipsoid-lm\", found " +
                          boost::json::serialize(method));

  sensor_calibration c;
  const auto& offset = rd.at(o, "offset");
  if (!offset.is_array() || offset.as_array().size() != 3)
    rd.fail("offset", "expected an array of 3 numbers");
  for (std::size_t i = 0; i < 3; ++i)
    c.offset(static_cast<Eigen::Index>(i)) = rd.finite_number(offset.as_array()[i], "offset");

  const auto& matrix = rd.at(o, "matrix");
  if (!matrix.is_array() || matrix.as_array().size() != 3)
    rd.fail("matrix", "expected 3 rows of 3 numbers");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& row = matrix.as_array()[i];
    if (!row.is_array() || row.as_array().size() != 3)
      rd.fail("matrix", "row " + std::to_string(i + 1) + ": expected 3 numbers");
    for (std::size_t k = 0; k < 3; ++k)
      c.matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
          rd.finite_number(row.as_array()[k], "matrix");
  }
  check_matrix(rd, c.matrix);

  c.field_radius = rd.finite_number(o, "field_radius");
  if (!(c.field_radius > 0)) rd.fail("field_radius", "must be positive");
  for (const char* key : {"residual_spread_pct", "fit_error_pct", "coverage", "condition_number",
                          "samples", "iterations"})
    if (const auto* v = o.if_contains(key)) rd.finite_number(*v, key);
  return c;
}

sensor_calibration read_calibration_json(const std::string& path) {
  return parse_calibration_json(read_text_file(path), path);
}

}  // namespace magfx::ref
