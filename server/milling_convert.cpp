// proto PredictForcesRequest + CoefficientSet -> core MillingRequest -> proto response.
#include "core/common/error.hpp"
#include "server/core_bridge.hpp"
#include "server/milling_service.hpp"

#ifdef SPHCUT_HAVE_MILLING
#include "core/milling/prediction.hpp"
#endif

namespace sphcut::server {

void predict_with_set(const v1::CoefficientSet& set, const v1::PredictForcesRequest& req,
                      v1::PredictForcesResponse* out) {
#ifdef SPHCUT_HAVE_MILLING_WIRED
#else
  (void)set;
  (void)req;
  (void)out;
  throw FailedPrecondition("this build has no milling force model (core/milling/prediction.hpp missing)");
#endif
}

}  // namespace sphcut::server
