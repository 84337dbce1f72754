#include "server/coefficient_service.hpp"

#include <spdlog/spdlog.h>

#include "core/common/error.hpp"
#include "core/sph/material.hpp"
#include "server/characterization.hpp"
#include "server/job_executor.hpp"
#include "server/job_queue.hpp"
#include "server/job_service.hpp"
#include "server/status_mapping.hpp"

namespace sphcut::server {

v1::Job start_characterization(ServiceDeps deps, const v1::CharacterizeSpec& spec,
                               const std::string& request_id) {
  validate_characterization(spec, deps.runner);
  v1::Job job;
  *job.mutable_characterize() = spec;
  if (!request_id.empty())
    if (auto known = deps.store.find_job_by_request_id(request_id)) {
      require_same_request(*known, job, request_id);
      return *known;
    }
  const std::string hash = characterization_hash(spec, deps.runner);
  if (auto cached = deps.store.find_coefficient_set_by_hash(hash)) {
    spdlog::info("Characterize {}: cache hit {}", request_id, cached->name());
    job.set_state(v1::JOB_STATE_SUCCEEDED);
    job.set_cache_hit(true);
    job.set_progress_note("served from the coefficient cache");
    *job.mutable_coefficient_set() = *cached;
    return deps.queue.record_finished(std::move(job), request_id, hash);
  }
  if (auto active = deps.store.find_active_job_by_hash(hash)) {
    spdlog::info("Characterize {}: identical {} already {}", request_id, active->name(),
                 v1::JobState_Name(active->state()));
    return deps.queue.get(parse_job_name(active->name()));
  }
  return deps.queue.submit(std::move(job), request_id, hash);
}

grpc::Status CoefficientServiceImpl::Characterize(grpc::ServerContext*, const v1::CharacterizeRequest* req,
                                                  v1::Job* out) {
  return guarded([&] {
    *out = start_characterization(deps_, req->spec(), req->request_id());
    spdlog::info("Characterize request_id='{}' -> {} {}", req->request_id(), out->name(),
                 v1::JobState_Name(out->state()));
  });
}

grpc::Status CoefficientServiceImpl::Fit(grpc::ServerContext*, const v1::FitRequest* req,
                                         v1::CoefficientSet* out) {
  return guarded([&] {
    std::vector<v1::OrthogonalResult> runs(req->samples().begin(), req->samples().end());
    for (const std::string& name : req->job_names()) {
      const v1::Job job = deps_.queue.get(parse_job_name(name));
      if (job.state() != v1::JOB_STATE_SUCCEEDED || !job.has_orthogonal_result())
        throw FailedPrecondition(name + " is not a succeeded orthogonal job");
      runs.push_back(job.orthogonal_result());
    }
    if (runs.size() < 2) throw InvalidArgument("samples", "needs >= 2 runs (job_names or samples)");
    v1::CharacterizeSpec spec;  // describes the data so the set gets a stable name and hash
    spec.set_material_name(req->material_name());
    *spec.mutable_edge() = req->edge();
    spec.set_speed_m_per_s(req->speed_m_per_s());
    spec.set_realisations(1);  // each sample is its own point of the fit, not a member of an ensemble
    for (const auto& r : runs) spec.add_feeds_um(r.feed_um());
    std::string data;
    for (const auto& r : runs) data += r.SerializeAsString();
    const std::string label = "fit-" + fnv1a64_hex(data);
    *out = make_coefficient_set(spec, runs, "", "user-data", data_hash(spec, label));
    for (const std::string& name : req->job_names()) out->add_job_names(name);
    deps_.store.put_coefficient_set(*out);
    spdlog::info("Fit {} runs -> {}", runs.size(), out->name());
  });
}

grpc::Status CoefficientServiceImpl::GetCoefficientSet(grpc::ServerContext*, const v1::GetCoefficientSetRequest* req,
                                                       v1::CoefficientSet* out) {
  return guarded([&] {
    require_coefficient_set_name("name", req->name());
    auto set = deps_.store.get_coefficient_set(req->name());
    if (!set) throw NotFound("no coefficient set '" + req->name() + "'");
    *out = *set;
  });
}

grpc::Status CoefficientServiceImpl::ListCoefficientSets(grpc::ServerContext*,
                                                         const v1::ListCoefficientSetsRequest* req,
                                                         v1::ListCoefficientSetsResponse* out) {
  return guarded([&] {
    const int limit = page_size_or_default(req->page_size());
    auto sets = deps_.store.list_coefficient_sets(req->material_name(), req->page_token(), limit + 1);
    const bool more = static_cast<int>(sets.size()) > limit;
    if (more) sets.pop_back();
    // A material with no set cached that the library lacks is the library's refusal, as in
    // PredictForces (a set from Fit may name a material outside the library, so the cache is asked first).
    if (sets.empty() && req->page_token().empty() && !req->material_name().empty())
      (void)sph::find_material(req->material_name());
    for (auto& s : sets) *out->add_coefficient_sets() = std::move(s);
    if (more) out->set_next_page_token(sets.back().name());
  });
}

}  // namespace sphcut::server
