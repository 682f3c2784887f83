// `magfx cordic` as library calls (cordic_report.hpp).
#include "magfx/analysis/cordic_report.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "appendf.hpp"
#include "magfx/analysis/cordic_accuracy.hpp"
#include "magfx/analysis/parallel_for.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/cordic_sizing.hpp"
#include "magfx/fixed/heading_pipeline.hpp"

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
  if (exhaustive && bits > 12)
    os << "Exhaustive: all " << (std::uint64_t{1} << (2 * bits))
       << " pairs, folded by the eight symmetries of the square (one representative per orbit, "
          "weighted by its size; docs/cordic.md, \"Folded sweep\").\n\n";
  else if (exhaustive)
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
  const bool exhaustive = bits <= 16;
  table_heading(os, bits, exhaustive, o);
  const double deg = 360.0 / std::ldexp(1.0, bits);
  for (const auto& c : table_configs(def)) {
    const mf::cordic_atan2 atan2{c};
    const auto r = bits <= 12   ? cordic_sweep_exhaustive(atan2, o.threads)
                   : exhaustive ? cordic_sweep_folded(atan2, o.threads)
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

/// Max |error| of cos and sin (output LSB, against double cos/sin: within 2^(f-50) LSB) over every
/// angle of unit u, and the angles whose error exceeds error_bound_lsb(2^(B-2)) in a component.
struct sincos_sweep {
  double max_lsb = 0.0, sum_sq = 0.0, bound = 0.0;
  std::uint64_t angles = 0, above = 0;
};

sincos_sweep sweep_every_angle(const mf::cordic_rotate& u, unsigned threads) {
  const auto& c = u.config();
  const int f = c.sincos_frac_bits(), w = c.angle_bits;
  const double scale = std::ldexp(1.0, f), turn = std::ldexp(1.0, w);
  const std::uint64_t count = std::uint64_t{1} << w, chunk = 65536;
  sincos_sweep total;
  total.bound = u.error_bound_lsb(std::ldexp(1.0, c.vector_bits - 2));
  std::vector<sincos_sweep> parts(threads);
  parallel_for((count + chunk - 1) / chunk, static_cast<int>(threads), [&](std::size_t i, int t) {
    const std::uint64_t a0 = i * chunk, n = std::min(chunk, count - a0);
    std::vector<std::uint64_t> a(n);
    std::vector<std::int64_t> cs(n), sn(n);
    for (std::uint64_t k = 0; k < n; ++k) a[k] = a0 + k;
    u.sincos_batch(a, cs, sn);
    sincos_sweep& p = parts[static_cast<std::size_t>(t)];
    for (std::uint64_t k = 0; k < n; ++k) {
      const double th = 2.0 * std::numbers::pi * static_cast<double>(a[k]) / turn;
      const double ec = std::fabs(static_cast<double>(cs[k]) - std::cos(th) * scale);
      const double es = std::fabs(static_cast<double>(sn[k]) - std::sin(th) * scale);
      p.max_lsb = std::max({p.max_lsb, ec, es});
      p.sum_sq += ec * ec + es * es;
      p.above += (ec > total.bound || es > total.bound) ? 1U : 0U;
    }
    p.angles += n;
  });
  for (const auto& p : parts) {
    total.max_lsb = std::max(total.max_lsb, p.max_lsb);
    total.sum_sq += p.sum_sq;
    total.angles += p.angles;
    total.above += p.above;
  }
  return total;
}

void unit_row_atan2(std::ostream& os, const std::string& spec, const char* unit,
                    const mf::cordic_atan2& u, const cordic_table_options& o) {
  const auto& c = u.config();
  const int n = c.input_bits;
  const bool folded = n <= 16;
  const auto r = folded ? cordic_sweep_folded(u, o.threads)
                        : cordic_sweep_sample(u, o.sample_rows, o.seed, o.threads);
  std::string line;
  appendf(
      line, "| `%s` | %s | %d-bit x, y | %d | %d | %d | %d | %s | %.4f | %.4f | %.4f | %llu |\n",
      spec.c_str(), unit, n, c.angle_bits, c.iterations, c.xy_guard_bits, c.angle_guard_bits,
      folded ? "exhaustive (folded)" : "sample", r.max_error_from(n - 2), r.max_error_from(n - 6),
      r.merged_from(n - 6).rms_lsb(), static_cast<ull>(r.budget_violations));
  os << line;
  if (o.log) o.log(spec + " " + unit + " done");
}

void unit_row_sincos(std::ostream& os, const std::string& spec, const char* unit,
                     const mf::cordic_rotate& u, const cordic_table_options& o) {
  const auto& c = u.config();
  const sincos_sweep r = sweep_every_angle(u, o.threads);
  const double rms = std::sqrt(r.sum_sq / (2.0 * static_cast<double>(r.angles)));
  std::string line;
  appendf(line,
          "| `%s` | %s | Q2.%d | %d | %d | %d | %d | every angle (%llu) | %.4f | %.4f | "
          "%.4f | %llu |\n",
          spec.c_str(), unit, c.sincos_frac_bits(), c.angle_bits, c.iterations, c.xy_guard_bits,
          c.angle_guard_bits, static_cast<ull>(r.angles), r.max_lsb, r.bound, rms,
          static_cast<ull>(r.above));
  os << line;
  if (o.log) o.log(spec + " " + unit + " done");
}

/// The CORDIC units of every shipped spec, each at its real widths.
void shipped_units(std::ostream& os, const cordic_table_options& o) {
  std::ostringstream atan2_rows, sincos_rows;
  for (const std::string& name : shipped_spec_names()) {
    const mf::pipeline_spec spec = load_spec(name);
    const mf::heading_pipeline p(spec, quantise(spec, {}));
    unit_row_atan2(atan2_rows, name, "heading", p.heading_unit(), o);
    if (const auto* u = p.attitude_pitch_unit()) unit_row_atan2(atan2_rows, name, "pitch", *u, o);
    if (const auto* u = p.attitude_roll_unit()) unit_row_atan2(atan2_rows, name, "roll", *u, o);
    if (spec.tilt == mf::tilt_form::eq5_sincos)
      unit_row_sincos(sincos_rows, name, "tilt", p.tilt_sincos_unit(), o);
    if (const auto* u = p.deviation_unit()) unit_row_sincos(sincos_rows, name, "deviation", *u, o);
  }
  os << "\n## The CORDIC units of the shipped specs\n\n"
     << "Each unit at the widths its spec gives it. atan2 (the heading unit, whose inputs have the "
        "level format's width): exhaustive, folded, up to 16-bit inputs; above that the seeded "
        "sample of the tables above (2^(2N) pairs is out of reach for N > 16). Max error for |v| "
        ">= 2^(N-2) and >= 2^(N-6), RMS for |v| >= 2^(N-6), pairs above the budget.\n\n"
     << "| spec | unit | inputs | W | n | G | Ga | method | max err, \\|v\\| >= 2^(N-2) (LSB) | "
        "max err, \\|v\\| >= 2^(N-6) (LSB) | RMS (LSB) | above budget |\n"
     << "|---|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|\n"
     << atan2_rows.str()
     << "\nsin/cos: every one of the 2^W angles through `sincos_batch`; max and RMS error of both "
        "components in output LSB against double cos/sin (within 2^(f-50) LSB), the unit's "
        "`error_bound_lsb(2^(B-2))` and the angles above it.\n\n"
     << "| spec | unit | output | W | n | G | Ga | method | max err (LSB) | bound (LSB) | RMS "
        "(LSB) "
        "| above bound |\n"
     << "|---|---|---|---:|---:|---:|---:|---|---:|---:|---:|---:|\n"
     << sincos_rows.str();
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
  const std::uint64_t total = (std::uint64_t{1} << (n - 1)) + 1;  // rows of the fold
  const auto r = cordic_sweep_folded(atan2, threads, [&](std::uint64_t done) {
    if (progress) progress(done, total);
  });
  if (progress) progress(total, total);
  cordic_sweep_report rep{
      r.batch_mismatches == 0 && r.angle_mismatches == 0 && r.budget_violations == 0, ""};
  appendf(rep.text, "%llu pairs (folded by symmetry) in %.1f s\n\n", static_cast<ull>(r.pairs),
          r.seconds);
  rep.text += format_octave_table(r, cfg.angle_bits) + "\n";
  const auto all = r.merged_from(0);
  appendf(rep.text, "all nonzero inputs: max %.4f LSB, RMS %.4f LSB\n", all.max_abs_lsb,
          all.rms_lsb());
  appendf(rep.text, "max error for |v| >= 2^%d: %.4f LSB; for |v| >= 2^%d: %.4f LSB\n", n - 2,
          r.max_error_from(n - 2), n - 6, r.max_error_from(n - 6));
  appendf(rep.text,
          "batch != scalar: %llu; angle() != scalar: %llu; error above the budget: %llu\n",
          static_cast<ull>(r.batch_mismatches), static_cast<ull>(r.angle_mismatches),
          static_cast<ull>(r.budget_violations));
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
  shipped_units(os, o);
  return os.str();
}

}  // namespace magfx::analysis
