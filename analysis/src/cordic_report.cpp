// `magfx cordic` as library calls (cordic_report.hpp).
#include "magfx/analysis/cordic_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "appendf.hpp"
#include "magfx/analysis/cordic_accuracy.hpp"
#include "magfx/fixed/cordic_sizing.hpp"

namespace mf = magfx::fixed;

namespace magfx::analysis {

namespace {

using ull = unsigned long long;

/// The sized default of `bits` and the variations of one parameter each.
std::vector<mf::cordic_atan2_config> table_configs(const mf::cordic_atan2_config& def) {
  std::vector<mf::cordic_atan2_config> cfgs;
  for (int dn : {-4, -2, 0, 2}) {
    auto c = def;
    c.iterations += dn;
    cfgs.push_back(c);
  }
  for (int dg : {-6, -3, 2}) {
    auto c = def;
    c.xy_guard_bits = std::max(c.xy_guard_bits + dg, 0);
    cfgs.push_back(c);
  }
  for (int da : {-6, -3}) {
    auto c = def;
    c.angle_guard_bits = std::max(c.angle_guard_bits + da, 0);
    cfgs.push_back(c);
  }
  return cfgs;
}

void table_heading(std::ostream& os, int bits, bool exhaustive, const cordic_table_options& o) {
  os << "\n## " << bits << "-bit inputs, " << bits << "-bit binary angle\n\n";
  if (exhaustive)
    os << "Exhaustive: all " << (std::uint64_t{1} << (2 * bits)) << " pairs.\n\n";
  else
    os << "Seeded sample: " << o.sample_rows << " rows x 4096 = " << o.sample_rows * 4096
       << " pairs (even rows uniform over the full range, odd rows octave-stratified over "
          "|v| in [2^"
       << (bits - 8) << ", 2^" << bits << ")), plus 49 corner pairs; seed " << o.seed << ".\n\n";
  os << "| n | G | Ga | max err, \\|v\\| >= 2^" << bits - 2
     << " (LSB) | (deg) | max err, \\|v\\| >= 2^" << bits - 6
     << " (LSB) | (deg) | RMS, \\|v\\| >= 2^" << bits - 6 << " (LSB) | budget at 2^" << bits - 2
     << " (LSB) | above budget |\n"
     << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
}

void table_rows(std::ostream& os, int bits, const cordic_table_options& o) {
  const auto def = mf::cordic_atan2_config::sized(bits, bits);
  const bool exhaustive = bits <= 12;
  table_heading(os, bits, exhaustive, o);
  const double deg = 360.0 / std::ldexp(1.0, bits);
  for (const auto& c : table_configs(def)) {
    const mf::cordic_atan2 atan2{c};
    const auto r = exhaustive ? cordic_sweep_exhaustive(atan2, o.threads)
                              : cordic_sweep_sample(atan2, o.sample_rows, o.seed, o.threads);
    const double big = r.max_error_from(bits - 2), small = r.max_error_from(bits - 6);
    const double bound = mf::cordic_atan2_error_bound_lsb(
        c.angle_bits, c.iterations, c.xy_guard_bits, c.angle_guard_bits, c.final_rounding,
        std::ldexp(1.0, bits - 2));
    const bool is_def = c.iterations == def.iterations && c.xy_guard_bits == def.xy_guard_bits &&
                        c.angle_guard_bits == def.angle_guard_bits;
    std::string line;
    appendf(line, "| %d%s | %d | %d | %.4f | %.6f | %.4f | %.6f | %.4f | %.4f | %llu |\n",
            c.iterations, is_def ? " (default)" : "", c.xy_guard_bits, c.angle_guard_bits, big,
            big * deg, small, small * deg, r.merged_from(bits - 6).rms_lsb(), bound,
            static_cast<ull>(r.budget_violations));
    os << line;
    if (o.log) {
      line.clear();
      appendf(line, "%d-bit n=%d G=%d Ga=%d done (%.1f s)", bits, c.iterations, c.xy_guard_bits,
              c.angle_guard_bits, r.seconds);
      o.log(line);
    }
  }
}

}  // namespace

std::string describe(const mf::cordic_atan2_config& c) {
  std::ostringstream os;
  os << "input_bits=" << c.input_bits << " angle_bits=" << c.angle_bits
     << " iterations=" << c.iterations << " xy_guard_bits=" << c.xy_guard_bits
     << " angle_guard_bits=" << c.angle_guard_bits << " final_rounding=" << name(c.final_rounding)
     << " (datapath " << c.datapath_bits() << " bits, accumulator " << c.accumulator_bits()
     << " bits)";
  return os.str();
}

cordic_sweep_report cordic_sweep(
    const mf::cordic_atan2_config& cfg, unsigned threads,
    const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  const int n = cfg.input_bits;
  const mf::cordic_atan2 atan2{cfg};
  const std::uint64_t total = std::uint64_t{1} << n;
  const auto r = cordic_sweep_exhaustive(atan2, threads, [&](std::uint64_t done) {
    if (progress) progress(done, total);
  });
  if (progress) progress(total, total);
  cordic_sweep_report rep{r.batch_mismatches == 0 && r.budget_violations == 0, ""};
  appendf(rep.text, "%llu pairs in %.1f s\n\n", static_cast<ull>(r.pairs), r.seconds);
  rep.text += format_octave_table(r, cfg.angle_bits) + "\n";
  const auto all = r.merged_from(0);
  appendf(rep.text, "all nonzero inputs: max %.4f LSB, RMS %.4f LSB\n", all.max_abs_lsb,
          all.rms_lsb());
  appendf(rep.text, "max error for |v| >= 2^%d: %.4f LSB; for |v| >= 2^%d: %.4f LSB\n", n - 2,
          r.max_error_from(n - 2), n - 6, r.max_error_from(n - 6));
  appendf(rep.text, "batch != scalar: %llu; error above the budget: %llu\n",
          static_cast<ull>(r.batch_mismatches), static_cast<ull>(r.budget_violations));
  if (!rep.ok)
    appendf(rep.text, "first offending pair: y=%lld x=%lld\n",
            static_cast<long long>(r.first_bad_y), static_cast<long long>(r.first_bad_x));
  return rep;
}

std::string cordic_accuracy_document(const cordic_table_options& o) {
  std::ostringstream os;
  os << "# CORDIC atan2 accuracy (generated)\n\n"
     << "Generated by `" << o.command_line << "` (magfx " << o.version
     << "); do not edit by hand. Method and error budget: docs/cordic.md.\n\n"
     << "Max |error| of the bit-exact `magfx::fixed::cordic_atan2` against the exact atan2 "
        "(double atan2, decided with 50-digit Boost.Multiprecision within 2^(W-48) LSB of a "
        "threshold), in output LSB and degrees, by iterations n, x/y guard bits G and angle "
        "guard bits Ga; final rounding half_to_even. The default row is "
        "`cordic_atan2_config::sized(N, N)` (targets <= 0.6 LSB for |v| >= 2^(N-2), <= 0.95 "
        "LSB for |v| >= 2^(N-6)); the other rows change one parameter. \"budget\" is "
        "`cordic_atan2_error_bound_lsb` at |v| = 2^(N-2); \"above budget\" counts pairs (any "
        "|v|) whose error exceeds the budget at their own length.\n";
  for (int bits : {12, 16, 20, 24}) table_rows(os, bits, o);
  return os.str();
}

}  // namespace magfx::analysis
