// The simulated cross-check: this shard's chunks of the envelope on parallel workers, merged.
#include "magfx/analysis/cross_check.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "cross_check_detail.hpp"
#include "magfx/analysis/parallel_for.hpp"

namespace magfx::analysis {
namespace {

void check_options(const cross_check_options& opt) {
  if (opt.shard_count < 1 || opt.shard_index < 0 || opt.shard_index >= opt.shard_count)
    throw std::invalid_argument("shard " + std::to_string(opt.shard_index) + "/" +
                                std::to_string(opt.shard_count) + " is not i/n with 0 <= i < n");
  if (opt.chunk_size == 0) throw std::invalid_argument("chunk_size = 0");
}

/// The chunks of this shard: c with c % shard_count == shard_index.
std::vector<std::uint64_t> shard_chunks(const cross_check_options& opt) {
  const std::uint64_t chunks = (opt.samples + opt.chunk_size - 1) / opt.chunk_size;
  std::vector<std::uint64_t> mine;
  for (std::uint64_t c = static_cast<std::uint64_t>(opt.shard_index); c < chunks;
       c += static_cast<std::uint64_t>(opt.shard_count))
    mine.push_back(c);
  return mine;
}

}  // namespace

cross_check_result run_cross_check(const fixed::pipeline_spec& spec, const envelope& env,
                                   const cross_check_options& opt) {
  spec.validate();
  check_options(opt);
  const budget_model bm(spec, conditions_for(env));
  const std::vector<std::uint64_t> mine = shard_chunks(opt);
  auto chunk_samples = [&opt](std::uint64_t c) {
    return std::min(opt.chunk_size, opt.samples - c * opt.chunk_size);
  };
  std::uint64_t my_samples = 0;
  for (std::uint64_t c : mine) my_samples += chunk_samples(c);

  std::vector<cross_check_result> part(static_cast<std::size_t>(checked_thread_count(opt.threads)),
                                       detail::empty_result(spec));
  std::atomic<std::uint64_t> done{0};
  parallel_for(mine.size(), opt.threads, [&](std::size_t j, int worker) {
    const std::uint64_t n = chunk_samples(mine[j]);
    detail::simulate_chunk(spec, env, bm, opt.seed, mine[j], n,
                           part[static_cast<std::size_t>(worker)]);
    done += n;
    if (worker == 0 && opt.progress) opt.progress(done.load(), my_samples);
  });

  cross_check_result r = detail::empty_result(spec);
  r.source = "simulation";
  r.seed = opt.seed;
  r.samples = opt.samples;
  r.chunk_size = opt.chunk_size;
  r.shard_count = opt.shard_count;
  r.shards = {opt.shard_index};
  for (const cross_check_result& p : part) detail::merge_into(r, p);
  return r;
}

}  // namespace magfx::analysis
