#pragma once
// Pluggable execution of one orthogonal cutting run, so the queue and services can be tested
// without minutes of SPH: "sph" calls core run_orthogonal, "synthetic" is a fast test double.
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "sphcut/v1/cutting.pb.h"

namespace sphcut::server {

/// What a run may use from its job: progress sink, cancel flag, output file, thread budget.
struct RunContext {
  std::function<void(double fraction, const std::string& note)> on_progress;  // never empty
  const std::atomic<bool>* cancel = nullptr;  // runs poll it and throw sphcut::Cancelled
  std::string out_h5_path;                    // HDF5 result file; empty = do not write
  int threads = 1;                            // OpenMP threads for this run (solver.threads may ask fewer)
};

class OrthogonalRunner {
 public:
  virtual ~OrthogonalRunner() = default;
  /// "sph" or "synthetic": recorded in each coefficient set's provenance.
  virtual std::string name() const = 0;
  /// Throws InvalidArgument naming the field (proto field names, e.g. "feed_um").
  virtual void validate(const v1::OrthogonalSpec& spec) const = 0;
  /// Stable text of everything that determines this run's answer (the cache-key input).
  virtual std::string canonical_json(const v1::OrthogonalSpec& spec) const = 0;
  /// Runs to completion (blocking), reporting progress; throws Cancelled when cancelled.
  virtual v1::OrthogonalResult run(const v1::OrthogonalSpec& spec, const RunContext& ctx) const = 0;
};

/// The real thing: core sph::run_orthogonal. Throws FailedPrecondition from run() when the
/// SPH cutting scene was not compiled in.
std::unique_ptr<OrthogonalRunner> make_sph_runner();

/// Test double: forces from the seed's AA7075-T6 lines (Fc = 15 + 1744 h, Ft = 29 + 1398 h,
/// N/mm, h in mm; chip ratio 0.667), taking `run_ms` of wall time per run in 10 ms slices
/// that report progress and honour cancel. Validates and keys a spec as the SPH runner does and
/// reports the resolved spec as its settings. Never used unless asked for (--runner synthetic).
std::unique_ptr<OrthogonalRunner> make_synthetic_runner(int run_ms);

}  // namespace sphcut::server
