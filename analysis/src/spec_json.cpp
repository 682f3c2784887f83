// Pipeline spec JSON: a strict reader (every key known, every value checked) and a canonical
// writer.
#include "magfx/analysis/spec_json.hpp"

#include <algorithm>
#include <array>
#include <boost/json.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "magfx/ref/json_text.hpp"
#include "magfx/ref/share_dir.hpp"

namespace magfx::analysis {
namespace {

namespace json = boost::json;
using fixed::spec_error;

/// 'value' as JSON text, for messages.
std::string quoted(const json::value& v) {
  std::string s(1, '\'');
  s += json::serialize(v);
  s += '\'';
  return s;
}

/// One JSON object being read: remembers its key path and which keys were taken, so that
/// finish() can refuse unknown keys by name.
class object_reader {
 public:
  object_reader(const json::value& v, std::string path, const std::string& origin)
      : path_(std::move(path)), origin_(origin) {
    if (!v.is_object()) fail(path_.empty() ? "(top level)" : path_, "must be a JSON object");
    obj_ = &v.as_object();
  }

  [[noreturn]] void fail(const std::string& key_path, const std::string& problem) const {
    throw spec_error(origin_ + ": " + key_path + ": " + problem);
  }
  std::string key_path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  bool has(std::string_view key) const { return obj_->contains(key); }

  const json::value& get(std::string_view key) {
    const json::value* v = obj_->if_contains(key);
    if (v == nullptr) fail(key_path(key), "missing");
    taken_.insert(std::string(key));
    return *v;
  }
  object_reader child(std::string_view key) { return {get(key), key_path(key), origin_}; }

