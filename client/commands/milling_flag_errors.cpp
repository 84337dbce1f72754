#include "client/commands/milling_flag_errors.hpp"

#include "client/flag_name.hpp"

namespace sphcut::cli {

std::string field_to_flag(const std::string& field) {
  if (field.rfind("--", 0) == 0) return field;
  std::string flag = field, key;
  if (const auto dot = field.find('.'); dot != std::string::npos) {
    flag = field.substr(0, dot);
    key = field.substr(dot + 1);
  }
  return dashed_flag(flag) + (key.empty() ? "" : " " + key);
}

}  // namespace sphcut::cli
