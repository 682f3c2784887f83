// Compass-swing recordings (swing_io.hpp).
#include "magfx/ref/swing_io.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "magfx/ref/heading_pipeline.hpp"

namespace magfx::ref {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// The columns of `names`, all present (true), none present (false), or a refusal naming them.
bool all_or_none(const column_table& t, const std::vector<std::string>& names,
                 std::vector<std::size_t>& at) {
  at.clear();
  for (const std::string& n : names)
    if (t.has(n)) at.push_back(t.find(n));
  if (at.empty()) return false;
  if (at.size() == names.size()) return true;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::runtime_error(t.name + ": header names some but not all of the columns " + list);
}

std::size_t required(const column_table& t, const std::string& column, const std::string& why) {
  if (!t.has(column))
    throw std::runtime_error(t.name + ": header has no column " + column + " (" + why + ")");
  return t.find(column);
}

/// CK of every row of a raw swing through the reference pipeline.
std::vector<double> compass_readings(const column_table& t, const sensor_calibration& cal) {
  std::vector<std::size_t> mag, angles, accel;
  all_or_none(t, {"x", "y", "z"}, mag);
  const bool has_angles = all_or_none(t, {"pitch_deg", "roll_deg"}, angles);
  const bool has_accel = all_or_none(t, {"ax", "ay", "az"}, accel);
  if (has_angles && has_accel)
    throw std::runtime_error(t.name +
                             ": give the attitude as pitch_deg, roll_deg or as ax, ay, "
                             "az, not both");
  const heading_pipeline pipeline({cal, {}, 0.0, std::nullopt});
  std::vector<double> ck;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const std::vector<double>& r = t.rows[i];
    const vec3 raw(r[mag[0]], r[mag[1]], r[mag[2]]);
    if (has_accel) {
      const vec3 f(r[accel[0]], r[accel[1]], r[accel[2]]);
      if (f.norm() == 0.0)
        throw std::runtime_error(t.name + ":" + std::to_string(t.lines[i]) +
                                 ": specific force ax, ay, az is zero (no attitude)");
      ck.push_back(pipeline.run_accel(raw, f).compass_heading_deg);
    } else {
      const attitude_angles att =
          has_angles ? attitude_angles{r[angles[0]] * deg, r[angles[1]] * deg} : attitude_angles{};
      ck.push_back(pipeline.run(raw, att).compass_heading_deg);
    }
  }
  return ck;
}

}  // namespace

const char* to_string(swing_format format) {
  return format == swing_format::raw ? "raw" : "pairs";
}

swing_recording swing_from_table(const column_table& t,
                                 const std::optional<sensor_calibration>& calibration) {
  swing_recording s;
  const std::size_t known = required(t, "known_deg", "the known magnetic heading, degrees");
  std::vector<std::size_t> mag;
  const bool raw = all_or_none(t, {"x", "y", "z"}, mag);
  if (raw == t.has("measured_deg"))
    throw std::runtime_error(t.name +
                             ": header must name either measured_deg (pairs) or x, y, "
                             "z (raw samples), " +
                             std::string(raw ? "not both" : "found neither"));
  std::vector<double> ck;
  if (raw) {
    if (!calibration)
      throw std::runtime_error(t.name + ": raw magnetometer samples need a calibration (--calib)");
    s.format = swing_format::raw;
    ck = compass_readings(t, *calibration);
  } else {
    const std::size_t measured = t.find("measured_deg");
    for (const auto& r : t.rows) ck.push_back(r[measured]);
  }
  for (std::size_t i = 0; i < t.rows.size(); ++i) s.points.push_back({ck[i], t.rows[i][known]});
  return s;
}

swing_recording read_swing(const std::string& path,
                           const std::optional<sensor_calibration>& calibration) {
  return swing_from_table(read_column_table(path), calibration);
}

}  // namespace magfx::ref
