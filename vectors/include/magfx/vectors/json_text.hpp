// Indented JSON text of a Boost.JSON value (manifests are read by people as well as tools).
#pragma once

#include <boost/json/value.hpp>
#include <string>

namespace magfx::vectors {

/// Two-space indented JSON, objects in insertion order, scalars as boost::json::serialize writes
/// them, ending in a newline. Arrays of scalars stay on one line.
std::string pretty_json(const boost::json::value& v);

}  // namespace magfx::vectors
