// The units a vector set exercises: the whole bit-exact pipeline of a spec, or one of its blocks
// alone (CORDIC atan2, CORDIC sin/cos, 3x3 matrix x vector). A block names its input and output
// columns and maps one record's inputs to its outputs with the fixed/ arithmetic.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/telemetry.hpp"
#include "magfx/vectors/column.hpp"

namespace magfx::vectors {

/// An analytic error bound of a block's outputs against the exact (real-number) reference.
struct error_bound {
  bool known = false;    ///< false: no analytic bound available (`note` says why)
  double lsb = 0.0;      ///< in the output LSB named by `output`
  double degrees = 0.0;  ///< the same in degrees (angle outputs), else 0
  std::string output;    ///< the column the bound is for
  std::string source;    ///< the function or formula it comes from
  std::string note;      ///< conditions (e.g. "for |(x, y)| >= 2^8")
};

/// A unit under test.
class block {
 public:
  virtual ~block() = default;
  /// "pipeline", "cordic-atan2", "cordic-sincos" or "matvec".
  [[nodiscard]] virtual std::string kind() const = 0;
  [[nodiscard]] const std::vector<column>& inputs() const noexcept { return in_; }
  [[nodiscard]] const std::vector<column>& outputs() const noexcept { return out_; }
  /// Outputs of one record (`in` has inputs().size() values, `out` outputs().size()). Inputs must
  /// fit their columns (the caller checks; generators produce them in range).
  virtual void compute(const std::int64_t* in, std::int64_t* out) const = 0;
  /// compute() on n rows of `stride` values laid out inputs then outputs (row r: inputs at
  /// rows + r stride, outputs right after them). The same values as compute() row by row; blocks
  /// with a batch form (the pipeline: run_batch) override it for speed.
  virtual void compute_rows(std::int64_t* rows, std::size_t n, std::size_t stride) const;
  /// The block's analytic bound against the reference (the datapath only).
  [[nodiscard]] virtual error_bound bound() const = 0;
  /// Overflow telemetry of everything computed so far (empty for blocks without sites).
  [[nodiscard]] virtual const fixed::overflow_telemetry* telemetry() const { return nullptr; }
  /// Index of the input or output column called `name`, or -1.
  [[nodiscard]] int input_index(const std::string& name) const;
  [[nodiscard]] int output_index(const std::string& name) const;

 protected:
  std::vector<column> in_, out_;
};

/// What a block is built from: the spec, its constants and, for the exhaustive atan2 block, the
/// input width.
struct block_params {
  fixed::pipeline_spec spec;
  fixed::pipeline_constants constants;
  int exhaustive_bits = 8;  ///< input width of the exhaustive atan2 unit
};

/// The block of `kind` ("pipeline", "cordic-atan2", "cordic-atan2-small", "cordic-sincos",
/// "matvec"); std::invalid_argument naming the kind otherwise.
std::unique_ptr<block> make_block(const std::string& kind, const block_params& p);

/// The pipeline's own columns, for callers that build pipeline_input records directly.
fixed::pipeline_input pipeline_input_from_row(const fixed::pipeline_spec& spec,
                                              const std::int64_t* row);

/// The pipeline block's output row (its outputs() order) from a sample's stages.
void pipeline_outputs_from_stages(const fixed::pipeline_spec& spec,
                                  const fixed::pipeline_stages& st, std::int64_t* out);

}  // namespace magfx::vectors
