// The analytic error budget; docs/error-budget.md derives every term.
#include "magfx/analysis/error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/cordic_sizing.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "magfx/fixed/heading_pipeline.hpp"

namespace magfx::analysis {
namespace {

using fixed::pipeline_spec;
using fixed::qformat;

/// Worst rounding error of requantising into f, in units of f's value (counts, or 1 for trig).
std::string fmt_num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

double round_err(const qformat& f) {
  return fixed::final_rounding_error_lsb(f.round) * std::ldexp(1.0, -f.frac);
}

/// Relative error of the double-precision reference per stage (a few roundings of 2^-53),
/// generously 2^-44: keeps the measured error provably under the bound.
constexpr double ref_rel = 0x1p-44;

/// Worst sin/cos component error of a CORDIC sincos unit, as a fraction of 1, from the unit's
/// own documented bound (cordic_rotate::error_bound_lsb).
double sincos_err(const fixed::cordic_rotate_config& c) {
  const fixed::cordic_rotate u(c);
  const int f = c.sincos_frac_bits();
  return u.error_bound_lsb(std::ldexp(1.0, f)) * std::ldexp(1.0, -f);
}

}  // namespace

double sincos_max_error(const fixed::cordic_rotate_config& c) {
  // The unit is deterministic: enumerating all 2^W input angles is a proof. Cached per
  // configuration (the search and the tests ask for the same units many times).
  static std::mutex mutex;
  static std::vector<std::pair<fixed::cordic_rotate_config, double>> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [config, error] : cache)
      if (config == c) return error;
  }
  const fixed::cordic_rotate u(c);
  const int angle_bits = c.angle_bits;
  const std::uint64_t n = std::uint64_t{1} << angle_bits;
  const int f = c.sincos_frac_bits();
  const unsigned threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::vector<double> worst(threads, 0.0);
  auto work = [&](unsigned t) {
    double w = 0;
    for (std::uint64_t a = t; a < n; a += threads) {
      const fixed::cordic_vec2 v = u.sincos(a);
      const double ang = std::ldexp(static_cast<double>(a), -angle_bits) * 2.0 * std::numbers::pi;
      w = std::max({w, std::abs(std::ldexp(static_cast<double>(v.x), -f) - std::cos(ang)),
                    std::abs(std::ldexp(static_cast<double>(v.y), -f) - std::sin(ang))});
    }
    worst[t] = w;
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  // cos and sin in double are within 2^-52 of the exact values (and the angle within 2^-50).
  const double r = *std::max_element(worst.begin(), worst.end()) + 0x1p-48;
  const std::lock_guard<std::mutex> lock(mutex);
  cache.emplace_back(c, r);
  return r;
}

budget_model::budget_model(const pipeline_spec& spec, const budget_conditions& c)
    : s_(spec), c_(c) {
  s_.validate();
  // Dual sensors: calibrated = (MR1 c1 + MR2 c2) / 2 with one rounding, so each term is the mean
  // of the two sensors' terms, each within the single-sensor bound of the same envelope.
  lsb_rad_ = 2.0 * std::numbers::pi / std::ldexp(1.0, s_.heading_bits);
  lsb_per_deg_ = std::ldexp(1.0, s_.heading_bits) / 360.0;
  const fixed::elaborated_spec e(s_);
  tilt_trig_err_ = sincos_err(e.tilt_sincos);
  if (s_.attitude_bits <= max_enumerated_angle_bits)
    tilt_trig_err_ = std::min(tilt_trig_err_, sincos_max_error(e.tilt_sincos));
  if (e.deviation_sincos) dev_trig_err_ = sincos_err(*e.deviation_sincos);
  if (e.tilt_pitch_rotate) pitch_rot_.emplace(*e.tilt_pitch_rotate);
  if (e.tilt_roll_rotate) roll_rot_.emplace(*e.tilt_roll_rotate);
  if (e.attitude_pitch && e.attitude_roll) {
    attitude_ = attitude_cordic_error(e);
    attitude_cordic_rad_ = attitude_.pitch_rad + attitude_.roll_rad;
  }
}

