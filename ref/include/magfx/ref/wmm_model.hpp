// World Magnetic Model coefficient sets: loading NOAA's coefficients from JSON (data/wmm/) and
// choosing the model whose validity window covers a date.
//
//   std::vector<wmm_model> models = load_wmm_models(shipped_path("data/wmm"));   // WMM-2020, -2025
//   const wmm_model& m = model_covering(models, decimal_year("2026-03-01"));  // WMM-2025
//
// The JSON holds the Gauss coefficients g, h (nT) and their secular variation (nT/year) as four
// arrays in the order n = 0..N, m = 0..n (entry 0 is the unused n = 0 term), with "epoch",
// "name", "n_max", "start_date" and "end_date" (ISO 8601; the time of day is ignored).
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "magfx/ref/wmm_date.hpp"

namespace magfx::ref {

/// One WMM release: degree n_max spherical harmonic coefficients at the epoch and their rates.
struct wmm_model {
  std::string name;    ///< e.g. "WMM-2025"
  double epoch = 0.0;  ///< decimal year t0 of g, h
  int n_max = 0;
  calendar_date valid_from, valid_until;  ///< the release's validity window, inclusive
  /// Indexed by wmm_index(n, m); g_dot, h_dot in nT per year.
  std::vector<double> g, h, g_dot, h_dot;

  /// True when decimal_year(valid_from) <= year <= decimal_year(valid_until).
  bool covers(double year) const;
  /// "WMM-2025 (valid 2024-11-13 .. 2029-11-13)", for messages.
  std::string describe() const;
};

/// Position of (n, m) in the coefficient arrays: n (n + 1) / 2 + m.
constexpr std::size_t wmm_index(int n, int m) {
  const auto un = static_cast<std::size_t>(n);
  return un * (un + 1) / 2 + static_cast<std::size_t>(m);
}

/// Parses and validates a model (all keys present, four arrays of (n_max + 1)(n_max + 2) / 2
/// finite numbers, h = 0 for m = 0, a window that contains the epoch). Throws std::runtime_error
/// "<name>: key '<key>': <problem>" or "<name>: <problem>".
wmm_model parse_wmm_model(const std::string& text, const std::string& name);
/// Reads one file; throws std::runtime_error naming the path if it cannot be read.
wmm_model read_wmm_model(const std::filesystem::path& path);
/// Every wmm-*.json in a directory, oldest epoch first; throws if there is none.
std::vector<wmm_model> load_wmm_models(const std::filesystem::path& directory);

/// The newest model whose window covers the decimal year. Throws std::invalid_argument naming the
/// year and every model's window when none does.
const wmm_model& model_covering(std::span<const wmm_model> models, double year);

}  // namespace magfx::ref
