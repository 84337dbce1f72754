#include "server/job_service.hpp"

#include <spdlog/spdlog.h>

#include "core/common/decimal_number.hpp"
#include "core/common/error.hpp"
#include "server/characterization.hpp"
#include "server/status_mapping.hpp"

namespace sphcut::server {

int page_size_or_default(int page_size) {
  if (page_size == 0) return 50;
  require_in_range("page_size", page_size, 1, 1000);
  return page_size;
}

std::int64_t parse_page_token(const std::string& token) {
  if (token.empty()) return 0;
  const auto after = parse_decimal_integer(token);
  if (!after || *after < 0 || token != std::to_string(*after))
    throw InvalidArgument("page_token", "must be a token returned by a previous List call");
  return *after;
}

grpc::Status JobServiceImpl::CreateJob(grpc::ServerContext*, const v1::CreateJobRequest* req, v1::Job* out) {
  return guarded([&] {
    v1::Job job;
    std::string hash;
    if (req->job().has_orthogonal()) {
      deps_.runner.validate(req->job().orthogonal());
      *job.mutable_orthogonal() = req->job().orthogonal();
    } else if (req->job().has_characterize()) {
      validate_characterization(req->job().characterize(), deps_.runner);
      *job.mutable_characterize() = req->job().characterize();
      hash = characterization_hash(job.characterize(), deps_.runner);
    } else {
      throw InvalidArgument("job.spec", "set one of job.orthogonal or job.characterize");
    }
    *out = deps_.queue.submit(std::move(job), req->request_id(), hash);
    spdlog::info("CreateJob request_id='{}' -> {}", req->request_id(), out->name());
  });
}

grpc::Status JobServiceImpl::GetJob(grpc::ServerContext*, const v1::GetJobRequest* req, v1::Job* out) {
  return guarded([&] { *out = deps_.queue.get(parse_job_name(req->name())); });
}

grpc::Status JobServiceImpl::ListJobs(grpc::ServerContext*, const v1::ListJobsRequest* req,
                                      v1::ListJobsResponse* out) {
  return guarded([&] {
    const int limit = page_size_or_default(req->page_size());
    auto jobs = deps_.store.list_jobs(req->state(), parse_page_token(req->page_token()), limit + 1);
    const bool more = static_cast<int>(jobs.size()) > limit;
    if (more) jobs.pop_back();
    for (auto& j : jobs) *out->add_jobs() = deps_.queue.get(parse_job_name(j.name()));
    if (more) out->set_next_page_token(std::to_string(parse_job_name(jobs.back().name())));
  });
}

grpc::Status JobServiceImpl::CancelJob(grpc::ServerContext*, const v1::CancelJobRequest* req, v1::Job* out) {
  return guarded([&] {
    *out = deps_.queue.cancel(parse_job_name(req->name()));
    spdlog::info("CancelJob {} -> {}", req->name(), v1::JobState_Name(out->state()));
  });
}

grpc::Status JobServiceImpl::WatchJob(grpc::ServerContext* ctx, const v1::WatchJobRequest* req,
                                      grpc::ServerWriter<v1::Job>* writer) {
  return guarded([&] {
    const std::int64_t id = parse_job_name(req->name());
    std::string last_sent;
    std::uint64_t seen = deps_.queue.changes();
    for (;;) {
      const v1::Job job = deps_.queue.get(id);
      std::string bytes = job.SerializeAsString();
      if (bytes != last_sent) {
        if (!writer->Write(job)) return;  // client went away
        last_sent = std::move(bytes);
      }
      if (is_terminal(job.state()) || ctx->IsCancelled()) return;
      seen = deps_.queue.wait_change(seen, std::chrono::milliseconds(500));
    }
  });
}

}  // namespace sphcut::server
