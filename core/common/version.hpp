#pragma once
// Solver version: part of every cache key, bump when results of the same inputs change.
namespace sphcut {
inline constexpr const char* kVersion = "0.1.0";
inline constexpr const char* kSolverVersion = "sph-0.3";
}  // namespace sphcut
