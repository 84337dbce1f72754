#include "server/job_executor.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "server/characterization.hpp"

namespace sphcut::server {

JobExecutor::JobExecutor(Store& store, const OrthogonalRunner& runner, std::string results_dir)
    : store_(store), runner_(runner), results_dir_(std::move(results_dir)) {}

std::string JobExecutor::result_path(const v1::Job& job, double feed_um, int realisation) const {
  if (runner_.name() != "sph") return "";  // the test double writes no files
  const auto dir = std::filesystem::path(results_dir_) / ("job-" + std::to_string(parse_job_name(job.name())));
  std::filesystem::create_directories(dir);
  const std::string tag = realisation > 0 ? "_r" + std::to_string(realisation) : "";  // realisation 0: as before
  return (dir / ("feed_" + std::to_string(static_cast<long>(feed_um * 1000)) + "nm" + tag + ".h5")).string();
}

void JobExecutor::operator()(v1::Job& job, const RunContext& ctx) const {
  if (job.has_orthogonal()) {
    RunContext run = ctx;
    run.out_h5_path = result_path(job, job.orthogonal().feed_um());
    *job.mutable_orthogonal_result() = runner_.run(job.orthogonal(), run);
  } else if (job.has_characterize()) {
    run_characterization(job, ctx);
  } else {
    throw InvalidArgument("job.spec", "set one of orthogonal or characterize");
  }
}

void JobExecutor::run_characterization(v1::Job& job, const RunContext& ctx) const {
  const v1::CharacterizeSpec& spec = job.characterize();
  const std::string hash = characterization_hash(spec, runner_);
  if (auto cached = store_.find_coefficient_set_by_hash(hash)) {  // finished by a twin job meanwhile
    *job.mutable_coefficient_set() = *cached;
    job.set_cache_hit(true);
    return;
  }
  // Runs one after another, feed-major: the job holds one worker's thread budget; concurrency
  // across runs is the worker pool's (several jobs), as for orthogonal jobs.
  std::vector<v1::OrthogonalResult> runs;
  const int n = spec.feeds_um_size(), m = characterization_realisations(spec), total = n * m;
  for (int i = 0; i < n; ++i)
    for (int r = 0; r < m; ++r) {
      const double feed = spec.feeds_um(i);
      const int k = i * m + r;
      RunContext run = ctx;
      run.out_h5_path = result_path(job, feed, r);
      const std::string label = m > 1 ? "run " + std::to_string(k + 1) + "/" + std::to_string(total) + " (feed " +
                                            std::to_string(i + 1) + "/" + std::to_string(n) + ", realisation " +
                                            std::to_string(r) + ")"
                                      : "feed " + std::to_string(i + 1) + "/" + std::to_string(n);
      run.on_progress = [&, k, label](double f, const std::string& note) {
        ctx.on_progress((k + f) / total, label + ": " + note);
      };
      runs.push_back(runner_.run(feed_run_spec(spec, feed, r), run));
      spdlog::info("job {}: feed {} um realisation {} -> Fc {:.2f} N/mm, Ft {:.2f} N/mm", job.name(), feed, r,
                   runs.back().fc_n_per_mm(), runs.back().ft_n_per_mm());
    }
  v1::CoefficientSet set = make_coefficient_set(spec, runs, job.name(), runner_.name(), hash);
  store_.put_coefficient_set(set);
  spdlog::info("job {}: stored {} (Kte {:.2f} N/mm, Ktc {:.1f} N/mm2)", job.name(), set.name(),
               set.kte_n_per_mm(), set.ktc_n_per_mm2());
  *job.mutable_coefficient_set() = set;
}

v1::CoefficientSet make_coefficient_set(const v1::CharacterizeSpec& spec,
                                        const std::vector<v1::OrthogonalResult>& runs,
                                        const std::string& job_name, const std::string& runner,
                                        const std::string& hash) {
  v1::CoefficientSet set = fit_ensemble(runs, characterization_realisations(spec), spec.edge().rake_deg());
  set.set_name("coefficients/" + hash);
  set.set_material_name(spec.material_name().empty() ? spec.custom_material().name() : spec.material_name());
  *set.mutable_edge() = spec.edge();
  set.set_speed_m_per_s(characterization_speed_m_per_s(spec));
  if (!job_name.empty()) set.add_job_names(job_name);
  set.set_spec_hash(hash);
  set.set_solver_version(kSolverVersion);
  set.set_runner(runner);
  set.set_create_time_unix_ms(now_unix_ms());
  return set;
}

}  // namespace sphcut::server
