// Private to the cross-check sources: one sample as both models see it, the models of one
// calibration, the per-sample evaluation, and the steps shared by the simulated and recorded runs.
#pragma once

#include <cstdint>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/ref/heading_pipeline.hpp"

namespace magfx::analysis::detail {

/// FNV-1a's offset basis: the start of every chain of stage outputs (hash_stages).
inline constexpr std::uint64_t output_hash_basis = 0xCBF29CE484222325ULL;

/// One sample as both models see it, with the truth where there is one.
struct sample_case {
  fixed::pipeline_input in;
  ref::vec3 raw;               // the same integers as in.mag[0]
  ref::vec3 raw2;              // dual-sensor specs: the same integers as in.mag[1]
  ref::attitude_angles att_q;  // the attitude the fixed pipeline sees, in radians (exact)
  bool accel = false;          // attitude from the accelerometer counts in in.accel
  bool has_truth = false;
  ref::attitude_angles att_true;
  ref::vec3 body;  // true M1 (counts)
  double h_true = 0, ck_true_deg = 0, heading_true_deg = 0;
};

/// Quantised attitude (angles source): nearest binary angles, and their exact value in radians.
void set_attitude(const fixed::pipeline_spec& s, const ref::attitude_angles& a, sample_case& c);
/// Accelerometer source: specific force in g to counts (1 g = 2^(accel_bits-2)).
void set_accel(const fixed::pipeline_spec& s, const ref::vec3& f, sample_case& c);

/// The models of one calibration: fixed, reference with dequantised and with exact constants.
struct models {
  fixed::heading_pipeline fixed;
  ref::heading_pipeline ref_dq, ref_exact;
  fixed::overflow_telemetry telemetry;
  models(const fixed::pipeline_spec& s, const reference_constants& rc);
  models(const models&) = delete;
  models& operator=(const models&) = delete;
  [[nodiscard]] ref::pipeline_config to_config(const reference_constants& r) const;
  /// The reference of either mode on a sample's raw readings.
  static ref::stage_outputs run(const ref::heading_pipeline& p, const sample_case& c,
                                const ref::attitude_angles& att);
};

/// Accumulates one sample's comparisons into `r`; `hash` chains the raw outputs.
void evaluate(const fixed::pipeline_spec& s, const models& m, const budget_model& bm,
              const sample_case& c, cross_check_result& r, std::uint64_t& hash);
/// The same with the fixed pipeline's stages of c already computed (st = m.fixed.run(c.in), e.g.
/// by run_batch over many cases).
void evaluate(const fixed::pipeline_spec& s, const models& m, const budget_model& bm,
              const sample_case& c, const fixed::pipeline_stages& st, cross_check_result& r,
              std::uint64_t& hash);

/// Adds the telemetry's overflow counts into `r`.
void collect_telemetry(const fixed::overflow_telemetry& t, cross_check_result& r);

/// A result with nothing in it yet, for spec `s`.
cross_check_result empty_result(const fixed::pipeline_spec& s);

/// Adds the measurements of `p` (not its identity: spec, seed, shards) into `into`.
void merge_into(cross_check_result& into, const cross_check_result& p);

/// One chunk of the simulated envelope (its own sensor model and seed): n samples into `r`.
void simulate_chunk(const fixed::pipeline_spec& s, const envelope& env, const budget_model& bm,
                    std::uint64_t seed, std::uint64_t chunk, std::uint64_t n,
                    cross_check_result& r);

}  // namespace magfx::analysis::detail
