// JSON of cross-check results and budgets.
#include "magfx/analysis/cross_check_json.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "magfx/ref/json_reader.hpp"

namespace magfx::analysis {
namespace json = boost::json;
namespace {

std::string hexf(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

using reader = ref::json_reader;

/// A double written by hexf ("%a"), exactly.
double hex(const reader& rd, const json::value& v, const std::string& key) {
  const std::string s = rd.string(v, key);
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') rd.fail(key, "'" + s + "' is not a number");
  return d;
}

/// A decimal integer up to 2^120 written as a string (fixed::to_string).
fixed::i128 i128(const reader& rd, const json::value& v, const std::string& key) {
  const std::string s = rd.string(v, key);
  fixed::i128 r = 0;
  std::size_t i = 0;
  const bool neg = !s.empty() && s[0] == '-';
  if (neg) i = 1;
  if (i == s.size()) rd.fail(key, "'" + s + "' is not an integer");
  for (; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9' || r > (fixed::i128{1} << 120))
      rd.fail(key, "'" + s + "' is not an integer");
    r = r * 10 + (s[i] - '0');
  }
  return neg ? -r : r;
}

json::object stats_json(const error_stats& e) {
  json::object o;
  o["count"] = e.count;
  o["max"] = hexf(e.max);
  o["sum_sq"] = fixed::to_string(e.sum_sq);
  json::array h;
  for (std::size_t b = 0; b < e.hist.size(); ++b)
    if (e.hist[b] != 0) h.push_back(json::array{b, e.hist[b]});
  o["hist"] = std::move(h);
  o["summary"] = {{"max", e.max}, {"p99.9", e.quantile(0.999)}, {"rms", e.rms()}};
  return o;
}

error_stats stats_from(const reader& rd, const json::value& v, const std::string& key) {
  const json::object& o = rd.object(v, key);
  error_stats e;
  e.count = rd.unsigned_integer(rd.at(o, "count"), key + ".count");
  e.max = hex(rd, rd.at(o, "max"), key + ".max");
  e.sum_sq = i128(rd, rd.at(o, "sum_sq"), key + ".sum_sq");
  const json::array& h = rd.array(rd.at(o, "hist"), key + ".hist");
  if (e.count != 0) e.hist.assign(error_stats::bin_count, 0);
  for (const json::value& p : h) {
    const json::array& pair = rd.array(p, key + ".hist[]");
    if (pair.size() != 2) rd.fail(key + ".hist[]", "not a [bin, count] pair");
    const std::uint64_t b = rd.unsigned_integer(pair[0], key + ".hist[].bin");
    if (b >= e.hist.size()) rd.fail(key + ".hist[]", "bin " + std::to_string(b) + " out of range");
    e.hist[b] = rd.unsigned_integer(pair[1], key + ".hist[].count");
  }
  return e;
}

json::object stages_json(const stage_errors& s) {
  return {{"calibrated_counts", stats_json(s.calibrated)},
          {"level_counts", stats_json(s.level)},
          {"magnetic_lsb", stats_json(s.magnetic)},
          {"heading_lsb", stats_json(s.heading)}};
}

stage_errors stages_from(const reader& rd, const json::value& v, const std::string& key) {
  const json::object& o = rd.object(v, key);
  stage_errors s;
  s.calibrated = stats_from(rd, rd.at(o, "calibrated_counts"), key + ".calibrated_counts");
  s.level = stats_from(rd, rd.at(o, "level_counts"), key + ".level_counts");
  s.magnetic = stats_from(rd, rd.at(o, "magnetic_lsb"), key + ".magnetic_lsb");
  s.heading = stats_from(rd, rd.at(o, "heading_lsb"), key + ".heading_lsb");
  return s;
}

json::object bounds_json(const stage_bounds& b) {
  return {{"calibrated_counts", b.calibrated_counts},
          {"level_counts", b.level_counts},
          {"magnetic_lsb", b.magnetic_lsb},
          {"heading_lsb", b.heading_lsb}};
}

}  // namespace

json::object to_json(const cross_check_result& r) {
  json::object o;
  o["spec"] = r.spec_name;
  o["source"] = r.source;
  o["heading_bits"] = r.heading_bits;
  o["seed"] = r.seed;
  o["samples"] = r.samples;
  o["chunk_size"] = r.chunk_size;
  o["shard_count"] = r.shard_count;
  json::array sh;
  for (int s : r.shards) sh.push_back(s);
  o["shards"] = std::move(sh);
  o["evaluated"] = r.evaluated;
  o["clipped"] = r.clipped;
  o["datapath"] = stages_json(r.datapath);
  o["implementation"] = stages_json(r.implementation);
  o["fixed_truth"] = stages_json(r.fixed_truth);
  o["ref_truth"] = stages_json(r.ref_truth);
  o["bound_violations"] = r.bound_violations;
  o["worst_bound_ratio"] = hexf(r.worst_bound_ratio);
  json::array status;
  for (const std::uint64_t n : r.status_counts) status.push_back(n);
  o["status_counts"] = std::move(status);
  o["worst_clear_datapath_lsb"] = hexf(r.worst_clear_datapath_lsb);
  o["worst_clear_truth_lsb"] = hexf(r.worst_clear_truth_lsb);
  json::object ov;
  for (const auto& [k, v] : r.overflow)
    ov[k] = {{"samples", v.samples}, {"saturations", v.saturations}, {"wraps", v.wraps}};
  o["overflow"] = std::move(ov);
  json::array a, b;
  for (double d : r.datapath_by_heading) a.push_back(json::string(hexf(d)));
  for (double d : r.truth_by_heading) b.push_back(json::string(hexf(d)));
  o["datapath_by_heading_lsb"] = std::move(a);
  o["truth_by_heading_lsb"] = std::move(b);
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, r.output_hash);
  o["output_hash"] = hash;
  return o;
}

cross_check_result result_from_json(const json::value& v, const std::string& origin) {
  const reader rd(origin);
  const json::object& o = rd.object(v, "(top)");
  cross_check_result r;
  r.spec_name = rd.string(rd.at(o, "spec"), "spec");
  r.source = rd.string(rd.at(o, "source"), "source");
  r.heading_bits = static_cast<int>(rd.unsigned_integer(rd.at(o, "heading_bits"), "heading_bits"));
  r.seed = rd.unsigned_integer(rd.at(o, "seed"), "seed");
  r.samples = rd.unsigned_integer(rd.at(o, "samples"), "samples");
  r.chunk_size = rd.unsigned_integer(rd.at(o, "chunk_size"), "chunk_size");
  r.shard_count = static_cast<int>(rd.unsigned_integer(rd.at(o, "shard_count"), "shard_count"));
  for (const json::value& s : rd.array(rd.at(o, "shards"), "shards"))
    r.shards.push_back(static_cast<int>(rd.unsigned_integer(s, "shards[]")));
  r.evaluated = rd.unsigned_integer(rd.at(o, "evaluated"), "evaluated");
  r.clipped = rd.unsigned_integer(rd.at(o, "clipped"), "clipped");
  r.datapath = stages_from(rd, rd.at(o, "datapath"), "datapath");
  r.implementation = stages_from(rd, rd.at(o, "implementation"), "implementation");
  r.fixed_truth = stages_from(rd, rd.at(o, "fixed_truth"), "fixed_truth");
  r.ref_truth = stages_from(rd, rd.at(o, "ref_truth"), "ref_truth");
  r.bound_violations = rd.unsigned_integer(rd.at(o, "bound_violations"), "bound_violations");
  r.worst_bound_ratio = hex(rd, rd.at(o, "worst_bound_ratio"), "worst_bound_ratio");
  // The status keys came with the status word; results written before it have none.
  if (o.contains("status_counts")) {
    const json::array& a = rd.array(rd.at(o, "status_counts"), "status_counts");
    if (a.size() != r.status_counts.size())
      rd.fail("status_counts", "needs " + std::to_string(r.status_counts.size()) +
                                   " entries, has " + std::to_string(a.size()));
    for (std::size_t i = 0; i < a.size(); ++i)
      r.status_counts[i] = rd.unsigned_integer(a[i], "status_counts[]");
    r.worst_clear_datapath_lsb =
        hex(rd, rd.at(o, "worst_clear_datapath_lsb"), "worst_clear_datapath_lsb");
    r.worst_clear_truth_lsb = hex(rd, rd.at(o, "worst_clear_truth_lsb"), "worst_clear_truth_lsb");
  }
  for (const auto& kv : rd.object(rd.at(o, "overflow"), "overflow")) {
    const std::string key = "overflow." + std::string(kv.key());
    const json::object& s = rd.object(kv.value(), key);
    r.overflow[std::string(kv.key())] = {
        rd.unsigned_integer(rd.at(s, "samples"), key + ".samples"),
        rd.unsigned_integer(rd.at(s, "saturations"), key + ".saturations"),
        rd.unsigned_integer(rd.at(s, "wraps"), key + ".wraps")};
  }
  auto by_heading = [&](const char* key, std::array<double, 360>& out) {
    const json::array& a = rd.array(rd.at(o, key), key);
    if (a.size() != 360) rd.fail(key, "needs 360 entries, has " + std::to_string(a.size()));
    for (std::size_t i = 0; i < 360; ++i) out[i] = hex(rd, a[i], key);
  };
  by_heading("datapath_by_heading_lsb", r.datapath_by_heading);
  by_heading("truth_by_heading_lsb", r.truth_by_heading);
  const std::string hash = rd.string(rd.at(o, "output_hash"), "output_hash");
  char* end = nullptr;
  r.output_hash = std::strtoull(hash.c_str(), &end, 16);
  if (hash.empty() || *end != '\0') rd.fail("output_hash", "'" + hash + "' is not hexadecimal");
  return r;
}

json::object to_json(const error_budget& b) {
  json::object o;
  o["h_min_counts"] = b.conditions.h_min_counts;
  o["max_field_counts"] = b.conditions.max_field_counts;
  o["max_inclination_deg"] = b.conditions.max_inclination_deg;
  o["lsb_deg"] = b.lsb_deg;
  o["datapath"] = bounds_json(b.datapath);
  o["implementation"] = bounds_json(b.implementation);
  o["end_to_end"] = bounds_json(b.end_to_end);
  json::array t;
  for (const budget_term& x : b.terms)
    t.push_back({{"stage", x.stage},
                 {"scope", x.scope},
                 {"name", x.name},
                 {"value", x.value},
                 {"unit", x.unit}});
  o["terms"] = std::move(t);
  return o;
}

}  // namespace magfx::analysis
