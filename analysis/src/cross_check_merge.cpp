// Merging cross-check results: per stage, per worker and per shard (exact in any order).
#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "cross_check_detail.hpp"

namespace magfx::analysis {

void stage_errors::merge(const stage_errors& o) {
  calibrated.merge(o.calibrated);
  level.merge(o.level);
  magnetic.merge(o.magnetic);
  heading.merge(o.heading);
}

void detail::merge_into(cross_check_result& into, const cross_check_result& p) {
  into.evaluated += p.evaluated;
  into.clipped += p.clipped;
  into.datapath.merge(p.datapath);
  into.implementation.merge(p.implementation);
  into.fixed_truth.merge(p.fixed_truth);
  into.ref_truth.merge(p.ref_truth);
  into.bound_violations += p.bound_violations;
  into.worst_bound_ratio = std::max(into.worst_bound_ratio, p.worst_bound_ratio);
  for (std::size_t b = 0; b < into.status_counts.size(); ++b)
    into.status_counts[b] += p.status_counts[b];
  into.worst_clear_datapath_lsb =
      std::max(into.worst_clear_datapath_lsb, p.worst_clear_datapath_lsb);
  into.worst_clear_truth_lsb = std::max(into.worst_clear_truth_lsb, p.worst_clear_truth_lsb);
  for (const auto& [k, v] : p.overflow) {
    site_counts& c = into.overflow[k];
    c.samples += v.samples;
    c.saturations += v.saturations;
    c.wraps += v.wraps;
  }
  for (std::size_t i = 0; i < 360; ++i) {
    into.datapath_by_heading[i] = std::max(into.datapath_by_heading[i], p.datapath_by_heading[i]);
    into.truth_by_heading[i] = std::max(into.truth_by_heading[i], p.truth_by_heading[i]);
  }
  into.output_hash += p.output_hash;
}

void merge(cross_check_result& into, const cross_check_result& part) {
  auto same = [](const char* what, const auto& a, const auto& b) {
    if (!(a == b)) {
      std::ostringstream os;
      os << "merge: " << what << " differs (" << a << " vs " << b << ")";
      throw std::invalid_argument(os.str());
    }
  };
  same("spec", into.spec_name, part.spec_name);
  same("source", into.source, part.source);
  same("seed", into.seed, part.seed);
  same("samples", into.samples, part.samples);
  same("chunk_size", into.chunk_size, part.chunk_size);
  same("shard count", into.shard_count, part.shard_count);
  for (int s : part.shards)
    if (std::find(into.shards.begin(), into.shards.end(), s) != into.shards.end())
      throw std::invalid_argument("merge: shard " + std::to_string(s) + "/" +
                                  std::to_string(part.shard_count) + " is given twice");
  into.shards.insert(into.shards.end(), part.shards.begin(), part.shards.end());
  std::sort(into.shards.begin(), into.shards.end());
  detail::merge_into(into, part);
}

}  // namespace magfx::analysis
