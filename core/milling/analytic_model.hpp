#pragma once
// Analytic ball-end (and flat / bull-nose) milling force model of Lee & Altintas (1996): the chip
// thickness of each edge element is h = c (f_hat . n), engaged where h > 0, below the stock top
// and on the stock side of the wall; the integral along the flute is a sum over edge elements.
#include "core/milling/cut_geometry.hpp"
#include "core/milling/force_history.hpp"

namespace sphcut::milling {

/// Forces at rotation angles k * step (k = 0 .. steps_per_rev - 1) of flute 1 at the tip.
ForceHistory analytic_forces(const CutGeometry& geometry);

/// Default element length along the flute for the analytic model (mm): converged to < 0.1 %.
double default_analytic_element_mm(const Cutter& cutter);

}  // namespace sphcut::milling
