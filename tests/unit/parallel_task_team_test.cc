// Unit tests of src/parallel/task_team.h: every index runs once per loop over many loops
// (the hand-off between a spinning and a sleeping team), on more than one thread when the
// team has members, and a throwing task leaves the others run and its exception, the
// lowest index's, rethrown with its type.
#include "parallel/task_team.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace whirl {
namespace {

TEST(TaskTeam, EveryIndexRunsOncePerLoop) {
  for (int threads : {1, 2, 4}) {
    TaskTeam team(threads);
    EXPECT_EQ(team.size(), threads);
    for (int loop = 0; loop < 2000; ++loop) {
      const int count = loop % 5;
      std::vector<std::atomic<int>> runs(count);
      team.run(count, [&](int i) { ++runs[i]; });
      for (const auto& r : runs) ASSERT_EQ(r.load(), 1) << threads << " threads, loop " << loop;
      // Now and then long enough for the members to fall asleep.
      if (loop % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
}

TEST(TaskTeam, MembersTakeTasks) {
  TaskTeam team(2);
  std::mutex mutex;
  std::set<std::thread::id> ids;
  // Tasks of ~20 us, as the run-up's film solves: some loop hands one to the member.
  for (int loop = 0; loop < 2000 && ids.size() < 2; ++loop)
    team.run(2, [&](int) {
      const auto end = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
      while (std::chrono::steady_clock::now() < end) {
      }
      std::lock_guard lock(mutex);
      ids.insert(std::this_thread::get_id());
    });
  EXPECT_EQ(ids.size(), 2u);
}

TEST(TaskTeam, RethrowsTheLowestThrowingIndexAfterAllRan) {
  TaskTeam team(2);
  std::vector<std::atomic<int>> runs(6);
  try {
    team.run(6, [&](int i) {
      ++runs[i];
      if (i == 4) throw std::runtime_error("four");
      if (i == 2) throw std::invalid_argument("two");
    });
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "two");
  }
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
  // The team is usable afterwards.
  std::atomic<int> sum{0};
  team.run(3, [&](int i) { sum += i; });
  EXPECT_EQ(sum.load(), 3);
}

}  // namespace
}  // namespace whirl
