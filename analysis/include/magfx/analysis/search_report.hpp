// `magfx budget --target-deg`: the cheapest spec whose implementation bound meets a target
// (spec_search.hpp), confirmed by a simulated cross-check, with an optional Pareto front; the
// printed report and the chosen spec.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "magfx/analysis/budget_report.hpp"
#include "magfx/analysis/spec_search.hpp"

namespace magfx::analysis {

struct search_request {
  double target_deg = 0.01;
  int mag_bits = 16, attitude_bits = 16;
  cost_model model = cost_model::area;
  double margin = 1.0;
  std::optional<double> h_min_counts;       ///< weakest horizontal field; default 300 cos 75 counts
  std::optional<region_conditions> region;  ///< the envelope of a site or region (region_field.hpp)
  std::uint64_t confirm_samples = 200000;
  bool pareto = false;
  std::string name = "search";  ///< name of the chosen spec
};

struct search_report {
  bool found = false;
  bool meets_target = false;  ///< the confirming cross-check stays within the target
  fixed::pipeline_spec chosen;
  std::string text;  ///< what `magfx budget` prints
};

/// "area" or "bits"; nullopt otherwise.
std::optional<cost_model> parse_cost_model(const std::string& name);
const char* name(cost_model m);

/// Searches, confirms the chosen spec with `base` (its sample count replaced by
/// confirm_samples) and reports.
search_report run_search(const search_request& request, const cross_check_options& base,
                         const progress_factory& progress);

}  // namespace magfx::analysis
