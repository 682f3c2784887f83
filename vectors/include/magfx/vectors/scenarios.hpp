// Scenarios: which inputs a vector set holds. Record k of a set is a pure function of the
// scenario, the seed, k and the set's total count, so any shard is generated on its own.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "magfx/vectors/blocks.hpp"

namespace magfx::vectors {

/// One sample of a recording, already in counts.
struct recorded_sample {
  std::array<std::int64_t, 3> mag{};    ///< magnetometer counts at the spec's mag_bits
  std::array<std::int64_t, 3> accel{};  ///< accelerometer counts (accel_counts_bits wide)
  bool has_accel = false;               ///< false: level attitude (pitch = roll = 0)
};

/// A recording for the replay scenario.
struct recording {
  std::vector<recorded_sample> samples;
  int accel_counts_bits = 16;  ///< width of the accelerometer counts (MPU-6050: 16, 1 g = 2^14)
  std::string source;          ///< file names and scaling, for the manifest
};

/// Generates the input columns of one block, record by record.
class scenario {
 public:
  virtual ~scenario() = default;
  /// The record count this scenario defines by itself (corners, exhaustive, replay), if any.
  [[nodiscard]] virtual std::optional<std::uint64_t> natural_count() const { return std::nullopt; }
  /// Inputs of record k of a set of `total` records into `row` (the block's input columns).
  virtual void inputs(std::uint64_t k, std::uint64_t total, std::int64_t* row) const = 0;
};

/// The scenario names, in documentation order.
const std::vector<std::string>& scenario_names();
/// The block a scenario exercises: "pipeline" for random, sweep, corners and replay, else the unit.
std::string block_kind_of(const std::string& scenario_name);

/// The scenario `name` for block `b` (built from `p`). `rec` is needed by "replay" only.
/// std::invalid_argument names an unknown scenario.
std::unique_ptr<scenario> make_scenario(const std::string& name, const block_params& p,
                                        const block& b, std::uint64_t seed, const recording* rec);

}  // namespace magfx::vectors
