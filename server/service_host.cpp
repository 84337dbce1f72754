#include "server/service_host.hpp"

#include <arpa/inet.h>
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <netinet/in.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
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

namespace {

// A count's range check that prints the count as typed ("got 99999999999", not "1e+11").
void require_count_in_range(const std::string& field, std::int64_t value, std::int64_t lo, std::int64_t hi,
                            const std::string& why = "") {
  if (value < lo || value > hi)
    throw InvalidArgument(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + why +
                                     ", got " + std::to_string(value));
}

// The directory the store lives in, made if missing: a path that cannot be one is bad input named
// as the option, not a filesystem exception's text.
void create_data_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InvalidArgument("data_dir", "cannot create directory '" + dir + "': " + ec.message());
}

}  // namespace

// Why HOST in HOST:PORT is not one gRPC can bind ("" when it is): a name, an IPv4 address, or an
// IPv6 address in brackets. Checked here, before gRPC logs its own parse error.
std::string host_problem(const std::string& host) {
  if (host.empty())
    return "no HOST before the port (e.g. 127.0.0.1, 0.0.0.0 for every interface, [::] or localhost)";
  if (host.front() == '[') {
    in6_addr a6{};
    if (host.size() < 2 || host.back() != ']' ||
        inet_pton(AF_INET6, host.substr(1, host.size() - 2).c_str(), &a6) != 1)
      return "'" + host + "' is not an IPv6 address in brackets (e.g. [::1])";
    return "";
  }
  if (host.find(':') != std::string::npos) {
    in6_addr a6{};
    if (inet_pton(AF_INET6, host.c_str(), &a6) == 1)
      return "'" + host + "' is an IPv6 address: put it in brackets (e.g. [::1]:50051)";
    return "'" + host + "' is not a host name, an IPv4 address or an IPv6 address (in brackets, e.g. [::1])";
  }
  if (host.find_first_not_of("0123456789.") == std::string::npos) {
    in_addr a4{};
    if (inet_pton(AF_INET, host.c_str(), &a4) != 1)
      return "'" + host +
             "' is not an IPv4 address (four numbers in [0, 255] separated by dots, e.g. 127.0.0.1)";
    return "";
  }
  // A host name: dot-separated labels of letters, digits and '-', each 1 to 63 long, no '-' at an end.
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = host.find('.', start);
    const std::string label = host.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const bool ok =
        !label.empty() && label.size() <= 63 && label.front() != '-' && label.back() != '-' &&
        std::all_of(label.begin(), label.end(), [](unsigned char c) { return std::isalnum(c) || c == '-'; });
    if (!ok || host.size() > 253)
      return "'" + host +
             "' is not a host name (letters, digits and '-' between dots), an IPv4 address or an IPv6 "
             "address in brackets";
    if (dot == std::string::npos) return "";
    start = dot + 1;
  }
}

std::optional<int> port_of(const std::string& host_port, int min_port) {
  const auto colon = host_port.rfind(':');
  const std::string port = colon == std::string::npos ? "" : host_port.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  const int value = std::stoi(port);
  if (value < min_port || value > 65535) return std::nullopt;
  return value;
}

void validate(const ServerOptions& o) {
  if (o.data_dir.empty()) throw InvalidArgument("data_dir", "must name a directory");
  std::error_code ec;
  if (std::filesystem::exists(o.data_dir, ec) && !std::filesystem::is_directory(o.data_dir, ec))
    throw InvalidArgument("data_dir", "'" + o.data_dir + "' exists and is not a directory");
  require_count_in_range("workers", o.workers, 1, 256);
  require_count_in_range("threads_per_job", o.threads_per_job, 1, 1024);
  // A job waits in the queue before a worker takes it: with room for none, every new job is refused.
  require_count_in_range("max_queued", o.max_queued, 1, 1000000, " (0 would refuse every new job)");
  if (o.runner != "sph" && o.runner != "synthetic")
    throw InvalidArgument("runner", "must be 'sph' or 'synthetic', got '" + o.runner + "'");
  require_count_in_range("synthetic_run_ms", o.synthetic_run_ms, 0, 3600000);
  const bool unix_socket = o.listen.rfind("unix:", 0) == 0 || o.listen.rfind("unix-abstract:", 0) == 0;
  if (!o.listen.empty() && !unix_socket) {  // empty: in-process only (the CLI's embedded service)
    if (!port_of(o.listen, 0))
      throw InvalidArgument("listen", "must be HOST:PORT with PORT in [0, 65535] (0 = any free port), got '" +
                                          o.listen + "'");
    if (const std::string problem = host_problem(o.listen.substr(0, o.listen.rfind(':'))); !problem.empty())
      throw InvalidArgument("listen", "must be HOST:PORT: " + problem + ", got '" + o.listen + "'");
  }
}

// Members in construction order: the lock before anything touches the directory; the queue's
// workers use store and executor.
struct ServiceHost::Parts {
  explicit Parts(const ServerOptions& o)
      : lock(o.run_jobs ? std::make_unique<DataDirLock>(o.data_dir) : nullptr),
        store((std::filesystem::path(o.data_dir) / "sphcut.db").string()),
        runner(o.runner == "synthetic" ? make_synthetic_runner(static_cast<int>(o.synthetic_run_ms))
                                       : make_sph_runner()),
        executor(store, *runner, (std::filesystem::path(o.data_dir) / "results").string()),
        queue(
            store, [this](v1::Job& job, const RunContext& ctx) { executor(job, ctx); },
            QueueOptions{static_cast<int>(o.workers), static_cast<int>(o.threads_per_job),
                         static_cast<std::size_t>(o.max_queued)}),  // in range: validate() ran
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
  create_data_dir(options.data_dir);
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
