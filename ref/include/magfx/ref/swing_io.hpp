// Compass-swing recordings, the input of `magfx swing` (docs/swing.md): one known magnetic heading
// per line with either the compass reading taken there or the raw sensor samples it came from.
// The header names the columns (any order, case-insensitive, other columns ignored):
//   pairs: known_deg, measured_deg                 (degrees: MK and the compass reading CK)
//   raw:   known_deg, x, y, z [, pitch_deg, roll_deg | , ax, ay, az]
// Raw samples become compass readings CK through the reference pipeline with a calibration
// (eq. 7 -> 5 -> 6, no deviation, no declination): attitude from pitch_deg/roll_deg, or from the
// specific force ax, ay, az (any unit), or level when neither is present.
//
//   swing_recording s = read_swing("swing.csv", calibration);   // calibration: raw format only
//   deviation_fit f = fit_deviation(s.points);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "magfx/ref/calibration.hpp"
#include "magfx/ref/deviation.hpp"
#include "magfx/ref/samples_io.hpp"

namespace magfx::ref {

/// Which of the two formats a swing file holds.
enum class swing_format { pairs, raw };
/// "pairs" or "raw".
const char* to_string(swing_format format);

/// A swing: its observations in file order.
struct swing_recording {
  swing_format format = swing_format::pairs;
  std::vector<swing_point> points;
};

/// The swing in `table`. Throws std::runtime_error naming the file (and line and column for a
/// value) for a header with neither measured_deg nor x, y, z, a raw file without `calibration`,
/// half an attitude (pitch_deg without roll_deg, or two of ax, ay, az), and a zero specific force.
swing_recording swing_from_table(const column_table& table,
                                 const std::optional<sensor_calibration>& calibration);
/// read_column_table(path), then swing_from_table.
swing_recording read_swing(const std::string& path,
                           const std::optional<sensor_calibration>& calibration);

}  // namespace magfx::ref
