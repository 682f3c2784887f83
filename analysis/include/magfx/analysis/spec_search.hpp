// Search for the cheapest spec meeting a heading-accuracy target, by the analytic budget (which
// prunes) and a cost model; and the Pareto front of cost against the bound. The measured
// cross-check confirms a choice (cmd_budget reruns it). docs/error-budget.md documents the cost
// model.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/fixed/pipeline_spec.hpp"

namespace magfx::analysis {

/// Cost of a spec's datapath, two ways.
struct spec_cost {
  double bits = 0;  ///< sum of every stored signal's and register's width (bits)
  double area = 0;  ///< full-adder equivalents: a*b per a x b multiplier, w per w-bit adder or
                    ///< register, CORDIC n (2 w_xy + w_z) unrolled
};
spec_cost cost_of(const fixed::pipeline_spec& spec);

enum class cost_model { bits, area };

/// The word lengths the search varies; every format's width follows from these (integer bits
/// from the magnetometer width and the ranges, docs/error-budget.md).
struct spec_knobs {
  int heading_bits = 16;
  int field_frac = 8;  ///< calibrated.frac = level.frac
  int offset_frac = 4;
  int matrix_frac = 16;
  int trig_frac = 18;                        ///< trig and trig_product fraction bits
  std::array<int, 3> tilt_cordic{20, 4, 6};  ///< iterations, guard, angle guard
  std::array<int, 3> heading_cordic{20, 4, 8};
  int deviation_trig_frac = 14;
  std::array<int, 3> deviation_cordic{16, 3, 3};
  int deviation_coef_frac = 4;
};

/// The spec of `k` for a magnetometer of mag_bits and attitude angles of attitude_bits
/// (eq. 5 with CORDIC sin/cos, half-to-even rounding, saturation everywhere).
fixed::pipeline_spec spec_from_knobs(const spec_knobs& k, int mag_bits, int attitude_bits,
                                     const std::string& name);

/// What to search for.
struct search_options {
  double target_deg = 0.01;  ///< implementation heading error bound (datapath + coefficients)
  double h_min_counts = 0;   ///< weakest horizontal field; 0: the envelope's
  int mag_bits = 16;
  int attitude_bits = 16;
  cost_model model = cost_model::area;
  double margin = 1.0;  ///< accept a spec when bound * margin <= target
  envelope env{};       ///< ranges, deviation model, noise (max_field_counts as given)
};

/// One evaluated spec.
struct search_point {
  fixed::pipeline_spec spec;
  spec_knobs knobs;
  double bound_deg = 0;  ///< implementation heading bound at H_min
  spec_cost cost;
};

struct search_result {
  bool found = false;
  search_point best;
  std::vector<search_point> pareto;  ///< non-dominated (cost, bound), cost ascending
  std::size_t evaluated = 0;         ///< specs whose bound was computed
};

/// Greedy descent from a generous spec: repeatedly takes the one-bit (or one-iteration) reduction
/// with the largest cost saving per increase of the bound while the bound still meets the target.
search_result search_spec(const search_options& opt);

/// The Pareto front over a ladder of targets from 1 degree down to the finest reachable.
std::vector<search_point> pareto_front(const search_options& opt);

}  // namespace magfx::analysis
