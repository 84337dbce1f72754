#pragma once
// Runs the built `sphcut` binary (SPHCUT_BINARY_DIR/bin/sphcut) and captures stdout, stderr and
// the exit status, for CLI contract tests.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace sphcut::cli_test {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// A file in the temp dir named for this process (ctest runs tests side by side, one process each),
// removed when the test's scope ends so that test runs leave nothing behind.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name)
      : path_(std::string(::testing::TempDir()) + "sphcut_cli_" + std::to_string(::getpid()) + "_" + name) {
    std::remove(path_.c_str());
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline CliResult run_sphcut(const std::string& args) {
  static int counter = 0;
  // The pid keeps tests that ctest runs side by side (one process each) off each other's file.
  const std::string err_path = std::string(::testing::TempDir()) + "sphcut_cli_err_" + std::to_string(::getpid()) +
                               "_" + std::to_string(counter++) + ".txt";
  const std::string command = std::string(SPHCUT_BINARY_DIR) + "/bin/sphcut " + args + " 2>" + err_path;
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  std::stringstream s;
  s << err.rdbuf();
  r.err = s.str();
  std::remove(err_path.c_str());
  return r;
}

}  // namespace sphcut::cli_test
