#pragma once
// A core or API field as the flag a person types: "threads_per_job" -> "--threads-per-job".
#include <string>
#include <string_view>

namespace sphcut::cli {

inline std::string dashed_flag(std::string_view field) {
  std::string flag = "--";
  for (const char c : field) flag += c == '_' ? '-' : c;
  return flag;
}

}  // namespace sphcut::cli
