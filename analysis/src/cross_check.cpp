// The cross-check: simulated envelope and real recordings, fixed vs reference vs truth.
#include "magfx/analysis/cross_check.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "magfx/analysis/quantise.hpp"
#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/fit.hpp"
#include "magfx/ref/heading.hpp"
#include "magfx/ref/heading_pipeline.hpp"
#include "magfx/ref/simulator.hpp"

namespace magfx::analysis {
namespace {

using fixed::pipeline_spec;
constexpr double deg = std::numbers::pi / 180.0;

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// One sample as both models see it, with the truth where there is one.
struct sample_case {
  fixed::pipeline_input in;
  ref::Vec3 raw;        // the same integers as in.mag[0]
  ref::Vec3 raw2;       // dual-sensor specs: the same integers as in.mag[1]
  ref::Attitude att_q;  // the attitude the fixed pipeline sees, in radians (exact)
  bool accel = false;   // attitude from the accelerometer counts in in.accel
  bool has_truth = false;
  ref::Attitude att_true;
  ref::Vec3 body;  // true M1 (counts)
  double h_true = 0, ck_true_deg = 0, heading_true_deg = 0;
};

/// Quantised attitude (angles source): nearest binary angles, and their exact value in radians.
void set_attitude(const pipeline_spec& s, const ref::Attitude& a, sample_case& c) {
  const int w = s.attitude_bits;
  c.in.pitch = fixed::angle_from_degrees(ref::rad2deg(a.pitch), w);
  c.in.roll = fixed::angle_from_degrees(ref::rad2deg(a.roll), w);
  const double turn = 2.0 * std::numbers::pi;
  c.att_q = {std::ldexp(static_cast<double>(fixed::signed_angle(c.in.pitch, w)) * turn, -w),
             std::ldexp(static_cast<double>(fixed::signed_angle(c.in.roll, w)) * turn, -w)};
}

/// Accelerometer source: specific force in g to counts (1 g = 2^(accel_bits-2)).
void set_accel(const pipeline_spec& s, const ref::Vec3& f, sample_case& c) {
  c.accel = true;
  for (int i = 0; i < 3; ++i)
    c.in.accel[static_cast<std::size_t>(i)] = std::llround(std::ldexp(f[i], s.accel_bits - 2));
  const ref::Vec3 counts(static_cast<double>(c.in.accel[0]), static_cast<double>(c.in.accel[1]),
                         static_cast<double>(c.in.accel[2]));
  c.att_q = ref::attitude_from_accel(counts);
}

double angle_err_lsb(std::uint64_t a, int bits, double ref_deg) {
  return ref::wrap_deg_signed(fixed::angle_to_degrees(a, bits) - ref_deg) * std::ldexp(1.0, bits) /
         360.0;
}

void compare(const pipeline_spec& s, const fixed::pipeline_stages& st, const ref::Vec3& cal,
             double lx, double ly, double ck_deg, double hd_deg, stage_errors& e) {
  const double cu = std::ldexp(1.0, -s.calibrated.frac), lu = std::ldexp(1.0, -s.level.frac);
  const ref::Vec3 fc(static_cast<double>(st.calibrated[0]) * cu,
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

/// The models of one calibration: fixed, reference with dequantised and with exact constants.
struct models {
  fixed::heading_pipeline fixed;
  ref::HeadingPipeline ref_dq, ref_exact;
  fixed::overflow_telemetry telemetry;
  models(const pipeline_spec& s, const reference_constants& rc)
      : fixed(s, quantise(s, rc)),
        ref_dq(to_config(dequantise(s, fixed.constants()))),
        ref_exact(to_config(rc)) {
    fixed.attach_telemetry(&telemetry);
  }
  models(const models&) = delete;
  models& operator=(const models&) = delete;
  ref::PipelineConfig to_config(const reference_constants& r) const {
    ref::PipelineConfig c{r.calibration[0], r.deviation, r.declination_deg, std::nullopt};
    if (fixed.spec().sensors == 2) c.second_sensor = r.calibration[1];
    return c;
  }
  /// The reference of either mode on a sample's raw readings.
  static ref::StageOutputs run(const ref::HeadingPipeline& p, const sample_case& c,
                               const ref::Attitude& att) {
    return p.config().second_sensor ? p.run_dual(c.raw, c.raw2, att) : p.run(c.raw, att);
  }
};

/// Accumulates one sample's comparisons into `r`; `hash` chains the raw outputs.
void evaluate(const pipeline_spec& s, const models& m, const budget_model& bm, const sample_case& c,
              cross_check_result& r, std::uint64_t& hash) {
  const fixed::pipeline_stages st = m.fixed.run(c.in);
  hash = hash_stages(hash, st);
  const ref::StageOutputs a = models::run(m.ref_dq, c, c.att_q);
  const ref::StageOutputs b = models::run(m.ref_exact, c, c.att_q);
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
  ++r.evaluated;
  if (!c.has_truth) return;
  const double ck = c.ck_true_deg * deg;
  const double lx = c.h_true * std::cos(ck), ly = -c.h_true * std::sin(ck);
  compare(s, st, c.body, lx, ly, c.ck_true_deg, c.heading_true_deg, r.fixed_truth);
  const ref::StageOutputs t = models::run(m.ref_exact, c, c.att_true);
  stage_errors& e = r.ref_truth;
  e.calibrated.add((t.calibrated - c.body).norm());
  e.level.add(std::hypot(t.level[0] - lx, t.level[1] - ly));
  const double lsb_per_deg = std::ldexp(1.0, s.heading_bits) / 360.0;
  e.magnetic.add(ref::wrap_deg_signed(t.compass_heading_deg - c.ck_true_deg) * lsb_per_deg);
  e.heading.add(ref::wrap_deg_signed(t.true_heading_deg - c.heading_true_deg) * lsb_per_deg);
  const auto bin =
      static_cast<std::size_t>(std::clamp(static_cast<int>(c.heading_true_deg), 0, 359));
  r.datapath_by_heading[bin] = std::max(r.datapath_by_heading[bin], err);
  r.truth_by_heading[bin] =
      std::max(r.truth_by_heading[bin],
               std::abs(angle_err_lsb(st.heading, s.heading_bits, c.heading_true_deg)));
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

/// One chunk of the simulated envelope: its own sensor model and seed.
void run_chunk(const pipeline_spec& s, const envelope& env, const budget_model& bm,
               std::uint64_t seed, std::uint64_t chunk, std::uint64_t n, cross_check_result& r) {
  const std::uint64_t cs = splitmix(seed ^ splitmix(chunk + 1));
  std::mt19937_64 rng(cs);
  auto u = [&rng] { return ref::uniform01(rng); };
  ref::RandomSensorSpec rs;
  rs.max_offset_frac = env.max_offset_frac;
  rs.max_soft_offdiag = env.max_soft_offdiag;
  rs.max_scale_dev = env.max_scale_dev;
  rs.max_misalignment_deg = env.max_misalignment_deg;
  rs.noise_frac = 0.0;
  rs.adc_bits = s.mag_bits;
  const ref::EarthField nominal{env.max_field_counts, 60.0, env.declination_deg};
  ref::SensorModel sensor = ref::random_sensor(rs, nominal, cs);
  sensor.adc_bits = s.mag_bits;
  sensor.full_scale = std::ldexp(1.0, s.mag_bits - 1);  // one count per field unit
  sensor.noise_sd = env.noise_counts;
  // Dual-sensor specs: a second, independently drawn sensor in the same body axes (its
  // misalignment is part of its calibration), seeing the same field; the vehicle's
  // antisymmetric field cancels exactly in the mean, so it is left out.
  const bool dual = s.sensors == 2;
  ref::SensorModel sensor2 = dual ? ref::random_sensor(rs, nominal, splitmix(cs ^ 0x5E2)) : sensor;
  sensor2.adc_bits = sensor.adc_bits;
  sensor2.full_scale = sensor.full_scale;
  sensor2.noise_sd = sensor.noise_sd;
  reference_constants rc;
  rc.calibration[0] = sensor.true_calibration(nominal);
  if (dual) rc.calibration[1] = sensor2.true_calibration(nominal);
  rc.deviation = env.deviation;
  rc.declination_deg = env.declination_deg;
  const models m(s, rc);
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  for (std::uint64_t i = 0; i < n; ++i) {
    const bool corner = u() < env.corner_fraction;
    auto sym = [&](double lim) {
      return corner ? (u() < 0.5 ? -lim : lim) : (2.0 * u() - 1.0) * lim;
    };
    const double field =
        corner ? env.min_field_counts
               : env.min_field_counts * std::pow(env.max_field_counts / env.min_field_counts, u());
    const double incl = sym(env.max_inclination_deg);
    const ref::Attitude att{sym(env.max_pitch_deg) * deg, sym(env.max_roll_deg) * deg};
    // Deviation as a heading-dependent field rotation: the sensor sees compass heading CK with
    // CK + Delta(CK) = psi, so the reference's correction of CK recovers psi.
    const double psi = 360.0 * u();
    double ck = psi;
    for (int it = 0; it < 12; ++it) ck = psi - env.deviation.delta(ck);
    ck = ref::wrap_deg(ck);
    ref::Simulator sim({field, incl, env.declination_deg}, sensor, splitmix(cs + i));
    const ref::SimSample ss = sim.sample({ck * deg, att});
    ref::SimSample ss2;
    if (dual) {
      ref::Simulator sim2({field, incl, env.declination_deg}, sensor2, splitmix(cs + i) ^ 0x5E2);
      ss2 = sim2.sample({ck * deg, att});
    }
    if (ss.clipped || (dual && ss2.clipped)) {
      ++r.clipped;
      continue;
    }
    sample_case c;
    for (int k = 0; k < 3; ++k) c.in.mag[0][static_cast<std::size_t>(k)] = std::llround(ss.raw[k]);
    c.raw = ss.raw;
    if (dual) {
      for (int k = 0; k < 3; ++k)
        c.in.mag[1][static_cast<std::size_t>(k)] = std::llround(ss2.raw[k]);
      c.raw2 = ss2.raw;
    }
    if (s.attitude == fixed::attitude_source::angles)
      set_attitude(s, att, c);
    else
      set_accel(s, ss.accel, c);
    c.has_truth = true;
    c.att_true = att;
    c.body = ss.body_field;
    c.h_true = field * std::cos(incl * deg);
    c.ck_true_deg = ck;
    c.heading_true_deg = ref::wrap_deg(ck + env.deviation.delta(ck) + env.declination_deg);
    evaluate(s, m, bm, c, r, hash);
  }
  collect_telemetry(m.telemetry, r);
  r.output_hash += splitmix(hash ^ chunk);  // a sum: the same for any chunk order
}

void merge_into(cross_check_result& into, const cross_check_result& p) {
  into.evaluated += p.evaluated;
  into.clipped += p.clipped;
  into.datapath.merge(p.datapath);
  into.implementation.merge(p.implementation);
  into.fixed_truth.merge(p.fixed_truth);
  into.ref_truth.merge(p.ref_truth);
  into.bound_violations += p.bound_violations;
  into.worst_bound_ratio = std::max(into.worst_bound_ratio, p.worst_bound_ratio);
  for (const auto& [k, v] : p.overflow) {
    site_counts& c = into.overflow[k];
    c.samples += v.samples;
    c.saturations += v.saturations;
    c.wraps += v.wraps;
  }
  for (std::size_t i = 0; i < 360; ++i) {
    into.datapath_by_heading[i] = std::max(into.datapath_by_heading[i], p.datapath_by_heading[i]);
    into.truth_by_heading[i] = std::max(into.truth_by_heading[i], p.truth_by_heading[i]);
  }
  into.output_hash += p.output_hash;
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
  // MR = misalignment^T soft^-1 diag(scale)^-1: norms within 1 / ((1 - scale)(1 - 2 soft)).
  const double g = 1.0 / ((1.0 - env.max_scale_dev) * (1.0 - 2.0 * env.max_soft_offdiag));
  c.matrix_norm = g;
  c.matrix_inv_norm = (1.0 + env.max_scale_dev) * (1.0 + 2.0 * env.max_soft_offdiag);
  c.deviation = env.deviation;
  c.declination_deg = env.declination_deg;
  c.noise_counts = env.noise_counts;
  return c;
}

void stage_errors::merge(const stage_errors& o) {
  calibrated.merge(o.calibrated);
  level.merge(o.level);
  magnetic.merge(o.magnetic);
  heading.merge(o.heading);
}

cross_check_result run_cross_check(const pipeline_spec& spec, const envelope& env,
                                   const cross_check_options& opt) {
  spec.validate();
  if (opt.shard_count < 1 || opt.shard_index < 0 || opt.shard_index >= opt.shard_count)
    throw std::invalid_argument("shard " + std::to_string(opt.shard_index) + "/" +
                                std::to_string(opt.shard_count) + " is not i/n with 0 <= i < n");
  if (opt.chunk_size == 0) throw std::invalid_argument("chunk_size = 0");
  const int threads = std::max(1, opt.threads);
  const budget_model bm(spec, conditions_for(env));
  const std::uint64_t chunks = (opt.samples + opt.chunk_size - 1) / opt.chunk_size;
  std::vector<std::uint64_t> mine;
  for (std::uint64_t c = static_cast<std::uint64_t>(opt.shard_index); c < chunks;
       c += static_cast<std::uint64_t>(opt.shard_count))
    mine.push_back(c);
  std::uint64_t my_samples = 0;
  for (std::uint64_t c : mine)
    my_samples += std::min(opt.chunk_size, opt.samples - c * opt.chunk_size);

  std::vector<cross_check_result> part(static_cast<std::size_t>(threads), empty_result(spec));
  std::atomic<std::size_t> next{0};
  std::atomic<std::uint64_t> done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&](std::size_t t) {
    try {
      for (std::size_t j = next++; j < mine.size(); j = next++) {
        const std::uint64_t c = mine[j];
        const std::uint64_t n = std::min(opt.chunk_size, opt.samples - c * opt.chunk_size);
        run_chunk(spec, env, bm, opt.seed, c, n, part[t]);
        done += n;
        if (t == 0 && opt.progress) opt.progress(done.load(), my_samples);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = mine.size();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, static_cast<std::size_t>(t));
  worker(0);
  for (std::thread& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);

  cross_check_result r = empty_result(spec);
  r.source = "simulation";
  r.seed = opt.seed;
  r.samples = opt.samples;
  r.chunk_size = opt.chunk_size;
  r.shard_count = opt.shard_count;
  r.shards = {opt.shard_index};
  for (const cross_check_result& p : part) merge_into(r, p);
  return r;
}

void merge(cross_check_result& into, const cross_check_result& part) {
  auto same = [](const char* what, const auto& a, const auto& b) {
    if (!(a == b)) {
      std::ostringstream os;
      os << "merge: " << what << " differs (" << a << " vs " << b << ")";
      throw std::invalid_argument(os.str());
    }
  };
  same("spec", into.spec_name, part.spec_name);
  same("source", into.source, part.source);
  same("seed", into.seed, part.seed);
  same("samples", into.samples, part.samples);
  same("chunk_size", into.chunk_size, part.chunk_size);
  same("shard count", into.shard_count, part.shard_count);
  for (int s : part.shards)
    if (std::find(into.shards.begin(), into.shards.end(), s) != into.shards.end())
      throw std::invalid_argument("merge: shard " + std::to_string(s) + "/" +
                                  std::to_string(part.shard_count) + " is given twice");
  into.shards.insert(into.shards.end(), part.shards.begin(), part.shards.end());
  std::sort(into.shards.begin(), into.shards.end());
  merge_into(into, part);
}

namespace {

struct stamped {
  double t;
  ref::Vec3 v;
};

std::vector<stamped> read_stamped_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<stamped> out;
  std::string line;
  std::getline(in, line);  // header t_s,x,y,z
  for (int no = 2; std::getline(in, line); ++no) {
    double t = 0, x = 0, y = 0, z = 0;
    if (line.empty()) continue;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &x, &y, &z) != 4)
      throw std::runtime_error(path + ":" + std::to_string(no) + ": expected t_s,x,y,z, got '" +
                               line + "'");
    out.push_back({t, {x, y, z}});
  }
  return out;
}

void fit_calibration(recording& r) {
  std::vector<ref::Vec3> raw;
  raw.reserve(r.mag.size());
  for (const auto& m : r.mag)
    raw.emplace_back(static_cast<double>(m[0]), static_cast<double>(m[1]),
                     static_cast<double>(m[2]));
  r.calibration = ref::fit(raw, ref::FitMethod::ellipsoid_lm).calibration;
}

}  // namespace

recording load_sunsided(const std::string& dir) {
  // HMC5883L at its default gain: 1090 counts per gauss; the file holds counts / 1090.
  constexpr double counts_per_gauss = 1090.0;
  const auto mag = read_stamped_csv(dir + "/hmc5883l_compass.csv");
  const auto acc = read_stamped_csv(dir + "/mpu6050_accelerometer.csv");
  recording r;
  r.name = "sunsided-fullsphere";
  std::size_t j = 0;
  for (std::size_t i = 0; i < mag.size(); ++i) {
    const stamped& m = mag[i];
    while (j + 1 < acc.size() && std::abs(acc[j + 1].t - m.t) <= std::abs(acc[j].t - m.t)) ++j;
    if (acc.empty() || std::abs(acc[j].t - m.t) > 0.010) continue;
    std::array<std::int64_t, 3> counts{};
    // Axes x forward, y left, z up -> ours: (x, -y, -z) (tests/ref/realdata_heading.cpp).
    const ref::Vec3 ours(m.v.x(), -m.v.y(), -m.v.z());
    for (int k = 0; k < 3; ++k) {
      const double c = ours[k] * counts_per_gauss;
      if (std::abs(c - std::nearbyint(c)) > 1e-3)
        throw std::runtime_error(dir + "/hmc5883l_compass.csv:" + std::to_string(i + 2) +
                                 ": value " + std::to_string(ours[k]) +
                                 " gauss is not a whole count at 1090/gauss");
      counts[static_cast<std::size_t>(k)] = std::llround(c);
    }
    r.mag.push_back(counts);
    const ref::Vec3& a = acc[j].v;  // gravity direction, their axes: specific force = (-x, y, z)
    r.attitude.push_back(ref::attitude_from_accel(ref::Vec3(-a.x(), a.y(), a.z())));
  }
  if (r.mag.size() < 100) throw std::runtime_error(dir + ": fewer than 100 paired samples");
  fit_calibration(r);
  return r;
}

recording load_bazhin(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  recording r;
  r.name = "bazhin";
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ls(line);
    std::array<std::int64_t, 3> v{};
    if (!(ls >> v[0] >> v[1] >> v[2]))
      throw std::runtime_error(path + ":" + std::to_string(no) +
                               ": expected three integers, got '" + line + "'");
    r.mag.push_back(v);
    r.attitude.push_back({});
  }
  fit_calibration(r);
  return r;
}

cross_check_result cross_check_recording(const pipeline_spec& spec, const recording& rec,
                                         const envelope& env) {
  spec.validate();
  if (spec.sensors != 1 || spec.attitude != fixed::attitude_source::angles)
    throw fixed::spec_error(
        "cross-check of a recording needs a single-sensor spec with angle inputs");
  budget_conditions bc = conditions_for(env);
  const budget_model bm(spec, bc);
  reference_constants rc;
  rc.calibration[0] = rec.calibration;
  rc.deviation = env.deviation;
  rc.declination_deg = env.declination_deg;
  const models m(spec, rc);
  cross_check_result r = empty_result(spec);
  r.source = rec.name;
  r.samples = rec.mag.size();
  r.shards = {0};
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  for (std::size_t i = 0; i < rec.mag.size(); ++i) {
    sample_case c;
    c.in.mag[0] = rec.mag[i];
    for (std::size_t k = 0; k < 3; ++k) {
      const std::int64_t lim = std::int64_t{1} << (spec.mag_bits - 1);
      if (rec.mag[i][k] < -lim || rec.mag[i][k] >= lim)
        throw std::out_of_range(
            rec.name + ": sample " + std::to_string(i) + " axis " + std::to_string(k) + " = " +
            std::to_string(rec.mag[i][k]) +
            " does not fit magnetometer.bits = " + std::to_string(spec.mag_bits));
      c.raw[static_cast<int>(k)] = static_cast<double>(rec.mag[i][k]);
    }
    set_attitude(spec, rec.attitude[i], c);
    evaluate(spec, m, bm, c, r, hash);
  }
  collect_telemetry(m.telemetry, r);
  r.output_hash = splitmix(hash);
  return r;
}

std::string cross_check_table(const pipeline_spec& spec, const error_budget& b,
                              const cross_check_result& r) {
  std::ostringstream os;
  const double lsb_deg = 360.0 / std::ldexp(1.0, spec.heading_bits);
  os << "spec " << spec.name << " (" << r.source << ", " << r.evaluated << " samples";
  if (r.source == "simulation") os << ", seed " << r.seed;
  os << "), heading LSB " << lsb_deg << " deg; H_min " << b.conditions.h_min_counts
     << " counts, |M| <= " << b.conditions.max_field_counts << " counts\n";
  auto line = [&](const char* stage, const char* unit, double bound, const error_stats& e,
                  double scale) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-11s %-6s %11.4g %11.4g %11.4g %11.4g\n", stage, unit,
                  bound * scale, e.max * scale, e.quantile(0.999) * scale, e.rms() * scale);
    os << buf;
  };
  auto block = [&](const char* title, const stage_bounds& sb, const stage_errors& e, bool bounded) {
    os << title << "\n  stage       unit         bound         max       p99.9         rms\n";
    const double nb = bounded ? 1.0 : std::nan("");
    line("calibrated", "counts", sb.calibrated_counts * nb, e.calibrated, 1.0);
    line("level", "counts", sb.level_counts * nb, e.level, 1.0);
    line("magnetic", "LSB", sb.magnetic_lsb * nb, e.magnetic, 1.0);
    line("heading", "LSB", sb.heading_lsb * nb, e.heading, 1.0);
    line("heading", "deg", sb.heading_lsb * nb, e.heading, lsb_deg);
  };
  block("datapath (fixed vs reference, same inputs and coefficients):", b.datapath, r.datapath,
        true);
  block("implementation (fixed vs reference with exact coefficients, same inputs):",
        b.implementation, r.implementation, true);
  if (r.fixed_truth.heading.count != 0) {
    block("end to end, fixed vs truth (adds sensor quantisation and noise):", b.end_to_end,
          r.fixed_truth, true);
    block("end to end, reference (exact constants and attitude) vs truth:", b.end_to_end,
          r.ref_truth, false);
  }
  os << "samples over their own datapath bound: " << r.bound_violations
     << "; worst error / own bound: " << r.worst_bound_ratio << "\n";
  os << "overflow telemetry:";
  for (const auto& [k, v] : r.overflow)
    os << ' ' << k << " " << v.saturations << " saturations " << v.wraps << " wraps /" << v.samples
       << ';';
  os << '\n';
  return os.str();
}

}  // namespace magfx::analysis
