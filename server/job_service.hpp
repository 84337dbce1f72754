#pragma once
// sphcut.v1.JobService: create, get, list, cancel and watch job resources.
#include "server/service_deps.hpp"
#include "sphcut/v1/jobs.grpc.pb.h"

namespace sphcut::server {

class JobServiceImpl final : public v1::JobService::Service {
 public:
  explicit JobServiceImpl(ServiceDeps deps) : deps_(deps) {}
  grpc::Status CreateJob(grpc::ServerContext*, const v1::CreateJobRequest*, v1::Job*) override;
  grpc::Status GetJob(grpc::ServerContext*, const v1::GetJobRequest*, v1::Job*) override;
  grpc::Status ListJobs(grpc::ServerContext*, const v1::ListJobsRequest*, v1::ListJobsResponse*) override;
  grpc::Status CancelJob(grpc::ServerContext*, const v1::CancelJobRequest*, v1::Job*) override;
  grpc::Status WatchJob(grpc::ServerContext*, const v1::WatchJobRequest*, grpc::ServerWriter<v1::Job>*) override;

 private:
  ServiceDeps deps_;
};

/// Page size with its default (0 -> 50) and limit (<= 1000); InvalidArgument("page_size").
int page_size_or_default(int page_size);
/// "" -> 0, else the integer cursor; InvalidArgument("page_token").
std::int64_t parse_page_token(const std::string& token);

}  // namespace sphcut::server
