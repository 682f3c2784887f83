// Shared by the rtl-model tests: seeded random constants and inputs over the full input widths,
// the spec variants (shipped, dual-sensor, accelerometer source), and an equivalence driver.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <random>
#include <string>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/rtl_model/clocked.hpp"

namespace rtl_test {

using namespace magfx;

/// MAGFX_EQUIV_SAMPLES if set, else 10^6.
inline std::uint64_t equivalence_samples() {
  if (const char* e = std::getenv("MAGFX_EQUIV_SAMPLES")) return std::strtoull(e, nullptr, 0);
  return 1000000;
}

/// A shipped spec, or a variant made from default-16: "dual-16" (two sensors), "accel-16"
/// (accelerometer attitude source), "accel-rot-12" (low-power-12 with the accelerometer).
inline fixed::pipeline_spec spec(const std::string& name) {
  if (name == "dual-16") {
    auto s = analysis::load_spec("default-16");
    s.name = name;
    s.sensors = 2;
    return s;
  }
  if (name == "accel-16" || name == "accel-rot-12") {
    auto s = analysis::load_spec(name == "accel-16" ? "default-16" : "low-power-12");
    s.name = name;
    s.attitude = fixed::attitude_source::accelerometer;
    s.accel_bits = name == "accel-16" ? 16 : 12;
    s.attitude_cordic = {name == "accel-16" ? 18 : 14, 4, 4};
    return s;
  }
  return analysis::load_spec(name);
}

/// Uniform raw value of a signed `bits` format, with its extremes and zero 1/8 of the time.
inline std::int64_t signed_value(std::mt19937_64& g, int bits) {
  const std::int64_t lo = -(std::int64_t{1} << (bits - 1)), hi = -lo - 1;
  switch (g() % 32) {
    case 0:
      return lo;
    case 1:
      return hi;
    case 2:
      return 0;
    case 3:
      return lo + 1;
    default:
      return std::uniform_int_distribution<std::int64_t>(lo, hi)(g);
  }
}

/// Constants: near-identity matrices and moderate offsets, or (1 time in 4) anywhere in their
/// formats, so that the saturating paths are exercised too.
inline fixed::pipeline_constants constants(const fixed::pipeline_spec& s, std::mt19937_64& g) {
  fixed::pipeline_constants k;
  const bool wild = g() % 4 == 0;
  for (auto& sc : k.sensor) {
    for (std::size_t i = 0; i < 3; ++i) {
      sc.offset[i] = wild ? signed_value(g, s.offset.width) : signed_value(g, s.offset.width - 3);
      for (std::size_t j = 0; j < 3; ++j) {
        const std::int64_t one = std::int64_t{1} << s.matrix.frac;
        const std::int64_t d = signed_value(g, s.matrix.frac - 2);
        std::int64_t v = wild ? signed_value(g, s.matrix.width) : (i == j ? one + d : d / 4);
        sc.matrix[3 * i + j] = std::clamp(v, s.matrix.min_raw(), s.matrix.max_raw());
      }
    }
  }
  for (auto& d : k.deviation)
    d = signed_value(g, wild ? s.deviation_coef.width : s.deviation_coef.width - 6);
  k.declination = signed_value(g, s.deviation_coef.width - 2);
  return k;
}

/// A random input over the full widths (extremes included).
inline fixed::pipeline_input input(const fixed::pipeline_spec& s, std::mt19937_64& g) {
  fixed::pipeline_input in;
  for (int n = 0; n < s.sensors; ++n)
    for (auto& v : in.mag[static_cast<std::size_t>(n)]) v = signed_value(g, s.mag_bits);
  const std::uint64_t amask = (std::uint64_t{1} << s.attitude_bits) - 1U;
  in.pitch = g() & amask;
  in.roll = g() & amask;
  if (s.attitude == fixed::attitude_source::accelerometer)
    for (auto& v : in.accel) v = signed_value(g, s.accel_bits);
  return in;
}

/// Streams `count` random samples through `model` (a new constant set every 65536 samples),
/// offering one every clock (`gap_every` > 0: an idle clock after every gap_every offers), and
/// checks every output against heading_pipeline::run() in order. Returns mismatches.
template <class Model>
std::uint64_t run_equivalence(const fixed::pipeline_spec& s, std::uint64_t count, std::uint64_t sd,
                              std::uint64_t* cycles_out = nullptr) {
  std::mt19937_64 g(sd);
  std::uint64_t done = 0, mismatches = 0, cycles = 0;
  while (done < count) {
    const auto k = constants(s, g);
    Model m(s, k);
    const fixed::heading_pipeline ref(s, k);
    std::deque<fixed::pipeline_stages> expect;
    const std::uint64_t batch = std::min<std::uint64_t>(65536, count - done);
    std::uint64_t offered = 0, received = 0;
    fixed::pipeline_input next = input(s, g);
    while (received < batch) {
      const bool offer = offered < batch;
      const bool accepted = m.step({offer, next});
      ++cycles;
      if (accepted) {
        expect.push_back(ref.run(next));
        ++offered;
        next = input(s, g);
      }
      if (m.output().valid) {
        if (expect.empty()) {
          ADD_FAILURE() << "output valid with no sample in flight at cycle " << m.cycle();
          return mismatches + 1;
        }
        if (!(*m.output().stages == expect.front())) {
          if (++mismatches <= 3)
            ADD_FAILURE() << s.name << ": sample " << done + received << " heading "
                          << m.output().stages->heading << " expected " << expect.front().heading;
        }
        expect.pop_front();
        ++received;
      }
    }
    done += batch;
  }
  if (cycles_out) *cycles_out = cycles;
  return mismatches;
}

}  // namespace rtl_test
