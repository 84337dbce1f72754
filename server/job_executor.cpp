#include "server/job_executor.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <mutex>

#include "core/common/concurrent_tasks.hpp"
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
  // The job's runs are independent: with a thread budget of T they run T at a time with one
  // OpenMP thread each (2 single-thread runs on 2 cores beat one 2-thread run by ~1.3x, and a
  // characterisation scene of ~1800 particles uses one thread anyway: one per 2048 particles),
  // one at a time with T threads when there is only one. Results keep the feed-major order, and a run's
  // numbers do not depend on its thread count, so the set is the same either way.
  const int n = spec.feeds_um_size(), m = characterization_realisations(spec), total = n * m;
  const int at_once = std::max(1, std::min(total, ctx.threads));
  std::vector<v1::OrthogonalResult> runs(total);
  std::vector<double> fraction(total, 0.0);
  std::mutex progress_mu;  // serialises ctx.on_progress and guards fraction
  run_tasks_concurrently(std::size_t(total), std::size_t(at_once), [&](std::size_t task) {
    const int k = int(task), i = k / m, r = k % m;
    const double feed = spec.feeds_um(i);
    RunContext run = ctx;
    run.threads = std::max(1, ctx.threads / at_once);
    run.out_h5_path = result_path(job, feed, r);
    const std::string label = m > 1 ? "run " + std::to_string(k + 1) + "/" + std::to_string(total) + " (feed " +
                                          std::to_string(i + 1) + "/" + std::to_string(n) + ", realisation " +
                                          std::to_string(r) + ")"
                                    : "feed " + std::to_string(i + 1) + "/" + std::to_string(n);
    run.on_progress = [&, k, label](double f, const std::string& note) {
      std::lock_guard<std::mutex> lock(progress_mu);
      fraction[k] = f;
      double sum = 0;
      for (double x : fraction) sum += x;
      ctx.on_progress(sum / total, label + ": " + note);
    };
    runs[k] = runner_.run(feed_run_spec(spec, feed, r), run);
    spdlog::info("job {}: feed {} um realisation {} -> Fc {:.2f} N/mm, Ft {:.2f} N/mm", job.name(), feed, r,
                 runs[k].fc_n_per_mm(), runs[k].ft_n_per_mm());
  });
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
