#pragma once
#include "core/milling/cut_geometry.hpp"
#include "core/milling/height_field.hpp"

namespace sphcut::milling {

// The stock before the run-in: top plane (and wall) minus the envelope that the ball swept while
// travelling the straight path up to path distance u0 (a capsule: cylinder of radius R0 about the
// centre line, closed by the sphere at u0). Exact, so the run-in only needs one flute pitch.
void initialise_swept_stock(HeightField& map, const CutGeometry& geometry, double u0_mm);

}  // namespace sphcut::milling
