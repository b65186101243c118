// Unit tests of src/parallel/worker_threads.h: every worker runs once (worker 0 on the
// calling thread), parallel_for visits each index once, parallel_chunks covers [0, count)
// with contiguous chunks, one per worker, for more workers than work too.
#include "parallel/worker_threads.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace whirl {
namespace {

TEST(WorkerThreads, EveryWorkerRunsOnceAndWorkerZeroOnTheCallingThread) {
  std::vector<std::atomic<int>> runs(5);
  std::thread::id zero;
  run_workers(5, [&](int w) {
    ++runs[w];
    if (w == 0) zero = std::this_thread::get_id();
  });
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
  EXPECT_EQ(zero, std::this_thread::get_id());
}

TEST(WorkerThreads, ParallelForVisitsEachIndexOnce) {
  for (int threads : {1, 3, 64}) {
    std::vector<std::atomic<int>> visits(37);
    parallel_for(37, threads, [&](int i) { ++visits[i]; });
    for (const auto& v : visits) EXPECT_EQ(v.load(), 1) << threads << " threads";
  }
}

TEST(WorkerThreads, ParallelChunksAreContiguousAndCoverTheRange) {
  for (int threads : {1, 4, 10}) {
    std::mutex mutex;
    std::vector<std::pair<int, int>> chunks;
    parallel_chunks(7, threads, [&](int begin, int end) {
      const std::lock_guard lock(mutex);
      chunks.emplace_back(begin, end);
    });
    std::sort(chunks.begin(), chunks.end());
    EXPECT_EQ(static_cast<int>(chunks.size()), std::min(threads, 7));
    int next = 0;
    for (const auto& [begin, end] : chunks) {
      EXPECT_EQ(begin, next);
      EXPECT_GT(end, begin);
      next = end;
    }
    EXPECT_EQ(next, 7);
  }
}

}  // namespace
}  // namespace whirl
