// The cross-check's simulated envelope: its bounds and budget conditions, and the sampling of one
// chunk (a sensor model drawn from the envelope, then samples through the simulator).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "cross_check_detail.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/simulator.hpp"
#include "magfx/ref/splitmix64.hpp"

namespace magfx::analysis {
namespace {

using fixed::pipeline_spec;
using ref::splitmix64;
constexpr double deg = std::numbers::pi / 180.0;

/// Seed of a dual-sensor spec's second sensor and simulator, from the first one's.
constexpr std::uint64_t second_sensor_salt = 0x5E2;

/// The sensors of one chunk and the exact constants that calibrate them.
struct chunk_sensors {
  ref::earth_field nominal;
  ref::sensor_model first, second;  // second = first for single-sensor specs
  reference_constants constants;
};

chunk_sensors draw_sensors(const pipeline_spec& s, const envelope& env, std::uint64_t cs) {
  ref::random_sensor_spec rs;
  rs.max_offset_frac = env.max_offset_frac;
  rs.max_soft_offdiag = env.max_soft_offdiag;
  rs.max_scale_dev = env.max_scale_dev;
  rs.max_misalignment_deg = env.max_misalignment_deg;
  rs.noise_frac = 0.0;
  rs.adc_bits = s.mag_bits;
  chunk_sensors c{{env.max_field_counts, 60.0, env.declination_deg}, {}, {}, {}};
  c.first = ref::random_sensor(rs, c.nominal, cs);
  c.first.adc_bits = s.mag_bits;
  c.first.full_scale = std::ldexp(1.0, s.mag_bits - 1);  // one count per field unit
  c.first.noise_sd = env.noise_counts;
  // Dual-sensor specs: a second, independently drawn sensor in the same body axes (its
  // misalignment is part of its calibration), seeing the same field; the vehicle's
  // antisymmetric field cancels exactly in the mean, so it is left out.
  const bool dual = s.sensors == 2;
  c.second =
      dual ? ref::random_sensor(rs, c.nominal, splitmix64(cs ^ second_sensor_salt)) : c.first;
  c.second.adc_bits = c.first.adc_bits;
  c.second.full_scale = c.first.full_scale;
  c.second.noise_sd = c.first.noise_sd;
  c.constants.calibration[0] = c.first.true_calibration(c.nominal);
  if (dual) c.constants.calibration[1] = c.second.true_calibration(c.nominal);
  c.constants.deviation = env.deviation;
  c.constants.declination_deg = env.declination_deg;
  return c;
}

/// The simulated readings of one situation as a sample case with its truth; false if an ADC axis
/// clipped.
bool simulate_sample(const pipeline_spec& s, const envelope& env, const chunk_sensors& sensors,
                     std::uint64_t sample_seed, double field, double incl, double ck,
                     const ref::attitude_angles& att, detail::sample_case& c) {
  const bool dual = s.sensors == 2;
  ref::sensor_simulator sim({field, incl, env.declination_deg}, sensors.first, sample_seed);
  const ref::sim_sample ss = sim.sample({ck * deg, att});
  ref::sim_sample ss2;
  if (dual) {
    ref::sensor_simulator sim2({field, incl, env.declination_deg}, sensors.second,
                               sample_seed ^ second_sensor_salt);
    ss2 = sim2.sample({ck * deg, att});
  }
  if (ss.clipped || (dual && ss2.clipped)) return false;
  for (int k = 0; k < 3; ++k) c.in.mag[0][static_cast<std::size_t>(k)] = std::llround(ss.raw[k]);
  c.raw = ss.raw;
  if (dual) {
    for (int k = 0; k < 3; ++k) c.in.mag[1][static_cast<std::size_t>(k)] = std::llround(ss2.raw[k]);
    c.raw2 = ss2.raw;
  }
  if (s.attitude == fixed::attitude_source::angles)
    detail::set_attitude(s, att, c);
  else
    detail::set_accel(s, ss.accel, c);
  c.has_truth = true;
  c.att_true = att;
  c.body = ss.body_field;
  c.h_true = field * std::cos(incl * deg);
  c.ck_true_deg = ck;
  c.heading_true_deg = ref::wrap_deg(ck + env.deviation.delta(ck) + env.declination_deg);
  return true;
}

}  // namespace

double envelope::h_min() const {
  return min_field_counts * std::cos(max_inclination_deg * deg);
}

double envelope::raw_per_field() const {
  // |raw - offset| <= (1 + scale) (1 + 2 soft) |B| (misalignment is a rotation); plus the offset.
  return (1.0 + max_scale_dev) * (1.0 + 2.0 * max_soft_offdiag) + max_offset_frac * std::sqrt(3.0);
}

envelope default_envelope(const pipeline_spec& spec) {
  envelope e;
  // Each raw axis must stay inside the ADC with 6 sd of noise to spare.
  const double room = std::ldexp(1.0, spec.mag_bits - 1) - 1.0 - 6.0 * e.noise_counts;
  e.max_field_counts = std::min(e.max_field_counts, std::floor(room / e.raw_per_field()));
  if (e.max_field_counts < e.min_field_counts)
    throw fixed::spec_error("magnetometer.bits = " + std::to_string(spec.mag_bits) +
                            ": the envelope's weakest field of " +
                            std::to_string(e.min_field_counts) + " counts does not fit");
  return e;
}

budget_conditions conditions_for(const envelope& env) {
  budget_conditions c;
  c.h_min_counts = env.h_min();
  c.max_field_counts = env.max_field_counts;
  c.max_inclination_deg = env.max_inclination_deg;
  c.max_roll_deg = env.max_roll_deg;  // the simulated specific force is exactly 1 g
  // MR = misalignment^T soft^-1 diag(scale)^-1: norms within 1 / ((1 - scale)(1 - 2 soft)).
  const double g = 1.0 / ((1.0 - env.max_scale_dev) * (1.0 - 2.0 * env.max_soft_offdiag));
  c.matrix_norm = g;
  c.matrix_inv_norm = (1.0 + env.max_scale_dev) * (1.0 + 2.0 * env.max_soft_offdiag);
  c.deviation = env.deviation;
  c.declination_deg = env.declination_deg;
  c.noise_counts = env.noise_counts;
  return c;
}

void detail::simulate_chunk(const pipeline_spec& s, const envelope& env, const budget_model& bm,
                            std::uint64_t seed, std::uint64_t chunk, std::uint64_t n,
                            cross_check_result& r) {
  const std::uint64_t cs = splitmix64(seed ^ splitmix64(chunk + 1));
  std::mt19937_64 rng(cs);
  auto u = [&rng] { return ref::uniform01(rng); };
  const chunk_sensors sensors = draw_sensors(s, env, cs);
  const models m(s, sensors.constants);
  std::uint64_t hash = output_hash_basis;
  // The fixed pipeline runs over blocks of simulated cases (run_batch: its SIMD lanes), then
  // each case is evaluated in sample order, so the results equal one run() per sample.
  constexpr std::size_t block = 256;
  std::vector<detail::sample_case> cases;
  std::vector<fixed::pipeline_input> inputs;
  std::vector<fixed::pipeline_stages> stages(block);
  cases.reserve(block);
  inputs.reserve(block);
  auto evaluate_block = [&] {
    const auto k = cases.size();
    m.fixed.run_batch(inputs, std::span(stages.data(), k));
    for (std::size_t j = 0; j < k; ++j) evaluate(s, m, bm, cases[j], stages[j], r, hash);
    cases.clear();
    inputs.clear();
  };
  for (std::uint64_t i = 0; i < n; ++i) {
    // The draws, in this order, are part of the seeded envelope: keep them so.
    const bool corner = u() < env.corner_fraction;
    auto sym = [&](double lim) {
      return corner ? (u() < 0.5 ? -lim : lim) : (2.0 * u() - 1.0) * lim;
    };
    const double field =
        corner ? env.min_field_counts
               : env.min_field_counts * std::pow(env.max_field_counts / env.min_field_counts, u());
    const double incl = sym(env.max_inclination_deg);
    const ref::attitude_angles att{sym(env.max_pitch_deg) * deg, sym(env.max_roll_deg) * deg};
    // Deviation as a heading-dependent field rotation: the sensor sees compass heading CK with
    // CK + Delta(CK) = psi, so the reference's correction of CK recovers psi.
    const double psi = 360.0 * u();
    double ck = psi;
    for (int it = 0; it < 12; ++it) ck = psi - env.deviation.delta(ck);
    ck = ref::wrap_deg(ck);
    detail::sample_case c;
    if (!simulate_sample(s, env, sensors, splitmix64(cs + i), field, incl, ck, att, c)) {
      ++r.clipped;
      continue;
    }
    inputs.push_back(c.in);
    cases.push_back(c);
    if (cases.size() == block) evaluate_block();
  }
  evaluate_block();
  collect_telemetry(m.telemetry, r);
  r.output_hash += splitmix64(hash ^ chunk);  // a sum: the same for any chunk order
}

}  // namespace magfx::analysis
