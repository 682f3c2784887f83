// Spec search: cost model, knobs to spec, greedy descent under the analytic bound, Pareto front.
#include "magfx/analysis/spec_search.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "magfx/analysis/error_budget.hpp"
#include "magfx/fixed/elaborated_spec.hpp"

namespace magfx::analysis {
namespace {

using fixed::pipeline_spec;
using fixed::qformat;
constexpr auto hte = fixed::rounding::half_to_even;
constexpr auto sat = fixed::overflow::saturate;

double cordic_cost(const fixed::cordic_spec& c, int xy_bits, int angle_bits) {
  const double wxy = fixed::cordic_register_bits(xy_bits, c.guard_bits),
               wz = angle_bits + c.angle_guard_bits;
  return c.iterations * (2.0 * wxy + wz);
}

double cordic_bits(const fixed::cordic_spec& c, int xy_bits, int angle_bits) {
  return 2.0 * fixed::cordic_register_bits(xy_bits, c.guard_bits) + angle_bits + c.angle_guard_bits;
}

double cost_value(const spec_cost& c, cost_model m) {
  return m == cost_model::bits ? c.bits : c.area;
}

/// Implementation bound in degrees, or +inf if the spec is not valid.
double bound_deg(const pipeline_spec& s, const budget_conditions& bc) {
  try {
    return analyse(s, bc).implementation.heading_lsb * 360.0 / std::ldexp(1.0, s.heading_bits);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
}

std::vector<std::function<bool(spec_knobs&)>> moves() {
  std::vector<std::function<bool(spec_knobs&)>> m;
  auto dec = [&m](auto field, int lo) {
    m.push_back([field, lo](spec_knobs& k) {
      int& v = field(k);
      if (v <= lo) return false;
      --v;
      return true;
    });
  };
  dec([](spec_knobs& k) -> int& { return k.heading_bits; }, 6);
  dec([](spec_knobs& k) -> int& { return k.field_frac; }, 0);
  dec([](spec_knobs& k) -> int& { return k.offset_frac; }, 0);
  dec([](spec_knobs& k) -> int& { return k.matrix_frac; }, 4);
  dec([](spec_knobs& k) -> int& { return k.trig_frac; }, 6);
  dec([](spec_knobs& k) -> int& { return k.deviation_trig_frac; }, 6);
  dec([](spec_knobs& k) -> int& { return k.deviation_coef_frac; }, 0);
  for (int i = 0; i < 3; ++i) {
    const int lo = i == 0 ? 4 : 0;
    dec([i](spec_knobs& k) -> int& { return k.tilt_cordic[static_cast<std::size_t>(i)]; }, lo);
    dec([i](spec_knobs& k) -> int& { return k.heading_cordic[static_cast<std::size_t>(i)]; }, lo);
    dec([i](spec_knobs& k) -> int& { return k.deviation_cordic[static_cast<std::size_t>(i)]; }, lo);
  }
  return m;
}

budget_conditions conditions(const search_options& opt) {
  budget_conditions bc = conditions_for(opt.env);
  if (opt.h_min_counts > 0) bc.h_min_counts = opt.h_min_counts;
  return bc;
}

/// A generous start: every knob at a value whose terms are negligible.
spec_knobs generous(int mag_bits) {
  spec_knobs k;
  k.heading_bits = 26;
  k.field_frac =
      std::min(16, 30 - mag_bits);  // level width mag_bits + 2 + frac <= 32 (atan2 input)
  k.offset_frac = 12;
  k.matrix_frac = 30;
  k.trig_frac = 24;  // CORDIC sin/cos: width + guard bits <= 30
  k.tilt_cordic = {30, 4, 14};
  k.heading_cordic = {32, 8, 12};
  k.deviation_trig_frac = 22;
  k.deviation_cordic = {28, 6, 8};
  k.deviation_coef_frac = 8;
  return k;
}

search_point point(const spec_knobs& k, const search_options& opt, const budget_conditions& bc,
                   std::size_t& evaluated) {
  search_point p;
  p.knobs = k;
  p.spec = spec_from_knobs(k, opt.mag_bits, opt.attitude_bits, "search");
  p.bound_deg = bound_deg(p.spec, bc);
  p.cost = cost_of(p.spec);
  ++evaluated;
  return p;
}

/// Greedy descent for one target (the cut with the best cost saving per bound increase first);
/// every accepted point is appended to `path`.
search_point descend(const search_options& opt, std::vector<search_point>& path,
                     std::size_t& evaluated) {
  const budget_conditions bc = conditions(opt);
  search_point cur = point(generous(opt.mag_bits), opt, bc, evaluated);
  if (cur.bound_deg * opt.margin > opt.target_deg) return cur;
  path.push_back(cur);
  const auto ms = moves();
  for (;;) {
    search_point best_next;
    double best_saving = 0, best_score = 0;
    for (const auto& mv : ms) {
      spec_knobs k = cur.knobs;
      if (!mv(k)) continue;
      search_point p = point(k, opt, bc, evaluated);
      if (!(p.bound_deg * opt.margin <= opt.target_deg)) continue;
      // Best saving per unit of bound spent: cheap-to-cut bits go first and the target's room
      // is not used up by one wasteful cut.
      const double saving = cost_value(cur.cost, opt.model) - cost_value(p.cost, opt.model);
      const double spent = std::max(p.bound_deg - cur.bound_deg, 1e-6 * opt.target_deg);
      if (saving > 0 && saving / spent > best_score) {
        best_score = saving / spent;
        best_saving = saving;
        best_next = std::move(p);
      }
    }
    if (best_saving <= 0) return cur;
    cur = std::move(best_next);
    path.push_back(cur);
  }
}

std::vector<search_point> non_dominated(std::vector<search_point> pts, cost_model m) {
  std::sort(pts.begin(), pts.end(), [m](const search_point& a, const search_point& b) {
    const double ca = cost_value(a.cost, m), cb = cost_value(b.cost, m);
    return ca != cb ? ca < cb : a.bound_deg < b.bound_deg;
  });
  std::vector<search_point> front;
  double best = std::numeric_limits<double>::infinity();
  for (search_point& p : pts)
    if (p.bound_deg < best) {
      best = p.bound_deg;
      front.push_back(std::move(p));
    }
  return front;
}

}  // namespace

spec_cost cost_of(const pipeline_spec& s) {
  spec_cost c;
  // Candidate specs may be invalid (their bound is then infinite): the width rules only.
  const int centred = fixed::elaborated_spec::centred_width(s);
  const int mac_sum = s.matrix.width + centred + 2;
  // Calibration: 3 offset subtractions, 9 multipliers, 6 adders, the three outputs.
  c.area +=
      3.0 * centred + 9.0 * s.matrix.width * centred + 6.0 * mac_sum + 3.0 * s.calibrated.width;
  c.bits += 3.0 * s.offset.width + 9.0 * s.matrix.width + 3.0 * centred + 3.0 * s.calibrated.width;
  if (s.tilt == fixed::tilt_form::eq5_sincos) {
    c.area += 2.0 * cordic_cost(s.tilt_cordic, s.trig.width, s.attitude_bits);
    c.area += 2.0 * s.trig.width * s.trig.width + 5.0 * s.calibrated.width * s.trig_product.width;
    c.area += 3.0 * (s.calibrated.width + s.trig_product.width + 2) + 2.0 * s.level.width;
    c.bits += 2.0 * cordic_bits(s.tilt_cordic, s.trig.width, s.attitude_bits) + 4.0 * s.trig.width +
              2.0 * s.trig_product.width + 2.0 * s.level.width;
  } else {
    // Both rotations charged at the wider (roll) unit's input width.
    const int rw = fixed::elaborated_spec::pitch_rotated_width(s);
    c.area += 2.0 * cordic_cost(s.tilt_cordic, rw, s.attitude_bits);
    c.area += 4.0 * rw * 30.0 + 2.0 * s.level.width;  // gain constants
    c.bits += 2.0 * cordic_bits(s.tilt_cordic, rw, s.attitude_bits) + 2.0 * s.level.width;
  }
  c.area += cordic_cost(s.heading_cordic, s.level.width, s.heading_bits) + s.heading_bits;
  c.bits += cordic_bits(s.heading_cordic, s.level.width, s.heading_bits) + s.heading_bits;
  if (s.deviation) {
    c.area += 2.0 * cordic_cost(s.deviation_cordic, s.deviation_trig.width, s.heading_bits);
    c.area += 4.0 * s.deviation_coef.width * s.deviation_trig.width +
              5.0 * (s.deviation_coef.width + s.deviation_trig.width) + s.heading_bits;
    c.bits += 2.0 * cordic_bits(s.deviation_cordic, s.deviation_trig.width, s.heading_bits) +
              6.0 * s.deviation_coef.width + 4.0 * s.deviation_trig.width + s.heading_bits;
  }
  return c;
}

pipeline_spec spec_from_knobs(const spec_knobs& k, int mag_bits, int attitude_bits,
                              const std::string& name) {
  pipeline_spec s;
  s.name = name;
  s.description = "found by magfx budget --target-deg";
  s.mag_bits = mag_bits;
  s.attitude_bits = attitude_bits;
  // Field signals hold |M1| up to sqrt(3) 2^(mag_bits-1) times the matrix gain: mag_bits + 2
  // integer bits (with the sign).
  s.offset = {mag_bits + 1 + k.offset_frac, k.offset_frac, true, hte, sat};
  s.matrix = {k.matrix_frac + 2, k.matrix_frac, true, hte, sat};
  s.calibrated = {mag_bits + 2 + k.field_frac, k.field_frac, true, hte, sat};
  s.tilt = fixed::tilt_form::eq5_sincos;
  s.trig = {k.trig_frac + 2, k.trig_frac, true, hte, sat};
  s.trig_product = s.trig;
  s.tilt_cordic = {k.tilt_cordic[0], k.tilt_cordic[1], k.tilt_cordic[2]};
  s.level = {mag_bits + 2 + k.field_frac, k.field_frac, true, hte, sat};
  s.heading_bits = k.heading_bits;
  s.heading_cordic = {k.heading_cordic[0], k.heading_cordic[1], k.heading_cordic[2]};
  s.heading_rounding = hte;
  s.deviation = true;
  // Coefficients and declination up to +-180 degrees = 2^(W-1) LSB: W + 1 integer bits.
  s.deviation_coef = {k.heading_bits + 1 + k.deviation_coef_frac, k.deviation_coef_frac, true, hte,
                      sat};
  s.deviation_trig = {k.deviation_trig_frac + 2, k.deviation_trig_frac, true, hte, sat};
  s.deviation_cordic = {k.deviation_cordic[0], k.deviation_cordic[1], k.deviation_cordic[2]};
  s.deviation_rounding = hte;
  return s;
}

search_result search_spec(const search_options& opt) {
  search_result r;
  std::vector<search_point> path;
  search_point best = descend(opt, path, r.evaluated);
  r.found = best.bound_deg * opt.margin <= opt.target_deg;
  r.best = std::move(best);
  r.pareto = non_dominated(std::move(path), opt.model);
  return r;
}

std::vector<search_point> pareto_front(const search_options& opt) {
  std::vector<search_point> all;
  std::size_t evaluated = 0;
  for (double t = 1.0; t > 1e-5; t /= 2.0) {
    search_options o = opt;
    o.target_deg = t;
    std::vector<search_point> path;
    search_point p = descend(o, path, evaluated);
    if (p.bound_deg * o.margin > t) break;
    all.push_back(std::move(p));
  }
  return non_dominated(std::move(all), opt.model);
}

}  // namespace magfx::analysis
