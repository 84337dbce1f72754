#pragma once
// Verdict on one particle state of a cutting run: finished (healthy), non-finite, or blown up.
// "Blown up" means any of: a particle left the domain box by more than a margin, a particle is
// faster than a bound, a workpiece density ratio rho/rho0 is outside [min, max], or a workpiece
// particle sits inside the tool deeper than a fraction of dx.
#include <functional>
#include <string>
#include <vector>

#include "core/sph/particles.hpp"

namespace sphcut::study {

enum class Verdict { kFinished, kNonFinite, kBlownUp };
std::string to_string(Verdict v);

/// Limits of a healthy state. All must be set by the caller (see stability_limits()).
struct StabilityLimits {
  double box_x_min_m = 0, box_x_max_m = 0, box_y_min_m = 0, box_y_max_m = 0;  ///< domain box
  double box_margin_m = 0;          ///< allowed excursion beyond the box, >= 0
  double max_speed_m_per_s = 0;     ///< speed bound, > 0
  double rho0_kg_per_m3 = 0;        ///< reference density of the workpiece, > 0
  double min_density_ratio = 0.5, max_density_ratio = 2.0;  ///< 0 < min < 1 < max
  double dx_m = 0;                  ///< particle spacing, > 0
  double max_penetration_fraction = 0.5;  ///< allowed depth inside the tool, in dx, >= 0
};

/// The usual limits: box margin = `box_margin_m`, speed bound 10 v_tool + 0.1 c0 (shock
/// particle speeds stay well below c0/10 in metals at these speeds), density ratio [0.5, 2],
/// penetration 0.5 dx.
StabilityLimits stability_limits(double box_x_min_m, double box_x_max_m, double box_y_min_m, double box_y_max_m,
                                 double box_margin_m, double tool_speed_m_per_s, double c0_m_per_s,
                                 double rho0_kg_per_m3, double dx_m);

/// What the classifier saw (the worst values over the particles).
struct StabilityReport {
  Verdict verdict = Verdict::kFinished;
  std::vector<std::string> reasons;  ///< one line per violated limit; empty when finished
  std::size_t non_finite_particles = 0, outside_box = 0, too_fast = 0, density_out = 0, penetrating = 0;
  double max_speed_m_per_s = 0, min_density_ratio = 0, max_density_ratio = 0;
  double max_penetration_dx = 0;     ///< deepest workpiece particle inside the tool, in dx (0: none)
  double max_box_excursion_m = 0;    ///< farthest distance outside the box (0: all inside)
};

/// Signed distance (m, negative inside the tool) of a world point; empty = no tool check.
using ToolDistanceFn = std::function<double(double x_m, double y_m)>;

/// Classifies the state. Non-finite wins over blown-up. Tool particles (kTool) are checked for
/// finiteness only; density and penetration limits apply to kWorkpiece particles; box and speed
/// to all non-tool particles. Throws InvalidArgument naming a bad limit field.
StabilityReport classify_state(const sph::ParticleSet& particles, const StabilityLimits& limits,
                               const ToolDistanceFn& tool_distance_m = {});

}  // namespace sphcut::study
