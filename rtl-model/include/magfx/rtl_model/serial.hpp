// The word-serial architecture, the low-power choice: one CORDIC stage (mode muxed between
// vectoring and rotation, table muxed between units) and one multiplier with an accumulator,
// reused over many clocks under a microcode sequencer. docs/rtl-model.md gives the program.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/rtl_model/clocked.hpp"
#include "magfx/rtl_model/resources.hpp"

namespace magfx::rtl_model {

/// Microcode operations of the serial datapath (one per clock).
enum class serial_op : std::uint8_t {
  centre,          ///< centred = mag 2^f - offset (all axes: 3 per sensor subtractors)
  mac,             ///< acc = (k == 0 ? 0 : acc) + coef[row][k] * centred[k]   (the multiplier)
  mac_round,       ///< calibrated[row] = round(acc)
  vec_pre,         ///< CORDIC vectoring pre-rotation (octant fold) of the unit's inputs
  vec_iter,        ///< one vectoring micro-rotation with the unit's table entry
  vec_finish,      ///< angle rounding and unfold (pitch: and magnitude gain, the multiplier)
  sincos_start,    ///< rotation-mode start vector for sin/cos of the unit's angle
  rot_start,       ///< rotation-mode start of a vector rotation (tilt_form::cordic_rotation)
  rot_iter,        ///< one rotation micro-rotation with the unit's table entry
  sincos_finish,   ///< sin/cos rounding into the unit's result registers
  rot_finish_x,    ///< x * (1/K) rounded (the multiplier)
  rot_finish_y,    ///< y * (1/K) rounded (the multiplier)
  tilt_products,   ///< sin_roll sin_pitch, sin_roll cos_pitch: 2 multiplier clocks
  tilt_level,      ///< Mx2, My2 (eq. 5): 5 multiplier clocks
  tilt_level_rot,  ///< level_x, level_y rounded from the rotations
  dev_sum,         ///< Delta(CK) + declination and the heading add: 4 multiplier clocks
};

/// One microcode word.
struct serial_step {
  serial_op op;
  std::uint8_t unit;  ///< which operand set / CORDIC table (see serial_model::unit_name)
  std::int16_t arg;   ///< iteration index, matrix row*8+k, or the clock within a multi-clock op
};

/// The registers of the serial datapath (all of them; registers() lists those a spec uses).
struct serial_registers {
  bool busy = false;                    ///< processing a sample: in_ready = !busy
  bool out_valid = false;               ///< a result loaded and not yet taken (out_ready)
  std::uint32_t pc = 0;                 ///< address of the next microcode word
  fixed::pipeline_input in{};           ///< input register (loaded on acceptance)
  fixed::pipeline_stages st{};          ///< result registers of the steps, `heading` is the output
  fixed::cordic_atan2_state cordic{};   ///< the CORDIC stage: x, y, z and the vectoring flags
  fixed::i128 acc = 0;                  ///< multiply-accumulate register
  std::int64_t att_mag = 0;             ///< |(a_x, -a_z)| from the pitch vectoring
  fixed::cordic_vec2 res_a{}, res_b{};  ///< held CORDIC results: tilt r1, r2 or deviation t1, t2
  /// Status flags of the sample in flight; the last word loads them into st.status, the output
  /// register held with `heading` (as the Verilog's `status`, docs/hdl.md).
  std::uint8_t status_flags = 0;
};

/// Cycle-accurate model of the word-serial datapath of one spec.
///
/// Timing: in_ready = !busy (and low while rst is high, which the environment drives). A sample
/// offered with in_valid while ready is captured at that edge t; the microcode runs one word per
/// edge t+1 .. t+P (P = program().size()); the last word loads the output register and out_valid
/// is high after edge t + P = t + latency() until an edge with out_ready takes it (one clock when
/// the consumer is ready). The model is ready again after that edge, so a new sample is accepted
/// every cycles_per_sample() = P + 1 clocks at best. Inputs offered while busy are not accepted
/// (the environment keeps offering them). Back-pressure: while a result is held (out_valid and
/// not out_ready), the last word waits (pc and every register hold), so no result is lost.
/// reset() clears busy, out_valid and pc; data registers keep their values.
class serial_model {
 public:
  serial_model(const fixed::pipeline_spec& spec, const fixed::pipeline_constants& constants);

  void reset() noexcept;
  [[nodiscard]] bool in_ready() const noexcept { return !r_.busy; }
  /// One rising clock edge; returns true if `in` was accepted. Throws std::out_of_range (before
  /// any register changes) if an accepted input exceeds its width.
  bool step(const input_port& in);
  [[nodiscard]] const output_port& output() const noexcept { return out_; }

  /// Edges from acceptance to out_valid: the microcode length P.
  [[nodiscard]] int latency() const noexcept { return static_cast<int>(program_.size()); }
  /// Clocks per sample at full rate: P + 1 (the accepting clock and P microcode clocks).
  [[nodiscard]] int cycles_per_sample() const noexcept { return latency() + 1; }
  [[nodiscard]] std::uint64_t cycle() const noexcept { return cycle_; }

  [[nodiscard]] const std::vector<serial_step>& program() const noexcept { return program_; }
  /// Name of a unit index of an operation (e.g. "heading", "pitch", "deviation_2ck").
  [[nodiscard]] static const char* unit_name(serial_op op, int unit) noexcept;
  /// One line per microcode word: address, operation, unit, argument.
  [[nodiscard]] std::string program_listing() const;
  [[nodiscard]] const serial_registers& state() const noexcept { return r_; }
  [[nodiscard]] std::span<const register_info> registers() const noexcept { return regs_; }
  [[nodiscard]] resource_report resources() const;
  void attach_probe(probe* p) { probe_ = p; }
  [[nodiscard]] const fixed::heading_pipeline& datapath() const noexcept { return pl_; }

 private:
  void exec(const serial_step& s);
  void finish_vectoring(const serial_step& s);
  void start_sincos(const serial_step& s);
  void finish_sincos(const serial_step& s);
  void build_program();
  void build_registers();
  void capture();
  const fixed::cordic_atan2& vec_unit(int u) const noexcept;
  const fixed::cordic_rotate& rot_unit(int u) const noexcept;

  struct reg_src {
    const void* ptr;
    std::uint8_t type;  // 0 int64, 1 uint64, 2 i128, 3 bool, 4 uint32, 5 atan2 flags
  };

  fixed::heading_pipeline pl_;
  std::vector<serial_step> program_;
  serial_registers r_;
  output_port out_{};
  std::uint64_t cycle_ = 0;
  std::array<std::array<std::int64_t, 6>, 3> coef_{};
  std::vector<register_info> regs_;
  std::vector<reg_src> srcs_;
  std::vector<std::uint64_t> values_;
  probe* probe_ = nullptr;
};

}  // namespace magfx::rtl_model
