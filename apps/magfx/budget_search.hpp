// The search mode of `magfx budget` (--target-deg): its options and its run.
#pragma once

#include <string>

#include "magfx/analysis/search_report.hpp"
#include "options.hpp"

namespace magfx::app {

/// The search options, stored into `q` and `cost` on parse.
void add_search_options(command_options& o, analysis::search_request& q, std::string& cost);

/// Searches, confirms, prints; writes the chosen spec to `out` if given. Exit status: 0 when the
/// chosen spec meets the target.
int run_budget_search(const command_options& o, analysis::search_request q, const std::string& cost,
                      const std::string& out, const analysis::cross_check_options& sim);

}  // namespace magfx::app
