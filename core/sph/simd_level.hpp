#pragma once
// Which vector instruction set the SPH pair loops run with. The packaged build targets plain
// x86-64 (SSE2); the pair loops are also compiled for AVX2+FMA and AVX-512 and picked at run time
// from the CPU (DESIGN.md §4: "a portable build, dispatch or an option"). The choice changes only
// the order of floating-point sums inside a particle's neighbour loop (round-off).
#include <string>

namespace sphcut::sph {

/// Candidate rows of the pair loops are padded to this many particles (NeighbourGrid::padded_rows):
/// one AVX-512 vector of doubles, and a multiple of the SSE2 (2) and AVX2 (4) widths, so the
/// vectorised loops never fall into their scalar remainder.
inline constexpr int kPairRowMultiple = 8;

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
