// The search mode of `magfx budget` (budget_search.hpp).
#include "budget_search.hpp"

#include <iostream>
#include <stdexcept>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/text_file.hpp"
#include "progress.hpp"

namespace magfx::app {

void add_search_options(command_options& o, analysis::search_request& q, std::string& cost) {
  o.add()("target-deg", po::value(&q.target_deg),
          "search the cheapest spec with an implementation bound within this")(
      "hmin", po::value<double>(),
      "weakest horizontal field for the search (counts; default 300 cos 75)")(
      "mag-bits", whole_number("mag-bits", &q.mag_bits, 4, 28), "search: magnetometer width")(
      "attitude-bits", whole_number("attitude-bits", &q.attitude_bits, 6, 30),
      "search: attitude angle width")("cost", po::value(&cost)->default_value("area"),
                                      "search cost model: area (full adders) or bits")(
      "margin", po::value(&q.margin)->default_value(1.0),
      "search: accept when bound * margin <= target")(
      "confirm-samples",
      whole_number<std::uint64_t>("confirm-samples", &q.confirm_samples, 1, max_count),
      "search: cross-check samples of the confirmation")(
      "pareto", "search: also print the Pareto front of cost against bound")(
      "name", po::value(&q.name)->default_value("search"), "search: name of the spec in --out");
}

int run_budget_search(const command_options& o, analysis::search_request q, const std::string& cost,
                      const std::string& out, const analysis::cross_check_options& sim) {
  const auto model = analysis::parse_cost_model(cost);
  if (!model) throw std::invalid_argument("--cost " + cost + ": use bits or area");
  q.model = *model;
  q.pareto = o.has("pareto");
  if (o.has("hmin")) q.h_min_counts = o.get<double>("hmin");
  const analysis::search_report r = analysis::run_search(q, sim, progress_lines("samples"));
  std::cout << r.text;
  if (r.found && !out.empty()) {
    analysis::write_text_file(out, analysis::spec_to_json(r.chosen) + "\n");
    std::cout << "wrote " << out << "\n";
  }
  return r.meets_target ? 0 : 1;
}

}  // namespace magfx::app
