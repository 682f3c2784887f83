// The report of `magfx budget` (budget_report.hpp).
#include "magfx/analysis/budget_report.hpp"

#include <algorithm>
#include <boost/json.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "magfx/analysis/cross_check_json.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/ref/json_reader.hpp"

namespace json = boost::json;

namespace magfx::analysis {

namespace {

json::object run_json(const budget_run& e) {
  json::object o;
  o["spec"] = json::parse(spec_to_json(e.spec));
  o["budget"] = to_json(e.budget);
  o["simulation"] = to_json(e.sim);
  json::array recs;
  for (const auto& r : e.recordings) recs.push_back(to_json(r));
  o["recordings"] = std::move(recs);
  return o;
}

/// Adds one run of a JSON file: a new spec, or a shard of one merged before.
void merge_run(std::vector<budget_run>& runs, const json::value& rv, const std::string& path) {
  const ref::json_reader rd(path);
  const json::object& run = rd.object(rv, "runs[]");
  const fixed::pipeline_spec spec = parse_spec(json::serialize(rd.at(run, "spec")), path);
  cross_check_result r = result_from_json(rd.at(run, "simulation"), path);
  auto it = std::find_if(runs.begin(), runs.end(),
                         [&](const budget_run& e) { return e.spec.name == spec.name; });
  if (it == runs.end()) {
    const envelope env = default_envelope(spec);
    runs.push_back({spec, analyse(spec, conditions_for(env)), std::move(r), {}, env});
    return;
  }
  if (spec_to_json(it->spec) != spec_to_json(spec))
    throw std::runtime_error(path + ": spec " + spec.name + " differs from the one merged before");
  merge(it->sim, r);
}

/// "x.xxxx LSB (y.yyyyy deg)".
std::string both(double lsb, double lsb_deg) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.3g LSB (%.3g°)", lsb, lsb * lsb_deg);
  return buf;
}

void table_row(std::ostream& os, const budget_run& e) {
  const double d = e.budget.lsb_deg;
  const auto& dp = e.sim.datapath.heading;
  const auto& ft = e.sim.fixed_truth.heading;
  char lsb[40];
  std::snprintf(lsb, sizeof lsb, "%.3g°", d);
  os << "| `" << e.spec.name << "` | " << lsb << " | " << both(e.budget.datapath.heading_lsb, d)
     << " | " << both(dp.max, d) << " | " << both(dp.quantile(0.999), d) << " | "
     << both(dp.rms(), d) << " | " << both(ft.max, d) << " | " << both(ft.quantile(0.999), d)
     << " | " << both(ft.rms(), d) << " | " << both(e.sim.ref_truth.heading.rms(), d) << " |\n";
}

void envelope_note(std::ostream& os, const std::vector<budget_run>& runs) {
  const auto& s = runs.front().sim;
  os << "\nSimulated envelope: " << s.samples << " samples per spec (seed " << s.seed
     << "), all headings, pitch and roll uniform in ±60°, inclination in ±75°, |B| log-uniform "
        "from 300 counts to what fits the magnetometer (30000 counts for 16 bits), noise 0.5 "
        "counts sd; bound for the samples whose status bit 4 is clear (threshold H_min = 300 cos "
        "75° = 77.6 counts), at the weakest H such a sample can have (docs/error-budget.md). ";
  for (const budget_run& e : runs)
    for (const auto& r : e.recordings)
      os << "`" << e.spec.name << "` on " << r.source << " (" << r.evaluated
         << " samples): datapath max " << both(r.datapath.heading.max, e.budget.lsb_deg) << ". ";
  os << "Regenerate with `magfx budget --readme-table --count " << s.samples
     << " --update-readme README.md`.\n";
}

}  // namespace

cross_check_result simulate(const fixed::pipeline_spec& spec, const envelope& env,
                            cross_check_options opt, const progress_factory& progress) {
  if (!progress) return run_cross_check(spec, env, opt);
  auto shown = progress(spec.name);
  opt.progress = shown;
  cross_check_result r = run_cross_check(spec, env, opt);
  shown(1, 1);
  return r;
}

envelope envelope_for(const fixed::pipeline_spec& spec,
                      const std::optional<region_conditions>& region) {
  return region ? region_envelope(spec, *region) : default_envelope(spec);
}

std::vector<budget_run> run_budgets(const budget_request& q) {
  std::vector<budget_run> runs;
  for (const std::string& name : q.specs) {
    budget_run e;
    e.spec = load_spec(name);
    const envelope env = envelope_for(e.spec, q.region);
    e.env = env;
    e.budget = analyse(e.spec, conditions_for(env));
    e.sim = simulate(e.spec, env, q.simulation, q.progress);
    // The recordings hold one sensor's readings and the recorded angles (cross_check_recording's
    // precondition): dual-sensor and accelerometer specs are budgeted on the simulation only.
    const bool recordable =
        e.spec.sensors == 1 && e.spec.attitude == fixed::attitude_source::angles;
    if (q.recordings && recordable) {
      e.recordings.push_back(cross_check_recording(
          e.spec, ref::load_sunsided(q.data_dir + "/sunsided-fullsphere"), env));
      e.recordings.push_back(
          cross_check_recording(e.spec, ref::load_bazhin(q.data_dir + "/bazhin/mag_out.txt"), env));
    }
    runs.push_back(std::move(e));
  }
  return runs;
}

std::vector<budget_run> merge_budget_files(const std::vector<std::string>& paths) {
  std::vector<budget_run> runs;
  for (const std::string& path : paths) {
    const json::value doc = ref::parse_json(ref::read_text_file(path), path);
    if (!doc.is_object() || !doc.as_object().contains("runs") ||
        !doc.as_object().at("runs").is_array())
      throw std::runtime_error(path + ": not a magfx budget JSON file (no \"runs\" array)");
    for (const json::value& rv : doc.as_object().at("runs").as_array()) merge_run(runs, rv, path);
  }
  return runs;
}

bool within_bound(const budget_run& e) {
  return e.sim.bound_violations == 0 && e.sim.datapath.heading.max <= e.budget.datapath.heading_lsb;
}

std::string budget_run_text(const budget_run& e) {
  std::ostringstream os;
  os << cross_check_table(e.spec, e.budget, e.sim);
  if (static_cast<int>(e.sim.shards.size()) != e.sim.shard_count)
    os << "(shards " << e.sim.shards.size() << " of " << e.sim.shard_count << ": partial result)\n";
  for (const auto& r : e.recordings) os << cross_check_table(e.spec, e.budget, r);
  os << budget_text(e.budget) << "\n";
  return os.str();
}

std::string budget_runs_json(const std::vector<budget_run>& runs) {
  json::array arr;
  for (const budget_run& e : runs) arr.push_back(run_json(e));
  return json::serialize(json::object{{"runs", std::move(arr)}}) + "\n";
}

std::string budget_readme_table(const std::vector<budget_run>& runs) {
  std::ostringstream os;
  os << "| spec | heading LSB | datapath bound | datapath max | datapath p99.9 | datapath RMS | "
        "end-to-end max | end-to-end p99.9 | end-to-end RMS | reference end-to-end RMS |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const budget_run& e : runs) table_row(os, e);
  if (!runs.empty()) envelope_note(os, runs);
  return os.str();
}

}  // namespace magfx::analysis
