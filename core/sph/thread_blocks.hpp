#pragma once
// The contiguous particle range of each thread in the step's pair passes: the split of an OpenMP
// schedule(static) loop over the particles (libgomp: near-equal blocks, the first n % T threads
// one longer), which every per-particle loop of the step uses. Each thread then reads what it
// wrote in the loops before from its own cache. (Dynamic chunks balanced the pair passes better
// but moved data between the cores' caches: 2 threads 8-12 % slower on the cutting benchmark.)
#include <cstddef>
#include <utility>

namespace sphcut::sph {

/// [begin, end) of thread t of `threads` over n particles.
inline std::pair<std::size_t, std::size_t> thread_block(std::size_t n, int t, int threads) {
  const std::size_t q = n / std::size_t(threads), rem = n % std::size_t(threads), ut = std::size_t(t);
  const std::size_t begin = ut * q + (ut < rem ? ut : rem);
  return {begin, begin + q + (ut < rem ? 1 : 0)};
}

}  // namespace sphcut::sph
