#pragma once
// What the RPC services share: the store, the job queue and the orthogonal runner.
#include "server/job_queue.hpp"
#include "server/orthogonal_runner.hpp"
#include "server/store.hpp"

namespace sphcut::server {

struct ServiceDeps {
  Store& store;
  JobQueue& queue;
  const OrthogonalRunner& runner;
};

}  // namespace sphcut::server
