// Scenarios: which inputs a vector set holds. Record k of a set is a pure function of the
// scenario, the seed, k and the set's total count, so any shard is generated on its own.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "magfx/ref/recording.hpp"
#include "magfx/vectors/blocks.hpp"

namespace magfx::vectors {

/// The replay scenario's input: a recording (magfx/ref/recording.hpp) whose magnetometer counts
/// are at the spec's mag_bits (load_recording, inputs_io.hpp).
using ref::recorded_sample;
using ref::recording;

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
