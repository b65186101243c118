// TaskTeam: a persistent team of threads for fine-grained parallel loops whose tasks take
// tens of microseconds (the film solves of independent bearings inside one run-up residual),
// where starting threads per job (worker_threads.h) would cost more than the tasks. The
// members spin briefly between loops, then sleep; a loop's hand-off costs about a
// microsecond while they spin. It pays only with a free core per member: a member
// preempted while it holds a task keeps the caller waiting (docs/numerics.md, "Run-up:
// bearings evaluated concurrently").
#pragma once

#include <exception>
#include <memory>
#include <type_traits>
#include <utility>

namespace whirl {

class TaskTeam {
 public:
  // threads: the calling thread plus threads - 1 members started here (at least 1: no
  // members, every loop runs on the caller).
  explicit TaskTeam(int threads);
  ~TaskTeam();
  TaskTeam(const TaskTeam&) = delete;
  TaskTeam& operator=(const TaskTeam&) = delete;

  int size() const { return size_; }
  // Runs task(i) for every i in [0, count), each index once, on any member (the caller
  // included); returns when all have run. Every task runs even when some throw; then the
  // exception of the lowest throwing index is rethrown unchanged, as a sequential loop that
  // ran them all would. task must not depend on which thread runs it.
  template <class Task>
  void run(int count, Task&& task) {
    using Plain = std::remove_reference_t<Task>;
    run_erased(count, [](void* t, int i) { (*static_cast<Plain*>(t))(i); }, static_cast<void*>(&task));
  }

 private:
  struct Shared;
  void run_erased(int count, void (*call)(void*, int), void* task);
  void stop_members();  // wakes the members to return and joins them

  int size_;
  std::unique_ptr<Shared> shared_;
};

}  // namespace whirl
