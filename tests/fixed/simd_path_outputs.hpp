// The outputs of every CORDIC lanes kernel (cordic_atan2::batch, cordic_rotate::sincos_batch,
// heading_pipeline::run_batch) on one SIMD path, and the same from the scalar functions, so that
// unit_simd_paths.cpp can compare every path with == and unit_simd_paths_broken.cpp can show the
// comparison catches a path broken on purpose. Needs magfx::analysis (shipped specs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/simd_path.hpp"
#include "pipeline_test_inputs.hpp"

namespace magfx::fixed::test {

/// Every kernel's outputs, concatenated over its configurations.
struct lanes_outputs {
  std::vector<std::uint32_t> atan2;
  std::vector<std::int64_t> sincos;  // cos, sin of every angle
  std::vector<pipeline_stages> pipeline;
  friend bool operator==(const lanes_outputs&, const lanes_outputs&) = default;
};

/// Every shipped spec and the mode-matrix specs (every rounding and overflow mode, narrow
/// formats that clip): run_batch's int64 and i128 stage forms all run.
inline std::vector<std::string> lanes_specs() {
  std::vector<std::string> names = {"low-power-12", "default-16", "precise-24",
                                    "accel-16",     "dual-16",    "rounded-16"};
  for (int m = 0; m < 6; ++m) names.push_back("modes/m" + std::to_string(m));
  return names;
}

/// The inputs: fixed seeds (the comparison is between paths, not over seeds). Sizes are not
/// multiples of any path's block, so every path runs a short tail.
struct lanes_inputs {
  static constexpr std::size_t count = 20011;
  std::vector<std::int32_t> y, x;
  std::vector<std::uint64_t> angles16, angles24;
  std::vector<pipeline_spec> specs;
  std::vector<pipeline_constants> constants;
  std::vector<std::vector<pipeline_input>> samples;  // per spec

  lanes_inputs() {
    std::mt19937_64 rng(20261216);
    const std::int32_t corners[] = {-32768, 32767, -1, 0, 1, -32767};
    for (std::size_t k = 0; k < count; ++k) {
      y.push_back(k < 36 ? corners[k % 6] : static_cast<std::int32_t>(rng() % 65536U) - 32768);
      x.push_back(k < 36 ? corners[k / 6] : static_cast<std::int32_t>(rng() % 65536U) - 32768);
    }
    for (std::uint64_t a = 0; a < 65536; ++a) angles16.push_back(a);
    for (std::size_t k = 0; k < count; ++k) angles24.push_back(rng() & 0xFFFFFFU);
    std::vector<pipeline_spec> all;
    for (const std::string& name : lanes_specs()) all.push_back(analysis::load_spec(name));
    // modes/m0 with an exact accumulation: its narrow calibrated format then clips in the int64
    // calibrate stage (the mode specs round their products, which takes i128).
    all.push_back(all[6]);  // modes/m0
    all.back().matrix_accumulation = accumulation::full();
    for (const pipeline_spec& spec : all) {
      specs.push_back(spec);
      constants.push_back(random_constants(specs.back(), rng));
      std::vector<pipeline_input> in(count);
      for (auto& v : in) v = random_input(specs.back(), rng);
      samples.push_back(std::move(in));
    }
  }
};

inline const lanes_inputs& shared_lanes_inputs() {
  static const lanes_inputs in;
  return in;
}

/// The atan2 and sin/cos configurations: int32 lanes (16 and 12 bits) in every rounding mode for
/// atan2; int32 (16-bit angles) and int64 (24-bit angles, 36-bit angle register) lanes for sin/cos.
inline std::vector<cordic_atan2_config> lanes_atan2_configs() {
  std::vector<cordic_atan2_config> c;
  for (int m = 0; m < 8; ++m) {
    auto cfg = cordic_atan2_config::sized(16, 16);
    cfg.final_rounding = static_cast<rounding>(m);
    c.push_back(cfg);
  }
  c.push_back(cordic_atan2_config::sized(12, 12));
  return c;
}

/// The outputs on path p (set for the call, restored after); scalar = true gives the scalar
/// functions' outputs instead (operator(), sincos(), run()), which use no lanes.
/// memo_tables = false leaves the sin/cos tables out (sincos_table::shared keeps tables built on
/// whichever path was active, so a path broken on purpose would leak into the others' outputs).
inline lanes_outputs compute_lanes_outputs(simd_path p, bool scalar = false,
                                           bool memo_tables = true) {
  const lanes_inputs& in = shared_lanes_inputs();
  const simd_path before = active_simd_path();
  set_simd_path(p);
  lanes_outputs out;
  for (const auto& cfg : lanes_atan2_configs()) {
    const cordic_atan2 u(cfg);
    std::vector<std::uint32_t> a(in.count);
    std::vector<std::int32_t> y(in.y), x(in.x);
    for (auto* v : {&y, &x})
      for (auto& e : *v) e >>= 16 - cfg.input_bits;  // the 16-bit corners become the config's
    if (scalar)
      for (std::size_t k = 0; k < a.size(); ++k)
        a[k] = static_cast<std::uint32_t>(u(y[k], x[k]).angle);
    else
      u.batch(y, x, a);
    out.atan2.insert(out.atan2.end(), a.begin(), a.end());
  }
  auto wide = cordic_rotate_config::sized(16, 24);
  wide.angle_guard_bits = 12;  // W + Ga = 36: int64 lanes
  for (const auto& [cfg, angles] : {std::pair{cordic_rotate_config::sized(16, 16), &in.angles16},
                                    std::pair{wide, &in.angles24}}) {
    const cordic_rotate u(cfg);
    std::vector<std::int64_t> c(angles->size()), s(angles->size());
    if (scalar)
      for (std::size_t k = 0; k < c.size(); ++k) {
        const cordic_vec2 v = u.sincos((*angles)[k]);
        c[k] = v.x;
        s[k] = v.y;
      }
    else
      u.sincos_batch(*angles, c, s);
    out.sincos.insert(out.sincos.end(), c.begin(), c.end());
    out.sincos.insert(out.sincos.end(), s.begin(), s.end());
  }
  for (std::size_t i = 0; i < in.specs.size(); ++i)
    for (const bool memo : {false, true}) {
      if (memo && !memo_tables) continue;
      const heading_pipeline pipe(in.specs[i], in.constants[i], pipeline_options{memo});
      std::vector<pipeline_stages> st(in.count);
      if (scalar)
        for (std::size_t k = 0; k < st.size(); ++k) st[k] = pipe.run(in.samples[i][k]);
      else
        pipe.run_batch(in.samples[i], st);
      out.pipeline.insert(out.pipeline.end(), st.begin(), st.end());
    }
  set_simd_path(before);
  return out;
}

/// Elements of a that differ from b (sizes must match), and the first such index in `first`.
template <class T>
std::size_t count_differences(const std::vector<T>& a, const std::vector<T>& b,
                              std::size_t& first) {
  std::size_t n = a.size() == b.size() ? 0 : 1;
  first = a.size();
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k)
    if (!(a[k] == b[k]) && n++ == 0) first = k;
  return n;
}

}  // namespace magfx::fixed::test
