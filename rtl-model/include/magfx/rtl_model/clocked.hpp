// The clocking and handshake interface shared by the rtl-model architectures: ports, register
// descriptions for waveforms and activity, the probe hook, and the architecture names.
//
//   magfx::rtl_model::pipelined_model m(spec, constants);
//   m.reset();
//   m.step({true, sample});                 // one rising clock edge; returns true if accepted
//   if (m.output().valid) use(m.output().stages->heading);
#pragma once

#include <cstdint>
#include <string>

#include "magfx/fixed/architecture.hpp"
#include "magfx/fixed/heading_pipeline.hpp"

namespace magfx::rtl_model {

/// The architectures (one enum for the model and the Verilog generator), by their fixed/ names.
using fixed::architecture;
using fixed::name;
using fixed::parse_architecture;

/// What the environment drives into the model before a clock edge.
struct input_port {
  bool valid = false;            ///< in_valid: `data` holds a sample
  fixed::pipeline_input data{};  ///< the sample (raw counts / binary angles)
  /// out_ready: the consumer takes the result shown by output() at this edge (if valid). While it
  /// is low a result is held, never lost (docs/hdl.md, "Handshake").
  bool out_ready = true;
};

/// What the model drives after a clock edge (registered outputs).
struct output_port {
  bool valid = false;  ///< out_valid: a result not yet taken (taken at an edge with out_ready)
  /// Every intermediate of the sample now at the output (its `heading` is the output register);
  /// points into the model and stays valid until the next step() or reset().
  const fixed::pipeline_stages* stages = nullptr;
};

/// One register (or register field) as waveforms and toggle counts see it.
struct register_info {
  std::string scope;  ///< stage or unit name (a VCD $scope)
  std::string name;   ///< field name within the scope
  int width = 1;      ///< bits (values are two's complement, low `width` bits)
};

class activity_counter;
class vcd_writer;

/// Observers called after every clock edge when attached (both off by default: the models test a
/// single null pointer per edge). `values[r]` is register r's value, low `width` bits.
struct probe {
  activity_counter* activity = nullptr;
  vcd_writer* vcd = nullptr;
  std::uint64_t width_violations = 0;  ///< register values found outside their declared width
};

/// Mask of the low `width` bits (width 1..64).
constexpr std::uint64_t width_mask(int width) noexcept {
  return width >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << width) - 1U;
}

/// Sends one edge's register values to the attached observers.
void record(probe& p, std::uint64_t cycle, const std::uint64_t* values, std::size_t count);

}  // namespace magfx::rtl_model
