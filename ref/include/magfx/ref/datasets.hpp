// Loaders of the recordings shipped in data/ (data/README.md), one per dataset, each with its axis
// mapping to ours (x forward, y right, z down) and its pairing rule.
//
// sunsided-fullsphere (data/sunsided-fullsphere/SET2_README.md). HMC5883L magnetometer at 75 Hz
// in gauss at its default gain (1090 counts/gauss, 12-bit counts; every value is checked to be a
// whole count) and MPU6050 accelerometer at 100 Hz in g (16384 counts/g, 16-bit counts), each with
// its own time stamps. Axes: x forward, y left, z up for both parts, and the accelerometer reads
// the gravity direction, not the specific force (level it reads (0, 0, -1) with z up); the data
// agree: whenever gravity lies along an axis, the magnetometer's large downward field component
// lies along the same axis with the same sign. Mapped to ours that is a 180-degree rotation about
// x:
//   magnetometer:  ours = ( x, -y, -z)
//   accelerometer: gravity in our axes = (x, -y, -z), so specific force = (-x, y, z)
// Pairing: each magnetometer sample takes the accelerometer sample nearest in time (the later one
// on a tie) and is dropped when that is more than 10 ms away (7741 of 8190 samples are kept).
//
// bazhin (data/bazhin/mag_out.txt): 347 magnetometer samples in counts, `x y z` per line, no time
// stamps and no accelerometer (attitude level); axes taken as ours.
#pragma once

#include <string>

#include "magfx/ref/recording.hpp"
#include "magfx/ref/share_dir.hpp"  // the shipped files' location

namespace magfx::ref {

/// The widest gap between a magnetometer sample and the accelerometer sample paired with it.
inline constexpr double max_pairing_gap_s = 0.010;

/// data/sunsided-fullsphere from its folder `dir` (see the file comment). Throws
/// std::runtime_error naming file, line and value for a malformed file or a value that is not a
/// whole count, and when fewer than 100 samples pair.
recording load_sunsided(const std::string& dir);

/// data/bazhin/mag_out.txt from its path. Throws std::runtime_error naming file, line and value
/// for a malformed file or a value that is not an integer.
recording load_bazhin(const std::string& path);

/// A recording from magnetometer counts `mag_path` (x y z per line, whole numbers, mag_bits wide,
/// axes ours) and optionally accelerometer counts `accel_path` (specific force, accel_bits wide,
/// 2^(accel_bits-2) counts per g, same number of lines); without it the attitude is level.
recording load_count_files(const std::string& mag_path, const std::string& accel_path, int mag_bits,
                           int accel_bits);

}  // namespace magfx::ref
