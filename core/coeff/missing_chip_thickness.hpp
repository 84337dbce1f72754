#pragma once
// A coarse or short SPH run can end before its chip has left the primary zone: its forces are
// measured but its chip thickness is not (hc = 0). Such a row still belongs in the force lines;
// only its chip ratio is unknown, and the fit's shear angle needs one per row.
#include <string>
#include <vector>

#include "core/coeff/orthogonal_fit.hpp"

namespace sphcut::coeff {

/// Rows with hc_mm <= 0 take the mean chip ratio h/hc of the rows that measured a chip. Returns
/// a note naming the filled rows by feed ("" when none was missing). Throws FailedPrecondition
/// when no row measured a chip (then no shear angle can be identified).
std::string fill_missing_chip_thickness(std::vector<OrthogonalSample>& samples);

}  // namespace sphcut::coeff
