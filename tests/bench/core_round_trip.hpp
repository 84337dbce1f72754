#pragma once
// How long a cache line takes to go from one CPU to another and back: two threads pinned to CPUs
// 0 and 1 pass a counter back and forth. On a shared virtual machine this moves with where the
// host puts the two vCPUs (~90 ns on one die, 300-430 ns across dies, measured on the 2-vCPU
// EPYC box), and the 2-thread speed-up of the step moves with it: every per-thread block a step
// touches must cross that way wherever the other thread last wrote or read it. A benchmark that
// prints a speed-up prints this beside it.
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace sphcut::bench {

inline void pin_to_cpu(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof(set), &set);  // unpinned where not allowed: still a round trip
}

/// Mean round trip in ns over `trips` exchanges between CPUs 0 and 1, on two helper threads (the
/// caller's affinity is left alone: the benchmark's OpenMP threads are not pinned); negative: fewer
/// than 2 CPUs.
inline double cross_cpu_round_trip_ns(long trips = 20000) {
  if (std::thread::hardware_concurrency() < 2) return -1;
  alignas(64) std::atomic<long> turn{0};
  double ns = -1;
  std::thread echo([&] {
    pin_to_cpu(1);
    for (long i = 0; i < trips; ++i) {
      while (turn.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      turn.store(2 * i + 2, std::memory_order_release);
    }
  });
  std::thread ask([&] {
    pin_to_cpu(0);
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < trips; ++i) {
      turn.store(2 * i + 1, std::memory_order_release);
      while (turn.load(std::memory_order_acquire) != 2 * i + 2) {
      }
    }
    ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / double(trips);
  });
  ask.join();
  echo.join();
  return ns;
}

}  // namespace sphcut::bench
