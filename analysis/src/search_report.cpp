// `magfx budget --target-deg`: the searched spec, confirmed and reported (search_report.hpp).
#include "magfx/analysis/search_report.hpp"

#include <cmath>

#include "appendf.hpp"

namespace magfx::analysis {

namespace {

search_options options_of(const search_request& q) {
  search_options so;
  so.target_deg = q.target_deg;
  so.mag_bits = q.mag_bits;
  so.attitude_bits = q.attitude_bits;
  so.model = q.model;
  so.margin = q.margin;
  fixed::pipeline_spec probe;
  probe.mag_bits = so.mag_bits;
  probe.name = q.name;
  so.env = envelope_for(probe, q.region);
  if (q.h_min_counts) {
    so.h_min_counts = *q.h_min_counts;
    so.env.min_field_counts =
        so.h_min_counts / std::cos(so.env.max_inclination_deg * 3.14159265358979323846 / 180.0);
  }
  return so;
}

void describe_chosen(std::string& out, const fixed::pipeline_spec& best, const search_point& p) {
  appendf(out,
          "chosen: heading %d bits, field frac %d, trig frac %d, heading CORDIC n=%d G=%d Ga=%d; "
          "bound %.6g deg; cost %.0f bits, %.0f full adders\n",
          best.heading_bits, best.level.frac, best.trig.frac, best.heading_cordic.iterations,
          best.heading_cordic.guard_bits, best.heading_cordic.angle_guard_bits, p.bound_deg,
          p.cost.bits, p.cost.area);
}

void describe_pareto(std::string& out, const search_options& so) {
  appendf(out, "Pareto front (cost %s vs bound):\n", name(so.model));
  for (const auto& p : pareto_front(so))
    appendf(out, "  cost %8.0f bits %9.0f adders  bound %.6g deg  heading %d bits, field frac %d\n",
            p.cost.bits, p.cost.area, p.bound_deg, p.spec.heading_bits, p.spec.level.frac);
}

}  // namespace

std::optional<cost_model> parse_cost_model(const std::string& n) {
  if (n == "area") return cost_model::area;
  if (n == "bits") return cost_model::bits;
  return std::nullopt;
}

const char* name(cost_model m) {
  return m == cost_model::bits ? "bits" : "area";
}

search_report run_search(const search_request& q, const cross_check_options& base,
                         const progress_factory& progress) {
  const search_options so = options_of(q);
  const search_result r = search_spec(so);
  search_report rep;
  appendf(rep.text,
          "search: target %.6g deg, H_min %.4g counts, %d-bit magnetometer, cost model %s, "
          "%zu specs bounded\n",
          so.target_deg, so.env.h_min(), so.mag_bits, name(so.model), r.evaluated);
  if (!r.found) {
    rep.text += "no spec within the search space meets the target\n";
    return rep;
  }
  rep.found = true;
  rep.chosen = r.best.spec;
  rep.chosen.name = q.name;
  describe_chosen(rep.text, rep.chosen, r.best);
  cross_check_options o = base;
  o.samples = q.confirm_samples;
  const cross_check_result m = simulate(rep.chosen, so.env, o, progress);
  const double lsb_deg = 360.0 / std::ldexp(1.0, rep.chosen.heading_bits);
  const double measured = m.implementation.heading.max * lsb_deg;
  rep.meets_target = measured <= so.target_deg;
  appendf(rep.text,
          "confirmed by the cross-check over %llu samples: implementation max %.6g deg, datapath "
          "max %.6g deg: %s\n",
          static_cast<unsigned long long>(m.evaluated), measured, m.datapath.heading.max * lsb_deg,
          rep.meets_target ? "meets the target" : "FAILS");
  if (q.pareto) describe_pareto(rep.text, so);
  return rep;
}

}  // namespace magfx::analysis
