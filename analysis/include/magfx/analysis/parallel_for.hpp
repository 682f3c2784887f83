// parallel_for: the one thread pool of the analysis code (the cross-check's chunks, the CORDIC
// accuracy sweep's rows). Items are handed out one at a time from a shared counter, so the split
// between workers depends on timing: callers keep one accumulator per worker whose merge does not
// depend on which worker did what.
//
//   std::vector<stats> part(threads);
//   parallel_for(items, threads, [&](std::size_t i, int worker) { part[worker].add(item(i)); });
#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace magfx::analysis {

/// More workers than this is taken for a mistake (a negative count read as unsigned, say).
inline constexpr int max_parallel_threads = 1024;

/// `threads` as a worker count; std::invalid_argument unless 1..max_parallel_threads. For callers
/// that size per-worker state before calling parallel_for (which checks the same).
inline int checked_thread_count(long long threads) {
  if (threads < 1 || threads > max_parallel_threads)
    throw std::invalid_argument("threads = " + std::to_string(threads) + ": must be 1.." +
                                std::to_string(max_parallel_threads));
  return static_cast<int>(threads);
}

/// Calls body(i, worker) once for every i in [0, count), on `threads` workers numbered
/// 0..threads-1 (worker 0 is the calling thread). The first exception a body throws stops the
/// handing out of items and is rethrown once every worker has finished. Throws
/// std::invalid_argument for threads outside 1..max_parallel_threads, and std::runtime_error if a
/// thread cannot be started (after joining those that were).
template <class Body>
void parallel_for(std::size_t count, int threads, Body&& body) {
  checked_thread_count(threads);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto stop_with = [&](std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(failure_mutex);
    if (!failure) failure = std::move(e);
    next = count;  // the other workers take no further items
  };
  auto worker = [&](int id) {
    try {
      for (std::size_t i = next++; i < count; i = next++) body(i, id);
    } catch (...) {
      stop_with(std::current_exception());
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  std::string start_error;
  for (int t = 1; t < threads && start_error.empty(); ++t) {
    try {
      pool.emplace_back(worker, t);
    } catch (const std::system_error& e) {
      start_error = "parallel_for: cannot start thread " + std::to_string(t) + " of " +
                    std::to_string(threads) + ": " + e.what();
      next = count;
    }
  }
  if (start_error.empty()) worker(0);
  for (std::thread& th : pool) th.join();
  if (!start_error.empty()) throw std::runtime_error(start_error);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace magfx::analysis
