// manifest.json writing and reading (Boost.JSON).
#include "magfx/vectors/manifest.hpp"

#include <boost/json.hpp>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "magfx/vectors/json_text.hpp"
#include "magfx/vectors/provenance.hpp"

namespace magfx::vectors {

namespace json = boost::json;

namespace {

json::array ints(const std::int64_t* p, std::size_t n) {
  json::array a;
  for (std::size_t i = 0; i < n; ++i) a.emplace_back(p[i]);
  return a;
}

struct reader {
  std::string path;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::runtime_error(path + ": key '" + key + "': " + what);
  }
  const json::value& at(const json::object& o, const std::string& key) const {
    const auto* v = o.if_contains(key);
    if (v == nullptr) fail(key, "missing");
    return *v;
  }
  const json::object& obj(const json::object& o, const std::string& key) const {
    const auto& v = at(o, key);
    if (!v.is_object()) fail(key, "not an object");
    return v.as_object();
  }
  const json::array& arr(const json::object& o, const std::string& key) const {
    const auto& v = at(o, key);
    if (!v.is_array()) fail(key, "not an array");
    return v.as_array();
  }
  std::string str(const json::object& o, const std::string& key) const {
    const auto& v = at(o, key);
    if (!v.is_string()) fail(key, "not a string");
    return std::string(v.as_string());
  }
  std::int64_t integer(const json::value& v, const std::string& key) const {
    if (v.is_int64()) return v.as_int64();
    if (v.is_uint64() && v.as_uint64() <= static_cast<std::uint64_t>(INT64_MAX))
      return static_cast<std::int64_t>(v.as_uint64());
    fail(key, "not an integer: " + json::serialize(v));
  }
  std::int64_t integer(const json::object& o, const std::string& key) const {
    return integer(at(o, key), key);
  }
  bool boolean(const json::object& o, const std::string& key) const {
    const auto& v = at(o, key);
    if (!v.is_bool()) fail(key, "not true/false");
    return v.as_bool();
  }
  double number(const json::object& o, const std::string& key) const {
    const auto& v = at(o, key);
    if (!v.is_number()) fail(key, "not a number");
    return v.to_number<double>();
  }
  template <std::size_t N>
  void fill(const json::object& o, const std::string& key, std::array<std::int64_t, N>& out) const {
    const auto& a = arr(o, key);
    if (a.size() != N)
      fail(key, "expected " + std::to_string(N) + " integers, found " + std::to_string(a.size()));
    for (std::size_t i = 0; i < N; ++i) out[i] = integer(a[i], key + "[" + std::to_string(i) + "]");
  }
};

// The "constants" object: raw integers of every sensor, the deviation and the declination.
json::object constants_json(const manifest& m) {
  json::object c;
  c["source"] = m.constants_source;
  json::array sensors;
  for (const auto& s : m.constants.sensor) {
    json::object so;
    so["offset"] = ints(s.offset.data(), 3);
    so["matrix"] = ints(s.matrix.data(), 9);
    sensors.emplace_back(std::move(so));
  }
  c["sensors"] = std::move(sensors);
  c["deviation"] = ints(m.constants.deviation.data(), 5);
  c["declination"] = m.constants.declination;
  c["note"] =
      "raw integers in the spec's offset, matrix and deviation.coef formats; "
      "sensors[1] is used only by dual-sensor specs";
  return c;
}

// One entry of "columns".
json::object column_json(const column& col) {
  json::object co;
  co["name"] = col.name;
  co["file"] = col.name + ".hex";
  co["direction"] = col.dir == direction::input ? "input" : "output";
  co["stage"] = col.stage;
  co["width"] = col.width;
  co["frac"] = col.frac;
  co["signed"] = col.is_signed;
  co["hex_digits"] = col.hex_digits();
  co["units"] = col.units;
  co["description"] = col.description;
  return co;
}

}  // namespace

void write_manifest(const manifest& m, const std::string& path) {
  json::object o;
  o["format"] = m.format;
  json::object g;
  g["name"] = "magfx vectors";
  g["version"] = m.generator_version.empty() ? generator_version() : m.generator_version;
  g["git_revision"] = m.git_revision.empty() ? git_revision() : m.git_revision;
  o["generator"] = std::move(g);
  o["command"] = m.command;
  o["spec"] = json::parse(m.spec_json);
  o["scenario"] = m.scenario;
  o["block"] = m.block;
  o["seed"] = m.seed;
  if (m.block == "cordic-atan2-small") o["exhaustive_bits"] = m.exhaustive_bits;
  json::object r;
  r["total"] = m.total;
  r["first"] = m.first;
  r["count"] = m.count;
  r["shard_index"] = m.shard_index;
  r["shard_count"] = m.shard_count;
  o["records"] = std::move(r);
  o["constants"] = constants_json(m);
  if (!m.recording_source.empty()) o["recording"] = m.recording_source;
  json::array cols;
  for (const column& col : m.columns) cols.emplace_back(column_json(col));
  o["columns"] = std::move(cols);
  json::object b;
  b["known"] = m.bound.known;
  if (m.bound.known) {
    b["lsb"] = m.bound.lsb;
    b["degrees"] = m.bound.degrees;
  }
  b["output"] = m.bound.output;
  b["source"] = m.bound.source;
  b["note"] = m.bound.note;
  o["error_bound"] = std::move(b);
  json::array t;
  for (const auto& e : m.telemetry) {
    json::object te;
    te["site"] = e.site;
    te["samples"] = e.samples;
    te["saturations"] = e.saturations;
    te["wraps"] = e.wraps;
    t.emplace_back(std::move(te));
  }
  o["overflow_telemetry"] = std::move(t);
  json::object f;
  for (const auto& [name, hash] : m.files) f[name] = hash;
  o["sha256"] = std::move(f);
  std::ofstream os(path, std::ios::binary);
  if (!os) throw std::runtime_error(path + ": cannot open for writing");
  os << pretty_json(o);
  if (!os) throw std::runtime_error(path + ": write failed");
}

