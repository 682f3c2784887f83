// activity_counter and the probe dispatch.
#include "magfx/rtl_model/activity.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <numeric>

#include "magfx/rtl_model/vcd_writer.hpp"

namespace magfx::rtl_model {

void record(probe& p, std::uint64_t cycle, const std::uint64_t* values, std::size_t count) {
  if (p.activity != nullptr) p.activity->observe(values, count);
  if (p.vcd != nullptr) p.vcd->observe(cycle, values, count);
}

activity_counter::activity_counter(std::span<const register_info> regs)
    : regs_(regs.begin(), regs.end()), last_(regs.size(), 0), toggles_(regs.size(), 0) {}

void activity_counter::observe(const std::uint64_t* values, std::size_t count) noexcept {
  const std::size_t n = std::min(count, last_.size());
  for (std::size_t r = 0; r < n; ++r) {
    toggles_[r] += static_cast<std::uint64_t>(std::popcount(values[r] ^ last_[r]));
    last_[r] = values[r];
  }
  ++edges_;
}

std::uint64_t activity_counter::total_toggles() const noexcept {
  return std::accumulate(toggles_.begin(), toggles_.end(), std::uint64_t{0});
}

std::vector<register_toggles> activity_counter::top(std::size_t n) const {
  std::vector<register_toggles> all(toggles_.size());
  for (std::size_t r = 0; r < all.size(); ++r) all[r] = {r, toggles_[r]};
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.toggles > b.toggles; });
  all.resize(std::min(n, all.size()));
  return all;
}

std::string activity_counter::summary(std::uint64_t samples, std::size_t n) const {
  const std::uint64_t total = total_toggles();
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "toggles: %llu over %llu edges, %.1f per sample, %.2f per edge (%zu registers)\n",
                static_cast<unsigned long long>(total), static_cast<unsigned long long>(edges_),
                samples ? static_cast<double>(total) / static_cast<double>(samples) : 0.0,
                edges_ ? static_cast<double>(total) / static_cast<double>(edges_) : 0.0,
                regs_.size());
  std::string out = buf;
  for (const auto& t : top(n)) {
    const auto& r = regs_[t.index];
    std::snprintf(buf, sizeof buf, "  %-34s %-14s %3d bits %12llu toggles %8.2f per sample\n",
                  r.scope.c_str(), r.name.c_str(), r.width,
                  static_cast<unsigned long long>(t.toggles),
                  samples ? static_cast<double>(t.toggles) / static_cast<double>(samples) : 0.0);
    out += buf;
  }
  return out;
}

void activity_counter::clear() noexcept {
  std::fill(toggles_.begin(), toggles_.end(), 0);
  edges_ = 0;
}

}  // namespace magfx::rtl_model
