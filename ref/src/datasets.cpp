// Loaders of the shipped recordings (data/README.md) and of count files, on read_samples.
#include "magfx/ref/datasets.hpp"

#include <cmath>
#include <stdexcept>

#include "magfx/ref/samples_io.hpp"

namespace magfx::ref {
namespace {

/// v * scale as an integer; refused (naming `where`) unless within 1e-3 of one.
std::int64_t whole_count(double v, double scale, const std::string& where) {
  const double c = v * scale;
  const double r = std::nearbyint(c);
  if (std::abs(c - r) > 1e-3)
    throw std::runtime_error(where + ": " + std::to_string(v) + " is not a whole count (" +
                             std::to_string(c) + ")");
  return static_cast<std::int64_t>(r);
}

/// The three axes of `v` (already in our axes) as whole counts at `scale` counts per unit.
std::array<std::int64_t, 3> counts(const vec3& v, double scale, const std::string& where) {
  std::array<std::int64_t, 3> c{};
  for (int a = 0; a < 3; ++a)
    c[static_cast<std::size_t>(a)] =
        whole_count(v[a], scale, where + ": field " + std::to_string(a + 1));
  return c;
}

/// Index of the sample of `acc` nearest in time to t, starting the search at `j` (the times of
/// successive calls do not decrease); the later one on a tie.
std::size_t nearest_from(const std::vector<stamped_sample>& acc, std::size_t j, double t) {
  while (j + 1 < acc.size() && std::abs(acc[j + 1].time_s - t) <= std::abs(acc[j].time_s - t)) ++j;
  return j;
}

}  // namespace

recording load_sunsided(const std::string& dir) {
  constexpr double mag_counts_per_gauss = 1090.0;  // HMC5883L at its default gain
  const std::string mag_path = dir + "/hmc5883l_compass.csv";
  const std::string accel_path = dir + "/mpu6050_accelerometer.csv";
  const std::vector<stamped_sample> mag = read_stamped_samples(mag_path);
  const std::vector<stamped_sample> acc = read_stamped_samples(accel_path);
  recording r;
  r.name = "sunsided-fullsphere";
  r.source =
      "data/sunsided-fullsphere/hmc5883l_compass.csv (x 1090 counts/G, axes (x, -y, -z)) with "
      "mpu6050_accelerometer.csv (x 16384 counts/g, specific force (-x, y, z), nearest in time "
      "within 10 ms)";
  r.mag_bits = 12;
  r.accel_bits = 16;
  r.accel_counts_per_g = 16384.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < mag.size(); ++i) {
    const stamped_sample& m = mag[i];
    j = nearest_from(acc, j, m.time_s);
    if (std::abs(acc[j].time_s - m.time_s) > max_pairing_gap_s) continue;
    const vec3& a = acc[j].value;
    recorded_sample s;
    s.time_s = m.time_s;
    // Line numbers: the header is line 1 (read_stamped_samples refuses a file without one).
    s.mag = counts(vec3(m.value.x(), -m.value.y(), -m.value.z()), mag_counts_per_gauss,
                   mag_path + ":" + std::to_string(i + 2));
    s.accel = counts(vec3(-a.x(), a.y(), a.z()), r.accel_counts_per_g,
                     accel_path + ":" + std::to_string(j + 2));
    s.has_accel = true;
    r.samples.push_back(s);
  }
  if (r.samples.size() < 100) throw std::runtime_error(dir + ": fewer than 100 paired samples");
  return r;
}

recording load_bazhin(const std::string& path) {
  recording r = load_count_files(path, "", 16, 16);
  r.name = "bazhin";
  r.source = "data/bazhin/mag_out.txt (counts, level attitude)";
  return r;
}

recording load_count_files(const std::string& mag_path, const std::string& accel_path, int mag_bits,
                           int accel_bits) {
  const std::vector<vec3> mag = read_samples(mag_path);
  std::vector<vec3> acc;
  if (!accel_path.empty()) {
    acc = read_samples(accel_path);
    if (acc.size() != mag.size())
      throw std::runtime_error(accel_path + " has " + std::to_string(acc.size()) + " samples but " +
                               mag_path + " has " + std::to_string(mag.size()) +
                               ": they must match line for line");
  }
  recording r;
  r.name = mag_path;
  r.source = mag_path + (accel_path.empty() ? " (level attitude)" : " with " + accel_path);
  r.mag_bits = mag_bits;
  r.accel_bits = accel_bits;
  r.accel_counts_per_g = std::ldexp(1.0, accel_bits - 2);
  for (std::size_t i = 0; i < mag.size(); ++i) {
    recorded_sample s;
    s.mag = counts(mag[i], 1.0, mag_path + ": sample " + std::to_string(i + 1));
    if (!acc.empty())
      s.accel = counts(acc[i], 1.0, accel_path + ": sample " + std::to_string(i + 1));
    s.has_accel = !acc.empty();
    r.samples.push_back(s);
  }
  return r;
}

}  // namespace magfx::ref
