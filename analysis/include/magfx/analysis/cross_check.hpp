// The cross-check of the bit-exact pipeline against the reference, side by side:
//   datapath:       fixed vs ref on the same quantised inputs and the same (dequantised) constants;
//   implementation: fixed vs ref with the exact constants on the same quantised inputs;
//   end to end:     fixed, and ref with exact constants and attitude, against the simulator's
//   truth.
// Each stage by stage (calibrated and level field in counts, magnetic and final heading in LSB),
// over a seeded envelope of simulated samples (multi-threaded, deterministic for any thread count,
// splittable into shards that merge exactly) or over a real recording (magfx/ref/recording.hpp).
//
//   auto env = default_envelope(spec);
//   cross_check_result r = run_cross_check(spec, env, {.samples = 200000, .seed = 1});
//   r.datapath.heading.max;   // output LSB
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "magfx/analysis/error_budget.hpp"
#include "magfx/analysis/error_stats.hpp"
#include "magfx/fixed/pipeline_spec.hpp"
#include "magfx/fixed/status_word.hpp"
#include "magfx/ref/attitude.hpp"
#include "magfx/ref/calibration.hpp"
#include "magfx/ref/datasets.hpp"
#include "magfx/ref/deviation.hpp"

namespace magfx::analysis {

/// The input envelope the simulated samples cover.
struct envelope {
  double max_pitch_deg = 60.0;        ///< pitch uniform in +-this
  double max_roll_deg = 60.0;         ///< roll uniform in +-this
  double max_inclination_deg = 75.0;  ///< dip uniform in +-this
  double min_field_counts = 300.0;    ///< |B| log-uniform between these (counts)
  double max_field_counts = 30000.0;
  double corner_fraction = 0.125;  ///< share of samples at |B| min, |dip|, |pitch|, |roll| max
  double noise_counts = 0.5;       ///< magnetometer noise sd per axis (counts)
  double max_offset_frac = 0.02;   ///< hard iron per axis, +-this * max_field_counts
  double max_soft_offdiag = 0.01;  ///< sensor model (ref::random_sensor_spec)
  double max_scale_dev = 0.01;
  double max_misalignment_deg = 1.0;
  ref::deviation_model deviation{0.5, -1.0, 0.7, 0.2, -0.3};  ///< eq. 4, degrees
  double declination_deg = 3.0;
  /// Weakest horizontal field: min_field_counts cos(max_inclination_deg).
  [[nodiscard]] double h_min() const;
  /// Bound on the raw reading's magnitude per count of |B| (gain and offset of the sensor model).
  [[nodiscard]] double raw_per_field() const;
};

/// The envelope for `spec`: max_field_counts lowered to what fits spec.mag_bits.
envelope default_envelope(const fixed::pipeline_spec& spec);

/// The budget conditions matching an envelope (deviation, declination, noise, field range).
budget_conditions conditions_for(const envelope& env);

/// Errors of one comparison, stage by stage.
struct stage_errors {
  error_stats calibrated;  ///< |M1 error|, counts
  error_stats level;       ///< |(Mx2, My2) error|, counts
  error_stats magnetic;    ///< CK, output LSB
  error_stats heading;     ///< final heading, output LSB
  void merge(const stage_errors& o);
  friend bool operator==(const stage_errors&, const stage_errors&) = default;
};

/// Overflow events of one telemetry site.
struct site_counts {
  std::uint64_t samples = 0, saturations = 0, wraps = 0;
  friend bool operator==(const site_counts&, const site_counts&) = default;
};

/// Options of a simulated run.
struct cross_check_options {
  std::uint64_t samples = 200000;
  std::uint64_t seed = 1;
  int threads = 2;      ///< 1..max_parallel_threads (parallel_for.hpp)
  int shard_index = 0;  ///< this run computes the chunks c with c % shard_count == index
  int shard_count = 1;
  std::uint64_t chunk_size = 1024;  ///< samples per chunk (one sensor model and seed per chunk)
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;  ///< from one thread
};

/// The result; every field merges exactly (see merge()).
struct cross_check_result {
  std::string spec_name;
  std::string source;  ///< "simulation" or the recording's name
  int heading_bits = 0;
  std::uint64_t seed = 0, samples = 0, chunk_size = 0;
  int shard_count = 1;
  std::vector<int> shards;      ///< shard indices included (sorted)
  std::uint64_t evaluated = 0;  ///< samples compared
  std::uint64_t clipped = 0;    ///< simulated samples skipped: an ADC axis clipped
  stage_errors datapath, implementation, fixed_truth, ref_truth;
  std::uint64_t bound_violations = 0;  ///< samples whose datapath heading error > own bound
  double worst_bound_ratio = 0;        ///< max over samples of error / own datapath bound
  /// Samples with each status bit set (fixed/status_word.hpp), by bit number.
  std::array<std::uint64_t, fixed::status_word_bits> status_counts{};
  /// Largest datapath and fixed-vs-truth heading errors (LSB) over the samples whose status bit
  /// 4 is clear: what the stated bound covers (docs/error-budget.md).
  double worst_clear_datapath_lsb = 0, worst_clear_truth_lsb = 0;
  std::map<std::string, site_counts> overflow;    ///< per telemetry site
  std::array<double, 360> datapath_by_heading{};  ///< max datapath error (LSB) per degree of truth
  std::array<double, 360> truth_by_heading{};     ///< max fixed-vs-truth error (LSB) per degree
  std::uint64_t output_hash = 0;  ///< order-independent hash of every raw stage output
  friend bool operator==(const cross_check_result&, const cross_check_result&) = default;
};

/// Runs the simulated cross-check (throws fixed::spec_error for dual-sensor specs, which the
/// simulator does not model yet, and std::invalid_argument for bad options).
cross_check_result run_cross_check(const fixed::pipeline_spec& spec, const envelope& env,
                                   const cross_check_options& opt);

/// Adds `part` into `into`: same spec, seed, sample count and sharding; disjoint shards.
/// Throws std::invalid_argument naming the mismatch.
void merge(cross_check_result& into, const cross_check_result& part);

/// The calibration the cross-check of a recording uses: an ellipsoid fit (Levenberg-Marquardt) to
/// its magnetometer samples.
ref::sensor_calibration fit_recording(const ref::recording& rec);

/// Datapath and implementation comparison over a recording, with the calibration of
/// fit_recording and each sample's attitude from its accelerometer sample (level without one); no
/// truth, so end-to-end stays empty. Samples outside spec.mag_bits are refused with
/// std::out_of_range naming sample and value.
cross_check_result cross_check_recording(const fixed::pipeline_spec& spec,
                                         const ref::recording& rec, const envelope& env);

/// A readable table: analytic bound beside measured max / p99.9 / RMS, per stage and comparison.
std::string cross_check_table(const fixed::pipeline_spec& spec, const error_budget& b,
                              const cross_check_result& r);

}  // namespace magfx::analysis
