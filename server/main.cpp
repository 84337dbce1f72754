// sphcutd: the sphcut gRPC service. SPH jobs on a worker pool, coefficient cache, predictions.
//   sphcutd --listen 0.0.0.0:50051 --data-dir /var/lib/sphcut --workers 2 --threads-per-job 4
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <string>

#include "client/decimal_options.hpp"
#include "client/flag_name.hpp"
#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "server/service_host.hpp"

int main(int argc, char** argv) {
  // 1. Options.
  sphcut::server::ServerOptions options;
  CLI::App app{"sphcutd: sphcut gRPC service"};
  app.set_version_flag("--version", std::string("sphcutd ") + sphcut::kVersion);
  app.add_option("--listen", options.listen,
                 "HOST:PORT to serve on: HOST a name, an IPv4 address or [IPv6]; PORT in [0, 65535], 0 = any "
                 "free port")
      ->capture_default_str();
  app.add_option("--data-dir", options.data_dir,
                 "directory for the SQLite store and HDF5 results (made if missing)")
      ->capture_default_str();
  app.add_option("--workers", options.workers, "SPH jobs run at once, in [1, 256]")->capture_default_str();
  app.add_option(
         "--threads-per-job", options.threads_per_job,
         "threads per SPH job, in [1, 1024] (a characterization runs that many of its runs at once, one "
         "OpenMP thread each)")
      ->capture_default_str();
  app.add_option("--max-queued", options.max_queued,
                 "jobs that may wait for a worker before a new one gets RESOURCE_EXHAUSTED, in [1, 1000000]")
      ->capture_default_str();
  app.add_option("--runner", options.runner, "orthogonal runner: sph | synthetic (test double)")->capture_default_str();
  auto* synthetic_run_ms =
      app.add_option("--synthetic-run-ms", options.synthetic_run_ms,
                     "with --runner synthetic: wall time of one synthetic run, in [0, 3600000]")
          ->capture_default_str();
  sphcut::cli::require_decimal_numbers(app);  // "--workers 010" is ten workers, "0x2" refused
  if (const auto problem = sphcut::cli::empty_value_problem(argc, argv)) {  // as sphcut does
    std::cerr << "sphcutd: invalid argument " << *problem << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ValidationError& e) {  // a value's check (decimal_options.hpp): "--flag: why"
    std::cerr << "sphcutd: invalid argument " << e.what() << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // help, version, or the parser's message naming the flag
    return code == 0 ? 0 : 2;      // bad input: the exit code of the other checks
  }
  if (options.listen.empty()) {  // the daemon serves a port; only the CLI's embedded service has none
    std::cerr << "sphcutd: invalid argument --listen: must be HOST:PORT, got ''\n";
    return 2;
  }
  if (synthetic_run_ms->count() > 0 && options.runner != "synthetic") {  // it would be ignored unsaid
    std::cerr
        << "sphcutd: invalid argument --synthetic-run-ms: applies to --runner synthetic only, got --runner "
        << options.runner << "\n";
    return 2;
  }

  spdlog::set_default_logger(spdlog::stderr_color_mt("sphcutd"));  // stdout carries only the port line
  std::signal(SIGPIPE, SIG_IGN);

  // 2. Block SIGTERM/SIGINT in every thread; this thread waits for them below.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  // 3. Start (store, recovery, queue, services, health, reflection), announce the port.
  try {
    sphcut::server::ServiceHost host(options);
    std::cout << "sphcutd listening on port " << host.port() << std::endl;  // tests read this line

    // 4. Wait for a signal, then shut down cleanly (running jobs are re-queued, not lost).
    int received = 0;
    sigwait(&signals, &received);
    spdlog::info("signal {} received, shutting down", received);
    host.shutdown();
  } catch (const sphcut::InvalidArgument& e) {  // the options' checks: bad input, named as typed
    std::cerr << "sphcutd: invalid argument " << sphcut::cli::dashed_flag(e.field()) << ": " << e.message()
              << "\n";
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("sphcutd: {}", e.what());
    return 1;
  }
  return 0;
}
