#include "client/remote/session.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "core/common/error.hpp"
#include "server/service_host.hpp"

namespace sphcut::cli {

std::string default_data_dir() {
  if (const char* env = std::getenv("SPHCUT_DATA_DIR")) {
    if (*env) return env;
    // Set but empty (a script's unset variable, most likely): the default store would be used unsaid.
    throw InvalidArgument("SPHCUT_DATA_DIR",
                          "is set but empty: name a directory, or unset it for the default "
                          "~/.local/share/sphcut");
  }
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.local/share/sphcut";
}

void add_session_options(CLI::App* cmd, SessionOptions& o) {
  auto* server = cmd->add_option("--server", o.server, "host:port of a sphcutd (default: run in-process)");
  cmd->add_option("--data-dir", o.data_dir,
                  "in-process store directory (default: $SPHCUT_DATA_DIR or ~/.local/share/sphcut); a server "
                  "keeps its own")
      ->excludes(server);
  cmd->add_option("--runner", o.runner, "in-process orthogonal runner: sph | synthetic (test double)")->group("");
}

namespace {
// HOST:PORT, refused by name before gRPC spends its connect timeout on it; a gRPC target URI
// (dns:///host:port, unix:/path) goes to gRPC as it is.
void check_server_address(const std::string& target) {
  if (target.find(":/") != std::string::npos || target.rfind("unix:", 0) == 0) return;
  if (!server::port_of(target, 1))
    throw InvalidArgument("--server", "must be HOST:PORT with PORT in [1, 65535], got '" + target + "'");
  const std::string host = target.substr(0, target.rfind(':'));
  // The server's own wording offers addresses to listen on (0.0.0.0); a client names one machine.
  if (host.empty())
    throw InvalidArgument("--server",
                          "must be HOST:PORT: no HOST before the port (the server's machine, e.g. "
                          "localhost:50051 or 192.168.1.20:50051), got '" +
                              target + "'");
  if (const std::string problem = server::host_problem(host); !problem.empty())
    throw InvalidArgument("--server", "must be HOST:PORT: " + problem + ", got '" + target + "'");
}

// Where the store directory came from, as the user gave it.
std::string data_dir_source(const SessionOptions& o) {
  const char* env = std::getenv("SPHCUT_DATA_DIR");
  if (!o.data_dir.empty()) return "--data-dir";
  return env && *env ? "SPHCUT_DATA_DIR" : "data directory";
}

// A store is made where work runs; a command that only reads (jobs get/list/cancel, a milling
// prediction from cached coefficients) or follows a job (jobs watch) does not leave an empty one
// behind a mistyped --data-dir.
void check_data_dir(const std::string& dir, const SessionOptions& o) {
  namespace fs = std::filesystem;
  const std::string field = data_dir_source(o);
  std::error_code ec;
  if ((!o.run_jobs || o.names_a_job) && !o.data_dir.empty() && !fs::exists(fs::path(dir) / "sphcut.db", ec))
    throw NotFound(field + ": no sphcut store in '" + dir + "' (nothing has run there)");
}
}  // namespace

Session::Session(const SessionOptions& o) {
  if (o.server.empty()) {
    // The embedded service logs to stderr, warnings only: stdout stays the command's output.
    auto logger = spdlog::get("sphcut-embedded");
    if (!logger) logger = spdlog::stderr_color_mt("sphcut-embedded");
    logger->set_level(spdlog::level::warn);
    spdlog::set_default_logger(logger);
    server::ServerOptions so;
    so.listen = "";
    so.data_dir = o.data_dir.empty() ? default_data_dir() : o.data_dir;
    check_data_dir(so.data_dir, o);
    so.threads_per_job = o.threads_per_job > 0 ? o.threads_per_job
                                               : std::max(1u, std::thread::hardware_concurrency());
    so.runner = o.runner;
    so.synthetic_run_ms = 100;
    so.run_jobs = o.run_jobs;
    try {
      host_ = std::make_unique<server::ServiceHost>(so);
    } catch (const InvalidArgument& e) {  // the service's check of the directory, under the user's name
      if (e.field() != "data_dir") throw;
      throw InvalidArgument(data_dir_source(o), e.message());
    }
    channel_ = host_->in_process_channel();
  } else {
    check_server_address(o.server);
    channel_ = grpc::CreateChannel(o.server, grpc::InsecureChannelCredentials());
    if (!channel_->WaitForConnected(std::chrono::system_clock::now() + std::chrono::seconds(10)))
      throw std::runtime_error("cannot connect to sphcutd at " + o.server);
  }
  jobs_ = v1::JobService::NewStub(channel_);
  coefficients_ = v1::CoefficientService::NewStub(channel_);
  milling_ = v1::MillingService::NewStub(channel_);
  materials_ = v1::MaterialService::NewStub(channel_);
}

Session::~Session() = default;

void check(const grpc::Status& s) {
  if (s.ok()) return;
  const std::string& msg = s.error_message();
  switch (s.error_code()) {
    case grpc::StatusCode::INVALID_ARGUMENT: {
      const auto colon = msg.find(": ");
      if (colon == std::string::npos) throw InvalidArgument("request", msg);
      throw InvalidArgument(msg.substr(0, colon), msg.substr(colon + 2));
    }
    case grpc::StatusCode::NOT_FOUND: throw NotFound(msg);
    case grpc::StatusCode::FAILED_PRECONDITION: throw FailedPrecondition(msg);
    case grpc::StatusCode::CANCELLED: throw Cancelled(msg);
    case grpc::StatusCode::RESOURCE_EXHAUSTED:  // a run's step budget, or the queue is full
      if (msg.rfind("max_steps: ", 0) == 0) throw BudgetExhausted(msg);
      throw std::runtime_error("server busy: " + msg);
    case grpc::StatusCode::UNAVAILABLE: throw std::runtime_error("server unavailable: " + msg);
    default: throw std::runtime_error("server error (" + std::to_string(s.error_code()) + "): " + msg);
  }
}

std::unique_ptr<grpc::ClientContext> make_context(double seconds) {
  auto ctx = std::make_unique<grpc::ClientContext>();
  if (seconds > 0)
    ctx->set_deadline(std::chrono::system_clock::now() +
                      std::chrono::milliseconds(static_cast<long>(seconds * 1000)));
  return ctx;
}

}  // namespace sphcut::cli
