// A CORDIC sin/cos unit memoised over its whole input domain. For a binary angle of W <= 16
// bits the unit's 2^W results are computed once, by the unit itself, so a lookup equals
// cordic_rotate::sincos() bit for bit by construction (and the tests check it exhaustively).
// This is the software model's shortcut only: the hardware keeps the CORDIC (rtl-model/ and
// hdl/ step its micro-rotations).
//
//   magfx::fixed::cordic_rotate unit{magfx::fixed::cordic_rotate_config::sized(18, 16)};
//   magfx::fixed::sincos_table table(unit);   // 2^16 entries, built in a few milliseconds
//   magfx::fixed::cordic_vec2 cs = table(angle);  // == unit.sincos(angle)
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/fixed/cordic_rotate.hpp"

namespace magfx::fixed {

class sincos_table {
 public:
  /// Widest memoised angle: 2^16 entries of (cos, sin), 256 KiB as int16 (vector_bits <= 16)
  /// or 512 KiB as int32, so a table stays in a 1 MiB L2 cache.
  static constexpr int max_angle_bits = 16;

  /// True if a unit of this configuration can be memoised (angle width and int32 outputs).
  [[nodiscard]] static bool fits(const cordic_rotate_config& c) noexcept {
    return c.angle_bits <= max_angle_bits && c.vector_bits <= 31;
  }

  /// Tabulates unit.sincos over every angle; std::invalid_argument unless fits(unit.config()).
  explicit sincos_table(const cordic_rotate& unit) {
    const cordic_rotate_config& c = unit.config();
    if (!fits(c))
      throw std::invalid_argument("sincos_table: angle_bits = " + std::to_string(c.angle_bits) +
                                  " exceeds " + std::to_string(max_angle_bits));
    const std::size_t n = std::size_t{1} << c.angle_bits;
    mask_ = n - 1U;
    std::vector<std::uint64_t> angle(n);
    for (std::size_t a = 0; a < n; ++a) angle[a] = a;
    std::vector<std::int64_t> cs(n), sn(n);
    unit.sincos_batch(angle, cs, sn);  // equal to sincos() per angle (tested)
    // Outputs are signed vector_bits wide, so the narrow form holds them exactly when B <= 16.
    if (c.vector_bits <= 16) {
      narrow_.resize(2 * n);
      for (std::size_t a = 0; a < n; ++a) {
        narrow_[2 * a] = static_cast<std::int16_t>(cs[a]);
        narrow_[2 * a + 1] = static_cast<std::int16_t>(sn[a]);
      }
    } else {
      wide_.resize(2 * n);
      for (std::size_t a = 0; a < n; ++a) {
        wide_[2 * a] = static_cast<std::int32_t>(cs[a]);
        wide_[2 * a + 1] = static_cast<std::int32_t>(sn[a]);
      }
    }
  }

  /// (cos, sin) of the angle's low angle_bits bits, as the unit's sincos() gives them.
  [[nodiscard]] cordic_vec2 operator()(std::uint64_t angle) const noexcept {
    const std::size_t i = 2 * (angle & mask_);
    if (!narrow_.empty()) return {narrow_[i], narrow_[i + 1]};
    return {wide_[i], wide_[i + 1]};
  }

  /// Starts loading the entry of `angle` into the cache (a lookup soon after then rarely waits).
  void prefetch(std::uint64_t angle) const noexcept {
    const std::size_t i = 2 * (angle & mask_);
    if (!narrow_.empty())
      __builtin_prefetch(narrow_.data() + i);
    else
      __builtin_prefetch(wide_.data() + i);
  }

  [[nodiscard]] std::size_t size() const noexcept { return mask_ + 1U; }

  /// Configurations whose tables shared() keeps.
  static constexpr std::size_t cache_entries = 8;

  /// The table of `unit` from a process-wide cache of the most recently used configurations: a
  /// table depends only on the configuration, and callers such as the cross-check build a
  /// pipeline per sensor model. Thread-safe; a configuration is built once while it stays among
  /// the last cache_entries used.
  [[nodiscard]] static std::shared_ptr<const sincos_table> shared(const cordic_rotate& unit) {
    const cordic_rotate_config& key = unit.config();  // a table depends on nothing else
    struct entry {
      cordic_rotate_config key;
      std::shared_ptr<const sincos_table> table;
      std::uint64_t used;
    };
    static std::mutex mutex;
    static std::vector<entry> cache;
    static std::uint64_t clock = 0;
    const std::lock_guard<std::mutex> lock(mutex);
    ++clock;
    for (entry& e : cache)
      if (e.key == key) {
        e.used = clock;
        return e.table;
      }
    auto table = std::make_shared<const sincos_table>(unit);
    if (cache.size() < cache_entries) {
      cache.push_back({key, table, clock});
    } else {
      entry* oldest = &cache.front();
      for (entry& e : cache)
        if (e.used < oldest->used) oldest = &e;
      *oldest = {key, table, clock};
    }
    return table;
  }

 private:
  std::vector<std::int16_t> narrow_;  // cos, sin interleaved, when vector_bits <= 16
  std::vector<std::int32_t> wide_;    // otherwise
  std::uint64_t mask_ = 0;
};

}  // namespace magfx::fixed
