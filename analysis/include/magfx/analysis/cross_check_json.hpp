// JSON form of cross-check results and budgets: lossless for the fields that merge (doubles that
// merge as a max are written as hex floats, the exact sum of squares as a decimal integer), so
// `magfx budget --merge` of shard files equals the unsharded run.
#pragma once

#include <boost/json.hpp>
#include <string>

#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/error_budget.hpp"

namespace magfx::analysis {

/// Lossless JSON of a result (with readable summaries beside the exact fields).
boost::json::object to_json(const cross_check_result& r);
/// Inverse of to_json; `origin` names the file in errors (std::runtime_error
/// "origin: key 'key': problem", ref/json_reader.hpp).
cross_check_result result_from_json(const boost::json::value& v, const std::string& origin);
/// The budget's terms and stage bounds (for reports; not read back).
boost::json::object to_json(const error_budget& b);

}  // namespace magfx::analysis
