// A persistent team of threads with a spin-then-sleep hand-off; see task_team.h.
#include "parallel/task_team.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace whirl {
namespace {

// How long a member polls for the next loop before it sleeps: longer than the caller's
// serial work between two loops of a run-up, short enough that an idle team costs nothing
// and an oversubscribed machine is not kept busy. The caller polls longer, for a film solve.
constexpr std::chrono::microseconds kMemberSpin{50}, kCallerSpin{200};

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Polls ready() for up to `time`; true when it held.
template <class Ready>
bool spin_until(std::chrono::microseconds time, Ready ready) {
  const auto end = std::chrono::steady_clock::now() + time;
  for (;;) {
    for (int k = 0; k < 32; ++k) {
      if (ready()) return true;
      relax();
    }
    if (std::chrono::steady_clock::now() > end) return ready();
  }
}

}  // namespace

// Every flag that a sleeper and its waker both read is seq_cst, so that either the sleeper
// sees the new value before it sleeps or the waker sees the sleeper and notifies it under
// the mutex. A loop's tasks are handed out by one ticket, (count << 32) | next index: a
// member late for a finished loop draws an index beyond its count and runs nothing, and
// the loop's call and task cannot change while a member holds one of its indices.
struct TaskTeam::Shared {
  std::atomic<std::uint64_t> generation{0};  // loops started: wakes the members
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> ticket{0};
  std::atomic<int> remaining{0};  // tasks of the current loop not yet finished
  std::atomic<int> sleeping{0};   // members asleep on wake
  std::atomic<bool> caller_sleeping{false};
  std::mutex mutex;
  std::condition_variable wake, done;
  void (*call)(void*, int) = nullptr;
  void* task = nullptr;
  std::vector<std::exception_ptr> errors;  // per task index
  std::vector<std::thread> members;

  // Takes indices until none is left.
  void work() {
    for (;;) {
      const std::uint64_t t = ticket.fetch_add(1);
      const int i = static_cast<int>(t & 0xffffffffu), count = static_cast<int>(t >> 32);
      if (i >= count) return;
      try {
        call(task, i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      if (remaining.fetch_sub(1) == 1 && caller_sleeping.load()) {
        std::lock_guard lock(mutex);
        done.notify_one();
      }
    }
  }

  void member_loop() {
    std::uint64_t seen = 0;
    for (;;) {
      if (!spin_until(kMemberSpin, [&] { return generation.load() != seen; })) {
        std::unique_lock lock(mutex);
        sleeping.fetch_add(1);
        wake.wait(lock, [&] { return generation.load() != seen; });
        sleeping.fetch_sub(1);
      }
      seen = generation.load();
      if (stop.load()) return;
      work();
    }
  }
};

TaskTeam::TaskTeam(int threads) : size_(std::max(threads, 1)), shared_(std::make_unique<Shared>()) {
  try {
    for (int m = 1; m < size_; ++m) shared_->members.emplace_back([s = shared_.get()] { s->member_loop(); });
  } catch (...) {
    stop_members();  // the destructor does not run: join the members already started
    throw;
  }
}

TaskTeam::~TaskTeam() { stop_members(); }

void TaskTeam::stop_members() {
  Shared& s = *shared_;
  s.stop.store(true);
  {
    std::lock_guard lock(s.mutex);
    s.generation.fetch_add(1);
    s.wake.notify_all();
  }
  for (std::thread& t : s.members) t.join();
}

void TaskTeam::run_erased(int count, void (*call)(void*, int), void* task) {
  if (count <= 0) return;
  Shared& s = *shared_;
  s.call = call;
  s.task = task;
  s.errors.assign(count, nullptr);
  s.remaining.store(count);
  s.ticket.store(static_cast<std::uint64_t>(count) << 32);
  if (!s.members.empty() && count > 1) {
    s.generation.fetch_add(1);
    if (s.sleeping.load() > 0) {
      std::lock_guard lock(s.mutex);
      s.wake.notify_all();
    }
  }
  s.work();
  // Also for one task: a member still in an earlier loop's work() may have drawn it.
  if (!spin_until(kCallerSpin, [&] { return s.remaining.load() == 0; })) {
    std::unique_lock lock(s.mutex);
    s.caller_sleeping.store(true);
    s.done.wait(lock, [&] { return s.remaining.load() == 0; });
    s.caller_sleeping.store(false);
  }
  for (const std::exception_ptr& e : s.errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace whirl
