#pragma once
// "Skip what a scene doesn't need": the saving and the effect on the answer of each economy
// option the orthogonal scene offers (velocity scaling, mass scaling, auto-sized cut length,
// conduction off), measured as variants of one base spec, plus the Péclet number that says
// whether conduction matters.
#include <string>
#include <vector>

#include "core/sph/cutting/orthogonal_spec.hpp"
#include "core/study/convergence_study.hpp"

namespace sphcut::study {

/// One variant of the base spec, run and compared with the base.
struct SkipVariant {
  std::string name;            ///< e.g. "velocity_scale=10"
  sph::OrthogonalSpec spec;
  bool ok = false;
  std::string error;
  double wall_s = 0;
  long steps = 0, particles = 0;
  double fc_n_per_mm = 0, ft_n_per_mm = 0, chip_thickness_um = 0;
  double speedup = 0;          ///< base updated particle-steps / this one's: the machine-independent saving
  double wall_speedup = 0;     ///< base wall / this wall (noisy on a shared machine; 0 if unknown)
  double fc_change = 0, ft_change = 0, hc_change = 0;  ///< relative to the base
  double frozen_fraction = 0;  ///< particle-steps held by the active zone (not counted as work)
  bool stopped_early = false;  ///< steady-stop ended the run
  double cut_length_run_mm = 0;  ///< tool travel when the run ended
  bool conduction_on = false;  ///< conduction computed (auto resolved)
};

/// The variants measured by default, in this order: base (the given spec with steady-stop and the
/// active zone off: the full reference), velocity_scale x10, mass_scale 100, cut length 2x the
/// auto size (what auto-sizing saves), conduction flipped against what "auto" resolves to for the
/// base, steady-stop at 0.05 and 0.02, active zone of 2, 3 and 5 feeds, all economy defaults of
/// OrthogonalSpec together, and (not a skip) the base at cfl x0.97: the noise floor, how far any
/// small perturbation moves the answer of this (chaotic, coarse) run.
std::vector<SkipVariant> default_skip_variants(const sph::OrthogonalSpec& base);

/// Runs every variant (the first is the base) and fills the comparison fields.
std::vector<SkipVariant> run_skip_study(std::vector<SkipVariant> variants, const OrthogonalRunner& runner = {});

/// Thermal Péclet number v h / alpha of the cut (alpha = k / (rho cp)): conduction over the
/// time the material crosses the shear zone matters when it is below ~10.
double cutting_peclet_number(const sph::OrthogonalSpec& spec);

std::string skip_study_text(const std::vector<SkipVariant>& variants);

}  // namespace sphcut::study
