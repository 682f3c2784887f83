// Reading JSON files with errors naming file and key.
#include "magfx/ref/json_reader.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "magfx/ref/input_file.hpp"

namespace magfx::ref {

namespace json = boost::json;

std::string read_text_file(const std::string& path) {
  std::ifstream in = open_input_file(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

json::value parse_json(std::string_view text, const std::string& origin) {
  boost::system::error_code ec;
  json::value v = json::parse(text, ec);
  if (ec) throw std::runtime_error(origin + ": not valid JSON: " + ec.message());
  return v;
}

void json_reader::fail(const std::string& key, const std::string& problem) const {
  throw std::runtime_error(origin_ + ": key '" + key + "': " + problem);
}

const json::value& json_reader::at(const json::object& o, const std::string& key) const {
  const json::value* v = o.if_contains(key);
  if (v == nullptr) fail(key, "missing");
  return *v;
}

const json::object& json_reader::object(const json::value& v, const std::string& key) const {
  if (!v.is_object()) fail(key, "not an object");
  return v.as_object();
}

const json::array& json_reader::array(const json::value& v, const std::string& key) const {
  if (!v.is_array()) fail(key, "not an array");
  return v.as_array();
}

std::string json_reader::string(const json::value& v, const std::string& key) const {
  if (!v.is_string()) fail(key, "not a string");
  return std::string(v.as_string());
}

bool json_reader::boolean(const json::value& v, const std::string& key) const {
  if (!v.is_bool()) fail(key, "not true/false");
  return v.as_bool();
}

double json_reader::number(const json::value& v, const std::string& key) const {
  if (!v.is_number()) fail(key, "not a number: " + json::serialize(v));
  return v.to_number<double>();
}

double json_reader::finite_number(const json::value& v, const std::string& key) const {
  const double d = number(v, key);
  if (!std::isfinite(d)) fail(key, "not a finite number");
  return d;
}

std::int64_t json_reader::integer(const json::value& v, const std::string& key) const {
  if (v.is_int64()) return v.as_int64();
  if (v.is_uint64() && v.as_uint64() <= static_cast<std::uint64_t>(INT64_MAX))
    return static_cast<std::int64_t>(v.as_uint64());
  fail(key, "not an integer: " + json::serialize(v));
}

std::uint64_t json_reader::unsigned_integer(const json::value& v, const std::string& key) const {
  if (v.is_uint64()) return v.as_uint64();
  if (v.is_int64() && v.as_int64() >= 0) return static_cast<std::uint64_t>(v.as_int64());
  fail(key, "not a non-negative integer: " + json::serialize(v));
}

}  // namespace magfx::ref
