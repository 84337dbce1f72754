#pragma once
// A number for a JSON report: JSON has no NaN or infinity, so a value that is not there (an
// undefined standard error, a line that no cut gives) is written as null.
#include <cmath>
#include <nlohmann/json.hpp>

namespace sphcut::io {

inline nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace sphcut::io
