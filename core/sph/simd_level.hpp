#pragma once
// Which vector instruction set the SPH pair loops run with. The packaged build targets plain
// x86-64 (SSE2); the pair loops are also compiled for AVX2+FMA and AVX-512 and picked at run time
// from the CPU (DESIGN.md §4: "a portable build, dispatch or an option"). The choice changes only
// the order of floating-point sums inside a particle's neighbour loop (round-off).
#include <cstring>
#include <string>

namespace sphcut::sph {

/// Candidate rows of the pair loops are padded to this many particles (NeighbourGrid::padded_rows):
/// one AVX-512 vector of doubles, and a multiple of the SSE2 (2) and AVX2 (4) widths, so the
/// vectorised loops never fall into their scalar remainder.
inline constexpr int kPairRowMultiple = 8;

/// The same for the float pair sums (SolverOptions::pair_precision = kFloat): one AVX-512 vector
/// of floats, so a trimmed row of ~13 candidates is one vector instead of two.
inline constexpr int kPairRowMultipleFloat = 16;

/// kPairRowMultiple or kPairRowMultipleFloat for the pair arithmetic type Real.
template <class Real>
inline constexpr int pair_row_multiple = sizeof(Real) == 4 ? kPairRowMultipleFloat : kPairRowMultiple;

/// Sum of the per-lane partial sums of one particle in the pair loops. Double: in lane order (as
/// ever). Float (16 lanes): a pairwise tree of vector halves, 8 instructions with AVX-512 (a
/// scalar loop over 16 lanes x 11 sums cost ~25 % of the float pass; GCC does not vectorise an
/// ordered float sum), as accurate as the lanes themselves.
template <class T, int L>
[[gnu::always_inline]] inline double lane_sum(const T (&v)[L]) {
  if constexpr (sizeof(T) == 4 && L == 16) {
    using F16 = float __attribute__((vector_size(64)));
    using F8 = float __attribute__((vector_size(32)));
    using F4 = float __attribute__((vector_size(16)));
    F16 x;
    std::memcpy(&x, v, sizeof x);
    const F8 a = __builtin_shufflevector(x, x, 0, 1, 2, 3, 4, 5, 6, 7) +
                 __builtin_shufflevector(x, x, 8, 9, 10, 11, 12, 13, 14, 15);
    const F4 b = __builtin_shufflevector(a, a, 0, 1, 2, 3) + __builtin_shufflevector(a, a, 4, 5, 6, 7);
    return double((b[0] + b[2]) + (b[1] + b[3]));
  } else {
    double s = 0;
    for (int l = 0; l < L; ++l) s += v[l];
    return s;
  }
}

/// lane_sum of up to 16 float vectors of 16 lanes at once: out[k] = lane_sum(*v[k]) bit for bit (the
/// same pairwise tree: lanes l and l+8, then l and l+4, l and l+2, l and l+1), but the vectors are
/// merged two by two at every level, 14 merges of 3 instructions for 14 sums instead of 8 each.
/// v: n_vectors pointers to 16 floats (n_vectors <= 16).
[[gnu::always_inline]] inline void lane_sums16(const float* const* v, int n_vectors, double* out) {
  using F16 = float __attribute__((vector_size(64)));
  F16 x[16];
  for (int k = 0; k < 16; ++k) {
    if (k < n_vectors)
      std::memcpy(&x[k], v[k], sizeof(F16));
    else
      x[k] = F16{};
  }
  F16 l1[8], l2[4], l3[2];
  for (int i = 0; i < 8; ++i)  // lanes 0-7: vector 2i's l + l+8; 8-15: vector 2i+1's
    l1[i] = __builtin_shufflevector(x[2 * i], x[2 * i + 1], 0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23) +
            __builtin_shufflevector(x[2 * i], x[2 * i + 1], 8, 9, 10, 11, 12, 13, 14, 15, 24, 25, 26, 27, 28, 29, 30, 31);
  for (int i = 0; i < 4; ++i)  // four lanes per vector: l + l+4
    l2[i] = __builtin_shufflevector(l1[2 * i], l1[2 * i + 1], 0, 1, 2, 3, 8, 9, 10, 11, 16, 17, 18, 19, 24, 25, 26, 27) +
            __builtin_shufflevector(l1[2 * i], l1[2 * i + 1], 4, 5, 6, 7, 12, 13, 14, 15, 20, 21, 22, 23, 28, 29, 30, 31);
  for (int i = 0; i < 2; ++i)  // two lanes per vector: l + l+2
    l3[i] = __builtin_shufflevector(l2[2 * i], l2[2 * i + 1], 0, 1, 4, 5, 8, 9, 12, 13, 16, 17, 20, 21, 24, 25, 28, 29) +
            __builtin_shufflevector(l2[2 * i], l2[2 * i + 1], 2, 3, 6, 7, 10, 11, 14, 15, 18, 19, 22, 23, 26, 27, 30, 31);
  const F16 sums = __builtin_shufflevector(l3[0], l3[1], 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30) +
                   __builtin_shufflevector(l3[0], l3[1], 1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
  for (int k = 0; k < n_vectors; ++k) out[k] = double(sums[k]);
}

/// Instruction-set level of the SPH pair loops, ordered: a level implies those below it.
enum class SimdLevel { kGeneric = 0, kAvx2 = 1, kAvx512 = 2 };

/// The level in use: by default the best the CPU supports, capped by the environment variable
/// SPHCUT_SIMD ("generic", "avx2", "avx512") when set. Cheap (cached).
SimdLevel simd_level();

/// Selects `wanted` for the rest of the process, lowered to what the CPU (and SPHCUT_SIMD) allow;
/// returns the level now in use. For tests and benchmarks that compare the paths.
SimdLevel use_simd_level(SimdLevel wanted);

/// "generic", "avx2" or "avx512".
std::string simd_level_name(SimdLevel level);

}  // namespace sphcut::sph
