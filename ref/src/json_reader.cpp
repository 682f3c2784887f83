// Reading JSON files with errors naming file and key.
#include "magfx/ref/json_reader.hpp"

#include <algorithm>
#include <boost/json/basic_parser_impl.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "magfx/ref/input_file.hpp"
#include "magfx/ref/number_text.hpp"

namespace magfx::ref {

namespace json = boost::json;

std::string read_text_file(const std::string& path) {
  std::ifstream in = open_input_file(path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return text.str();
}

namespace {

/// "line L column C" of a byte offset.
std::string position(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + " column " + std::to_string(column);
}

/// A Boost.JSON parse handler that builds nothing and stops at the first key an object holds
/// twice (Boost.JSON itself keeps the last one silently).
struct duplicate_key_finder {
  static constexpr std::size_t max_object_size = std::size_t(-1);
  static constexpr std::size_t max_array_size = std::size_t(-1);
  static constexpr std::size_t max_key_size = std::size_t(-1);
  static constexpr std::size_t max_string_size = std::size_t(-1);

  std::vector<std::set<std::string>> objects;  // keys seen, one set per open object
  std::string key;                             // the key being read (it may come in parts)
  std::string duplicate;                       // the first key seen twice
  bool found = false;

  bool on_document_begin(boost::system::error_code&) { return true; }
  bool on_document_end(boost::system::error_code&) { return true; }
  bool on_object_begin(boost::system::error_code&) {
    objects.emplace_back();
    return true;
  }
  bool on_object_end(std::size_t, boost::system::error_code&) {
    objects.pop_back();
    return true;
  }
  bool on_array_begin(boost::system::error_code&) { return true; }
  bool on_array_end(std::size_t, boost::system::error_code&) { return true; }
  bool on_key_part(json::string_view s, std::size_t, boost::system::error_code&) {
    key.append(s.data(), s.size());
    return true;
  }
  bool on_key(json::string_view s, std::size_t, boost::system::error_code& ec) {
    key.append(s.data(), s.size());
    const bool fresh = objects.back().insert(key).second;
    if (!fresh) {
      duplicate = key;
      found = true;
      ec = json::error::syntax;  // stops the parser here
    }
    key.clear();
    return fresh;
  }
  bool on_string_part(json::string_view, std::size_t, boost::system::error_code&) { return true; }
  bool on_string(json::string_view, std::size_t, boost::system::error_code&) { return true; }
  bool on_number_part(json::string_view, boost::system::error_code&) { return true; }
  bool on_int64(std::int64_t, json::string_view, boost::system::error_code&) { return true; }
  bool on_uint64(std::uint64_t, json::string_view, boost::system::error_code&) { return true; }
  bool on_double(double, json::string_view, boost::system::error_code&) { return true; }
  bool on_bool(bool, boost::system::error_code&) { return true; }
  bool on_null(boost::system::error_code&) { return true; }
  bool on_comment_part(json::string_view, boost::system::error_code&) { return true; }
  bool on_comment(json::string_view, boost::system::error_code&) { return true; }
};

}  // namespace

json::value parse_json(std::string_view text, const std::string& origin) {
  // First pass: syntax, duplicate keys and trailing text, each with its position. The messages
  // are ours: Boost's error_code text would add its own source location.
  json::basic_parser<duplicate_key_finder> check(json::parse_options{});
  boost::system::error_code ec;
  const std::size_t used = check.write_some(false, text.data(), text.size(), ec);
  if (check.handler().found)
    throw std::runtime_error(origin + ": " + position(text, used) + ": duplicate key '" +
                             shown_text(check.handler().duplicate) + "'");
  // basic_parser stops after the value (parser::write would call the rest "extra data").
  std::size_t after = ec ? text.size() : used;
  while (after < text.size() && std::isspace(static_cast<unsigned char>(text[after])) != 0) ++after;
  if (!ec && after < text.size())
    throw std::runtime_error(origin + ": trailing characters after the JSON value at " +
                             position(text, after));
  if (std::all_of(text.begin(), text.end(),
                  [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }))
    throw std::runtime_error(origin + ": empty, expected a JSON value");
  if (ec == json::error::incomplete || (ec && used >= text.size()))
    throw std::runtime_error(origin + ": incomplete JSON: the text ends at " +
                             position(text, text.size()) + " inside a value");
  if (ec)
    throw std::runtime_error(origin + ": " + position(text, used) +
                             ": not valid JSON: " + ec.message());
  return json::parse(text);  // the same text: it cannot fail now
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
