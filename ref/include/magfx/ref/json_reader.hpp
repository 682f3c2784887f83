// Reading magfx's JSON files: parsing with the file named in errors, and typed access to members
// whose refusals name the file and the key, "<origin>: key '<key>': <problem>". The one way the
// calibration, deviation, cross-check result and vector manifest readers check what they read
// (the spec reader, analysis/spec_json.cpp, adds unknown-key refusal on top of its own).
#pragma once

#include <boost/json.hpp>
#include <cstdint>
#include <string>
#include <string_view>

namespace magfx::ref {

/// The text of the file at `path`; std::runtime_error "<path>: cannot open" if it cannot be read,
/// "<path>: is a directory, not a file" for a folder.
std::string read_text_file(const std::string& path);

/// `text` parsed strictly, the one JSON parser of magfx's inputs. std::runtime_error naming origin
/// and position otherwise: "<origin>: line L column C: not valid JSON: <reason>", "<origin>:
/// line L column C: duplicate key 'k'" (Boost.JSON would keep the last value), "<origin>: trailing
/// characters after the JSON value at line L column C", "<origin>: incomplete JSON: ...".
boost::json::value parse_json(std::string_view text, const std::string& origin);

/// Typed access to JSON values; every refusal is a std::runtime_error naming origin and key.
class json_reader {
 public:
  explicit json_reader(std::string origin) : origin_(std::move(origin)) {}
  [[nodiscard]] const std::string& origin() const { return origin_; }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  /// Member `key` of `o` ("missing" if absent).
  const boost::json::value& at(const boost::json::object& o, const std::string& key) const;

  // The value itself, with `key` naming it in errors.
  const boost::json::object& object(const boost::json::value& v, const std::string& key) const;
  const boost::json::array& array(const boost::json::value& v, const std::string& key) const;
  std::string string(const boost::json::value& v, const std::string& key) const;
  bool boolean(const boost::json::value& v, const std::string& key) const;
  double number(const boost::json::value& v, const std::string& key) const;  ///< any JSON number
  double finite_number(const boost::json::value& v, const std::string& key) const;
  std::int64_t integer(const boost::json::value& v, const std::string& key) const;
  std::uint64_t unsigned_integer(const boost::json::value& v, const std::string& key) const;

  // Member `key` of `o`, checked the same way.
  const boost::json::object& object(const boost::json::object& o, const std::string& key) const {
    return object(at(o, key), key);
  }
  const boost::json::array& array(const boost::json::object& o, const std::string& key) const {
    return array(at(o, key), key);
  }
  std::string string(const boost::json::object& o, const std::string& key) const {
    return string(at(o, key), key);
  }
  bool boolean(const boost::json::object& o, const std::string& key) const {
    return boolean(at(o, key), key);
  }
  double number(const boost::json::object& o, const std::string& key) const {
    return number(at(o, key), key);
  }
  double finite_number(const boost::json::object& o, const std::string& key) const {
    return finite_number(at(o, key), key);
  }
  std::int64_t integer(const boost::json::object& o, const std::string& key) const {
    return integer(at(o, key), key);
  }
  std::uint64_t unsigned_integer(const boost::json::object& o, const std::string& key) const {
    return unsigned_integer(at(o, key), key);
  }

 private:
  std::string origin_;
};

}  // namespace magfx::ref
