#include "server_process.hpp"

#include <grpcpp/health_check_service_interface.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

namespace sphcut::testing {

namespace {
// The data dirs this test process made, removed when it exits (its servers have stopped by then),
// so that test runs leave nothing in the temp dir.
struct DataDirs {
  std::vector<std::filesystem::path> dirs;
  ~DataDirs() {
    std::error_code ignored;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ignored);
  }
};
DataDirs& data_dirs() {
  static DataDirs d;
  return d;
}
}  // namespace

std::string fresh_data_dir(const std::string& test_name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sphcut-it-" + test_name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  data_dirs().dirs.push_back(dir);
  return dir.string();
}

ServerProcess::ServerProcess(const std::string& data_dir, const std::vector<std::string>& extra_args) {
  std::vector<std::string> args = {SPHCUT_BINARY_DIR "/bin/sphcutd", "--listen", "127.0.0.1:0", "--data-dir", data_dir};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  int out[2];
  if (pipe(out) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(out[1]);
  FILE* f = fdopen(out[0], "r");
  char line[256];
  while (fgets(line, sizeof line, f)) {  // logs go to stderr; stdout carries only the port line
    if (sscanf(line, "sphcutd listening on port %d", &port_) == 1) break;
  }
  fclose(f);
  if (port_ == 0) throw std::runtime_error("sphcutd did not start (see its stderr)");
  channel_ = grpc::CreateChannel(address(), grpc::InsecureChannelCredentials());
  if (!channel_->WaitForConnected(std::chrono::system_clock::now() + std::chrono::seconds(10)))
    throw std::runtime_error("cannot connect to sphcutd");
  jobs_ = v1::JobService::NewStub(channel_);
  coefficients_ = v1::CoefficientService::NewStub(channel_);
  milling_ = v1::MillingService::NewStub(channel_);
  materials_ = v1::MaterialService::NewStub(channel_);
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0) terminate();
}

void ServerProcess::kill9() {
  kill(pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

int ServerProcess::terminate() {
  kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return status;
}

v1::Job wait_terminal(v1::JobService::Stub& jobs, const std::string& name, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  v1::Job job;
  while (std::chrono::steady_clock::now() < end) {
    grpc::ClientContext ctx;
    v1::GetJobRequest req;
    req.set_name(name);
    if (!jobs.GetJob(&ctx, req, &job).ok()) break;
    if (job.state() >= v1::JOB_STATE_SUCCEEDED) return job;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return job;
}

v1::CharacterizeSpec seed_characterization() {
  v1::CharacterizeSpec spec;
  spec.set_material_name("AA7075-T6");
  spec.mutable_edge()->set_rake_deg(0);
  spec.mutable_edge()->set_edge_radius_um(20);
  for (double f : {50.0, 200.0, 250.0}) spec.add_feeds_um(f);
  spec.set_speed_m_per_s(10);
  return spec;
}

v1::OrthogonalSpec orthogonal_spec(double feed_um) {
  v1::OrthogonalSpec spec;
  spec.set_material_name("AA7075-T6");
  spec.mutable_edge()->set_edge_radius_um(20);
  spec.set_feed_um(feed_um);
  spec.set_speed_m_per_s(10);
  return spec;
}

}  // namespace sphcut::testing
