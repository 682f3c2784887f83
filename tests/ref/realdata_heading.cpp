// Real-data test of tilt compensation and heading on the sunsided full-sphere recording
// (HMC5883L magnetometer at 75 Hz, MPU6050 accelerometer at 100 Hz, separate time stamps).
//
// The recording, its axis mapping to ours and its pairing rule (nearest accelerometer sample within
// 10 ms) come from the one loader, magfx/ref/datasets.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "magfx/ref/attitude.hpp"
#include "magfx/ref/datasets.hpp"
#include "magfx/ref/fit.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/tilt.hpp"

using namespace magfx::ref;

namespace {
struct Paired {
  double t;
  vec3 mag;    // raw, our axes
  vec3 accel;  // specific force in g, our axes
};

struct Recording {
  std::vector<Paired> samples;
  sensor_calibration cal;
};

const Recording& shipped_recording() {
  static const Recording r = [] {
    const magfx::ref::recording rec =
        load_sunsided(std::string(MAGFX_DATA_DIR) + "/sunsided-fullsphere");
    Recording out;
    for (const recorded_sample& s : rec.samples)
      out.samples.push_back({s.time_s, s.mag_vector(), s.accel_g(rec.accel_counts_per_g)});
    out.cal = fit(rec.mag_vectors(), fit_method::ellipsoid_lm).calibration;
    std::printf("%zu magnetometer samples paired with the accelerometer\n", out.samples.size());
    return out;
  }();
  return r;
}

// Mean direction and circular standard deviation sqrt(-2 ln R) of headings, degrees.
struct Circular {
  double mean_deg, sd_deg;
};
Circular circular(const std::vector<double>& deg) {
  double c = 0, s = 0;
  for (double d : deg) c += std::cos(deg2rad(d)), s += std::sin(deg2rad(d));
  const double n = static_cast<double>(deg.size());
  const double r = std::hypot(c, s) / n;
  return {wrap_deg(rad2deg(std::atan2(s, c))), rad2deg(std::sqrt(-2.0 * std::log(r)))};
}

bool quasi_static(const Paired& p) {
  return std::abs(p.accel.norm() - 1.0) < 0.03;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
}  // namespace

// The dip angle asin(Mz2 / |M2|) is the angle between the field and gravity: the same in every
// orientation. Through eq. 5 with the accelerometer's pitch and roll it must stay steady over the
// whole full-sphere recording; with the magnetometer's axes left unmapped it does not.
TEST(RealDataHeading, dip_angle_is_steady_in_every_orientation) {
  const Recording& r = shipped_recording();
  std::vector<double> dip, dip_unmapped;
  for (const Paired& p : r.samples) {
    if (!quasi_static(p)) continue;
    const attitude_angles a = attitude_from_accel(p.accel);
    const vec3 m2 = tilt_compensate(r.cal.apply(p.mag), a);
    dip.push_back(rad2deg(std::asin(m2.z() / m2.norm())));
    // The file's magnetometer axes taken as ours: calibrating the unmapped samples gives the
    // mapped calibrated field with y and z negated.
    const vec3 u2 = tilt_compensate(r.cal.apply(p.mag).cwiseProduct(vec3(1, -1, -1)), a);
    dip_unmapped.push_back(rad2deg(std::asin(u2.z() / u2.norm())));
  }
  std::printf(
      "%zu quasi-static samples: dip %.2f +- %.2f deg; unmapped magnetometer axes %.2f +- %.2f\n",
      dip.size(), mean(dip), sd(dip), mean(dip_unmapped), sd(dip_unmapped));
  ASSERT_GT(dip.size(), 1000u);
  EXPECT_LT(sd(dip), 3.0);
  EXPECT_GT(sd(dip_unmapped), 5.0 * sd(dip));
  // Field points down (northern hemisphere); the recording's site dip is in central-European range.
  EXPECT_GT(mean(dip), 55.0);
  EXPECT_LT(mean(dip), 75.0);
}

// From 25.5 s to 33.5 s the board is pitched through a full loop about its y axis ("around
// Y'left" in the recording's README) with the heading held: in the Z-X-Y convention a pitch loop
// keeps the heading, so tilt-compensated heading stays put while the raw heading sweeps round.
TEST(RealDataHeading, tilt_compensated_heading_is_steady_through_a_pitch_loop) {
  const Recording& r = shipped_recording();
  std::vector<double> comp, uncomp;
  double pmin = 1e9, pmax = -1e9;
  for (const Paired& p : r.samples) {
    if (p.t < 25.5 || p.t > 33.5) continue;
    const attitude_angles a = attitude_from_accel(p.accel);
    const vec3 m1 = r.cal.apply(p.mag);
    comp.push_back(heading_deg(tilt_compensate(m1, a)));
    uncomp.push_back(heading_deg(m1));
    pmin = std::min(pmin, rad2deg(a.pitch));
    pmax = std::max(pmax, rad2deg(a.pitch));
  }
  const Circular c = circular(comp), u = circular(uncomp);
  std::printf(
      "pitch loop %.1f..%.1f deg, %zu samples: compensated heading %.1f +- %.1f deg, "
      "uncompensated %.1f +- %.1f deg\n",
      pmin, pmax, comp.size(), c.mean_deg, c.sd_deg, u.mean_deg, u.sd_deg);
  ASSERT_GT(comp.size(), 300u);
  EXPECT_GT(pmax - pmin, 300.0);  // the loop is really there
  EXPECT_LT(c.sd_deg, 15.0);
  EXPECT_GT(u.sd_deg, 4.0 * c.sd_deg);
}

// The first 3.6 s (before the spin about z starts) are held nearly level and still. The
// accelerometer is noisy here (|a| wanders by +-4 %), and at 65 degrees of dip a tilt error e moves
// the heading by up to tan(dip) e ~ 2 e, so the per-sample compensated heading jitters by several
// degrees; averaging the accelerometer over +-12 samples (+-0.16 s) must make it steady.
TEST(RealDataHeading, level_still_period_gives_a_stable_heading_with_averaged_accelerometer) {
  const Recording& r = shipped_recording();
  std::vector<double> raw_accel, averaged;
  const std::size_t half = 12;
  for (std::size_t i = half; i + half < r.samples.size() && r.samples[i].t < 3.6; ++i) {
    vec3 mean_accel = vec3::Zero();
    for (std::size_t j = i - half; j <= i + half; ++j) mean_accel += r.samples[j].accel;
    const vec3 m1 = r.cal.apply(r.samples[i].mag);
    raw_accel.push_back(heading_deg(tilt_compensate(m1, attitude_from_accel(r.samples[i].accel))));
    averaged.push_back(heading_deg(tilt_compensate(m1, attitude_from_accel(mean_accel))));
  }
  const Circular a = circular(raw_accel), b = circular(averaged);
  std::printf(
      "still period, %zu samples: heading %.2f +- %.2f deg per-sample accelerometer, "
      "%.2f +- %.2f deg averaged\n",
      averaged.size(), a.mean_deg, a.sd_deg, b.mean_deg, b.sd_deg);
  ASSERT_GT(averaged.size(), 200u);
  EXPECT_LT(b.sd_deg, 3.0);
  EXPECT_LT(b.sd_deg, a.sd_deg);
  EXPECT_LT(std::abs(wrap_deg_signed(a.mean_deg - b.mean_deg)), 2.0);  // averaging adds no bias
}
