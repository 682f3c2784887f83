// A Value Change Dump (IEEE 1364 section 18) writer: header with $timescale and one $scope/$var
// per register, a clock, then value changes only. GTKWave and every HDL viewer open it.
#pragma once

#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "magfx/rtl_model/clocked.hpp"

namespace magfx::rtl_model {

/// Writes the registers of one model as a VCD. Edge k (k >= 1) is at time 10 k (ns): clk rises,
/// registers take their new values; clk falls at 10 k + 5. Time 0 holds the power-up values.
class vcd_writer {
 public:
  /// Writes the header; `module` names the top scope (e.g. "pipelined_default_16").
  vcd_writer(std::ostream& out, std::span<const register_info> regs, const std::string& module,
             const std::string& comment);

  /// One edge's values (one per register). Only values that changed are written.
  void observe(std::uint64_t cycle, const std::uint64_t* values, std::size_t count);

  /// Number of value-change records written (clock excluded).
  [[nodiscard]] std::uint64_t changes() const noexcept { return changes_; }

 private:
  void write_value(std::size_t r, std::uint64_t v);
  std::ostream& out_;
  std::vector<int> widths_;
  std::vector<std::string> ids_;
  std::vector<std::uint64_t> last_;
  std::uint64_t changes_ = 0;
};

}  // namespace magfx::rtl_model
