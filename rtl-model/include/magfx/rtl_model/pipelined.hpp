// The fully pipelined architecture: one sample per clock, every operation its own hardware, each
// CORDIC unrolled one micro-rotation per stage. docs/rtl-model.md lists its stages and registers.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/simd_path.hpp"
#include "magfx/rtl_model/clocked.hpp"
#include "magfx/rtl_model/resources.hpp"

namespace magfx::rtl_model {

enum class lane_reg : std::uint8_t;  // the CORDIC registers kept as lanes (pipelined_detail.hpp)

/// One pipeline stage: its register name prefix and the operations that load it.
struct stage_info {
  int index = 0;
  std::string name;              ///< e.g. "s25_heading_pre"
  std::vector<std::string> ops;  ///< operations computed between stage index-1 and index
  long register_bits = 0;        ///< live registers of the stage, valid bit included
};

/// Cycle-accurate model of the fully pipelined datapath of one spec.
///
/// Timing: stage 0 is the input register. A sample offered with in_valid at edge t is captured
/// there at edge t and leaves stage k at edge t + k; out_valid is high after edge t + latency()
/// with that sample's result. Output back-pressure never stalls the pipeline: a result the
/// consumer does not take (out_ready low) waits in an output buffer of output_buffer_depth()
/// entries, and in_ready is low while that many samples are accepted and not yet taken; with
/// out_ready high, in_ready stays high (a new sample every clock) and the buffer stays empty.
/// reset() clears every valid bit and empties the buffer; data registers keep their values (no
/// reset, as in most datapaths) and load only when their stage's incoming valid is high.
class pipelined_model {
 public:
  pipelined_model(const fixed::pipeline_spec& spec, const fixed::pipeline_constants& constants);
  ~pipelined_model();
  pipelined_model(const pipelined_model&) = delete;
  pipelined_model& operator=(const pipelined_model&) = delete;

  /// Synchronous reset: every stage's valid bit cleared, the cycle count kept.
  void reset() noexcept;
  /// in_ready before the next edge (the environment also holds it low while rst is high).
  [[nodiscard]] bool in_ready() const noexcept {
    return flight_ + held_ < static_cast<std::size_t>(output_buffer_depth());
  }
  /// Entries of the output buffer: latency() + 1 samples in flight plus the one taken at the edge
  /// in_ready looks at (the generator's magfx_heading has the same).
  [[nodiscard]] int output_buffer_depth() const noexcept { return last_ + 2; }
  /// One rising clock edge. Returns true if `in` was accepted (in.valid && in_ready()).
  /// Throws std::out_of_range (before any register changes) if an accepted input exceeds its width.
  bool step(const input_port& in);
  /// Registered outputs after the last edge.
  [[nodiscard]] const output_port& output() const noexcept { return out_; }

  /// Edges from acceptance to out_valid (= index of the last stage).
  [[nodiscard]] int latency() const noexcept { return last_; }
  /// Clocks between accepted samples at full rate.
  [[nodiscard]] static constexpr int cycles_per_sample() noexcept { return 1; }
  /// Edges since construction.
  [[nodiscard]] std::uint64_t cycle() const noexcept { return cycle_; }

  [[nodiscard]] const std::vector<stage_info>& stages() const noexcept { return stages_; }
  /// Every live register (stage scope, field, width), valid bits included: what VCD and activity
  /// see.
  [[nodiscard]] std::span<const register_info> registers() const noexcept { return regs_; }
  /// Operators, register bits and constants of this architecture, from its stage list.
  [[nodiscard]] resource_report resources() const;
  /// Observers called after every edge; nullptr detaches.
  void attach_probe(probe* p);
  /// The bit-exact pipeline whose arithmetic the stages call.
  [[nodiscard]] const fixed::heading_pipeline& datapath() const noexcept { return pl_; }

  struct op;     // one operation of one stage (pipelined.cpp)
  struct token;  // the registers a sample occupies as it travels (pipelined.cpp)
  struct iteration_run;
  struct unit_lanes;
  struct reg_ref;

 private:
  void exec(const op& o, token& t, std::size_t lane);
  void exec_calibration_attitude(const op& o, token& t, std::size_t lane);
  void exec_tilt(const op& o, token& t, std::size_t lane);
  void exec_heading_deviation(const op& o, token& t, std::size_t lane);
  void iterate_runs();
  template <fixed::simd_path P>
  void iterate_run(const iteration_run& r, std::size_t lane, std::size_t from, std::size_t n);
  [[nodiscard]] std::int64_t* lanes(lane_reg r) noexcept {
    return lanes_.data() + static_cast<std::size_t>(r) * lane_stride_;
  }
  [[nodiscard]] unit_lanes at(lane_reg x, std::size_t lane) noexcept;
  void build_plan();
  void capture();
  void build_schedule();
  void build_registers();

  fixed::heading_pipeline pl_;
  std::vector<op> ops_;
  std::vector<op> plan_;             // ops_ but the micro-rotations, which runs_ holds
  std::vector<iteration_run> runs_;  // each unit's consecutive micro-rotations, one entry
  std::vector<token> slots_;         // ring: the sample in stage s is slots_[(head_ - s) & mask_]
  std::vector<std::int64_t> lanes_;  // the CORDIC x, y, z of slot i at lane mask_ - i
  std::size_t lane_stride_ = 0;      // elements per lane register (slots plus padding)
  fixed::simd_path path_;            // the micro-rotations' instruction set (at construction)
  std::size_t mask_ = 0, head_ = 0;
  int last_ = 0;
  std::uint64_t cycle_ = 0;
  output_port out_{};
  std::vector<fixed::pipeline_stages> buffer_;  // output buffer ring, held_ entries from buf_head_
  std::size_t buf_head_ = 0, held_ = 0, flight_ = 0;  // flight_: accepted, not yet at the end
  std::vector<stage_info> stages_;
  std::vector<register_info> regs_;
  std::vector<reg_ref> reg_refs_;
  std::vector<std::uint64_t> values_;
  probe* probe_ = nullptr;
  std::array<std::array<std::int64_t, 6>, 3> coef_{};  // matrix row j, operand k (dual: 6)
  std::array<std::int64_t, 2> sincos_x0_{};  // start_sincos's x: tilt sin/cos, deviation units
};

}  // namespace magfx::rtl_model
