#pragma once
// sphcut.v1.CoefficientService: characterise (SPH sweep + fit, cached), fit, get, list.
#include "server/service_deps.hpp"
#include "sphcut/v1/coefficients.grpc.pb.h"

namespace sphcut::server {

class CoefficientServiceImpl final : public v1::CoefficientService::Service {
 public:
  explicit CoefficientServiceImpl(ServiceDeps deps) : deps_(deps) {}
  grpc::Status Characterize(grpc::ServerContext*, const v1::CharacterizeRequest*, v1::Job*) override;
  grpc::Status Fit(grpc::ServerContext*, const v1::FitRequest*, v1::CoefficientSet*) override;
  grpc::Status GetCoefficientSet(grpc::ServerContext*, const v1::GetCoefficientSetRequest*,
                                 v1::CoefficientSet*) override;
  grpc::Status ListCoefficientSets(grpc::ServerContext*, const v1::ListCoefficientSetsRequest*,
                                   v1::ListCoefficientSetsResponse*) override;

 private:
  ServiceDeps deps_;
};

/// The characterisation job for `spec`: a cache hit (already SUCCEEDED, cache_hit set), the
/// identical job already queued or running, or a newly queued one. Throws InvalidArgument,
/// QueueFull.
v1::Job start_characterization(ServiceDeps deps, const v1::CharacterizeSpec& spec,
                               const std::string& request_id);

}  // namespace sphcut::server
