// The readable cross-check table: analytic bound beside measured max / p99.9 / RMS.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "magfx/analysis/cross_check.hpp"

namespace magfx::analysis {

std::string cross_check_table(const fixed::pipeline_spec& spec, const error_budget& b,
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
  os << "status bit 4 (weak horizontal field) set on " << r.status_counts[4]
     << " samples; with it clear, worst datapath error " << r.worst_clear_datapath_lsb
     << " LSB (bound " << b.datapath.heading_lsb << ")";
  if (r.fixed_truth.heading.count != 0)
    os << ", worst fixed-vs-truth " << r.worst_clear_truth_lsb << " LSB (bound "
       << b.end_to_end.heading_lsb << ")";
  os << "\nstatus bits set (0..7):";
  for (const std::uint64_t n : r.status_counts) os << ' ' << n;
  os << '\n';
  os << "overflow telemetry:";
  for (const auto& [k, v] : r.overflow)
    os << ' ' << k << " " << v.saturations << " saturations " << v.wraps << " wraps /" << v.samples
       << ';';
  os << '\n';
  return os.str();
}

}  // namespace magfx::analysis
