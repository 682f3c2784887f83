// The Verilog generator of magfx: a pipeline spec in, synthesizable Verilog-2005 of the heading
// pipeline (pipelined or word-serial architecture) and its $readmemh testbench out.
//
//   auto d = magfx::hdl::generate(spec, magfx::hdl::architecture::pipelined, opts);
//   for (const auto& f : d.files) write(dir / f.name, f.text);   // or magfx::hdl::write_design
#pragma once

#include <string>
#include <vector>

#include "magfx/fixed/architecture.hpp"
#include "magfx/fixed/pipeline_spec.hpp"

namespace magfx::hdl {

/// The two architectures of docs/hdl.md (one sample per clock, or one shared CORDIC stage and
/// one shared multiplier): the enum the rtl-model uses too.
using fixed::architecture;
using fixed::name;

/// fixed::parse_architecture for a command-line value: throws std::invalid_argument naming the
/// text if it is not an architecture name.
architecture parse_architecture(const std::string& text);

/// What goes into the provenance header of every generated file.
struct options {
  std::string command_line = "magfx hdl";  ///< the command that produced the files
  std::string version = "unknown";         ///< magfx version
  /// > 0 (pipelined only): tb_magfx_blocks.sv also holds magfx_atan2_small, the heading CORDIC
  /// with inputs this wide, for the exhaustive block sets (scenario exhaustive, --bits). Test
  /// only: magfx_heading.v does not change.
  int small_atan2_bits = 0;
};

/// One generated file: a name relative to the output folder and its text.
struct file {
  std::string name;
  std::string text;
};

/// A generated design and the timing facts the testbenches and docs rely on.
struct design {
  std::string top;      ///< top module name: magfx_heading
  architecture arch{};  ///< architecture generated
  int latency = 0;      ///< clock edges from accepting a sample to its heading out_valid
  int interval = 1;     ///< clocks between accepted samples at full rate
  /// magfx_requant.v, one file per module (magfx_<block>.v, then magfx_heading.v), the
  /// testbenches tb_magfx_heading.sv (and tb_magfx_blocks.sv for the pipelined blocks), the
  /// place-and-route wrapper magfx_pnr_top.v with its pins magfx_pnr_up5k.pcf, and
  /// magfx_sources.f (the `sources`, one per line)
  std::vector<file> files;
  std::vector<std::string> sources;  ///< the synthesizable files of magfx_heading, in order
};

/// The design of any valid spec (one or two sensors, angles or accelerometer, exact, rounded or
/// narrow matrix accumulation, every rounding and overflow mode). Throws fixed::spec_error (via
/// validate) for a spec that does not hold together.
design generate(const fixed::pipeline_spec& spec, architecture arch, const options& opts);

/// The hand-written parameterised primitives (hdl/rtl/magfx_requant.v), embedded at build time.
const std::string& primitives_source();

/// Writes every file of `d` into `dir` (created if missing), each atomically; throws
/// std::runtime_error naming the file that could not be written or is a symbolic link.
void write_design(const design& d, const std::string& dir);

/// The files an earlier write_design left beside its magfx_sources.f (at `sources_list`): the
/// sources it lists, itself, and every testbench and place-and-route file the generator writes.
/// What `magfx hdl --force` may replace.
std::vector<std::string> design_files_listed_in(const std::string& sources_list);

}  // namespace magfx::hdl
