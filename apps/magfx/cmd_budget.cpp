// magfx budget: the analytic error budget of a pipeline spec beside the measured cross-check
// (stage by stage), JSON and plots, sharded sweeps that merge exactly, the spec search for a
// target accuracy, and the README table of the shipped specs.
#include <algorithm>
#include <boost/json.hpp>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/cross_check_json.hpp"
#include "magfx/analysis/error_budget.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/spec_search.hpp"

namespace po = boost::program_options;
namespace json = boost::json;
namespace mp = magfx::analysis;

namespace magfx::app {
namespace {

/// One spec's analysis: budget and measured results (simulation, then any recordings).
struct run_entry {
  fixed::pipeline_spec spec;
  mp::error_budget budget;
  mp::cross_check_result sim;
  std::vector<mp::cross_check_result> recordings;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << text)) throw std::runtime_error(path + ": cannot write");
}

/// Progress on stderr, shown only once a run has taken more than two seconds.
struct progress_line {
  std::string label;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last = start;
  bool shown = false;
  void operator()(std::uint64_t done, std::uint64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (now - start < std::chrono::seconds(2) || now - last < std::chrono::milliseconds(500))
      return;
    last = now;
    shown = true;
    std::fprintf(stderr, "\r  %s: %llu / %llu samples (%.0f %%)", label.c_str(),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                 100.0 * static_cast<double>(done) / static_cast<double>(total));
    std::fflush(stderr);
  }
  void finish() const {
    if (shown) std::fprintf(stderr, "\n");
  }
};

mp::cross_check_result simulate(const fixed::pipeline_spec& spec, const mp::envelope& env,
                                mp::cross_check_options opt) {
  progress_line p{spec.name};
  opt.progress = [&p](std::uint64_t d, std::uint64_t t) { p(d, t); };
  mp::cross_check_result r = mp::run_cross_check(spec, env, opt);
  p.finish();
  return r;
}

json::object entry_json(const run_entry& e) {
  json::object o;
  o["spec"] = json::parse(mp::spec_to_json(e.spec));
  o["budget"] = mp::to_json(e.budget);
  o["simulation"] = mp::to_json(e.sim);
  json::array recs;
  for (const auto& r : e.recordings) recs.push_back(mp::to_json(r));
  o["recordings"] = std::move(recs);
  return o;
}

/// "x.xxxx LSB (y.yyyyy deg)".
std::string both(double lsb, double lsb_deg) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.3g LSB (%.3g°)", lsb, lsb * lsb_deg);
  return buf;
}

std::string readme_table(const std::vector<run_entry>& runs) {
  std::ostringstream os;
  os << "| spec | heading LSB | datapath bound | datapath max | datapath p99.9 | datapath RMS | "
        "end-to-end max | end-to-end p99.9 | end-to-end RMS | reference end-to-end RMS |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const run_entry& e : runs) {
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
  if (!runs.empty()) {
    const auto& s = runs.front().sim;
    os << "\nSimulated envelope: " << s.samples << " samples per spec (seed " << s.seed
       << "), all headings, pitch and roll uniform in ±60°, inclination in ±75°, |B| log-uniform "
          "from 300 counts to what fits the magnetometer (30000 counts for 16 bits), noise 0.5 "
          "counts sd; bound at H_min = 300 cos 75° = 77.6 counts. ";
    for (const run_entry& e : runs)
      for (const auto& r : e.recordings)
        os << "`" << e.spec.name << "` on " << r.source << " (" << r.evaluated
           << " samples): datapath max " << both(r.datapath.heading.max, e.budget.lsb_deg) << ". ";
    os << "Regenerate with `magfx budget --readme-table --samples " << s.samples
       << " --update-readme README.md`.\n";
  }
  return os.str();
}

void update_readme(const std::string& path, const std::string& table) {
  const std::string text = read_file(path);
  const std::string b = "<!-- budget-table:begin -->", en = "<!-- budget-table:end -->";
  const auto i = text.find(b), j = text.find(en);
  if (i == std::string::npos || j == std::string::npos || j < i)
    throw std::runtime_error(path + ": markers " + b + " / " + en + " not found");
  write_file(path, text.substr(0, i + b.size()) + "\n" + table + text.substr(j));
}

