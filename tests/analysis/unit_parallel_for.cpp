// parallel_for: every item once, the first exception rethrown after all workers stop, thread
// counts outside 1..max_parallel_threads refused by name.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "magfx/analysis/parallel_for.hpp"

namespace {

using magfx::analysis::max_parallel_threads;
using magfx::analysis::parallel_for;

TEST(ParallelFor, visits_every_item_once_on_any_thread_count) {
  for (int threads : {1, 2, 5}) {
    std::vector<std::atomic<int>> seen(1000);
    std::atomic<int> bad_worker{0};
    parallel_for(seen.size(), threads, [&](std::size_t i, int worker) {
      ++seen[i];
      if (worker < 0 || worker >= threads) ++bad_worker;
    });
    for (const auto& s : seen) ASSERT_EQ(s.load(), 1) << threads << " threads";
    EXPECT_EQ(bad_worker.load(), 0);
  }
}

TEST(ParallelFor, no_items_is_fine) {
  int calls = 0;
  parallel_for(0, 3, [&](std::size_t, int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, rethrows_the_first_exception_and_stops_handing_out_items) {
  // One worker: items are taken in order, so exactly 0..10 run.
  std::atomic<int> calls{0};
  try {
    parallel_for(100000, 1, [&](std::size_t i, int) {
      ++calls;
      if (i == 10) throw std::runtime_error("item 10");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "item 10");
  }
  EXPECT_EQ(calls.load(), 11);
}

TEST(ParallelFor, other_workers_stop_once_an_item_has_thrown) {
  // Two workers. The items after 10 wait until item 10 is about to throw and then take 1 ms each,
  // so the other worker can only run a few of them while the exception unwinds; without the stop
  // it would run all 99989 (100 s). No item can wait forever: 10 is claimed before any later one.
  std::atomic<int> calls{0};
  std::atomic<bool> item_10_throws{false};
  try {
    parallel_for(100000, 2, [&](std::size_t i, int) {
      ++calls;
      if (i == 10) {
        item_10_throws = true;
        throw std::runtime_error("item 10");
      }
      if (i > 10) {
        while (!item_10_throws) std::this_thread::yield();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "item 10");
  }
  EXPECT_LT(calls.load(), 1000);
}

TEST(ParallelFor, refuses_thread_counts_outside_the_range) {
  for (int threads : {0, -1, max_parallel_threads + 1}) {
    try {
      parallel_for(10, threads, [](std::size_t, int) {});
      FAIL() << threads;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "threads = " + std::to_string(threads) + ": must be 1..1024");
    }
  }
}

}  // namespace
