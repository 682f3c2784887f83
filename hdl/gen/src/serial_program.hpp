// The serial architecture's microcode: the widths of its shared hardware and the program of words
// it runs (one word per clock, the same program as magfx::rtl_model::serial_model). serial.cpp
// emits the Verilog that decodes and executes it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "blocks.hpp"

namespace magfx::hdl::detail {

// One microcode word: the action at its clock, and what it asks of the shared multiplier and
// CORDIC stage (decoded combinationally from the program counter).
struct word {
  std::string action;  // statements executed at this word's edge
  std::string ma, mb;  // multiplier operands (empty: multiplier idle)
  int shift = -1;      // CORDIC iteration: shift amount and table entry
  std::int64_t table = 0;
  bool vectoring = false;
  int asel = 0;        // angle select of the sin/cos start (0: first angle, 1: second)
  int wa = 0, wb = 0;  // widths of the operands ma, mb (sign-extended to the multiplier's)
  std::array<std::string, 2> start = {};  // a CORDIC run's start values of X, Y (empty: none)
};

// The widths of the shared hardware, derived once from the spec.
struct serial_dims {
  bool eq5 = false, dev = false;                       // eq5_sincos tilt; deviation on
  int cw = 0, lw = 0, kw = 0, bt = 0, pw = 0, db = 0;  // calibrated, level, coef, trig widths
  int tf = 0, pf = 0, cf = 0, f = 0, lf = 0, dtf = 0;  // fraction bits (f: max(trig, product))
  int dwm = 0, zwm = 0;                                // shared CORDIC x/y and z registers
  int aw = 0, bwd = 0, prw = 0, acw = 0;               // multiplier operands, product, accumulator
  int cal_sum = 0, lx_sum = 0, ly_sum = 0, dev_sum = 0;  // exact sums the accumulator holds
  int prr = 0;  // bits of the product register: as many as any product that is read needs
};

serial_dims derive_dims(const fixed::pipeline_spec& sp, const widths& w);

// The whole program of a spec, calibration to deviation.
std::vector<word> serial_program(const fixed::pipeline_spec& sp, const widths& w,
                                 const serial_dims& d);

}  // namespace magfx::hdl::detail