  int integer(std::string_view key) {
    const json::value& v = get(key);
    if (!v.is_int64() && !v.is_uint64()) fail(key_path(key), quoted(v) + " is not an integer");
    const auto i = v.is_int64() ? v.as_int64() : static_cast<std::int64_t>(v.as_uint64());
    if (v.is_uint64() &&
        v.as_uint64() > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      fail(key_path(key), json::serialize(v) + " is out of range");
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
      fail(key_path(key), json::serialize(v) + " is out of range");
    return static_cast<int>(i);
  }
  /// A finite JSON number (integer or not).
  double number(std::string_view key) { return number_of(get(key), key_path(key)); }
  /// A JSON array of exactly two finite numbers.
  std::array<double, 2> number_pair(std::string_view key) {
    const json::value& v = get(key);
    const std::string path = key_path(key);
    if (!v.is_array() || v.as_array().size() != 2)
      fail(path, quoted(v) + " is not an array of two numbers");
    return {number_of(v.as_array()[0], path + "[0]"), number_of(v.as_array()[1], path + "[1]")};
  }
  bool boolean(std::string_view key) {
    const json::value& v = get(key);
    if (!v.is_bool()) fail(key_path(key), quoted(v) + " is not true or false");
    return v.as_bool();
  }
  std::string string(std::string_view key) {
    const json::value& v = get(key);
    if (!v.is_string()) fail(key_path(key), quoted(v) + " is not a string");
    return std::string(v.as_string());
  }
  /// A string that must be one of `names`; returns its index.
  std::size_t choice(std::string_view key, std::initializer_list<std::string_view> names) {
    const std::string s = string(key);
    std::size_t i = 0;
    std::string all;
    for (std::string_view n : names) {
      if (n == s) return i;
      if (i++ != 0) all += ", ";
      all += n;
    }
    fail(key_path(key), "'" + s + "' is not one of " + all);
  }

  /// Refuses keys that were not read.
  void finish() const {
    for (const auto& kv : *obj_)
      if (!taken_.count(std::string(kv.key()))) fail(key_path(kv.key()), "unknown key");
  }

 private:
  double number_of(const json::value& v, const std::string& path) const {
    if (!v.is_number()) fail(path, quoted(v) + " is not a number");
    const double d = v.to_number<double>();
    if (!std::isfinite(d)) fail(path, quoted(v) + " is out of range");
    return d;
  }

  const json::object* obj_ = nullptr;
  std::string path_;
  const std::string& origin_;
  std::set<std::string> taken_;
};

// The modes' names come from fixed/ (name(), parse_*()), so the JSON spelling is the library's.
fixed::rounding read_rounding(object_reader& r, std::string_view key) {
  using fixed::rounding;
  const std::size_t i =
      r.choice(key, {name(rounding::trunc_to_neg_inf), name(rounding::trunc_to_zero),
                     name(rounding::half_to_pos_inf), name(rounding::half_to_zero),
                     name(rounding::half_away_from_zero), name(rounding::half_to_neg_inf),
                     name(rounding::half_to_even), name(rounding::half_to_odd)});
  return static_cast<rounding>(i);
}
fixed::overflow read_overflow(object_reader& r, std::string_view key) {
  using fixed::overflow;
  const std::size_t i =
      r.choice(key, {name(overflow::wrap), name(overflow::saturate),
                     name(overflow::saturate_to_zero), name(overflow::saturate_symmetric)});
  return static_cast<overflow>(i);
}

fixed::qformat read_format(object_reader& parent, std::string_view key) {
  object_reader r = parent.child(key);
  fixed::qformat f;
  f.width = r.integer("width");
  f.frac = r.integer("frac");
  f.is_signed = r.has("signed") ? r.boolean("signed") : true;
  f.round = read_rounding(r, "rounding");
  f.ovf = read_overflow(r, "overflow");
  r.finish();
  return f;
}

fixed::cordic_spec read_cordic(object_reader& parent, std::string_view key) {
  object_reader r = parent.child(key);
  fixed::cordic_spec c;
  c.iterations = r.integer("iterations");
  c.guard_bits = r.integer("guard_bits");
  c.angle_guard_bits = r.integer("angle_guard_bits");
  r.finish();
  return c;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw spec_error(path + ": cannot open spec file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// "line L, column C" of a byte offset, for parse errors.
std::string position(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  const auto last_nl = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const std::size_t col =
      last_nl == std::string_view::npos || offset == 0 ? offset + 1 : offset - last_nl;
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

/// The shipped specs: found at run time (magfx/ref/share_dir.hpp), never a compiled-in path.
std::filesystem::path specs_dir() {
  return ref::shipped_path("specs");
}

json::object format_json(const fixed::qformat& f) {
  return {{"width", f.width},
          {"frac", f.frac},
          {"signed", f.is_signed},
          {"rounding", std::string(fixed::name(f.round))},
          {"overflow", std::string(fixed::name(f.ovf))}};
}
json::object cordic_json(const fixed::cordic_spec& c) {
  return {{"iterations", c.iterations},
          {"guard_bits", c.guard_bits},
          {"angle_guard_bits", c.angle_guard_bits}};
}

/// The spec's sections, each refusing keys it does not know.
void read_attitude(object_reader& top, fixed::pipeline_spec& s) {
  object_reader a = top.child("attitude");
  s.attitude = a.choice("source", {"angles", "accelerometer"}) == 0
                   ? fixed::attitude_source::angles
                   : fixed::attitude_source::accelerometer;
  s.attitude_bits = a.integer("bits");
  if (s.attitude == fixed::attitude_source::accelerometer) {
    s.accel_bits = a.integer("accelerometer_bits");
    s.attitude_cordic = read_cordic(a, "cordic");
    s.attitude_rounding = read_rounding(a, "rounding");
  }
  a.finish();
}

void read_matrix(object_reader& top, fixed::pipeline_spec& s) {
  object_reader m = top.child("matrix");
  s.matrix = read_format(m, "coef");
  if (m.has("accumulation")) {
    object_reader a = m.child("accumulation");
    auto& acc = s.matrix_accumulation;
    acc.round_products = a.boolean("round_products");
    if (acc.round_products) acc.product = read_format(a, "product");
    acc.acc_width = a.integer("accumulator_bits");
    if (acc.acc_width != 0) acc.acc_ovf = read_overflow(a, "accumulator_overflow");
    a.finish();
  }
  m.finish();
}

void read_tilt(object_reader& top, fixed::pipeline_spec& s) {
  object_reader t = top.child("tilt");
  s.tilt = t.choice("form", {"eq5_sincos", "cordic_rotation"}) == 0
               ? fixed::tilt_form::eq5_sincos
               : fixed::tilt_form::cordic_rotation;
  s.trig = read_format(t, "trig");
  if (s.tilt == fixed::tilt_form::eq5_sincos) s.trig_product = read_format(t, "trig_product");
  s.tilt_cordic = read_cordic(t, "cordic");
  t.finish();
}

void read_heading(object_reader& top, fixed::pipeline_spec& s) {
  object_reader h = top.child("heading");
  s.heading_bits = h.integer("bits");
  s.heading_rounding = read_rounding(h, "rounding");
  s.heading_cordic = read_cordic(h, "cordic");
  h.finish();
}

void read_deviation(object_reader& top, fixed::pipeline_spec& s) {
  object_reader d = top.child("deviation");
  s.deviation = d.boolean("enabled");
  if (s.deviation) {
    s.deviation_coef = read_format(d, "coef");
    s.deviation_trig = read_format(d, "trig");
    s.deviation_cordic = read_cordic(d, "cordic");
    s.deviation_rounding = read_rounding(d, "rounding");
  }
  d.finish();
}

/// The optional status object (docs/status.md); absent keys keep their defaults.
void read_status(object_reader& top, fixed::pipeline_spec& s) {
  if (!top.has("status")) return;
  object_reader st = top.child("status");
  if (st.has("min_horizontal")) s.status.min_horizontal = st.number("min_horizontal");
  if (st.has("accel_window")) {
    const std::array<double, 2> w = st.number_pair("accel_window");
    s.status.accel_window_lo = w[0];
    s.status.accel_window_hi = w[1];
  }
  st.finish();
}

}  // namespace

fixed::pipeline_spec parse_spec(std::string_view text, const std::string& origin) {
  boost::system::error_code ec;
  json::parse_options opt;
  opt.allow_comments = false;
  json::stream_parser p({}, opt);
  const std::size_t used = p.write_some(text.data(), text.size(), ec);
  if (!ec) p.finish(ec);
  if (ec)
    throw spec_error(origin + ": " + position(text, used) + ": invalid JSON: " + ec.message());
  const json::value root = p.release();

  object_reader top(root, "", origin);
  fixed::pipeline_spec s;
  s.name = top.string("name");
  s.description = top.has("description") ? top.string("description") : std::string{};
  s.sensors = top.integer("sensors");
  {
    object_reader m = top.child("magnetometer");
    s.mag_bits = m.integer("bits");
    m.finish();
  }
  read_attitude(top, s);
  s.offset = read_format(top, "offset");
  read_matrix(top, s);
  s.calibrated = read_format(top, "calibrated");
  read_tilt(top, s);
  s.level = read_format(top, "level");
  read_heading(top, s);
  read_deviation(top, s);
  read_status(top, s);
  top.finish();
  try {
    s.validate();
  } catch (const spec_error& e) {
    throw spec_error(origin + ": " + e.what());
  }
  return s;
}

fixed::pipeline_spec load_spec(const std::string& name_or_path) {
  std::filesystem::path p = name_or_path;
  // A name without extension (default-16, or modes/m0 for a spec family in a subfolder) is a
  // file of specs/.
  if (!std::filesystem::exists(p) && p.extension().empty() && p.is_relative()) {
    std::filesystem::path shipped;
    try {
      shipped = specs_dir() / (name_or_path + ".json");
    } catch (const std::runtime_error& e) {
      throw spec_error(name_or_path + ": no such spec file, and " + e.what());
    }
    if (!std::filesystem::exists(shipped)) {
      std::string names;
      for (const auto& n : shipped_spec_names()) names += (names.empty() ? "" : ", ") + n;
      throw spec_error(name_or_path + ": no such spec file, and not a shipped spec (" + names +
                       ")");
    }
    p = shipped;
  }
  return parse_spec(read_file(p.string()), p.string());
}

std::vector<std::string> shipped_spec_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(specs_dir(), ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string spec_to_json(const fixed::pipeline_spec& s) {
  json::object o;
  o["name"] = s.name;
  o["description"] = s.description;
  o["sensors"] = s.sensors;
  o["magnetometer"] = {{"bits", s.mag_bits}};
  json::object att{
      {"source", s.attitude == fixed::attitude_source::angles ? "angles" : "accelerometer"},
      {"bits", s.attitude_bits}};
  if (s.attitude == fixed::attitude_source::accelerometer) {
    att["accelerometer_bits"] = s.accel_bits;
    att["cordic"] = cordic_json(s.attitude_cordic);
    att["rounding"] = std::string(fixed::name(s.attitude_rounding));
  }
  o["attitude"] = std::move(att);
  o["offset"] = format_json(s.offset);
  const auto& acc = s.matrix_accumulation;
  json::object accumulation{{"round_products", acc.round_products}};
  if (acc.round_products) accumulation["product"] = format_json(acc.product);
  accumulation["accumulator_bits"] = acc.acc_width;
  if (acc.acc_width != 0)
    accumulation["accumulator_overflow"] = std::string(fixed::name(acc.acc_ovf));
  o["matrix"] = {{"coef", format_json(s.matrix)}, {"accumulation", std::move(accumulation)}};
  o["calibrated"] = format_json(s.calibrated);
  json::object tilt{
      {"form", s.tilt == fixed::tilt_form::eq5_sincos ? "eq5_sincos" : "cordic_rotation"},
      {"trig", format_json(s.trig)}};
  if (s.tilt == fixed::tilt_form::eq5_sincos) tilt["trig_product"] = format_json(s.trig_product);
  tilt["cordic"] = cordic_json(s.tilt_cordic);
  o["tilt"] = std::move(tilt);
  o["level"] = format_json(s.level);
  o["heading"] = {{"bits", s.heading_bits},
                  {"rounding", std::string(fixed::name(s.heading_rounding))},
                  {"cordic", cordic_json(s.heading_cordic)}};
  json::object dev{{"enabled", s.deviation}};
  if (s.deviation) {
    dev["coef"] = format_json(s.deviation_coef);
    dev["trig"] = format_json(s.deviation_trig);
    dev["cordic"] = cordic_json(s.deviation_cordic);
    dev["rounding"] = std::string(fixed::name(s.deviation_rounding));
  }
  o["deviation"] = std::move(dev);
  // Written only when it differs from the defaults, so specs without it keep their canonical text
  // (and every manifest and header that records it).
  if (s.status != fixed::status_spec{})
    o["status"] = {
        {"min_horizontal", s.status.min_horizontal},
        {"accel_window", json::array{s.status.accel_window_lo, s.status.accel_window_hi}}};
  // Canonical text: keys in insertion order, two-space indentation, leaf objects on one line.
  return ref::pretty_json(o, ref::json_layout::leaf_objects_flat);
}

}  // namespace magfx::analysis
