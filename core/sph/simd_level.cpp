#include "core/sph/simd_level.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>

namespace sphcut::sph {

namespace {
SimdLevel detect() {
  SimdLevel best = SimdLevel::kGeneric;
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) best = SimdLevel::kAvx2;
  if (best == SimdLevel::kAvx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl"))
    best = SimdLevel::kAvx512;
#endif
  if (const char* env = std::getenv("SPHCUT_SIMD")) {
    SimdLevel cap = best;
    if (std::strcmp(env, "generic") == 0) cap = SimdLevel::kGeneric;
    else if (std::strcmp(env, "avx2") == 0) cap = SimdLevel::kAvx2;
    else if (std::strcmp(env, "avx512") == 0) cap = SimdLevel::kAvx512;
    best = std::min(best, cap);
  }
  return best;
}

SimdLevel supported() {
  static const SimdLevel level = detect();
  return level;
}

std::atomic<int>& level_store() {
  static std::atomic<int> level{static_cast<int>(supported())};
  return level;
}
}  // namespace

SimdLevel simd_level() { return static_cast<SimdLevel>(level_store().load(std::memory_order_relaxed)); }

SimdLevel use_simd_level(SimdLevel wanted) {
  const SimdLevel now = std::min(wanted, supported());
  level_store().store(static_cast<int>(now));
  return now;
}

std::string simd_level_name(SimdLevel level) {
  switch (level) {
    case SimdLevel::kAvx2: return "avx2";
    case SimdLevel::kAvx512: return "avx512";
    default: return "generic";
  }
}

}  // namespace sphcut::sph
