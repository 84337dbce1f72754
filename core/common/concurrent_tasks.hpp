#pragma once
// Independent tasks on a few worker threads: the calling thread is one of them, tasks are taken
// in index order, and the first task error is rethrown once the running tasks have finished
// (tasks not yet started are then skipped). Used for independent SPH runs, which scale ~2x on
// 2 cores where one run's OpenMP threads give ~1.5x.
#include <cstddef>
#include <functional>

namespace sphcut {

/// Calls task(i) for i in [0, count) on min(workers, count) threads (workers >= 1).
void run_tasks_concurrently(std::size_t count, std::size_t workers, const std::function<void(std::size_t)>& task);

}  // namespace sphcut
