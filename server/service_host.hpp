#pragma once
// Everything a running sphcut service is: store, runner, job queue, the four services, health
// checking and reflection, on a TCP port and/or an in-process channel. Used by sphcutd and by
// the CLI's embedded (no --server) mode, so both answer the same requests the same way.
#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

namespace sphcut::server {

struct ServerOptions {
  std::string listen = "127.0.0.1:50051";  // host:port ("...:0" = any free port); "" = in-process only
  std::string data_dir = "sphcut-data";    // SQLite database and HDF5 results live here
  int workers = 1;                         // SPH jobs run at once
  int threads_per_job = 1;                 // OpenMP threads per SPH job
  std::size_t max_queued = 64;             // queued jobs before RESOURCE_EXHAUSTED
  std::string runner = "sph";              // "sph" | "synthetic" (fast test double)
  int synthetic_run_ms = 300;              // wall time of one synthetic run
  bool run_jobs = true;                    // false: serve requests but run no jobs (CLI read-only use)
};

/// Throws InvalidArgument naming the option ("workers", "runner", ...).
void validate(const ServerOptions& options);

class ServiceHost {
 public:
  /// Opens the store under data_dir, recovers and starts the queue, starts the gRPC server.
  /// Throws std::runtime_error when the port cannot be bound.
  explicit ServiceHost(const ServerOptions& options);
  ~ServiceHost();

  /// The port actually bound (useful with ":0"); 0 when in-process only.
  int port() const { return port_; }
  /// A channel to this server that bypasses the network.
  std::shared_ptr<grpc::Channel> in_process_channel();
  /// Stops accepting RPCs (in-flight ones get `grace_ms`), then stops the workers.
  void shutdown(int grace_ms = 2000);

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  bool stopped_ = false;
};

}  // namespace sphcut::server
