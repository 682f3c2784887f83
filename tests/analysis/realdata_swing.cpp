// A compass swing made from a shipped recording (data/sunsided-fullsphere): the recorded raw
// samples near level, their known headings from the recording's own calibration, read through a
// calibration with a hard- and soft-iron error that the swing must correct. The error of such a
// calibration on a level compass is a semicircular plus quadrantal deviation, which is what eq. 4
// models, so the swing removes most of it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/ref/datasets.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/heading_pipeline.hpp"
#include "magfx/ref/swing_io.hpp"

using namespace magfx;

TEST(SwingRealData, swing_from_the_sunsided_recording_removes_a_calibration_error) {
  const ref::recording rec =
      ref::load_sunsided(std::string(MAGFX_DATA_DIR) + "/sunsided-fullsphere");
  const ref::sensor_calibration good = analysis::fit_recording(rec);
  const ref::heading_pipeline truth({good, {}, 0.0, std::nullopt});
  // The swing's calibration: hard iron off by 4 % of the field along x and y, a 3 % gain error.
  ref::sensor_calibration off = good;
  off.offset += ref::vec3(0.04, -0.03, 0.0) * good.field_radius;
  off.matrix = off.matrix * ref::vec3(1.03, 0.98, 1.0).asDiagonal();
  // The level samples (|pitch|, |roll| < 5 degrees) with their known heading.
  constexpr double deg = std::numbers::pi / 180.0;
  std::ostringstream os;
  os.precision(17);
  os << "known_deg,x,y,z,ax,ay,az\n";
  std::size_t level = 0;
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    const ref::attitude_angles a = rec.attitude(i);
    if (std::abs(a.pitch) > 5 * deg || std::abs(a.roll) > 5 * deg) continue;
    const auto& s = rec.samples[i];
    const ref::vec3 f = s.accel_g(rec.accel_counts_per_g);
    os << truth.run_accel(s.mag_vector(), f).compass_heading_deg << ',' << s.mag[0] << ','
       << s.mag[1] << ',' << s.mag[2] << ',' << f.x() << ',' << f.y() << ',' << f.z() << '\n';
    ++level;
  }
  ASSERT_GE(level, 20U) << "too few level samples in the recording for a swing";
  std::istringstream in(os.str());
  const ref::swing_recording swing =
      ref::swing_from_table(ref::parse_column_table(in, "sunsided-swing"), off);
  ASSERT_EQ(swing.points.size(), level);
  double before = 0;
  for (const auto& p : swing.points) {
    const double e = ref::wrap_deg_signed(p.magnetic_deg - p.compass_deg);
    before += e * e;
  }
  before = std::sqrt(before / static_cast<double>(level));
  const ref::deviation_fit fit = ref::fit_deviation(swing.points);
  RecordProperty("level_samples", static_cast<int>(level));
  std::printf("level samples %zu: deviation RMS %.3f deg before the swing, %.3f deg after\n", level,
              before, fit.rms_residual_deg);
  EXPECT_GT(before, 1.0);  // the wrong calibration costs degrees
  EXPECT_LT(fit.rms_residual_deg, before / 4);
}
