// Indented JSON writer.
#include "magfx/ref/json_text.hpp"

#include <algorithm>
#include <boost/json.hpp>

namespace magfx::ref {

namespace {
bool is_scalar(const boost::json::value& v) {
  return !v.is_object() && !v.is_array();
}

/// Appends a newline and `indent` spaces.
void new_line(int indent, std::string& out) {
  out += '\n';
  out.append(static_cast<std::size_t>(indent), ' ');
}

void write(const boost::json::value& v, int indent, json_layout layout, std::string& out);

void write_object(const boost::json::object& o, int indent, json_layout layout, std::string& out) {
  if (o.empty()) {
    out += "{}";
    return;
  }
  const bool flat =
      layout == json_layout::leaf_objects_flat &&
      std::none_of(o.begin(), o.end(), [](const auto& kv) { return kv.value().is_object(); });
  out += '{';
  bool first = true;
  for (const auto& kv : o) {
    if (!first) out += ',';
    if (flat && !first) out += ' ';
    if (!flat) new_line(indent + 2, out);
    first = false;
    out += boost::json::serialize(boost::json::string(kv.key()));
    out += ": ";
    write(kv.value(), indent + 2, layout, out);
  }
  if (!flat) new_line(indent, out);
  out += '}';
}

void write_array(const boost::json::array& a, int indent, json_layout layout, std::string& out) {
  if (std::all_of(a.begin(), a.end(), is_scalar)) {
    out += boost::json::serialize(a);
    return;
  }
  out += '[';
  bool first = true;
  for (const auto& e : a) {
    if (!first) out += ',';
    first = false;
    new_line(indent + 2, out);
    write(e, indent + 2, layout, out);
  }
  new_line(indent, out);
  out += ']';
}

void write(const boost::json::value& v, int indent, json_layout layout, std::string& out) {
  if (v.is_object())
    write_object(v.as_object(), indent, layout, out);
  else if (v.is_array())
    write_array(v.as_array(), indent, layout, out);
  else
    out += boost::json::serialize(v);
}
}  // namespace

std::string pretty_json(const boost::json::value& v, json_layout layout) {
  std::string out;
  write(v, 0, layout, out);
  out += "\n";
  return out;
}

}  // namespace magfx::ref
