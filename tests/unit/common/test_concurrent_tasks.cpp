// run_tasks_concurrently: every task once, really concurrent, first error rethrown after the
// running tasks finish.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "core/common/concurrent_tasks.hpp"

namespace sphcut {
namespace {

TEST(ConcurrentTasks, EveryTaskRunsOnceForAnyWorkerCount) {
  for (std::size_t workers : {1u, 2u, 3u, 8u}) {
    std::vector<std::atomic<int>> hits(17);
    run_tasks_concurrently(hits.size(), workers, [&](std::size_t i) { ++hits[i]; });
    for (std::size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].load(), 1) << "task " << i << ", " << workers;
  }
  run_tasks_concurrently(0, 2, [](std::size_t) { FAIL() << "no task to run"; });
}

TEST(ConcurrentTasks, TwoWorkersRunTwoTasksAtOnce) {
  // Each task waits for the other to start: only concurrent execution lets both finish in time.
  std::mutex mu;
  std::condition_variable cv;
  int started = 0;
  bool both_seen = true;
  run_tasks_concurrently(2, 2, [&](std::size_t) {
    std::unique_lock<std::mutex> lock(mu);
    ++started;
    cv.notify_all();
    if (!cv.wait_for(lock, std::chrono::seconds(20), [&] { return started == 2; })) both_seen = false;
  });
  EXPECT_TRUE(both_seen);
}

TEST(ConcurrentTasks, FirstErrorIsRethrownAndLaterTasksAreSkipped) {
  std::atomic<int> ran{0};
  try {
    run_tasks_concurrently(100, 1, [&](std::size_t i) {
      ++ran;
      if (i == 3) throw std::runtime_error("task 3 failed");
    });
    FAIL() << "expected the task's error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 3 failed");
  }
  EXPECT_EQ(ran.load(), 4);  // one worker: tasks 0..3, nothing after the failure
}

}  // namespace
}  // namespace sphcut