manifest read_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  json::value v;
  try {
    v = json::parse(ss.str());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  if (!v.is_object()) throw std::runtime_error(path + ": not a JSON object");
  const reader rd{path};
  const json::object& o = v.as_object();
  manifest m;
  m.format = rd.str(o, "format");
  if (m.format != "magfx-vectors/1") rd.fail("format", "'" + m.format + "' is not magfx-vectors/1");
  const auto& g = rd.obj(o, "generator");
  m.generator_version = rd.str(g, "version");
  m.git_revision = rd.str(g, "git_revision");
  m.command = rd.str(o, "command");
  const auto& spec = rd.at(o, "spec");
  if (!spec.is_object()) rd.fail("spec", "not an object");
  m.spec_json = json::serialize(spec);
  m.scenario = rd.str(o, "scenario");
  m.block = rd.str(o, "block");
  m.seed = static_cast<std::uint64_t>(rd.integer(o, "seed"));
  if (o.contains("exhaustive_bits"))
    m.exhaustive_bits = static_cast<int>(rd.integer(o, "exhaustive_bits"));
  const auto& r = rd.obj(o, "records");
  m.total = static_cast<std::uint64_t>(rd.integer(r, "total"));
  m.first = static_cast<std::uint64_t>(rd.integer(r, "first"));
  m.count = static_cast<std::uint64_t>(rd.integer(r, "count"));
  m.shard_index = static_cast<int>(rd.integer(r, "shard_index"));
  m.shard_count = static_cast<int>(rd.integer(r, "shard_count"));
  const auto& c = rd.obj(o, "constants");
  m.constants_source = rd.str(c, "source");
  const auto& sensors = rd.arr(c, "sensors");
  if (sensors.size() != 2) rd.fail("constants.sensors", "expected 2 entries");
  for (std::size_t n = 0; n < 2; ++n) {
    if (!sensors[n].is_object()) rd.fail("constants.sensors", "entry is not an object");
    rd.fill(sensors[n].as_object(), "offset", m.constants.sensor[n].offset);
    rd.fill(sensors[n].as_object(), "matrix", m.constants.sensor[n].matrix);
  }
  rd.fill(c, "deviation", m.constants.deviation);
  m.constants.declination = rd.integer(c, "declination");
  if (o.contains("recording")) m.recording_source = rd.str(o, "recording");
  for (const auto& cv : rd.arr(o, "columns")) {
    if (!cv.is_object()) rd.fail("columns", "entry is not an object");
    const auto& co = cv.as_object();
    column col;
    col.name = rd.str(co, "name");
    const std::string dir = rd.str(co, "direction");
    if (dir != "input" && dir != "output")
      rd.fail("columns." + col.name + ".direction", "'" + dir + "'");
    col.dir = dir == "input" ? direction::input : direction::output;
    col.stage = rd.str(co, "stage");
    col.width = static_cast<int>(rd.integer(co, "width"));
    if (col.width < 1 || col.width > 63) rd.fail("columns." + col.name + ".width", "outside 1..63");
    col.frac = static_cast<int>(rd.integer(co, "frac"));
    col.is_signed = rd.boolean(co, "signed");
    col.units = rd.str(co, "units");
    col.description = rd.str(co, "description");
    m.columns.push_back(col);
  }
  const auto& b = rd.obj(o, "error_bound");
  m.bound.known = rd.boolean(b, "known");
  if (m.bound.known) {
    m.bound.lsb = rd.number(b, "lsb");
    m.bound.degrees = rd.number(b, "degrees");
  }
  m.bound.output = rd.str(b, "output");
  m.bound.source = rd.str(b, "source");
  m.bound.note = rd.str(b, "note");
  for (const auto& [name, hash] : rd.obj(o, "sha256")) {
    if (!hash.is_string()) rd.fail("sha256." + std::string(name), "not a string");
    m.files[std::string(name)] = std::string(hash.as_string());
  }
  return m;
}

}  // namespace magfx::vectors
