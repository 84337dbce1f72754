#pragma once
// Independent orthogonal runs executed concurrently: each run on its own thread with one OpenMP
// thread, because independent runs scale ~2x on 2 cores where one run's OpenMP threads give ~1.6x.
#include <functional>
#include <vector>

#include "core/study/convergence_study.hpp"

namespace sphcut::study {

/// One finished run, as the pool reports it.
struct PoolRunDone {
  std::size_t index = 0;       ///< position in the input
  std::size_t done = 0, total = 0;
  double cpu_s = 0;            ///< CPU time of the run's thread
  const sph::OrthogonalResult* result = nullptr;
};

struct PoolRun {
  sph::OrthogonalResult result;
  double cpu_s = 0;  ///< CPU seconds of the thread that ran it (= the run's, with one OpenMP thread)
};

/// Runs every spec (each with threads = 1) on min(threads, specs) worker threads (threads 0 = the
/// hardware concurrency; [0, 256], InvalidArgument "threads"). Results are in input order, so the
/// answer does not depend on the thread count or the finishing order. `on_done` (may be empty)
/// is called once per finished run, serialised. The first run error is rethrown once running
/// runs have finished; runs not yet started are then skipped.
std::vector<PoolRun> run_concurrently(const std::vector<sph::OrthogonalSpec>& specs, int threads,
                                      const OrthogonalRunner& runner = {},
                                      const std::function<void(const PoolRunDone&)>& on_done = {});

}  // namespace sphcut::study
