#pragma once
// Scene economy and robustness: an SPH cutting run can eject a few free-surface particles at
// the tool tip. One runaway particle would stretch the neighbour grid over the whole flight
// path (the solver treats that as a blow-up). The guard retires such particles: they become
// kFixed and are parked in an isolated "graveyard" row under the workpiece (spaced beyond the
// kernel support, so they interact with nothing). The run reports how many were retired.
#include <cstddef>

#include "core/sph/cutting/workpiece_scene.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {

class StrayParticleGuard {
 public:
  /// A workpiece particle is a stray when outside the box around workpiece and chip reach
  /// (x in [-20 h, L + 20 h], y in [-H - 2 h, cut + 20 h]; this bounds the neighbour grid) or
  /// faster than max(`speed_factor` x the tool speed, `wave_speed_floor_m_per_s`) (it would leave
  /// the box within a few steps). The factor is high on purpose: particles inside a coarse chip
  /// jitter at up to ~8x the tool speed and must not be removed, that would take mass out of the
  /// chip. The floor is for slow cuts: a stress wave of the flow stress sets material moving at
  /// sigma / (rho c0) whatever the tool speed (tens of m/s in metals; elastic_wave_particle_speed).
  StrayParticleGuard(const SceneLayout& layout, double tool_speed_m_per_s, double speed_factor = 30.0,
                     double support_m = 0, double wave_speed_floor_m_per_s = 0);

  /// Retires the strays of `ps` (between solver steps); returns how many it retired now.
  std::size_t retire(ParticleSet& ps);
  std::size_t retired() const { return retired_; }

 private:
  SceneLayout layout_;
  double v2_max_, x_lo_, x_hi_, y_lo_, y_hi_, pitch_m_;
  std::size_t retired_ = 0;
};

/// Particle speed a stress wave of `stress_pa` carries where it reflects at a free surface,
/// 2 sigma / (rho c0): the fastest a particle of intact material moves from stress alone.
double elastic_wave_particle_speed_m_per_s(double stress_pa, double density_kg_m3, double sound_speed_m_per_s);

}  // namespace sphcut::sph
