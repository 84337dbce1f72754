#include "server/service_host.hpp"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

#include "core/common/error.hpp"
#include "server/coefficient_service.hpp"
#include "server/data_dir_lock.hpp"
#include "server/job_executor.hpp"
#include "server/job_service.hpp"
#include "server/material_service.hpp"
#include "server/milling_service.hpp"

namespace sphcut::server {

void validate(const ServerOptions& o) {
  if (o.data_dir.empty()) throw InvalidArgument("data_dir", "must name a directory");
  std::error_code ec;
  if (std::filesystem::exists(o.data_dir, ec) && !std::filesystem::is_directory(o.data_dir, ec))
    throw InvalidArgument("data_dir", "'" + o.data_dir + "' exists and is not a directory");
  require_in_range("workers", o.workers, 1, 256);
  require_in_range("threads_per_job", o.threads_per_job, 1, 1024);
  require_in_range("max_queued", static_cast<double>(o.max_queued), 0, 1e6);
  if (o.runner != "sph" && o.runner != "synthetic")
    throw InvalidArgument("runner", "must be 'sph' or 'synthetic', got '" + o.runner + "'");
  require_in_range("synthetic_run_ms", o.synthetic_run_ms, 0, 3.6e6);
  const bool unix_socket = o.listen.rfind("unix:", 0) == 0 || o.listen.rfind("unix-abstract:", 0) == 0;
  if (!o.listen.empty() && !unix_socket) {  // empty: in-process only (the CLI's embedded service)
    const auto colon = o.listen.rfind(':');
    const std::string port = colon == std::string::npos ? "" : o.listen.substr(colon + 1);
    const bool digits = !port.empty() && port.size() <= 5 && port.find_first_not_of("0123456789") == std::string::npos;
    if (!digits || std::stol(port) > 65535)
      throw InvalidArgument("listen", "must be HOST:PORT with PORT in [0, 65535] (0 = any free port), got '" +
                                          o.listen + "'");
  }
}

// Members in construction order: the lock before anything touches the directory; the queue's
// workers use store and executor.
struct ServiceHost::Parts {
  explicit Parts(const ServerOptions& o)
      : lock(o.run_jobs ? std::make_unique<DataDirLock>(o.data_dir) : nullptr),
        store((std::filesystem::create_directories(o.data_dir), (std::filesystem::path(o.data_dir) / "sphcut.db").string())),
        runner(o.runner == "synthetic" ? make_synthetic_runner(o.synthetic_run_ms) : make_sph_runner()),
        executor(store, *runner, (std::filesystem::path(o.data_dir) / "results").string()),
        queue(store, [this](v1::Job& job, const RunContext& ctx) { executor(job, ctx); },
              QueueOptions{o.workers, o.threads_per_job, o.max_queued}),
        jobs({store, queue, *runner}),
        coefficients({store, queue, *runner}),
        milling({store, queue, *runner}) {}
  std::unique_ptr<DataDirLock> lock;  // only a host that runs jobs needs the directory to itself
  Store store;
  std::unique_ptr<OrthogonalRunner> runner;
  JobExecutor executor;
  JobQueue queue;
  JobServiceImpl jobs;
  CoefficientServiceImpl coefficients;
  MillingServiceImpl milling;
  MaterialServiceImpl materials;
};

ServiceHost::ServiceHost(const ServerOptions& options) {
  validate(options);
  parts_ = std::make_unique<Parts>(options);
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  // gRPC sets SO_REUSEPORT by default: a second server on the same port would then share it, each
  // answering from its own store. One port, one server.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  if (!options.listen.empty())
    builder.AddListeningPort(options.listen, grpc::InsecureServerCredentials(), &port_);
  builder.RegisterService(&parts_->jobs);
  builder.RegisterService(&parts_->coefficients);
  builder.RegisterService(&parts_->milling);
  builder.RegisterService(&parts_->materials);
  server_ = builder.BuildAndStart();
  if (!server_ || (!options.listen.empty() && port_ == 0))
    throw std::runtime_error("cannot listen on " + options.listen + " (address in use, or not this host's)");
  if (options.run_jobs) parts_->queue.start();
  spdlog::info("sphcut service up: listen '{}' (port {}), data dir '{}', {} worker(s) x {} thread(s), "
               "max {} queued, runner '{}'", options.listen, port_, options.data_dir, options.workers,
               options.threads_per_job, options.max_queued, options.runner);
}

ServiceHost::~ServiceHost() { shutdown(); }

std::shared_ptr<grpc::Channel> ServiceHost::in_process_channel() {
  return server_->InProcessChannel(grpc::ChannelArguments());
}

void ServiceHost::shutdown(int grace_ms) {
  if (stopped_) return;
  stopped_ = true;
  parts_->queue.stop();  // first: running jobs go back to QUEUED, watchers see it
  server_->Shutdown(std::chrono::system_clock::now() + std::chrono::milliseconds(grace_ms));
  server_->Wait();
  spdlog::info("sphcut service stopped");
}

}  // namespace sphcut::server
