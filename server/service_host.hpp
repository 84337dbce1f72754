#pragma once
// Everything a running sphcut service is: store, runner, job queue, the four services, health
// checking and reflection, on a TCP port and/or an in-process channel. Used by sphcutd and by
// the CLI's embedded (no --server) mode, so both answer the same requests the same way.
#include <grpcpp/grpcpp.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace sphcut::server {

// The counts are 64-bit so that a value as typed reaches validate() and is refused with its range,
// not narrowed or refused by the parser first.
struct ServerOptions {
  std::string listen = "127.0.0.1:50051";  // host:port ("...:0" = any free port); "" = in-process only
  std::string data_dir = "sphcut-data";    // SQLite database and HDF5 results live here (made if missing)
  std::int64_t workers = 1;                // SPH jobs run at once, in [1, 256]
  std::int64_t threads_per_job = 1;        // OpenMP threads per SPH job, in [1, 1024]
  std::int64_t max_queued = 64;            // queued jobs before RESOURCE_EXHAUSTED, in [1, 1e6]
  std::string runner = "sph";              // "sph" | "synthetic" (fast test double)
  std::int64_t synthetic_run_ms = 300;     // wall time of one synthetic run, in [0, 3.6e6]
  bool run_jobs = true;                    // false: serve requests but run no jobs (CLI read-only use)
};

/// Throws InvalidArgument naming the option ("workers", "runner", "listen", ...) and what it
/// allows. `listen` is HOST:PORT (HOST a name, an IPv4 address or a bracketed IPv6 address; PORT
/// in [0, 65535]), unix:PATH, or "" (in-process only).
void validate(const ServerOptions& options);

/// The PORT of HOST:PORT when it is a decimal in [min_port, 65535] (nothing otherwise): the
/// server's --listen takes 0 (any free port), a client's target does not.
std::optional<int> port_of(const std::string& host_port, int min_port);

/// Why HOST (of HOST:PORT, without the port) is not a host name, an IPv4 address or a bracketed
/// IPv6 address; "" when it is one. The server's --listen and a client's --server use it.
std::string host_problem(const std::string& host);

class ServiceHost {
 public:
  /// Opens the store under data_dir (InvalidArgument("data_dir") when it cannot be made), recovers
  /// and starts the queue, starts the gRPC server. Throws std::runtime_error when the port cannot
  /// be bound.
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
