// Opt-in overflow telemetry: per-site counts of saturations and wraps, observed range, report.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "magfx/fixed/int128.hpp"
#include "magfx/fixed/overflow.hpp"

namespace magfx::fixed {

/// Number of bits a two's complement (or unsigned) integer needs to hold every value in [lo, hi].
constexpr int bits_needed(i128 lo, i128 hi, bool is_signed) noexcept {
  int w = 1;
  while (w < 127 && !(fits_width(lo, w, is_signed) && fits_width(hi, w, is_signed))) ++w;
  return w;
}

/// One quantisation point (a signal) being watched. Pass a pointer to it to requantize(); a null
/// pointer means telemetry is off and costs one predictable branch.
struct overflow_site {
  std::string name;               ///< the signal's name, e.g. "tilt.my2"
  std::uint64_t samples = 0;      ///< values observed
  std::uint64_t saturations = 0;  ///< out-of-range values clamped (or zeroed) by a saturate mode
  std::uint64_t wraps = 0;        ///< out-of-range values wrapped
  i128 min_seen = std::numeric_limits<i128>::max();  ///< smallest pre-overflow value (raw LSBs)
  i128 max_seen = std::numeric_limits<i128>::min();  ///< largest pre-overflow value (raw LSBs)
  int width = 0;                                     ///< destination width of the last observation
  bool is_signed = true;  ///< destination signedness of the last observation
  i128 range_lo = 0;      ///< destination minimum (raw) of the last observation
  i128 range_hi = 0;      ///< destination maximum (raw) of the last observation

  overflow_site() = default;
  /// A site named `site_name`.
  explicit overflow_site(std::string site_name) : name(std::move(site_name)) {}

  /// Record one pre-overflow value `v` about to be fitted into `dest_width` bits with `mode`.
  /// The range is the mode's own: saturate_symmetric treats the signed minimum as out of range.
  void observe(i128 v, int dest_width, bool dest_signed, overflow mode) noexcept {
    width = dest_width;
    is_signed = dest_signed;
    range_lo = min_raw_of(dest_width, dest_signed);
    range_hi = max_raw_of(dest_width, dest_signed);
    const i128 lo = (mode == overflow::saturate_symmetric && dest_signed) ? -range_hi : range_lo;
    ++samples;
    if (v < min_seen) min_seen = v;
    if (v > max_seen) max_seen = v;
    if (v < lo || v > range_hi) {
      if (mode == overflow::wrap) {
        ++wraps;
      } else {
        ++saturations;
      }
    }
  }

  /// Total out-of-range events.
  [[nodiscard]] std::uint64_t overflows() const noexcept { return saturations + wraps; }

  /// How far the observed range went outside the destination range, in destination LSBs
  /// (0 if it never left it).
  [[nodiscard]] i128 max_excess_lsb() const noexcept {
    if (samples == 0) return 0;
    i128 excess = 0;
    if (max_seen > range_hi) excess = max_seen - range_hi;
    if (min_seen < range_lo && range_lo - min_seen > excess) excess = range_lo - min_seen;
    return excess;
  }

  /// Extra integer bits the destination would need to hold every observed value (0 if none).
  [[nodiscard]] int excess_bits() const noexcept {
    if (samples == 0) return 0;
    const int need = bits_needed(min_seen, max_seen, is_signed);
    return need > width ? need - width : 0;
  }

  /// Forget all observations, keep the name.
  void reset() noexcept { *this = overflow_site(std::move(name)); }
};

/// A registry of named sites. Sites have stable addresses (std::map nodes), so pointers handed to
/// requantize() stay valid while the registry lives.
class overflow_telemetry {
 public:
  /// The site called `site_name`, created on first use.
  overflow_site& site(std::string_view site_name) {
    auto it = sites_.find(site_name);
    if (it == sites_.end()) {
      it = sites_.emplace(std::string(site_name), overflow_site(std::string(site_name))).first;
    }
    return it->second;
  }

  /// The site called `site_name`, or nullptr if it was never created.
  [[nodiscard]] const overflow_site* find(std::string_view site_name) const {
    const auto it = sites_.find(site_name);
    return it == sites_.end() ? nullptr : &it->second;
  }

  /// Every site, sorted by name.
  [[nodiscard]] std::vector<const overflow_site*> sites() const {
    std::vector<const overflow_site*> out;
    out.reserve(sites_.size());
    for (const auto& kv : sites_) out.push_back(&kv.second);
    return out;
  }

  /// True if any site saw an out-of-range value.
  [[nodiscard]] bool any_overflow() const noexcept {
    for (const auto& kv : sites_) {
      if (kv.second.overflows() != 0) return true;
    }
    return false;
  }

  /// Reset every site's counters.
  void reset() noexcept {
    for (auto& kv : sites_) kv.second.reset();
  }

  /// A plain-text table: one line per site with samples, saturations, wraps, observed raw range,
  /// destination range, and the excess in LSBs and bits. Overflowing sites are marked "OVERFLOW".
  [[nodiscard]] std::string report() const {
    std::ostringstream os;
    os << "site samples saturations wraps min_seen max_seen range_lo range_hi excess_lsb "
          "excess_bits status\n";
    for (const auto& kv : sites_) {
      const overflow_site& s = kv.second;
      os << s.name << ' ' << s.samples << ' ' << s.saturations << ' ' << s.wraps << ' ';
      if (s.samples == 0) {
        os << "- - - - 0 0 unused\n";
        continue;
      }
      os << to_string(s.min_seen) << ' ' << to_string(s.max_seen) << ' ' << to_string(s.range_lo)
         << ' ' << to_string(s.range_hi) << ' ' << to_string(s.max_excess_lsb()) << ' '
         << s.excess_bits() << ' ' << (s.overflows() != 0 ? "OVERFLOW" : "ok") << '\n';
    }
    return os.str();
  }

 private:
  std::map<std::string, overflow_site, std::less<>> sites_;
};

}  // namespace magfx::fixed