void plot(const std::string& dir, const run_entry& e, const mp::envelope& env,
          const mp::cross_check_options& base) {
  const double d = e.budget.lsb_deg;
  const std::string stem = dir + "/" + e.spec.name;
  {
    std::ofstream f(stem + "-vs-heading.dat");
    f << "# truth heading (deg)  max datapath error (deg)  max fixed-vs-truth error (deg)\n";
    for (std::size_t i = 0; i < 360; ++i)
      f << static_cast<double>(i) + 0.5 << ' ' << e.sim.datapath_by_heading[i] * d << ' '
        << e.sim.truth_by_heading[i] * d << '\n';
  }
  {
    // Word-length sweep: calibrated and level fraction bits around the spec's, bound vs measured.
    std::ofstream f(stem + "-vs-wordlength.dat");
    f << "# field frac bits  datapath bound (deg)  measured datapath max (deg)\n";
    mp::cross_check_options o = base;
    o.samples = std::max<std::uint64_t>(20000, base.samples / 20);
    o.shard_index = 0;
    o.shard_count = 1;
    for (int df = -6; df <= 4; ++df) {
      fixed::pipeline_spec s = e.spec;
      s.calibrated.frac += df;
      s.calibrated.width += df;
      s.level.frac += df;
      s.level.width += df;
      try {
        s.validate();
        const auto b = mp::analyse(s, mp::conditions_for(env));
        const auto r = mp::run_cross_check(s, env, o);
        f << s.calibrated.frac << ' ' << b.datapath.heading_lsb * d << ' '
          << r.datapath.heading.max * d << '\n';
      } catch (const std::exception&) {
        continue;  // a width outside the spec's limits: no point
      }
    }
  }
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,500\nset grid\n"
     << "set output '" << stem << "-vs-heading.png'\nset xlabel 'true heading (deg)'\n"
     << "set ylabel 'max |error| (deg)'\nset logscale y\nset title '" << e.spec.name
     << ": heading error against heading'\n"
     << "plot '" << stem
     << "-vs-heading.dat' u 1:2 w l t 'datapath (fixed vs reference)', '' u 1:3 w l t "
        "'end to end (fixed vs truth)'\n"
     << "set output '" << stem
     << "-vs-wordlength.png'\nset xlabel 'calibrated / level fraction bits'\n"
     << "set title '" << e.spec.name << ": datapath heading error against word length'\n"
     << "plot '" << stem
     << "-vs-wordlength.dat' u 1:2 w lp t 'analytic bound', '' u 1:3 w lp t 'measured max'\n";
  write_file(stem + ".gp", gp.str());
  const std::string cmd = "gnuplot '" + stem + ".gp'";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed on " + stem + ".gp");
  std::printf("plots: %s-vs-heading.png, %s-vs-wordlength.png\n", stem.c_str(), stem.c_str());
}

int search(const po::variables_map& vm, const mp::cross_check_options& base) {
  mp::search_options so;
  so.target_deg = vm["target-deg"].as<double>();
  so.mag_bits = vm["mag-bits"].as<int>();
  so.attitude_bits = vm["attitude-bits"].as<int>();
  so.model = vm["cost"].as<std::string>() == "bits" ? mp::cost_model::bits : mp::cost_model::area;
  if (vm["cost"].as<std::string>() != "bits" && vm["cost"].as<std::string>() != "area")
    throw std::invalid_argument("--cost " + vm["cost"].as<std::string>() + ": use bits or area");
  so.margin = vm["margin"].as<double>();
  fixed::pipeline_spec probe;
  probe.mag_bits = so.mag_bits;
  so.env = mp::default_envelope(probe);
  if (vm.count("hmin")) {
    so.h_min_counts = vm["hmin"].as<double>();
    so.env.min_field_counts =
        so.h_min_counts / std::cos(so.env.max_inclination_deg * 3.14159265358979323846 / 180.0);
  }
  const mp::search_result r = mp::search_spec(so);
  std::printf(
      "search: target %.6g deg, H_min %.4g counts, %d-bit magnetometer, cost model %s, "
      "%zu specs bounded\n",
      so.target_deg, so.env.h_min(), so.mag_bits, vm["cost"].as<std::string>().c_str(),
      r.evaluated);
  if (!r.found) {
    std::printf("no spec within the search space meets the target\n");
    return 1;
  }
  fixed::pipeline_spec best = r.best.spec;
  best.name = vm["name"].as<std::string>();
  std::printf(
      "chosen: heading %d bits, field frac %d, trig frac %d, heading CORDIC n=%d G=%d Ga=%d; "
      "bound %.6g deg; cost %.0f bits, %.0f full adders\n",
      best.heading_bits, best.level.frac, best.trig.frac, best.heading_cordic.iterations,
      best.heading_cordic.guard_bits, best.heading_cordic.angle_guard_bits, r.best.bound_deg,
      r.best.cost.bits, r.best.cost.area);
  mp::cross_check_options o = base;
  o.samples = vm["confirm-samples"].as<std::uint64_t>();
  const mp::cross_check_result m = simulate(best, so.env, o);
  const double lsb_deg = 360.0 / std::ldexp(1.0, best.heading_bits);
  const double measured = m.implementation.heading.max * lsb_deg;
  std::printf(
      "confirmed by the cross-check over %llu samples: implementation max %.6g deg, datapath max "
      "%.6g deg: %s\n",
      static_cast<unsigned long long>(m.evaluated), measured, m.datapath.heading.max * lsb_deg,
      measured <= so.target_deg ? "meets the target" : "FAILS");
  if (vm.count("pareto")) {
    std::printf("Pareto front (cost %s vs bound):\n", vm["cost"].as<std::string>().c_str());
    for (const auto& p : mp::pareto_front(so))
      std::printf(
          "  cost %8.0f bits %9.0f adders  bound %.6g deg  heading %d bits, field frac %d\n",
          p.cost.bits, p.cost.area, p.bound_deg, p.spec.heading_bits, p.spec.level.frac);
  }
  if (vm.count("out")) {
    write_file(vm["out"].as<std::string>(), mp::spec_to_json(best) + "\n");
    std::printf("wrote %s\n", vm["out"].as<std::string>().c_str());
  }
  return measured <= so.target_deg ? 0 : 1;
}

