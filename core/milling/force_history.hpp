#pragma once
// Raw output of a force model: one value per rotation step over one revolution.
#include <vector>

namespace sphcut::milling {

struct ForceHistory {
  std::vector<double> fx_n, fy_n, fz_n;  ///< forces on the tool
  std::vector<double> torque_n_mm;       ///< about the tool axis, resisting the rotation
  void resize(int n) {
    fx_n.assign(n, 0.0);
    fy_n.assign(n, 0.0);
    fz_n.assign(n, 0.0);
    torque_n_mm.assign(n, 0.0);
  }
};

}  // namespace sphcut::milling
