#pragma once
// Scratch paths for the io tests: one directory per test binary run under the build tree.
#include <filesystem>
#include <string>

namespace sphcut::io::test {

/// <build>/test_output/io/<name>; the directory is created on first use and kept for inspection.
inline std::string output_path(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SPHCUT_BINARY_DIR) / "test_output" / "io";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace sphcut::io::test
