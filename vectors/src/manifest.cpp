// manifest.json writing and reading (Boost.JSON).
#include "magfx/vectors/manifest.hpp"

#include <boost/json.hpp>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "magfx/ref/json_reader.hpp"
#include "magfx/ref/json_text.hpp"
#include "magfx/ref/output_file.hpp"
#include "magfx/ref/output_folder.hpp"
#include "provenance.hpp"

namespace magfx::vectors {

namespace json = boost::json;

namespace {

json::array ints(const std::int64_t* p, std::size_t n) {
  json::array a;
  for (std::size_t i = 0; i < n; ++i) a.emplace_back(p[i]);
  return a;
}

using reader = ref::json_reader;

/// Member `key` of `o`: exactly N integers.
template <std::size_t N>
void fill(const reader& rd, const json::object& o, const std::string& key,
          std::array<std::int64_t, N>& out) {
  const auto& a = rd.array(o, key);
  if (a.size() != N)
    rd.fail(key, "expected " + std::to_string(N) + " integers, found " + std::to_string(a.size()));
  for (std::size_t i = 0; i < N; ++i)
    out[i] = rd.integer(a[i], key + "[" + std::to_string(i) + "]");
}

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

json::array columns_json(const manifest& m) {
  json::array cols;
  for (const column& col : m.columns) {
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
    cols.emplace_back(std::move(co));
  }
  return cols;
}

/// Only a plain file of a plausible size is read: a link to /dev/zero would never end.
void check_manifest_file(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::symlink_status(path, ec);
  if (!std::filesystem::exists(st)) throw std::runtime_error(path + ": cannot open (no such file)");
  if (!std::filesystem::is_regular_file(st))
    throw std::runtime_error(path + ": not a plain file (a link, device or folder); refused");
  if (std::filesystem::file_size(path, ec) > max_manifest_bytes)
    throw std::runtime_error(path + ": larger than " + std::to_string(max_manifest_bytes >> 20) +
                             " MiB, not a manifest; refused");
}

/// The "columns" entries: plain, distinct names.
std::vector<column> read_columns(const reader& rd, const json::object& o) {
  std::vector<column> cols;
  for (const auto& cv : rd.array(o, "columns")) {
    if (!cv.is_object()) rd.fail("columns", "entry is not an object");
    const auto& co = cv.as_object();
    column col;
    col.name = rd.string(co, "name");
    if (col.name.empty() || !ref::is_plain_file_name(col.name + ".hex") ||
        col.name.find("..") != std::string::npos)
      rd.fail("columns", "name '" + col.name + "' is not a plain file name");
    for (const column& earlier : cols)
      if (earlier.name == col.name) rd.fail("columns", "'" + col.name + "' is listed twice");
    const std::string dir = rd.string(co, "direction");
    if (dir != "input" && dir != "output")
      rd.fail("columns." + col.name + ".direction", "'" + dir + "'");
    col.dir = dir == "input" ? direction::input : direction::output;
    col.stage = rd.string(co, "stage");
    col.width = static_cast<int>(rd.integer(co, "width"));
    if (col.width < 1 || col.width > 63) rd.fail("columns." + col.name + ".width", "outside 1..63");
    col.frac = static_cast<int>(rd.integer(co, "frac"));
    col.is_signed = rd.boolean(co, "signed");
    col.units = rd.string(co, "units");
    col.description = rd.string(co, "description");
    cols.push_back(col);
  }
  return cols;
}

}  // namespace

std::string manifest_text(const manifest& m) {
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
  o["columns"] = columns_json(m);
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
  return ref::pretty_json(o);
}

void write_manifest(const manifest& m, const std::string& path) {
  ref::write_file(path, manifest_text(m), ref::link_rule::refuse);
}

manifest read_manifest(const std::string& path) {
  check_manifest_file(path);
  const json::value v = ref::parse_json(ref::read_text_file(path), path);
  if (!v.is_object()) throw std::runtime_error(path + ": not a JSON object");
  const reader rd(path);
  const json::object& o = v.as_object();
  manifest m;
  m.format = rd.string(o, "format");
  if (m.format != "magfx-vectors/1") rd.fail("format", "'" + m.format + "' is not magfx-vectors/1");
  const auto& g = rd.object(o, "generator");
  m.generator_version = rd.string(g, "version");
  m.git_revision = rd.string(g, "git_revision");
  m.command = rd.string(o, "command");
  const auto& spec = rd.at(o, "spec");
  if (!spec.is_object()) rd.fail("spec", "not an object");
  m.spec_json = json::serialize(spec);
  m.scenario = rd.string(o, "scenario");
  m.block = rd.string(o, "block");
  m.seed = static_cast<std::uint64_t>(rd.integer(o, "seed"));
  if (o.contains("exhaustive_bits"))
    m.exhaustive_bits = static_cast<int>(rd.integer(o, "exhaustive_bits"));
  const auto& r = rd.object(o, "records");
  m.total = static_cast<std::uint64_t>(rd.integer(r, "total"));
  m.first = static_cast<std::uint64_t>(rd.integer(r, "first"));
  m.count = static_cast<std::uint64_t>(rd.integer(r, "count"));
  m.shard_index = static_cast<int>(rd.integer(r, "shard_index"));
  m.shard_count = static_cast<int>(rd.integer(r, "shard_count"));
  const auto& c = rd.object(o, "constants");
  m.constants_source = rd.string(c, "source");
  const auto& sensors = rd.array(c, "sensors");
  if (sensors.size() != 2) rd.fail("constants.sensors", "expected 2 entries");
  for (std::size_t n = 0; n < 2; ++n) {
    if (!sensors[n].is_object()) rd.fail("constants.sensors", "entry is not an object");
    fill(rd, sensors[n].as_object(), "offset", m.constants.sensor[n].offset);
    fill(rd, sensors[n].as_object(), "matrix", m.constants.sensor[n].matrix);
  }
  fill(rd, c, "deviation", m.constants.deviation);
  m.constants.declination = rd.integer(c, "declination");
  if (o.contains("recording")) m.recording_source = rd.string(o, "recording");
  m.columns = read_columns(rd, o);
  const auto& b = rd.object(o, "error_bound");
  m.bound.known = rd.boolean(b, "known");
  if (m.bound.known) {
    m.bound.lsb = rd.number(b, "lsb");
    m.bound.degrees = rd.number(b, "degrees");
  }
  m.bound.output = rd.string(b, "output");
  m.bound.source = rd.string(b, "source");
  m.bound.note = rd.string(b, "note");
  for (const auto& [name, hash] : rd.object(o, "sha256")) {
    if (!ref::is_plain_file_name(name) || name == "manifest.json")
      rd.fail("sha256", "'" + std::string(name) +
                            "' is not a plain file name of the folder (no '/', no '..'); refused");
    if (!hash.is_string()) rd.fail("sha256." + std::string(name), "not a string");
    m.files[std::string(name)] = std::string(hash.as_string());
  }
  return m;
}

}  // namespace magfx::vectors