/// The source tree's data/ folder, from this file's path (the build passes absolute paths).
std::string default_data_dir() {
  std::string f = __FILE__;
  const std::string tail = "apps/magfx/cmd_budget.cpp";
  if (f.size() >= tail.size() && f.compare(f.size() - tail.size(), tail.size(), tail) == 0)
    return f.substr(0, f.size() - tail.size()) + "data";
  return "data";
}

std::pair<int, int> parse_shard(const std::string& s) {
  int i = 0, n = 0;
  char slash = 0;
  std::istringstream is(s);
  if (!(is >> i >> slash >> n) || slash != '/' || !is.eof() || n < 1 || i < 0 || i >= n)
    throw std::invalid_argument("--shard " + s + ": expected i/n with 0 <= i < n");
  return {i, n};
}

}  // namespace

int cmd_budget(int argc, char** argv) {
  po::options_description od("magfx budget: analytic error budget vs measured cross-check");
  od.add_options()("help,h", "this help")(
      "spec", po::value<std::vector<std::string>>()->composing(),
      "spec name or JSON file (repeatable; default default-16)")(
      "samples", po::value<std::uint64_t>()->default_value(200000), "simulated samples per spec")(
      "seed", po::value<std::uint64_t>()->default_value(1), "seed of the simulated envelope")(
      "threads",
      po::value<int>()->default_value(
          static_cast<int>(std::max(1u, std::min(2u, std::thread::hardware_concurrency())))),
      "worker threads")("shard", po::value<std::string>(),
                        "compute part i/n of the sweep (merge the JSON files with --merge)")(
      "json", po::value<std::string>(), "write the results (lossless) to this file")(
      "plot", po::value<std::string>(),
      "write gnuplot PNGs (error vs heading, vs word length) to this directory")(
      "realdata", "also cross-check the shipped recordings (sunsided full sphere, bazhin)")(
      "data-dir", po::value<std::string>()->default_value(default_data_dir()),
      "the repository's data/ folder (recordings)")(
      "merge", po::value<std::vector<std::string>>()->multitoken(),
      "merge shard JSON files instead of simulating")(
      "readme-table", "print the Markdown table of the shipped specs (all of them unless --spec)")(
      "update-readme", po::value<std::string>(),
      "with --readme-table: replace the table between the markers in this file")(
      "target-deg", po::value<double>(),
      "search the cheapest spec with an implementation bound within this")(
      "hmin", po::value<double>(),
      "weakest horizontal field for the search (counts; default 300 cos 75)")(
      "mag-bits", po::value<int>()->default_value(16), "search: magnetometer width")(
      "attitude-bits", po::value<int>()->default_value(16), "search: attitude angle width")(
      "cost", po::value<std::string>()->default_value("area"),
      "search cost model: area (full adders) or bits")(
      "margin", po::value<double>()->default_value(1.0),
      "search: accept when bound * margin <= target")(
      "confirm-samples", po::value<std::uint64_t>()->default_value(200000),
      "search: cross-check samples of the confirmation")(
      "pareto", "search: also print the Pareto front of cost against bound")(
      "name", po::value<std::string>()->default_value("search"),
      "search: name of the spec written by --out")("out", po::value<std::string>(),
                                                   "search: write the chosen spec here");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, od), vm);
  po::notify(vm);
  if (vm.count("help")) {
    std::cout << od << "\n";
    return 0;
  }
  mp::cross_check_options opt;
  opt.samples = vm["samples"].as<std::uint64_t>();
  opt.seed = vm["seed"].as<std::uint64_t>();
  opt.threads = vm["threads"].as<int>();
  if (opt.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  if (vm.count("shard"))
    std::tie(opt.shard_index, opt.shard_count) = parse_shard(vm["shard"].as<std::string>());
  if (vm.count("target-deg")) return search(vm, opt);

  std::vector<run_entry> runs;
  if (vm.count("merge")) {
    for (const std::string& path : vm["merge"].as<std::vector<std::string>>()) {
      const json::value doc = json::parse(read_file(path));
      if (!doc.is_object() || !doc.as_object().contains("runs") || !doc.at("runs").is_array())
        throw std::runtime_error(path + ": not a magfx budget JSON file (no \"runs\" array)");
      for (const json::value& rv : doc.at("runs").as_array()) {
        const fixed::pipeline_spec spec = mp::parse_spec(json::serialize(rv.at("spec")), path);
        mp::cross_check_result r = mp::result_from_json(rv.at("simulation"), path);
        auto it = std::find_if(runs.begin(), runs.end(),
                               [&](const run_entry& e) { return e.spec.name == spec.name; });
        if (it == runs.end()) {
          runs.push_back({spec,
                          mp::analyse(spec, mp::conditions_for(mp::default_envelope(spec))),
                          std::move(r),
                          {}});
        } else {
          if (mp::spec_to_json(it->spec) != mp::spec_to_json(spec))
            throw std::runtime_error(path + ": spec " + spec.name +
                                     " differs from the one merged before");
          mp::merge(it->sim, r);
        }
      }
    }
  } else {
    std::vector<std::string> names;
    if (vm.count("spec"))
      names = vm["spec"].as<std::vector<std::string>>();
    else if (vm.count("readme-table"))
      names = mp::shipped_spec_names();
    else
      names = {"default-16"};
    for (const std::string& n : names) {
      run_entry e;
      e.spec = mp::load_spec(n);
      const mp::envelope env = mp::default_envelope(e.spec);
      e.budget = mp::analyse(e.spec, mp::conditions_for(env));
      e.sim = simulate(e.spec, env, opt);
      if (vm.count("realdata") || vm.count("readme-table")) {
        const std::string data = vm["data-dir"].as<std::string>();
        e.recordings.push_back(mp::cross_check_recording(
            e.spec, mp::load_sunsided(data + "/sunsided-fullsphere"), env));
        e.recordings.push_back(
            mp::cross_check_recording(e.spec, mp::load_bazhin(data + "/bazhin/mag_out.txt"), env));
      }
      runs.push_back(std::move(e));
    }
  }
  bool ok = true;
  for (const run_entry& e : runs) {
    const bool complete = static_cast<int>(e.sim.shards.size()) == e.sim.shard_count;
    if (!vm.count("readme-table")) {
      std::cout << mp::cross_check_table(e.spec, e.budget, e.sim);
      if (!complete)
        std::cout << "(shards " << e.sim.shards.size() << " of " << e.sim.shard_count
                  << ": partial result)\n";
      for (const auto& r : e.recordings) std::cout << mp::cross_check_table(e.spec, e.budget, r);
      std::cout << mp::budget_text(e.budget) << "\n";
    }
    ok = ok && e.sim.bound_violations == 0 &&
         e.sim.datapath.heading.max <= e.budget.datapath.heading_lsb;
  }
  if (vm.count("readme-table")) {
    const std::string t = readme_table(runs);
    std::cout << t;
    if (vm.count("update-readme")) update_readme(vm["update-readme"].as<std::string>(), t);
  }
  if (vm.count("json")) {
    json::array arr;
    for (const run_entry& e : runs) arr.push_back(entry_json(e));
    write_file(vm["json"].as<std::string>(),
               json::serialize(json::object{{"runs", std::move(arr)}}) + "\n");
  }
  if (vm.count("plot"))
    for (const run_entry& e : runs)
      plot(vm["plot"].as<std::string>(), e, mp::default_envelope(e.spec), opt);
  if (!ok) std::cout << "FAILED: a measured datapath error exceeds its analytic bound\n";
  return ok ? 0 : 1;
}

}  // namespace magfx::app
