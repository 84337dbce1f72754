#pragma once
// sphcut.v1.MillingService: forces from a cached coefficient set, in milliseconds. Runs on the
// gRPC server's own threads, never on the SPH worker pool, so it never waits behind jobs.
#include "server/service_deps.hpp"
#include "sphcut/v1/coefficients_types.pb.h"
#include "sphcut/v1/milling.grpc.pb.h"

namespace sphcut::server {

class MillingServiceImpl final : public v1::MillingService::Service {
 public:
  explicit MillingServiceImpl(ServiceDeps deps) : deps_(deps) {}
  grpc::Status PredictForces(grpc::ServerContext*, const v1::PredictForcesRequest*,
                             v1::PredictForcesResponse*) override;

 private:
  ServiceDeps deps_;
};

/// The set a request names, or the newest for its (material, edge); nullopt when none.
/// Throws NotFound for an unknown explicit name.
std::optional<v1::CoefficientSet> resolve_coefficient_set(Store& store, const v1::PredictForcesRequest& req);

/// Runs the core milling model with `set`; fills forces and summaries. Throws InvalidArgument
/// naming the field, FailedPrecondition when the milling model is not in this build.
void predict_with_set(const v1::CoefficientSet& set, const v1::PredictForcesRequest& req,
                      v1::PredictForcesResponse* out);

}  // namespace sphcut::server
