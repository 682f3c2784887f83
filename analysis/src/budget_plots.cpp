// The plots of `magfx budget --plot DIR` (budget_plots.hpp).
#include "magfx/analysis/budget_plots.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "gnuplot.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/ref/output_file.hpp"

namespace magfx::analysis {

namespace {

void write_heading_data(const std::string& path, const budget_run& e) {
  const double d = e.budget.lsb_deg;
  ref::output_file out(path);
  std::ostream& f = out.stream();
  f << "# truth heading (deg)  max datapath error (deg)  max fixed-vs-truth error (deg)\n";
  for (std::size_t i = 0; i < 360; ++i)
    f << static_cast<double>(i) + 0.5 << ' ' << e.sim.datapath_by_heading[i] * d << ' '
      << e.sim.truth_by_heading[i] * d << '\n';
  out.commit();
}

void write_word_length_data(const std::string& path, const std::vector<word_length_point>& pts) {
  ref::output_file out(path);
  std::ostream& f = out.stream();
  f << "# field frac bits  datapath bound (deg)  measured datapath max (deg)\n";
  for (const auto& p : pts)
    f << p.field_frac << ' ' << p.bound_deg << ' ' << p.measured_max_deg << '\n';
  out.commit();
}

std::string gnuplot_script(const std::string& stem, const std::string& name) {
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,500\nset grid\n"
     << "set output '" << stem << "-vs-heading.png'\nset xlabel 'true heading (deg)'\n"
     << "set ylabel 'max |error| (deg)'\nset logscale y\nset title '" << name
     << ": heading error against heading'\n"
     << "plot '" << stem
     << "-vs-heading.dat' u 1:2 w l t 'datapath (fixed vs reference)', '' u 1:3 w l t "
        "'end to end (fixed vs truth)'\n"
     << "set output '" << stem
     << "-vs-wordlength.png'\nset xlabel 'calibrated / level fraction bits'\n"
     << "set title '" << name << ": datapath heading error against word length'\n"
     << "plot '" << stem
     << "-vs-wordlength.dat' u 1:2 w lp t 'analytic bound', '' u 1:3 w lp t 'measured max'\n";
  return gp.str();
}

}  // namespace

std::vector<word_length_point> word_length_sweep(const fixed::pipeline_spec& spec,
                                                 const envelope& env,
                                                 const cross_check_options& base) {
  cross_check_options o = base;
  o.samples = std::max<std::uint64_t>(20000, base.samples / 20);
  o.shard_index = 0;
  o.shard_count = 1;
  o.progress = nullptr;
  std::vector<word_length_point> pts;
  for (int df = -6; df <= 4; ++df) {
    fixed::pipeline_spec s = spec;
    s.calibrated.frac += df;
    s.calibrated.width += df;
    s.level.frac += df;
    s.level.width += df;
    try {
      s.validate();
      const auto b = analyse(s, conditions_for(env));
      const auto r = run_cross_check(s, env, o);
      pts.push_back({s.calibrated.frac, b.datapath.heading_lsb * b.lsb_deg,
                     r.datapath.heading.max * b.lsb_deg});
    } catch (const std::exception&) {
      continue;  // a width outside the spec's limits: no point
    }
  }
  return pts;
}

std::vector<std::string> write_budget_plots(const std::string& dir, const budget_run& e,
                                            const cross_check_options& base) {
  std::filesystem::create_directories(dir);
  const std::string stem = dir + "/" + e.spec.name;
  write_heading_data(stem + "-vs-heading.dat", e);
  write_word_length_data(stem + "-vs-wordlength.dat", word_length_sweep(e.spec, e.env, base));
  write_text_file(stem + ".gp", gnuplot_script(stem, e.spec.name));
  run_gnuplot(stem + ".gp");
  return {stem + "-vs-heading.png", stem + "-vs-wordlength.png"};
}

}  // namespace magfx::analysis
