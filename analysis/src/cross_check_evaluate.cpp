// The cross-check's per-sample evaluation: both models on one sample, compared stage by stage.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "cross_check_detail.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/ref/heading.hpp"

namespace magfx::analysis::detail {
namespace {

using fixed::pipeline_spec;
constexpr double deg = std::numbers::pi / 180.0;

double angle_err_lsb(std::uint64_t a, int bits, double ref_deg) {
  return ref::wrap_deg_signed(fixed::angle_to_degrees(a, bits) - ref_deg) * std::ldexp(1.0, bits) /
         360.0;
}

void compare(const pipeline_spec& s, const fixed::pipeline_stages& st, const ref::vec3& cal,
             double lx, double ly, double ck_deg, double hd_deg, stage_errors& e) {
  const double cu = std::ldexp(1.0, -s.calibrated.frac), lu = std::ldexp(1.0, -s.level.frac);
  const ref::vec3 fc(static_cast<double>(st.calibrated[0]) * cu,
                     static_cast<double>(st.calibrated[1]) * cu,
                     static_cast<double>(st.calibrated[2]) * cu);
  e.calibrated.add((fc - cal).norm());
  e.level.add(std::hypot(static_cast<double>(st.level_x) * lu - lx,
                         static_cast<double>(st.level_y) * lu - ly));
  e.magnetic.add(angle_err_lsb(st.magnetic_heading, s.heading_bits, ck_deg));
  e.heading.add(angle_err_lsb(st.heading, s.heading_bits, hd_deg));
}

std::uint64_t hash_stages(std::uint64_t h, const fixed::pipeline_stages& st) {
  auto mix = [&h](std::int64_t v) {
    h ^= static_cast<std::uint64_t>(v);
    h *= 0x100000001B3ULL;
  };
  for (auto v : st.calibrated) mix(v);
  mix(static_cast<std::int64_t>(st.pitch));
  mix(static_cast<std::int64_t>(st.roll));
  for (auto v : {st.cos_pitch, st.sin_pitch, st.cos_roll, st.sin_roll, st.sin_roll_sin_pitch,
                 st.sin_roll_cos_pitch, st.rotated_z, st.level_x, st.level_y, st.correction})
    mix(v);
  mix(static_cast<std::int64_t>(st.magnetic_heading));
  mix(static_cast<std::int64_t>(st.heading));
  return h;
}

/// The end-to-end comparisons of a simulated sample against its truth.
void compare_with_truth(const pipeline_spec& s, const models& m, const sample_case& c,
                        const fixed::pipeline_stages& st, double datapath_err,
                        cross_check_result& r) {
  const double ck = c.ck_true_deg * deg;
  const double lx = c.h_true * std::cos(ck), ly = -c.h_true * std::sin(ck);
  compare(s, st, c.body, lx, ly, c.ck_true_deg, c.heading_true_deg, r.fixed_truth);
  const ref::stage_outputs t = models::run(m.ref_exact, c, c.att_true);
  stage_errors& e = r.ref_truth;
  e.calibrated.add((t.calibrated - c.body).norm());
  e.level.add(std::hypot(t.level[0] - lx, t.level[1] - ly));
  const double lsb_per_deg = std::ldexp(1.0, s.heading_bits) / 360.0;
  e.magnetic.add(ref::wrap_deg_signed(t.compass_heading_deg - c.ck_true_deg) * lsb_per_deg);
  e.heading.add(ref::wrap_deg_signed(t.true_heading_deg - c.heading_true_deg) * lsb_per_deg);
  const auto bin =
      static_cast<std::size_t>(std::clamp(static_cast<int>(c.heading_true_deg), 0, 359));
  r.datapath_by_heading[bin] = std::max(r.datapath_by_heading[bin], datapath_err);
  r.truth_by_heading[bin] =
      std::max(r.truth_by_heading[bin],
               std::abs(angle_err_lsb(st.heading, s.heading_bits, c.heading_true_deg)));
}

}  // namespace

void set_attitude(const pipeline_spec& s, const ref::attitude_angles& a, sample_case& c) {
  const int w = s.attitude_bits;
  c.in.pitch = fixed::angle_from_degrees(ref::rad2deg(a.pitch), w);
  c.in.roll = fixed::angle_from_degrees(ref::rad2deg(a.roll), w);
  const double turn = 2.0 * std::numbers::pi;
  c.att_q = {std::ldexp(static_cast<double>(fixed::signed_angle(c.in.pitch, w)) * turn, -w),
             std::ldexp(static_cast<double>(fixed::signed_angle(c.in.roll, w)) * turn, -w)};
}

void set_accel(const pipeline_spec& s, const ref::vec3& f, sample_case& c) {
  c.accel = true;
  for (int i = 0; i < 3; ++i)
    c.in.accel[static_cast<std::size_t>(i)] = std::llround(std::ldexp(f[i], s.accel_bits - 2));
  const ref::vec3 counts(static_cast<double>(c.in.accel[0]), static_cast<double>(c.in.accel[1]),
                         static_cast<double>(c.in.accel[2]));
  c.att_q = ref::attitude_from_accel(counts);
}

models::models(const pipeline_spec& s, const reference_constants& rc)
    : fixed(s, quantise(s, rc)),
      ref_dq(to_config(dequantise(s, fixed.constants()))),
      ref_exact(to_config(rc)) {
  fixed.attach_telemetry(&telemetry);
}

ref::pipeline_config models::to_config(const reference_constants& r) const {
  ref::pipeline_config c{r.calibration[0], r.deviation, r.declination_deg, std::nullopt};
  if (fixed.spec().sensors == 2) c.second_sensor = r.calibration[1];
  return c;
}

ref::stage_outputs models::run(const ref::heading_pipeline& p, const sample_case& c,
                               const ref::attitude_angles& att) {
  return p.config().second_sensor ? p.run_dual(c.raw, c.raw2, att) : p.run(c.raw, att);
}

void evaluate(const pipeline_spec& s, const models& m, const budget_model& bm, const sample_case& c,
              cross_check_result& r, std::uint64_t& hash) {
  evaluate(s, m, bm, c, m.fixed.run(c.in), r, hash);
}

void evaluate(const pipeline_spec& s, const models& m, const budget_model& bm, const sample_case& c,
              const fixed::pipeline_stages& st, cross_check_result& r, std::uint64_t& hash) {
  hash = hash_stages(hash, st);
  const ref::stage_outputs a = models::run(m.ref_dq, c, c.att_q);
  const ref::stage_outputs b = models::run(m.ref_exact, c, c.att_q);
  compare(s, st, a.calibrated, a.level[0], a.level[1], a.compass_heading_deg, a.true_heading_deg,
          r.datapath);
  compare(s, st, b.calibrated, b.level[0], b.level[1], b.compass_heading_deg, b.true_heading_deg,
          r.implementation);
  const double err = std::abs(angle_err_lsb(st.heading, s.heading_bits, a.true_heading_deg));
  const double bound =
      bm.at(std::hypot(a.level[0], a.level[1]), a.calibrated.norm(), budget_scope::datapath)
          .heading_lsb;
  if (err > bound) ++r.bound_violations;
  r.worst_bound_ratio = std::max(r.worst_bound_ratio, err / bound);
  for (std::size_t bit = 0; bit < r.status_counts.size(); ++bit)
    r.status_counts[bit] += (st.status >> bit) & 1U;
  const bool clear =
      (st.status & fixed::status_mask(fixed::status_bit::weak_horizontal_field)) == 0;
  if (clear) r.worst_clear_datapath_lsb = std::max(r.worst_clear_datapath_lsb, err);
  ++r.evaluated;
  if (c.has_truth) {
    compare_with_truth(s, m, c, st, err, r);
    if (clear)
      r.worst_clear_truth_lsb =
          std::max(r.worst_clear_truth_lsb,
                   std::abs(angle_err_lsb(st.heading, s.heading_bits, c.heading_true_deg)));
  }
}

void collect_telemetry(const fixed::overflow_telemetry& t, cross_check_result& r) {
  for (const fixed::overflow_site* site : t.sites()) {
    site_counts& c = r.overflow[site->name];
    c.samples += site->samples;
    c.saturations += site->saturations;
    c.wraps += site->wraps;
  }
}

cross_check_result empty_result(const pipeline_spec& s) {
  cross_check_result r;
  r.spec_name = s.name;
  r.heading_bits = s.heading_bits;
  return r;
}

}  // namespace magfx::analysis::detail
