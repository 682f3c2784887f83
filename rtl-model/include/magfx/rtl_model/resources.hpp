// Hardware cost of an architecture: adders/subtractors and multipliers by operand width, register
// bits, table ROM bits and constant bits, collected from the model's own stage/program structure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace magfx::rtl_model {

/// A kind of arithmetic operator.
enum class op_kind : std::uint8_t {
  add_sub,     ///< adder, subtractor, negator, comparator or rounding incrementer
  multiplier,  ///< two-operand multiplier
  const_mult,  ///< multiplier by a constant (CORDIC gain compensation)
};

/// "add/sub", "multiplier", "const multiplier".
const char* name(op_kind k) noexcept;

/// `count` operators of one kind and operand widths (width_b = 0 for add/sub).
struct operator_group {
  op_kind kind = op_kind::add_sub;
  int width_a = 0;
  int width_b = 0;
  long count = 0;
  std::string where;  ///< the stages or steps that use it, comma separated
};

/// Everything one architecture instantiates.
struct resource_report {
  std::vector<operator_group> operators;  ///< merged by (kind, widths), widest first
  long register_bits = 0;                 ///< flip-flops of the datapath and control
  long rom_bits = 0;          ///< CORDIC angle tables stored as ROM (serial: muxed per step)
  long constant_bits = 0;     ///< hard-wired constants (pipelined table entries, gain constants)
  long coefficient_bits = 0;  ///< calibration and deviation coefficients (configuration registers)

  /// Adds n operators (merged with an existing group of the same kind and widths).
  void add(op_kind k, int width_a, int width_b, long n, const std::string& where);
  [[nodiscard]] long count(op_kind k) const noexcept;
  /// The table printed by `magfx rtl`.
  [[nodiscard]] std::string table() const;
};

}  // namespace magfx::rtl_model
