#include "core/io/output_path.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/common/error.hpp"

namespace sphcut::io {

void require_writable_output(const std::string& field, const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InvalidArgument(field, "cannot write '" + path + "': it is a directory");
  // Through a symlink (dangling or not) the file written is its target: probe and clean up that,
  // never the link itself.
  const std::filesystem::path target = std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec))
                                           ? std::filesystem::weakly_canonical(path, ec)
                                           : std::filesystem::path(path);
  const bool existed = std::filesystem::exists(target, ec);
  errno = 0;
  std::FILE* f = std::fopen(target.c_str(), "ab");  // append: probes without truncating an existing file
  if (!f) throw InvalidArgument(field, "cannot write '" + path + "': " + std::strerror(errno));
  std::fclose(f);
  if (!existed) std::filesystem::remove(target, ec);
}

}  // namespace sphcut::io
