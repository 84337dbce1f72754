#pragma once
// A parallel loop over particles in fixed chunks with per-chunk partial sums, added in chunk order
// afterwards: the same bits for any thread count, which an OpenMP reduction (per-thread partials)
// does not give. Static schedule: each thread keeps (nearly) the particle block of the step's other
// loops (thread_blocks.hpp); dynamic chunks balanced better but cost more in cache misses.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "core/sph/balanced_blocks.hpp"

namespace sphcut::sph {

/// Particles per chunk: small, so that a thread's chunks stay close to its thread_block.
inline constexpr std::size_t kSumChunk = 128;

/// Calls body(a0, a1, sums) for the chunks [a0, a1) of [0, n), sums = K zeroed doubles the body adds
/// to; returns the K totals (chunk sums added in chunk order). scratch: reused storage. balance (may
/// be null): contiguous chunk ranges per thread balanced by time (balanced_blocks.hpp), for loops
/// whose cost varies along the particles; null: static schedule.
template <int K, class Body>
std::array<double, K> chunked_sums(std::size_t n, int threads, std::vector<double>& scratch, Body&& body,
                                   BalancedBlocks* balance = nullptr) {
  const std::size_t chunks = (n + kSumChunk - 1) / kSumChunk;
  scratch.assign(chunks * K, 0.0);
  double* part = scratch.data();
  auto chunk = [&](std::size_t c) { body(c * kSumChunk, std::min(n, (c + 1) * kSumChunk), part + c * K); };
  if (balance) {
    balance->run(chunks, threads, [&](std::size_t c0, std::size_t c1) {
      for (std::size_t c = c0; c < c1; ++c) chunk(c);
    });
  } else {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t c = 0; c < chunks; ++c) chunk(c);
  }
  std::array<double, K> total{};
  for (std::size_t c = 0; c < chunks; ++c)
    for (int k = 0; k < K; ++k) total[k] += part[c * K + k];
  return total;
}

}  // namespace sphcut::sph
