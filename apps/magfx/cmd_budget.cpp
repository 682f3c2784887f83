// magfx budget: the analytic error budget of a pipeline spec beside the measured cross-check
// (stage by stage), JSON and plots, sharded sweeps that merge exactly, the spec search for a
// target accuracy, and the README table of the shipped specs (magfx/analysis/budget_report.hpp).
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "budget_search.hpp"
#include "magfx/analysis/budget_plots.hpp"
#include "magfx/analysis/budget_report.hpp"
#include "magfx/analysis/marked_section.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/analysis/world_map.hpp"
#include "magfx/ref/share_dir.hpp"
#include "progress.hpp"
#include "region_options.hpp"

namespace mp = magfx::analysis;

namespace magfx::app {

namespace {
/// --world-map DIR: the heat map of the first --spec (default-16) and where it keeps --limit-lsb.
int run_world_map(const command_options& o) {
  const auto spec =
      mp::load_spec(o.has("spec") ? o.get<std::vector<std::string>>("spec").front() : "default-16");
  const std::vector<ref::wmm_model> models = ref::load_wmm_models(ref::shipped_path("data/wmm"));
  const mp::world_map m =
      mp::bound_map(spec, models, date_or_newest_epoch(o, models), o.get<double>("counts-per-ut"));
  const double limit = o.get<double>("limit-lsb");
  const std::string summary = mp::map_summary(m, limit);
  std::cout << summary;
  if (o.has("update-readme"))
    mp::update_marked_section(o.get<std::string>("update-readme"), "world-map-summary", summary);
  std::cout << "wrote " << mp::write_world_map(o.get<std::string>("world-map"), m, limit) << "\n";
  return 0;
}
}  // namespace

int cmd_budget(int argc, char** argv) {
  mp::budget_request q;
  mp::search_request sq;
  std::string json, out, plot, readme, cost;
  command_options o("magfx budget: analytic error budget vs measured cross-check");
  o.specs("spec name or JSON file (repeatable; default default-16)")
      .count(&q.simulation.samples, 200000, "simulated samples per spec")
      .seed(&q.simulation.seed, 1, "seed of the simulated envelope")
      .threads(&q.simulation.threads, default_threads(2))
      .shard("compute part i/n of the sweep (merge the JSON files with --merge)")
      .json(&json, "write the results (lossless) to this file")
      .out(&out, "search: write the chosen spec here", false)
      .deprecated("samples", "count");
  o.add()("plot", po::value(&plot), "write gnuplot PNGs (error vs heading, vs word length) to DIR")(
      "realdata", "also cross-check the shipped recordings (sunsided full sphere, bazhin)")(
      "data-dir", po::value(&q.data_dir),
      "folder of the recordings (default: the shipped data/, docs/install.md)")(
      "merge", po::value<std::vector<std::string>>()->multitoken(),
      "merge shard JSON files instead of simulating")(
      "readme-table", "print the Markdown table of the shipped specs (all of them unless --spec)")(
      "update-readme", po::value(&readme),
      "with --readme-table: replace the table between the markers in this file; with "
      "--world-map: the world-map-summary section");
  add_search_options(o, sq, cost);
  add_site_options(o, "whose WMM field the budget holds for");
  add_region_options(o);
  if (!o.parse(argc, argv)) return 0;
  if (o.has("update-readme") && !o.has("readme-table") && !o.has("world-map"))
    throw std::invalid_argument(
        "--update-readme FILE needs --readme-table (or --world-map): it replaces their section");
  if (o.has("world-map")) return run_world_map(o);
  q.region = sq.region = region_conditions_of(o);
  if (q.region) std::cout << mp::region_text(*q.region);
  const shard s = o.get_shard();
  q.simulation.shard_index = s.index;
  q.simulation.shard_count = s.count;
  if (o.has("target-deg")) return run_budget_search(o, sq, cost, out, q.simulation);
  if (!out.empty()) throw std::invalid_argument("--out belongs to the search (--target-deg)");
  const bool table = o.has("readme-table");
  q.specs = o.has("spec") ? o.get<std::vector<std::string>>("spec")
            : table       ? mp::shipped_spec_names()
                          : std::vector<std::string>{"default-16"};
  q.recordings = table || o.has("realdata");
  if (q.recordings && !o.has("data-dir")) q.data_dir = ref::shipped_path("data").string();
  q.progress = progress_lines("samples");
  const auto runs = o.has("merge")
                        ? mp::merge_budget_files(o.get<std::vector<std::string>>("merge"))
                        : mp::run_budgets(q);
  bool ok = true;
  for (const auto& e : runs) {
    if (!table) std::cout << mp::budget_run_text(e);
    ok = ok && mp::within_bound(e);
  }
  const std::string readme_table = table ? mp::budget_readme_table(runs) : "";
  std::cout << readme_table;
  if (table && !readme.empty()) mp::update_marked_section(readme, "budget-table", readme_table);
  if (!json.empty()) mp::write_text_file(json, mp::budget_runs_json(runs));
  for (const auto& e : runs)
    if (!plot.empty())
      for (const auto& png : mp::write_budget_plots(plot, e, q.simulation))
        std::cout << "wrote " << png << "\n";
  if (!ok) std::cout << "FAILED: a measured datapath error exceeds its analytic bound\n";
  return ok ? 0 : 1;
}

}  // namespace magfx::app
