#pragma once
// Contiguous per-thread particle blocks for one pair pass, moved at every call toward equal thread
// times. The cost per particle varies along the sorted order (tool particles skip the
// renormalisation, the chip and the free surface have fewer neighbours), so equal blocks left one
// of 2 threads waiting ~30 % of the renormalisation pass; dynamic chunks balanced it but moved data
// between the cores' caches (slower). Only for loops whose results do not depend on the split
// (each particle writes only its own outputs): the split follows the clock, the numbers do not.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/sph/thread_blocks.hpp"

namespace sphcut::sph {

class BalancedBlocks {
 public:
  /// Calls fn(a0, a1) once per thread over a split of [0, n) into `threads` contiguous blocks.
  template <class Fn>
  void run(std::size_t n, int threads, Fn&& fn) {
    if (threads <= 1 || n < 2 * std::size_t(threads)) {
      fn(std::size_t(0), n);
      return;
    }
    if (int(share_.size()) != threads) share_.assign(threads, 1.0 / threads);
    begin_.resize(threads + 1);
    seconds_.assign(threads, 0.0);
    double acc = 0;
    begin_[0] = 0;
    for (int t = 0; t < threads; ++t) {
      acc += share_[t];
      begin_[t + 1] = t + 1 == threads ? n : std::min(n, std::size_t(acc * double(n) + 0.5));
    }
    bool full_team = true;
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num(), team = omp_get_num_threads();
      if (team != threads) {  // fewer threads than asked (nested or limited): plain equal blocks
        if (t == 0) full_team = false;
        const auto [a0, a1] = thread_block(n, t, team);
        fn(a0, a1);
      } else {
        const double t0 = omp_get_wtime();
        fn(begin_[t], begin_[t + 1]);
        seconds_[t] = omp_get_wtime() - t0;
      }
    }
    if (full_team) rebalance();
  }

  /// Fraction of the particles per thread for the next call (empty before the first split).
  const std::vector<double>& shares() const { return share_; }

 private:
  // New shares proportional to each thread's particles per second, half-way from the old ones
  // (timer noise), each kept above a quarter of an equal share.
  void rebalance() {
    const int threads = int(share_.size());
    std::vector<double>& rate = rate_;
    rate.resize(threads);
    double sum = 0;
    for (int t = 0; t < threads; ++t) {
      const double count = double(begin_[t + 1] - begin_[t]);
      if (!(seconds_[t] > 0) || count <= 0) return;  // timer too coarse: keep the split
      rate[t] = count / seconds_[t];
      sum += rate[t];
    }
    const double floor = 0.25 / threads;
    double total = 0;
    for (int t = 0; t < threads; ++t) {
      share_[t] = std::max(floor, 0.5 * share_[t] + 0.5 * rate[t] / sum);
      total += share_[t];
    }
    for (double& s : share_) s /= total;
  }

  std::vector<double> share_, seconds_, rate_;
  std::vector<std::size_t> begin_;
};

}  // namespace sphcut::sph