namespace {

/// The floor shifts of a vectoring unit of n micro-rotations: step i >= 1 (step 0 shifts by 0,
/// exactly) adds an error e_i of both coordinates, |e_i| < sqrt2 register LSB, which the later
/// steps grow by K_n / K_(i+1). Returns S = sum_{i=1}^{n-1} 1 / K_(i+1), rounded up.
double floor_growth_sum(int n) {
  double s = 0, k2 = 1;  // k2 = K_(i+1)^2 after step i
  for (int i = 0; i < n; ++i) {
    k2 *= 1.0 + std::ldexp(1.0, -2 * i);
    if (i >= 1) s += 1.0 / std::sqrt(k2);
  }
  return s * (1.0 + 0x1p-40);
}

/// The floor shifts' share of a vectoring unit's angle error (radians) at input length |v|
/// (register LSB, > sqrt2 S): v_n = K_n R(-Z) v_0 + E with |E| <= sqrt2 K_n S, so Z is off the
/// angle of v_0 by the final vector's angle |phi_n| plus asin(sqrt2 S / |v|); and each e_i turns
/// the vector by at most asin(sqrt2 / (K_(i+1) |v| (1 - d))), d = sqrt2 S / |v|, which the later
/// decisions leave in |phi_n| beyond the residual 2^-(n-1) (|phi_(i+1)| <= max(|phi_i| - a_i, a_i)
/// + that turn).
struct vectoring_floor_error {
  double decisions_rad = 0;  ///< what the turns leave in |phi_n|
  double final_rad = 0;      ///< asin(sqrt2 S / |v|)
};
vectoring_floor_error floor_angle_error(int n, double v) {
  const double s = floor_growth_sum(n), d = std::sqrt(2.0) * s / v;
  vectoring_floor_error r;
  r.final_rad = std::asin(std::min(1.0, d));
  double k2 = 1;
  for (int i = 0; i < n; ++i) {
    k2 *= 1.0 + std::ldexp(1.0, -2 * i);
    if (i >= 1) r.decisions_rad += std::asin(std::min(1.0, std::sqrt(2.0 / k2) / (v * (1 - d))));
  }
  // Double rounding of the sums (a few ulp of each term).
  r.decisions_rad *= 1.0 + 0x1p-40;
  r.final_rad *= 1.0 + 0x1p-40;
  return r;
}

}  // namespace

attitude_cordic_bounds budget_model::attitude_cordic_error(const fixed::elaborated_spec& e) const {
  // pitch = atan2(a_x, -a_z) on |(a_x, a_z)| = |a| cos(roll); roll = atan2(-a_y, r) with r the
  // pitch unit's magnitude, rounded to counts. Each rounded axis moves |a| by at most sqrt(3)/2.
  const double a_min = c_.min_accel_g * std::ldexp(1.0, s_.accel_bits - 2) - std::sqrt(3.0) / 2.0;
  const double max_roll = c_.max_roll_deg * std::numbers::pi / 180.0;
  const double att_lsb = 2.0 * std::numbers::pi / std::ldexp(1.0, s_.attitude_bits);
  // A unit's angle bound at input length `magnitude` (counts): the documented rounding, residual
  // and table terms (the documented bound without its floor-shift term, i.e. at infinite length)
  // and the floor shifts' two shares above.
  auto angle_bound = [&](const fixed::cordic_atan2_config& u, double magnitude) {
    const vectoring_floor_error f =
        floor_angle_error(u.iterations, std::ldexp(magnitude, u.xy_guard_bits));
    return fixed::cordic_atan2_error_bound_lsb(u.angle_bits, u.iterations, u.xy_guard_bits,
                                               u.angle_guard_bits, u.final_rounding,
                                               std::numeric_limits<double>::infinity()) *
               att_lsb +
           f.decisions_rad + f.final_rad;
  };
  const fixed::cordic_atan2_config& p = *e.attitude_pitch;
  const double r_min = a_min * std::cos(max_roll);
  // Magnitude error of the pitch unit: x_n = |v_n| cos(phi_n) with ||v_n| - K_n |v_0|| <= sqrt2
  // K_n S, times round(2^30 / K_n) (within 2^-31 of 2^30 / K_n, so r 2^-30 relative), then the
  // output rounding; phi_n (the residual and the turns) costs r phi_n^2 / 2.
  const double r_max = std::ldexp(1.0, s_.accel_bits);  // |(a_x, a_z)| < sqrt2 2^(bits-1)
  const double phi_n =
      std::ldexp(1.0, -(p.iterations - 1)) +
      floor_angle_error(p.iterations, std::ldexp(r_min, p.xy_guard_bits)).decisions_rad;
  attitude_cordic_bounds b;
  b.magnitude_counts = fixed::final_rounding_error_lsb(p.final_rounding) +
                       std::sqrt(2.0) * floor_growth_sum(p.iterations) *
                           std::ldexp(1.0, -p.xy_guard_bits) * (1.0 + 0x1p-30) +
                       r_max * (std::ldexp(1.0, -30) + phi_n * phi_n / 2.0);
  const double dr = b.magnitude_counts;
  // d roll / d r = -sin(roll) / |(a_y, r)|, |roll| <= max roll.
  const double roll_from_r = dr * std::sin(max_roll) / (a_min - dr);
  b.pitch_rad = angle_bound(p, r_min);
  b.roll_rad = angle_bound(*e.attitude_roll, a_min - dr) + roll_from_r;
  return b;
}

