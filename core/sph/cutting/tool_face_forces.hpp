#pragma once
// The tool force split by where on the tool it acts (rake face, cutting edge, wear land,
// clearance face), binned like the total force so that the steady window of Fc applies to each
// part. Why: what rubs the clearance face is what a machining engineer reads as flank wear load,
// and it is where the particle contact's resolution error sits (core/sph/cutting/README.md,
// session 14): every run reports it.
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "core/sph/cutting/penalty_contact.hpp"
#include "core/sph/cutting/steady_state.hpp"
#include "core/sph/cutting/tool_profile.hpp"
#include "core/sph/solver.hpp"

namespace sphcut::sph {

/// Steady means of one face's share of the tool force (N per mm of width).
struct ToolFaceForce {
  std::string face;  ///< tool_face_name
  double fc_n_per_mm = 0, ft_n_per_mm = 0;
};

/// The named face's entry of a split (zero forces when the split lacks it).
ToolFaceForce face_force(const std::vector<ToolFaceForce>& faces, ToolFace face);

class ToolFaceForces {
 public:
  /// Labels the solver's kTool particles by the face nearest each (tool frame: their position
  /// less `tool_origin_m`, the tool's position now) and makes them the solver's tool-force
  /// groups. `contact` (may be null): the penalty contact or backstop, whose force is split by the
  /// face nearest each contact. The land is reported whenever the tool has one.
  ToolFaceForces(Solver& solver, const ToolProfile& tool, const Eigen::Vector2d& tool_origin_m,
                 const PenaltyContact* contact);

  /// After each step of length dt: adds each face's impulse of the step.
  void add_step(const Solver& solver, double dt_s);
  /// Adds impulses (N s/m) applied between steps (penetration_stop.hpp), by face.
  void add_impulse(const std::array<Eigen::Vector2d, kToolFaces>& impulse_by_face);
  /// Closes a force bin of length bin_s: appends each face's mean force (N/mm) to its series.
  void close_bin(double bin_s);

  /// The faces this tool has (the land only when worn), in ToolFace order, and their series.
  std::vector<ToolFace> faces() const;
  const std::vector<double>& fc_series(ToolFace f) const { return fc_[index(f)]; }
  const std::vector<double>& ft_series(ToolFace f) const { return ft_[index(f)]; }
  /// HDF5 column names of the series: "fc_<face>_n_per_mm", "ft_<face>_n_per_mm".
  static std::string fc_column(ToolFace f);
  static std::string ft_column(ToolFace f);
  /// Restart: the bins written before (a series shorter than the force history is not used).
  void restore(ToolFace f, std::vector<double> fc_n_per_mm, std::vector<double> ft_n_per_mm);

  /// Means over the steady window of the total force (whose series has `bins` entries); empty
  /// when the face series do not cover every bin (a restart from a file written without them).
  std::vector<ToolFaceForce> window_means(const SteadyWindow& window, std::size_t bins) const;

 private:
  static std::size_t index(ToolFace f) { return static_cast<std::size_t>(f); }
  const PenaltyContact* contact_;
  bool has_land_ = false;
  std::array<Eigen::Vector2d, kToolFaces> impulse_;  // zeroed by the constructor
  std::array<std::vector<double>, kToolFaces> fc_, ft_;
};

}  // namespace sphcut::sph
