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
  const bool existed = std::filesystem::exists(path, ec);
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "ab");  // append: probes without truncating an existing file
  if (!f) throw InvalidArgument(field, "cannot write '" + path + "': " + std::strerror(errno));
  std::fclose(f);
  if (!existed) std::filesystem::remove(path, ec);
}

}  // namespace sphcut::io
