#pragma once
// Runs one job's spec to its result: an orthogonal run, or a characterisation (sweep + fit +
// coefficient set stored in the cache). Called on a worker thread by the JobQueue.
#include <string>

#include "server/orthogonal_runner.hpp"
#include "server/store.hpp"

namespace sphcut::server {

class JobExecutor {
 public:
  /// `results_dir`: HDF5 result files go to <results_dir>/job-<id>/.
  JobExecutor(Store& store, const OrthogonalRunner& runner, std::string results_dir);
  /// Fills job's result; throws on failure (Cancelled when ctx.cancel was set).
  void operator()(v1::Job& job, const RunContext& ctx) const;

 private:
  void run_characterization(v1::Job& job, const RunContext& ctx) const;
  std::string result_path(const v1::Job& job, double feed_um, int realisation = 0) const;

  Store& store_;
  const OrthogonalRunner& runner_;
  std::string results_dir_;
};

/// Builds a coefficient set from runs (feed-major, spec's realisations per feed): fit_ensemble + name "coefficients/<hash>" + provenance.
v1::CoefficientSet make_coefficient_set(const v1::CharacterizeSpec& spec,
                                        const std::vector<v1::OrthogonalResult>& runs,
                                        const std::string& job_name, const std::string& runner,
                                        const std::string& hash);

}  // namespace sphcut::server
