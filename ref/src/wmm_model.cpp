// WMM coefficient files (Boost.JSON): validated reading, and the model that covers a date.
#include "magfx/ref/wmm_model.hpp"

#include <algorithm>
#include <boost/json.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "magfx/ref/input_file.hpp"
#include "magfx/ref/json_reader.hpp"

namespace magfx::ref {

namespace {
[[noreturn]] void fail(const std::string& name, const std::string& key, const std::string& what) {
  throw std::runtime_error(name + ": key '" + key + "': " + what);
}

const boost::json::value& member(const boost::json::object& o, const std::string& name,
                                 const char* key) {
  const auto* v = o.if_contains(key);
  if (!v) fail(name, key, "missing");
  return *v;
}

double number(const boost::json::object& o, const std::string& name, const char* key) {
  const boost::json::value& v = member(o, name, key);
  if (!v.is_number()) fail(name, key, "expected a number, found " + boost::json::serialize(v));
  const double d = v.to_number<double>();
  if (!std::isfinite(d)) fail(name, key, "not a finite number");
  return d;
}

std::string text(const boost::json::object& o, const std::string& name, const char* key) {
  const boost::json::value& v = member(o, name, key);
  if (!v.is_string()) fail(name, key, "expected a string, found " + boost::json::serialize(v));
  return std::string(v.as_string());
}

calendar_date date_part(const boost::json::object& o, const std::string& name, const char* key) {
  const std::string iso = text(o, name, key);
  try {
    return parse_date(std::string_view(iso).substr(0, 10));
  } catch (const std::invalid_argument& e) {
    fail(name, key, e.what());
  }
}

std::vector<double> coefficients(const boost::json::object& o, const std::string& name,
                                 const char* key, std::size_t count) {
  const boost::json::value& v = member(o, name, key);
  if (!v.is_array() || v.as_array().size() != count)
    fail(name, key, "expected an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const boost::json::value& x : v.as_array()) {
    if (!x.is_number() || !std::isfinite(x.to_number<double>()))
      fail(name, key, "entry " + std::to_string(out.size()) + " is not a finite number");
    out.push_back(x.to_number<double>());
  }
  return out;
}

void check_zonal_h_is_zero(const wmm_model& m, const std::string& name) {
  for (int n = 0; n <= m.n_max; ++n)
    if (m.h[wmm_index(n, 0)] != 0.0 || m.h_dot[wmm_index(n, 0)] != 0.0)
      throw std::runtime_error(name + ": h(" + std::to_string(n) + ", 0) is not 0");
}
}  // namespace

bool wmm_model::covers(double year) const {
  return decimal_year(valid_from) <= year && year <= decimal_year(valid_until);
}

std::string wmm_model::describe() const {
  return name + " (valid " + to_string(valid_from) + " .. " + to_string(valid_until) + ")";
}

wmm_model parse_wmm_model(const std::string& json_text, const std::string& name) {
  const boost::json::value doc = parse_json(json_text, name);
  if (!doc.is_object()) throw std::runtime_error(name + ": expected a JSON object");
  const auto& o = doc.as_object();
  wmm_model m;
  m.name = text(o, name, "name");
  m.epoch = number(o, name, "epoch");
  const double n_max = number(o, name, "n_max");
  if (n_max != std::floor(n_max) || n_max < 1 || n_max > 20)
    fail(name, "n_max", "expected an integer 1..20");
  m.n_max = static_cast<int>(n_max);
  if (number(o, name, "n_max_sec_var") != n_max)
    fail(name, "n_max_sec_var", "expected the same degree as n_max");
  const std::size_t count = wmm_index(m.n_max + 1, 0);
  m.g = coefficients(o, name, "main_field_coeff_g", count);
  m.h = coefficients(o, name, "main_field_coeff_h", count);
  m.g_dot = coefficients(o, name, "secular_var_coeff_g", count);
  m.h_dot = coefficients(o, name, "secular_var_coeff_h", count);
  check_zonal_h_is_zero(m, name);
  m.valid_from = date_part(o, name, "start_date");
  m.valid_until = date_part(o, name, "end_date");
  if (!(decimal_year(m.valid_from) <= m.epoch && m.epoch <= decimal_year(m.valid_until)))
    throw std::runtime_error(name + ": the validity window " + to_string(m.valid_from) + " .. " +
                             to_string(m.valid_until) + " does not contain the epoch");
  return m;
}

wmm_model read_wmm_model(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_wmm_model(ss.str(), path.string());
}

std::vector<wmm_model> load_wmm_models(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.starts_with("wmm-") && file.ends_with(".json")) files.push_back(entry.path());
  }
  if (ec) throw std::runtime_error(directory.string() + ": cannot list: " + ec.message());
  if (files.empty()) throw std::runtime_error(directory.string() + ": no wmm-*.json model files");
  std::vector<wmm_model> models;
  for (const auto& file : files) models.push_back(read_wmm_model(file));
  std::sort(models.begin(), models.end(),
            [](const wmm_model& a, const wmm_model& b) { return a.epoch < b.epoch; });
  return models;
}

const wmm_model& model_covering(std::span<const wmm_model> models, double year) {
  for (auto it = models.rbegin(); it != models.rend(); ++it)
    if (it->covers(year)) return *it;
  char when[32];
  std::snprintf(when, sizeof when, "%.3f", year);
  std::string windows;
  for (const wmm_model& m : models) windows += (windows.empty() ? "" : ", ") + m.describe();
  throw std::invalid_argument(
      std::string("decimal year ") + when +
      " is outside every World Magnetic Model loaded: " + (windows.empty() ? "none" : windows));
}

}  // namespace magfx::ref