namespace {

/// Collects the named terms of a bound when they are wanted: the names are built only then (the
/// per-sample bound skips them).
class term_sink {
 public:
  explicit term_sink(std::vector<budget_term>* out) : out_(out) {}
  template <class Name>
  double operator()(const char* stage, const char* sc, Name&& name, double v,
                    const char* unit) const {
    if (out_ != nullptr) out_->push_back({stage, sc, name(), v, unit});
    return v;
  }

 private:
  std::vector<budget_term>* out_;
};

}  // namespace

double budget_model::weakest_clear_h(double m, budget_scope scope) const {
  // Bit 4 clear: mag = sr(x_n, G) >= T, T = horizontal_threshold(H_min) (the budget's H_min is the
  // status threshold). x_n <= K_n |L| 2^G + e_x: each floor shift of a micro-rotation is off by
  // < 1 register LSB in x and in y, and a y error reaches x scaled by at most the gain, so
  // e_x < 1.65 sqrt2 n (the angle bound's datapath term); the final rounding adds its own.
  const auto& hc = s_.heading_cordic;
  const std::int64_t t = fixed::elaborated_spec::horizontal_threshold(s_, c_.h_min_counts);
  const double e_mag = fixed::final_rounding_error_lsb(s_.heading_rounding) +
                       1.65 * std::sqrt(2.0) * hc.iterations * std::ldexp(1.0, -hc.guard_bits);
  // K_n from the same constant, widened by its rounding (< 2^-30 relative).
  const double kn = std::ldexp(1.0, fixed::inverse_gain_bits) /
                    static_cast<double>(fixed::inverse_gain(hc.iterations)) * (1.0 + 0x1p-29);
  const double level_min = (static_cast<double>(t) - e_mag) / kn * std::ldexp(1.0, -s_.level.frac);
  // The reference (or the truth) differs from |(level_x, level_y)| by at most the level bound.
  const double lev = level_bound(calibrated_bound(m, scope, nullptr), m, scope, nullptr);
  return std::max(level_min - lev, 1e-9);
}

stage_bounds budget_model::at(double h, double m, budget_scope scope,
                              std::vector<budget_term>* out) const {
  stage_bounds r;
  r.calibrated_counts = calibrated_bound(m, scope, out);
  r.level_counts = level_bound(r.calibrated_counts, m, scope, out);
  r.magnetic_lsb = magnetic_bound(h, r.level_counts, out);
  r.heading_lsb = heading_bound(r.magnetic_lsb, scope, out);
  return r;
}

double budget_model::calibrated_bound(double m, budget_scope scope,
                                      std::vector<budget_term>* out) const {
  const term_sink term(out);
  const bool impl = scope != budget_scope::datapath;
  const bool e2e = scope == budget_scope::end_to_end;
  // --- calibrated: M1 = round(MR (M - MR0)), one rounding per component (exact products) ---
  double comp = round_err(s_.calibrated);
  if (s_.matrix_accumulation.round_products)
    comp += 3.0 * round_err(s_.matrix_accumulation.product);
  double cal = term(
      "calibrated", "datapath",
      [&] { return std::string("requantisation to " + s_.calibrated.name() + " (3-D)"); },
      std::sqrt(3.0) * comp, "counts");
  cal += term(
      "calibrated", "datapath", [&] { return std::string("reference double arithmetic"); },
      ref_rel * m, "counts");
  if (impl) {
    cal += term(
        "calibrated", "coefficients",
        [&] { return std::string("offset " + s_.offset.name() + " through MR"); },
        c_.matrix_norm * std::sqrt(3.0) * round_err(s_.offset), "counts");
    cal += term(
        "calibrated", "coefficients",
        [&] { return std::string("matrix " + s_.matrix.name() + " x |M - MR0|"); },
        3.0 * round_err(s_.matrix) * c_.matrix_inv_norm * m, "counts");
  }
  if (e2e) {
    cal += term(
        "calibrated", "sensor",
        [&] { return std::string("ADC rounding (1/2 count per axis) through MR"); },
        c_.matrix_norm * std::sqrt(3.0) * 0.5, "counts");
    cal += term(
        "calibrated", "sensor",
        [&] {
          return std::string("noise (" + fmt_num(c_.noise_sigmas) +
                             " sd of the 3-D norm) through MR");
        },
        c_.matrix_norm * c_.noise_sigmas * c_.noise_counts, "counts");
  }
  return cal;
}

