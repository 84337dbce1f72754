#pragma once
// `milling predict --material ...`: the cut of a core MillingRequest predicted by the service
// (embedded or --server) with its cached coefficient set for (material, rake, edge radius).
#include <string>

#include "client/remote/session.hpp"
#include "core/coeff/coefficient_model.hpp"
#include "core/milling/prediction.hpp"

namespace sphcut::cli {

struct ServicePrediction {
  milling::MillingPrediction prediction;
  coeff::CoefficientModel coefficients;  // the cached set, as the model used it
  std::string coefficient_set;           // its name
};

/// Predicts `request`'s cut (its own coefficients are ignored) from the newest cached set for
/// (material, rake_deg, edge_radius_um). FailedPrecondition when none is cached.
ServicePrediction predict_with_cached_coefficients(const SessionOptions& session, const std::string& material,
                                                   double rake_deg, double edge_radius_um,
                                                   const milling::MillingRequest& request);

}  // namespace sphcut::cli
