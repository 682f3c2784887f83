// Mergeable error distribution.
#include "magfx/analysis/error_stats.hpp"

#include <algorithm>
#include <cmath>

namespace magfx::analysis {

int error_stats::bin_of(double e) {
  const double a = std::abs(e);
  if (!(a > std::ldexp(1.0, min_octave))) return 0;
  const double pos = (std::log2(a) - min_octave) * bins_per_octave;
  return std::clamp(static_cast<int>(std::ceil(pos)), 1, bin_count - 1);
}

double error_stats::bin_upper(int b) {
  return std::exp2(static_cast<double>(b) / bins_per_octave + min_octave);
}

void error_stats::add(double e) {
  const double a = std::abs(e);
  if (hist.empty()) hist.assign(bin_count, 0);
  ++count;
  max = std::max(max, a);
  // Squares up to 2^100 units (|e| < 2^22) are summed exactly; anything larger is clamped there.
  const double sq = std::min(std::ldexp(a * a, sq_frac), std::ldexp(1.0, 100));
  sum_sq += static_cast<fixed::i128>(std::nearbyint(sq));
  ++hist[static_cast<std::size_t>(bin_of(a))];
}

void error_stats::merge(const error_stats& o) {
  if (o.count == 0) return;
  if (hist.empty()) hist.assign(bin_count, 0);
  count += o.count;
  max = std::max(max, o.max);
  sum_sq += o.sum_sq;
  for (std::size_t i = 0; i < hist.size(); ++i) hist[i] += o.hist[i];
}

double error_stats::rms() const {
  if (count == 0) return 0.0;
  return std::sqrt(std::ldexp(static_cast<double>(sum_sq), -sq_frac) / static_cast<double>(count));
}

double error_stats::quantile(double q) const {
  if (count == 0) return 0.0;
  const auto need = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count)));
  std::uint64_t cum = 0;
  for (std::size_t b = 0; b < hist.size(); ++b) {
    cum += hist[b];
    if (cum >= need)
      return b == 0 ? std::min(max, std::ldexp(1.0, min_octave))
                    : std::min(max, bin_upper(static_cast<int>(b)));
  }
  return max;
}

}  // namespace magfx::analysis
