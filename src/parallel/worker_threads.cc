// Worker threads started per job (no idle pool kept between jobs: a job is seconds long).
#include "parallel/worker_threads.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace whirl {

void run_workers(int workers, const std::function<void(int)>& work) {
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(std::max(workers - 1, 0)));
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  if (workers > 0) work(0);
  for (std::thread& t : pool) t.join();
}

void parallel_for(int count, int threads, const std::function<void(int)>& task) {
  const int workers = std::clamp(threads, 1, std::max(count, 1));
  std::atomic<int> next{0};
  run_workers(workers, [&](int) {
    for (int i = next++; i < count; i = next++) task(i);
  });
}

void parallel_chunks(int count, int threads, const std::function<void(int, int)>& chunk) {
  const int workers = std::clamp(threads, 1, std::max(count, 1));
  const auto bound = [&](int w) { return static_cast<int>(static_cast<long>(count) * w / workers); };
  run_workers(workers, [&](int w) { chunk(bound(w), bound(w + 1)); });
}

}  // namespace whirl
