#pragma once
// `sphcut orthogonal run --server HOST:PORT`: the run the in-process flags describe, as an
// orthogonal job on a sphcutd (same core spec, converted by server/cutting_convert).
#include <string>

#include "core/sph/cutting/orthogonal_spec.hpp"

namespace sphcut::cli {

struct RemoteRunOptions {
  std::string server;      // host:port of the sphcutd
  std::string request_id;  // optional idempotency key
  std::string format;      // table | json
};

/// Submits `spec` (validated by the caller), follows the job to its end and prints it.
/// Throws the job's error when it failed (check()).
void run_orthogonal_remote(const sph::OrthogonalSpec& spec, const RemoteRunOptions& options);

}  // namespace sphcut::cli
