#pragma once
// A connection to the sphcut service for CLI commands: a remote sphcutd (--server host:port) or,
// by default, an embedded one in this process over an in-process channel, with its store under
// --data-dir (default $SPHCUT_DATA_DIR or ~/.local/share/sphcut). Same requests either way.
#include <CLI/CLI.hpp>
#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "sphcut/v1/coefficients.grpc.pb.h"
#include "sphcut/v1/jobs.grpc.pb.h"
#include "sphcut/v1/materials.grpc.pb.h"
#include "sphcut/v1/milling.grpc.pb.h"

namespace sphcut::server {
class ServiceHost;
}

namespace sphcut::cli {

struct SessionOptions {
  std::string server;          // host:port of a sphcutd; "" = embedded
  std::string data_dir;        // embedded store; "" = default_data_dir()
  int threads_per_job = 0;     // embedded SPH threads; 0 = all cores
  std::string runner = "sph";  // embedded runner ("synthetic" for quick tests)
  bool run_jobs = true;        // embedded: run queued jobs while this command lives
  bool names_a_job = false;    // the command acts on a job that must exist (jobs watch)
};

/// $SPHCUT_DATA_DIR, else $HOME/.local/share/sphcut; InvalidArgument("SPHCUT_DATA_DIR") if set but empty.
std::string default_data_dir();

/// Adds --server and --data-dir (and hidden --runner) to `cmd`.
void add_session_options(CLI::App* cmd, SessionOptions& options);

class Session {
 public:
  explicit Session(const SessionOptions& options);
  ~Session();
  bool embedded() const { return host_ != nullptr; }
  v1::JobService::Stub& jobs() { return *jobs_; }
  v1::CoefficientService::Stub& coefficients() { return *coefficients_; }
  v1::MillingService::Stub& milling() { return *milling_; }
  v1::MaterialService::Stub& materials() { return *materials_; }

 private:
  std::unique_ptr<server::ServiceHost> host_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::JobService::Stub> jobs_;
  std::unique_ptr<v1::CoefficientService::Stub> coefficients_;
  std::unique_ptr<v1::MillingService::Stub> milling_;
  std::unique_ptr<v1::MaterialService::Stub> materials_;
};

/// Throws the core error a non-OK status stands for (InvalidArgument with its field, NotFound,
/// FailedPrecondition, Cancelled; std::runtime_error otherwise), so the CLI's exit codes hold.
void check(const grpc::Status& status);

/// A ClientContext with a deadline of `seconds` (0 = none).
std::unique_ptr<grpc::ClientContext> make_context(double seconds = 30);

}  // namespace sphcut::cli
