// Indented JSON text of a Boost.JSON value, the one writer of magfx's JSON files meant for people
// as well as tools (vector manifests, pipeline specs).
#pragma once

#include <boost/json/value.hpp>
#include <string>

namespace magfx::ref {

/// How pretty_json lays out objects.
enum class json_layout {
  expanded,          ///< every non-empty object one member per line (vector manifests)
  leaf_objects_flat  ///< objects without object members on one line: {"bits": 16} (specs)
};

/// Two-space indented JSON, objects in insertion order, scalars as boost::json::serialize writes
/// them, ending in a newline. Arrays of scalars stay on one line, other arrays one element per
/// line.
std::string pretty_json(const boost::json::value& v, json_layout layout = json_layout::expanded);

}  // namespace magfx::ref
