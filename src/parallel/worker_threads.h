// The one thread pool of whirl: a fixed number of workers started for one job and joined at
// its end, the calling thread being worker 0. Campbell sweeps (speeds, crossing refinements)
// and screens (designs) both run on it.
#pragma once

#include <functional>

namespace whirl {

// Runs work(w) for w in [0, workers) at once, work(0) on the calling thread and the others on
// new threads; returns when all have returned. work must not throw.
void run_workers(int workers, const std::function<void(int)>& work);

// Runs task(i) for i in [0, count) on up to `threads` workers, each taking the next index
// as it becomes free; task must not throw.
void parallel_for(int count, int threads, const std::function<void(int)>& task);

// Runs chunk(begin, end) on up to `threads` workers over contiguous, nearly equal chunks of
// [0, count), one chunk per worker; chunk must not throw.
void parallel_chunks(int count, int threads, const std::function<void(int, int)>& chunk);

}  // namespace whirl
