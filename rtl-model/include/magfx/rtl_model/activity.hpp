// Switching activity: per-register toggle counts (bits that change at a clock edge), the usual
// proxy for a datapath's dynamic power (P ~ toggles x capacitance x V^2 x f).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "magfx/rtl_model/clocked.hpp"

namespace magfx::rtl_model {

/// Toggles of one register over a run.
struct register_toggles {
  std::size_t index = 0;      ///< position in the model's registers()
  std::uint64_t toggles = 0;  ///< bit changes summed over every edge observed
};

/// Counts, for every register of a model, how many bits change at each edge.
class activity_counter {
 public:
  /// Registers as the model lists them; every value starts at 0 (the model's power-up state).
  explicit activity_counter(std::span<const register_info> regs);

  /// One edge's values (one per register, low bits as in register_info::width).
  void observe(const std::uint64_t* values, std::size_t count) noexcept;

  [[nodiscard]] std::uint64_t edges() const noexcept { return edges_; }
  [[nodiscard]] std::uint64_t total_toggles() const noexcept;
  [[nodiscard]] std::span<const std::uint64_t> toggles() const noexcept { return toggles_; }
  /// The `n` registers with the most toggles, most first (ties by register order).
  [[nodiscard]] std::vector<register_toggles> top(std::size_t n) const;
  /// A text summary: total, per sample, per edge, and the top `n` registers.
  [[nodiscard]] std::string summary(std::uint64_t samples, std::size_t n) const;
  /// Zeroes the counts (the last values are kept, so the next edge counts from them).
  void clear() noexcept;

 private:
  std::vector<register_info> regs_;
  std::vector<std::uint64_t> last_, toggles_;
  std::uint64_t edges_ = 0;
};

}  // namespace magfx::rtl_model
