#pragma once
// The secondary shear zone: the chip's material along the rake face. Where the tool wall sticks,
// the rake face's friction is the shear stress of the first rows of material, so two profiles show
// what carries it: across the face (by distance from it: how thick the sheared layer is, how
// strained and how hot, how fast it slips) and along it (the contact row by height up the face:
// contact pressure and shear stress distributions, the interface temperature, the contact length).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/sph/cutting/tool_profile.hpp"
#include "core/sph/cutting/workpiece_scene.hpp"
#include "core/sph/particles.hpp"

namespace sphcut::sph {

/// Means per distance bin over the sampled states; bins no particle reached are left out, so every
/// vector has the same length and distance_um holds the centres of the bins that are there.
struct RakeLayerProfile {
  double band_from_um = 0, band_to_um = 0;  ///< stretch of the rake face sampled: height up the face
                                            ///< from the tool's lowest point (1 to 2 feeds)
  double bin_width_um = 0;                  ///< feed / 20
  std::size_t states = 0;                   ///< particle states averaged
  std::vector<double> distance_um;          ///< bin centre: distance from the rake face
  std::vector<double> particles;            ///< particles in the bin, per state
  std::vector<double> eps_p;                ///< mean equivalent plastic strain
  std::vector<double> temperature_k;        ///< mean temperature
  std::vector<double> shear_stress_mpa;     ///< mean t.S.n: > 0 drags the tool up the face, with the chip
  std::vector<double> slip_speed_m_per_s;   ///< mean speed up the face relative to the tool
  /// Along the face: the contact row (material within feed / 10 of the face, or one particle
  /// spacing where that is more: the first row sits half a spacing off the tool) in bins of feed / 4
  /// by height up the face from the tool's lowest point, out to 8 feeds. Its normal and shear
  /// stress are the distributions a tool-chip contact model (Zorev's) describes.
  double along_bin_um = 0;                 ///< feed / 4
  std::vector<double> along_height_um;     ///< bin centre
  std::vector<double> along_particles;     ///< per state
  std::vector<double> along_pressure_mpa;  ///< mean -n.sigma.n (the EOS pressure less n.S.n), > 0 pressing
  std::vector<double> along_shear_stress_mpa;  ///< mean t.S.n, as above
  std::vector<double> along_temperature_k;
  std::vector<double> along_eps_p;
  /// Height up the face of the highest bin where the contact row is there in at least half the
  /// states (the chip's contact length measured from the tool's lowest point; 0: no contact).
  double contact_height_um = 0;
};

/// Collects the layer from states of a run (the tool moves along -x at tool_speed_m_per_s) and
/// averages those from a given time on, as the steady window is known only at the end.
class RakeLayerSampler {
 public:
  static constexpr int kBins = 10;       ///< bins of feed / 20 out to half a feed from the face
  static constexpr int kAlongBins = 32;  ///< bins of feed / 4 up to 8 feeds up the face

  RakeLayerSampler(const ToolProfile& tool, const SceneLayout& layout, double tool_speed_m_per_s);

  /// Adds the workpiece particles whose nearest tool surface is the rake face: within half a feed
  /// of it and 1 to 2 feeds up it (across), within the contact row up to 8 feeds (along).
  /// `tool_origin_m` is the tool-frame origin in the world frame.
  void add(const ParticleSet& ps, const Eigen::Vector2d& tool_origin_m, double time_s);

  /// The profile over the states added at or after `from_time_s`.
  RakeLayerProfile profile(double from_time_s) const;

 private:
  template <int N>
  using Bins = std::array<double, N>;
  struct State {  // sums per bin
    double time_s = 0;
    Bins<kBins> count{}, eps_p{}, temperature_k{}, shear_pa{}, slip_m_per_s{};
    Bins<kAlongBins> a_count{}, a_pressure_pa{}, a_shear_pa{}, a_temperature_k{}, a_eps_p{};
    State& operator+=(const State& o);
  };
  const ToolProfile& tool_;
  double feed_m_, bin_m_, along_bin_m_, contact_row_m_, speed_m_per_s_;
  std::vector<State> states_;
};

}  // namespace sphcut::sph
