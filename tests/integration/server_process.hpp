#pragma once
// Starts a real sphcutd on a loopback port for integration tests, with stubs to talk to it.
#include <grpcpp/grpcpp.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <thread>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "sphcut/v1/coefficients.grpc.pb.h"
#include "sphcut/v1/jobs.grpc.pb.h"
#include "sphcut/v1/materials.grpc.pb.h"
#include "sphcut/v1/milling.grpc.pb.h"

namespace sphcut::testing {

/// A fresh, empty directory under the system temp dir (removed by the test's SetUp of the next run).
std::string fresh_data_dir(const std::string& test_name);

class ServerProcess {
 public:
  /// Starts build/bin/sphcutd --listen 127.0.0.1:0 --data-dir `data_dir` `extra_args...` and
  /// waits until it prints its port and answers health checks.
  ServerProcess(const std::string& data_dir, const std::vector<std::string>& extra_args);
  ~ServerProcess();  // SIGTERM + wait if still running

  int port() const { return port_; }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  void kill9();       // SIGKILL, no cleanup: the crash case
  int terminate();    // SIGTERM, returns the exit status

  v1::JobService::Stub& jobs() { return *jobs_; }
  v1::CoefficientService::Stub& coefficients() { return *coefficients_; }
  v1::MillingService::Stub& milling() { return *milling_; }
  v1::MaterialService::Stub& materials() { return *materials_; }
  std::shared_ptr<grpc::Channel> channel() { return channel_; }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::JobService::Stub> jobs_;
  std::unique_ptr<v1::CoefficientService::Stub> coefficients_;
  std::unique_ptr<v1::MillingService::Stub> milling_;
  std::unique_ptr<v1::MaterialService::Stub> materials_;
};

/// Polls GetJob until the job is terminal or `timeout` passes; returns the last job seen.
v1::Job wait_terminal(v1::JobService::Stub& jobs, const std::string& name,
                      std::chrono::seconds timeout = std::chrono::seconds(60));

/// A quick characterisation spec (AA7075-T6, rake 0, r 20 um, feeds 50/200/250 um).
v1::CharacterizeSpec seed_characterization();

/// A single orthogonal run spec at `feed_um` (AA7075-T6, rake 0, r 20 um, 10 m/s).
v1::OrthogonalSpec orthogonal_spec(double feed_um);

}  // namespace sphcut::testing
