#pragma once
// Maps the core's field names in InvalidArgument ("axial_depth_mm", "orthogonal.kte") to the CLI
// flags a user typed ("--axial-depth-mm", "--orthogonal kte"), so messages name the flag.
#include <string>
#include <utility>

#include "core/common/error.hpp"

namespace sphcut::cli {

/// "axial_depth_mm" -> "--axial-depth-mm"; "orthogonal.kte" -> "--orthogonal kte"; "--x" unchanged.
std::string field_to_flag(const std::string& field);

/// Runs f(); an InvalidArgument from it is rethrown with its field turned into the flag name.
template <class F>
auto with_flag_names(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(field_to_flag(e.field()), e.message());
  }
}

}  // namespace sphcut::cli