double budget_model::level_bound(double cal, double m, budget_scope scope,
                                 std::vector<budget_term>* out) const {
  const term_sink term(out);
  const bool e2e = scope == budget_scope::end_to_end;
  // --- level: the calibrated error rotates (norm kept); tilt adds its own ---
  double lev = cal;
  if (s_.tilt == fixed::tilt_form::eq5_sincos) {
    const double et = tilt_trig_err_;
    const double ep = s_.trig_product.frac < 2 * s_.trig.frac ? round_err(s_.trig_product) : 0.0;
    const double ex = std::sqrt(2.0) * et;  // cos, sin of pitch
    // My2 = x (sr sp) + y cr - z (sr cp): the product errors are at most (|sr| + |sp|) et + et^2 +
    // ep and (|sr| + |cp|) et + et^2 + ep; their squares sum to at most 2 ((1 + 1/sqrt 2) et + et^2
    // + ep)^2 (at |sr| = 1, |sp| = |cp|); with cr's et, Cauchy-Schwarz against |M1|.
    const double py = (1.0 + std::sqrt(0.5)) * et + et * et + ep;
    const double ey = std::sqrt(2.0 * py * py + et * et);
    lev += term(
        "level", "datapath",
        [&] {
          return std::string("CORDIC sin/cos " + s_.trig.name() + " and products " +
                             s_.trig_product.name() + " x |M1|");
        },
        std::hypot(ex, ey) * m, "counts");
    const bool rounds = s_.level.frac < s_.calibrated.frac + s_.trig.frac;
    lev += term(
        "level", "datapath",
        [&] { return std::string("requantisation to " + s_.level.name() + " (2-D)"); },
        rounds ? std::sqrt(2.0) * round_err(s_.level) : 0.0, "counts");
  } else {
    const int cf = s_.calibrated.frac;
    const double e1 = pitch_rot_->error_bound_lsb(m * std::ldexp(1.0, cf)) * std::ldexp(1.0, -cf);
    const double e2 = roll_rot_->error_bound_lsb(m * std::ldexp(1.0, cf)) * std::ldexp(1.0, -cf);
    lev += term(
        "level", "datapath",
        [&] { return std::string("CORDIC rotation by pitch, then roll (2-D)"); },
        std::hypot(e1, e1 + e2), "counts");
    lev += term(
        "level", "datapath",
        [&] { return std::string("requantisation to " + s_.level.name() + " (2-D)"); },
        s_.level.frac < cf ? std::sqrt(2.0) * round_err(s_.level) : 0.0, "counts");
  }
  lev += term(
      "level", "datapath", [&] { return std::string("reference double arithmetic"); }, ref_rel * m,
      "counts");
  if (s_.attitude == fixed::attitude_source::accelerometer) {
    // An angle error d turns the rotations' output by at most d |M1| each.
    lev += term(
        "level", "datapath",
        [&] {
          return std::string("attitude CORDIC (pitch, roll and the rounded magnitude) x |M1|");
        },
        attitude_cordic_rad_ * m, "counts");
  }
  if (e2e) {
    const double da = 0.5 * 2.0 * std::numbers::pi / std::ldexp(1.0, s_.attitude_bits);
    lev += term(
        "level", "sensor",
        [&] { return std::string("attitude quantisation (1/2 LSB of pitch and roll) x |M1|"); },
        2.0 * da * m, "counts");
  }
  return lev;
}

double budget_model::magnetic_bound(double h, double lev, std::vector<budget_term>* out) const {
  const term_sink term(out);
  // --- magnetic heading: the level error turns the vector by at most asin(e / H) ---
  const double turn = std::asin(std::min(1.0, lev / h)) / lsb_rad_;
  double ck = term(
      "magnetic", "datapath", [&] { return std::string("level error / H"); }, turn, "LSB");
  const auto& hc = s_.heading_cordic;
  const double mag = std::max(h - lev, 1e-9) * std::ldexp(1.0, s_.level.frac);
  ck += term(
      "magnetic", "datapath",
      [&] { return std::string("CORDIC atan2 (rounding, atan(2^-(n-1)), table, datapath)"); },
      fixed::cordic_atan2_error_bound_lsb(s_.heading_bits, hc.iterations, hc.guard_bits,
                                          hc.angle_guard_bits, s_.heading_rounding, mag),
      "LSB");
  return ck;
}

