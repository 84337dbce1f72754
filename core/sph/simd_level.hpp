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
