#pragma once
// Bounded job queue with a worker pool. Every accepted job is a row in the Store before the
// caller hears of it; state changes are written through, so kill -9 loses nothing that was
// acknowledged. Cancellation is cooperative (a flag the run polls).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/orthogonal_runner.hpp"
#include "server/store.hpp"

namespace sphcut::server {

struct QueueOptions {
  int workers = 1;                  // jobs run at once
  int threads_per_job = 1;          // OpenMP threads each job may use
  std::size_t max_queued = 64;      // queued (not running) jobs before RESOURCE_EXHAUSTED
  int max_attempts = 2;             // runs of one job across restarts before it is marked FAILED
  int progress_write_interval_ms = 500;  // progress reaches SQLite at most this often
};

class JobQueue {
 public:
  /// Runs one job to completion, filling its result; throws on failure or cancel.
  using Execute = std::function<void(v1::Job& job, const RunContext& ctx)>;

  JobQueue(Store& store, Execute execute, QueueOptions options);
  ~JobQueue();

  /// Recovers what a previous process left (RUNNING -> re-queued, or FAILED after
  /// max_attempts), re-enqueues QUEUED jobs in submission order, then starts the workers.
  void start();
  /// Stops the workers; running jobs are interrupted and go back to QUEUED for the next start.
  void stop();

  /// Stores and enqueues `job` (state QUEUED). A known `request_id` returns the existing job
  /// unchanged (InvalidArgument when its spec differs). Throws QueueFull when max_queued jobs wait.
  v1::Job submit(v1::Job job, const std::string& request_id, const std::string& spec_hash);
  /// Stores an already finished job (e.g. a cache hit), not queued.
  v1::Job record_finished(v1::Job job, const std::string& request_id, const std::string& spec_hash);
  /// The stored job with its live progress. Throws NotFound.
  v1::Job get(std::int64_t id);
  /// Queued: cancelled at once. Running: cancel requested (state changes when the run stops).
  v1::Job cancel(std::int64_t id);

  /// Change counter: increases on every job change (state or progress).
  std::uint64_t changes() const { return changes_.load(); }
  /// Blocks until changes() != seen or `timeout` passes; returns changes().
  std::uint64_t wait_change(std::uint64_t seen, std::chrono::milliseconds timeout);

 private:
  struct Live {
    double progress = 0;
    std::string note;
    std::chrono::steady_clock::time_point written;
    std::shared_ptr<std::atomic<bool>> cancel;
  };
  void worker_loop();
  void run_one(std::int64_t id);
  void report_progress(std::int64_t id, double fraction, const std::string& note);
  void notify();

  Store& store_;
  Execute execute_;
  QueueOptions options_;
  std::mutex mutex_;
  std::condition_variable work_cv_;
  std::deque<std::int64_t> queued_;
  std::map<std::int64_t, Live> running_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> changes_{0};
  std::mutex change_mutex_;
  std::condition_variable change_cv_;
};

/// True for SUCCEEDED, FAILED, CANCELLED.
bool is_terminal(v1::JobState state);

/// Throws InvalidArgument("request_id") unless `requested` asks for what `known` (the job stored
/// under `request_id`) was created with: the same spec, solver.threads aside (a resource, not
/// what the job computes). A retry must not silently return a job of other settings.
void require_same_request(const v1::Job& known, const v1::Job& requested, const std::string& request_id);

}  // namespace sphcut::server
