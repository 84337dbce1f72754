#pragma once
// Terminal progress bar for long runs. On a terminal it redraws one line in place (carriage return)
// with a bar, percent, ETA and a note, at most ~10 times a second; when the stream is not a
// terminal (logs, CI, pipes) it prints at most ten plain lines per run (each 10 %, then "done").
#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>

namespace sphcut::io {

class ProgressBar {
 public:
  /// Seconds on a monotonic clock; replaceable for tests.
  using Clock = std::function<double()>;

  /// Draws on stderr; interactive if stderr is a terminal.
  explicit ProgressBar(std::string label);
  /// Draws on `out` (which must outlive the bar); `interactive` selects the in-place bar.
  ProgressBar(std::string label, std::ostream& out, bool interactive, Clock clock = {});
  /// Calls finish() if it was not called.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Reports progress `fraction` in [0, 1] (clamped; NaN ignored) with an optional short note.
  /// Thread-safe; cheap when nothing needs drawing. Ignored after finish().
  void update(double fraction, const std::string& note = "");
  /// Draws the final state (100 %, elapsed time) and ends the line. Idempotent.
  void finish();
  /// Ends the line at the last reported fraction with `outcome` (e.g. "failed", "cancelled")
  /// instead of 100 %: a run that did not complete must not look done. Idempotent with finish().
  void abandon(const std::string& outcome);

  /// "12s", "3m05s", "2h07m": a compact duration for ETA and elapsed time; "--" if negative or NaN.
  static std::string format_duration(double seconds);

 private:
  void draw_line(double fraction, const std::string& note, bool final_line, const std::string& outcome = "done");

  std::string label_;
  std::ostream& out_;
  bool interactive_;
  Clock clock_;
  std::mutex mutex_;
  double start_s_ = 0.0, last_draw_s_ = -1.0;
  double fraction_ = 0.0;
  int next_decile_ = 1;  // plain mode: next multiple of 10 % to print
  std::size_t last_width_ = 0;
  bool finished_ = false;
};

}  // namespace sphcut::io
