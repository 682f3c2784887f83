// The two hardware architectures of the heading datapath, shared by the cycle-accurate model
// (rtl-model/) and the Verilog generator (hdl/), and their names ("pipelined", "serial").
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace magfx::fixed {

/// The architectures of docs/rtl-model.md and docs/hdl.md.
enum class architecture : std::uint8_t {
  pipelined,  ///< one sample per clock, every operation its own hardware
  serial,     ///< one CORDIC stage and one multiplier reused over many clocks (low power)
};

/// "pipelined" or "serial".
constexpr const char* name(architecture a) noexcept {
  return a == architecture::pipelined ? "pipelined" : "serial";
}

/// Inverse of name(architecture); nullopt for an unknown name.
constexpr std::optional<architecture> parse_architecture(std::string_view s) noexcept {
  if (s == "pipelined") return architecture::pipelined;
  if (s == "serial") return architecture::serial;
  return std::nullopt;
}

}  // namespace magfx::fixed
