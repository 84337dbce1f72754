#include "core/study/run_pool.hpp"

#include <time.h>

#include <algorithm>
#include <mutex>
#include <thread>

#include "core/common/concurrent_tasks.hpp"
#include "core/common/error.hpp"

namespace sphcut::study {
namespace {
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace

std::vector<PoolRun> run_concurrently(const std::vector<sph::OrthogonalSpec>& specs, int threads,
                                      const OrthogonalRunner& runner,
                                      const std::function<void(const PoolRunDone&)>& on_done) {
  require_in_range("threads", threads, 0, 256);
  const OrthogonalRunner run = runner ? runner : [](const sph::OrthogonalSpec& s) { return sph::run_orthogonal(s); };
  const std::size_t n = specs.size();
  const int hw = std::max(1, int(std::thread::hardware_concurrency()));
  const std::size_t workers = std::min<std::size_t>(n, std::size_t(threads > 0 ? threads : hw));
  std::vector<PoolRun> out(n);
  std::mutex mu;  // guards done and on_done
  std::size_t done = 0;
  run_tasks_concurrently(n, workers, [&](std::size_t i) {
    auto s = specs[i];
    s.threads = 1;
    const double c0 = thread_cpu_s();
    out[i].result = run(s);
    out[i].cpu_s = thread_cpu_s() - c0;
    std::lock_guard<std::mutex> lock(mu);
    ++done;
    if (on_done) on_done({i, done, n, out[i].cpu_s, &out[i].result});
  });
  return out;
}

}  // namespace sphcut::study
