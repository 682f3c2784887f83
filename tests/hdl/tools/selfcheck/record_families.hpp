// The record families of hdl_selfcheck_vectors, one .cpp each in this folder: the default
// corner and random records, and the directed sets aimed at the rounding and overflow sites and
// the constants of the generated Verilog (docs/hdl.md, "Directed records"). Each draws from the
// one generator of a run, in a fixed order: the order is part of the set.
#pragma once

#include <random>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// ---- The default records (random_records.cpp)

// `count` records: the first 343 every combination of 0, +-1, the extremes and the halves on the
// three axes (both sensors of a dual spec, at rest and level with an accelerometer), the rest
// random fields, attitudes and accelerometer counts.
std::vector<mf::pipeline_input> corner_and_random_inputs(const mf::pipeline_spec& spec, long count,
                                                         std::mt19937_64& g);

// ---- directed: the whole set, in order (directed_records.cpp)

// Pitch and roll at every multiple of 45 degrees and one LSB either side, then the start-value,
// rounding and overflow site, weak-field, zero-level, rotation-gain and heading atan2 x-update
// records, in that order (one generator stream: the order is part of the set).
std::vector<mf::pipeline_input> directed_inputs(const mf::pipeline_spec& spec,
                                                const mf::pipeline_constants& k,
                                                std::mt19937_64& g);

// ---- directed: the sin/cos units' start constants (start_value_records.cpp)

// For each sin/cos unit, quarter and start value x0 + 1, x0 - 1, inputs whose sin/cos words
// change under it (four for the tilt unit, pitch twice and roll twice; twelve for the deviation
// unit, magnetic headings or twice them in that quarter, as the correction's rounding hides about
// half of such changes), so a one-LSB change of any one of the four start constants of a unit
// shows at an output.
void add_start_value_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                             std::vector<mf::pipeline_input>& out);

// ---- directed: every rounding and overflow site (site_records.cpp)

// For every site, records that tell the site's mode from its alternative (ties at a rounding
// site, fields near full scale at an overflow site), each with mag_x one LSB either side; at the
// per-axis sites until every axis differs.
void site_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                  std::vector<mf::pipeline_input>& out);

// ---- directed: the weak-field flag, status bit 4 (weak_field_records.cpp)

// Status bit 4 at its edge: records whose heading-unit magnitude K_n |(level_x, level_y)| is
// exactly the threshold (bit clear) and one below it (bit set), searched with fields of about
// H_min around the offsets, so that a compare off by one in either direction fails; then the
// magnitude ties at threshold - 1.
void weak_field_edges(const mf::pipeline_spec& spec, const mf::pipeline_constants& k,
                      std::mt19937_64& g, std::vector<mf::pipeline_input>& out);

// ---- The heading atan2's octant fold (octant_records.cpp)

// directed-octant: level fields on the axes and diagonals (the atan2 unit's exact cases),
// searched with pitch and roll near 0 under constants whose x and y rows are equal.
std::vector<mf::pipeline_input> octant_inputs(const mf::pipeline_spec& spec,
                                              const mf::pipeline_constants& k, std::mt19937_64& g);

// Both level fields 0 (x = y = 0 at the heading atan2, where its octant fold's `>` against `>=`
// gives 0 against 90 degrees): every field equal to its offset in whole counts (the directed
// offsets have no fraction bits), so every calibrated axis is 0, under random attitudes.
void zero_level_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                        std::vector<mf::pipeline_input>& out);

// ---- directed: the cordic_rotation tilt units' gain constant (rotation_gain_records.cpp)

// cordic_rotation: the rotation units' gain constant round(2^30 / K_n) one lower (the generated
// Verilog's constant mutant) moves a product by |x| << 2^SH, so it shows only where the product
// sits within |x| of a rounding boundary: inputs whose rotated x (pitch unit: also its y, through
// the roll unit) change under the lower constant. (No records for the other tilt forms.)
void rotation_gain_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                           std::vector<mf::pipeline_input>& out);

// ---- directed: the heading atan2's micro-rotation x updates (atan2_x_update_records.cpp)

// Inputs for every mutated x update of the heading unit (up to 2 each), from random fields, small
// fields and fields near the offsets (magnitudes near the weak-field threshold).
void atan2_x_update_records(const mf::heading_pipeline& p, std::mt19937_64& g,
                            std::vector<mf::pipeline_input>& out);

// ---- directed-saturate (saturating_records.cpp)

// For each overflow site, inputs near full scale whose outputs change with the site's overflow
// mode, until every axis of it differs (the constants saturate all three).
std::vector<mf::pipeline_input> saturating_inputs(const mf::pipeline_spec& spec,
                                                  const mf::pipeline_constants& k,
                                                  std::mt19937_64& g);

}  // namespace selfcheck
