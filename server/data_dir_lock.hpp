#pragma once
// One job-running service per data directory. A second one (another sphcutd, or a CLI without
// --server) would re-queue the first one's running jobs as "interrupted" and run them twice, so
// the directory is locked (flock on <dir>/lock, released by the kernel when the process dies,
// so a kill -9 leaves no stale lock).
#include <string>

namespace sphcut::server {

class DataDirLock {
 public:
  /// Creates `data_dir` if needed and locks it. Throws FailedPrecondition naming data_dir and
  /// the holder's pid when another process holds it.
  explicit DataDirLock(const std::string& data_dir);
  ~DataDirLock();
  DataDirLock(const DataDirLock&) = delete;
  DataDirLock& operator=(const DataDirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace sphcut::server
