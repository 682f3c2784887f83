// The report of `magfx budget`: per spec the analytic error budget beside the measured
// cross-check (simulation, then the shipped recordings), computed or merged from shard JSON
// files, as text, lossless JSON and the README table of the shipped specs.
//
//   budget_request q;
//   q.specs = shipped_spec_names();
//   std::vector<budget_run> runs = run_budgets(q);
//   std::string table = budget_readme_table(runs);
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/error_budget.hpp"
#include "magfx/analysis/region_field.hpp"
#include "magfx/fixed/pipeline_spec.hpp"

namespace magfx::analysis {

/// One spec's analysis: budget and measured results (simulation, then any recordings).
struct budget_run {
  fixed::pipeline_spec spec;
  error_budget budget;
  cross_check_result sim;
  std::vector<cross_check_result> recordings;
  envelope env;  ///< what the simulation sampled (the plots' word-length sweep reuses it)
};

/// Progress of a simulated cross-check: called with a label (the spec's name), returns the
/// callback for that run, which is called with done == total once the run has ended.
using progress_factory =
    std::function<std::function<void(std::uint64_t done, std::uint64_t total)>(const std::string&)>;

/// What to analyse.
struct budget_request {
  std::vector<std::string> specs;  ///< shipped names or JSON files
  bool recordings = false;         ///< also cross-check data/sunsided-fullsphere and data/bazhin
  std::string data_dir = "data";
  cross_check_options simulation;
  progress_factory progress;  ///< may be empty
  /// The field of a site or region (magfx budget --site/--region) in place of the fixed envelope.
  std::optional<region_conditions> region;
};

/// The envelope a run uses: region_envelope(spec, *region), or default_envelope(spec).
envelope envelope_for(const fixed::pipeline_spec& spec,
                      const std::optional<region_conditions>& region);

/// The simulated cross-check of `spec` over `env`, with progress under the spec's name.
cross_check_result simulate(const fixed::pipeline_spec& spec, const envelope& env,
                            cross_check_options opt, const progress_factory& progress);

/// Budget and cross-check of every requested spec, in order.
std::vector<budget_run> run_budgets(const budget_request& request);

/// The runs of `magfx budget --json` files (shards of the same sweep merge exactly, in order of
/// first appearance). Throws std::runtime_error naming the file for a foreign or mismatched file.
std::vector<budget_run> merge_budget_files(const std::vector<std::string>& paths);

/// The measured datapath error stays within the analytic bound (and no sample exceeded its own).
bool within_bound(const budget_run& run);

/// The printed report of one run: cross-check tables (simulation, recordings) and the budget.
std::string budget_run_text(const budget_run& run);

/// {"runs": [...]} with spec, budget, simulation and recordings of each run (lossless), + "\n".
std::string budget_runs_json(const std::vector<budget_run>& runs);

/// The Markdown table of the README (between its budget-table markers) with the envelope note.
std::string budget_readme_table(const std::vector<budget_run>& runs);

}  // namespace magfx::analysis
