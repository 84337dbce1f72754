#pragma once
// Z-map engagement model (seed §4.2): the stock is a height field, the flutes are chains of
// elementary edges. Per rotation step each elementary edge erases material from the Z-map; the
// erased volume V gives its chip area V / (omega R dt) = V / (R dphi) (seed eq. 3) and so its
// forces, summed after projection (seed eq. 4). Any stock surface is allowed by the method; this
// implementation sets up a flat or inclined top and the wall of a partial radial immersion, starts
// from the envelope the tool has already swept along its straight path, runs in until every
// engaged angle has been cut by the previous flute, then records one revolution.
// Details that matter for accuracy and speed:
//  - a cell's column is cut when the flute, at the height of the column's middle, passes it (the
//    helix lag sets the step); its volume is shared among the elements by height;
//  - a cell spans w / r radians, so its volume is spread over that angle (anti-aliasing the grid
//    against the rotation steps; without it the forces jitter by several percent);
//  - edge forces act on an element when the cell under its edge point holds material above the
//    tool surface (a contact probe), not only when it erased volume;
//  - only the ring of cells each element owns, within its sweep window, is visited (each row
//    clipped to the window's two edge half-planes), and sweeps where the first-order chip c (f.n)
//    is clearly negative (the back of the tool) are skipped, as are sweeps wholly behind the tool
//    axis by more than a feed per tooth (plus the down-hill reach R0 |f_z| / f_x): the ball only
//    rises there over what earlier passes cut. Near the tip the chip bound never applies and this
//    one removes most of the back half (Table 6: 9000 of 25000 element sweeps cut nothing);
//  - an element's sweep depends on the tool position only through a shift along x, so its rows
//    and their cell intervals (in cell units) are planned once per phase of the rotation and
//    reused by every flute and revolution that sweeps that phase (about twice per prediction);
//  - a flute cuts a cell once per pass: the sliver the tool's advance leaves above a cell just cut
//    goes to the next flute (a per-cell last-cut stamp; forces move by < 0.2 % RMS of the peak);
//  - the run-in steps only shape the stock: no volume or contact bookkeeping there.
// Measured and not kept: replaying each cell on its own, evaluated only near the steps where a
// flute passes it (cells are independent), costs more than this sweep (Table 6: 88M against 66M
// instructions per prediction; ~1.7 phase evaluations with atan2 and a prediction per cut against
// ~3 cheap visits per cut here), also when used for the run-in alone. Having no windows, it also
// showed what the windows' slack misses: 0.18 % RMS of the peak on Table 6 (0.15 mm/tooth), nothing
// measurable at 0.02 mm/tooth (5e-14 N).
// Measured and not kept (Table 6, callgrind; the forces of the kept changes are bit-identical to
// the previous code on the unit-test cases, Table 6 and 29 more configurations): a branch-free
// cell loop (cheap tests collecting candidates, selects instead of branches) ran 20 % slower on
// this CPU, whose predictor does better than callgrind's model; booking cuts inside the cell loop
// (53.3M against 52.1M); merging adjacent elements' row pieces would remove only 30 % of them,
// column-major pieces 18 %; settling the run-in per cell on first use would touch 70000 cells at
// >= 250 instructions each, what the run-in sweep costs; a coarser run-in step with the exact tool
// position needs ~2 atan2 per cut and its own plans (estimated -1M of 45M).
// Against the analytic model the difference is O(c / 2R(z)): the Z-map measures the true
// trochoidal chip, the analytic model uses h = c sin(phi) sin(kappa).
#include "core/milling/cut_geometry.hpp"
#include "core/milling/force_history.hpp"

namespace sphcut::milling {

/// Forces at rotation angles k * step (k = 0 .. steps_per_rev - 1). Ball-end cutters only, axial
/// reach (ap + |tan slope| R0) <= R0: a single height field cannot hold the overhangs that the
/// helix makes on a vertical side, so flat and bull-nose cutters are rejected (InvalidArgument
/// "cutter"). Only cells under the engaged edge elements are visited.
ForceHistory zmap_forces(const CutGeometry& geometry, const Cutter& cutter, double cell_mm);

/// Z-map cells one prediction may hold (a height and a last-cut tag each, ~12 bytes: ~240 MB).
inline constexpr double kMaxZmapCells = 2e7;

/// Default Z-map cell size (mm) and edge element length (mm) for a cutter.
double default_zmap_cell_mm(const Cutter& cutter);
double default_zmap_element_mm(const Cutter& cutter);

}  // namespace sphcut::milling