double budget_model::heading_bound(double ck, budget_scope scope,
                                   std::vector<budget_term>* out) const {
  const term_sink term(out);
  const bool impl = scope != budget_scope::datapath;
  // --- heading: CK error through Delta, Delta's own sin/cos, one rounding ---
  if (!s_.deviation) return ck;
  const auto& d = c_.deviation;
  const double slope = std::numbers::pi / 180.0 *
                       (std::abs(d.B) + std::abs(d.C) + 2.0 * std::abs(d.D) + 2.0 * std::abs(d.E));
  double hd = term(
      "heading", "datapath", [&] { return std::string("CK error x (1 + |dDelta/dCK|)"); },
      ck * (1.0 + slope), "LSB");
  const double coef_lsb =
      (std::abs(d.B) + std::abs(d.C) + std::abs(d.D) + std::abs(d.E)) * lsb_per_deg_;
  hd += term(
      "heading", "datapath",
      [&] {
        return std::string("deviation CORDIC sin/cos " + s_.deviation_trig.name() + " x |B..E|");
      },
      coef_lsb * dev_trig_err_, "LSB");
  hd += term(
      "heading", "datapath", [&] { return std::string("rounding of Delta + declination"); },
      fixed::final_rounding_error_lsb(s_.deviation_rounding), "LSB");
  hd += term(
      "heading", "datapath", [&] { return std::string("reference double arithmetic"); },
      ref_rel * std::ldexp(1.0, s_.heading_bits), "LSB");
  if (impl)
    hd += term(
        "heading", "coefficients",
        [&] { return std::string("A..E and declination " + s_.deviation_coef.name()); },
        (2.0 + 2.0 * std::sqrt(2.0)) * round_err(s_.deviation_coef), "LSB");
  return hd;
}

error_budget analyse(const pipeline_spec& spec, const budget_conditions& c) {
  const budget_model ev(spec, c);
  error_budget out;
  out.conditions = c;
  out.lsb_deg = 360.0 / std::ldexp(1.0, spec.heading_bits);
  const double cos_i = std::cos(c.max_inclination_deg * std::numbers::pi / 180.0);
  const double m_max = c.max_field_counts;
  // |M| of a sample near the threshold: H <= H_min plus the end-to-end level error, over cos I.
  const double m0 = std::min(c.h_min_counts / cos_i, m_max);
  const double m_h = std::min(
      (c.h_min_counts + ev.at(c.h_min_counts, m0, budget_scope::end_to_end).level_counts) / cos_i,
      m_max);
  auto bounds = [&](budget_scope sc, double& clear_h, std::vector<budget_term>* terms) {
    // Field stages at the largest field (where the |M|-proportional terms peak); angle stages at
    // the weakest horizontal field a sample with status bit 4 clear can have, where e / H peaks.
    clear_h = ev.weakest_clear_h(m_h, sc);
    const stage_bounds big = ev.at(std::min(clear_h, m_max), m_max, sc, nullptr);
    stage_bounds weak = ev.at(clear_h, m_h, sc, terms);
    weak.calibrated_counts = std::max(weak.calibrated_counts, big.calibrated_counts);
    weak.level_counts = std::max(weak.level_counts, big.level_counts);
    return weak;
  };
  out.datapath = bounds(budget_scope::datapath, out.clear_h_datapath, nullptr);
  out.implementation = bounds(budget_scope::implementation, out.clear_h_implementation, nullptr);
  out.end_to_end = bounds(budget_scope::end_to_end, out.clear_h_end_to_end, &out.terms);
  return out;
}

std::string budget_text(const error_budget& b) {
  std::ostringstream os;
  os << "analytic budget for status bit 4 clear (threshold H_min = " << b.conditions.h_min_counts
     << " counts; weakest H then " << b.clear_h_datapath << " datapath, " << b.clear_h_end_to_end
     << " end to end), |M| <= " << b.conditions.max_field_counts
     << " counts, inclination <= " << b.conditions.max_inclination_deg
     << " deg (LSB = " << b.lsb_deg << " deg)\n";
  for (const budget_term& t : b.terms)
    os << "  " << std::left << std::setw(11) << t.stage << std::setw(13) << t.scope << std::right
       << std::setw(12) << std::setprecision(4) << t.value << ' ' << std::left << std::setw(7)
       << t.unit << t.name << '\n'
       << std::right;
  return os.str();
}

}  // namespace magfx::analysis
