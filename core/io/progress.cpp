#include "core/io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace sphcut::io {
namespace {

double steady_now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

constexpr int kBarCells = 30;
constexpr double kRedrawInterval_s = 0.1;

}  // namespace

ProgressBar::ProgressBar(std::string label)
    : ProgressBar(std::move(label), std::cerr, isatty(STDERR_FILENO) != 0) {}

ProgressBar::ProgressBar(std::string label, std::ostream& out, bool interactive, Clock clock)
    : label_(std::move(label)),
      out_(out),
      interactive_(interactive),
      clock_(clock ? std::move(clock) : steady_now_s) {
  start_s_ = clock_();
}

ProgressBar::~ProgressBar() {
  try {
    finish();
  } catch (...) {
    // Output failures at destruction are not worth a terminate().
  }
}

std::string ProgressBar::format_duration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%lds", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return buf;
}

void ProgressBar::update(double fraction, const std::string& note) {
  if (std::isnan(fraction)) return;
  std::lock_guard lock(mutex_);
  if (finished_) return;
  fraction_ = std::clamp(fraction, 0.0, 1.0);
  if (interactive_) {
    const double now = clock_();
    if (last_draw_s_ >= 0.0 && now - last_draw_s_ < kRedrawInterval_s) return;  // keep the terminal calm
    last_draw_s_ = now;
    draw_line(fraction_, note, false);
    return;
  }
  const int decile = static_cast<int>(std::floor(fraction_ * 10.0 + 1e-9));
  if (decile >= next_decile_ && decile < 10) {
    next_decile_ = decile + 1;
    draw_line(decile / 10.0, note, false);
  }
}

void ProgressBar::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw_line(1.0, "", true);
}

void ProgressBar::abandon(const std::string& outcome) {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw_line(fraction_, "", true, outcome);
}

void ProgressBar::draw_line(double fraction, const std::string& note, bool final_line, const std::string& outcome) {
  const double elapsed = clock_() - start_s_;
  const double eta = fraction > 0.01 ? elapsed * (1.0 - fraction) / fraction : NAN;
  char pct[16];
  std::snprintf(pct, sizeof pct, "%5.1f%%", 100.0 * fraction);
  std::string line;
  if (interactive_) {
    const int filled = static_cast<int>(std::lround(fraction * kBarCells));
    line = label_ + " [" + std::string(filled, '#') + std::string(kBarCells - filled, '-') + "] " + pct;
    line += final_line ? "  " + outcome + " in " + format_duration(elapsed) : "  ETA " + format_duration(eta);
    if (!note.empty()) line += "  " + note;
    const std::size_t width = line.size();
    if (width < last_width_) line += std::string(last_width_ - width, ' ');  // erase the longer old line
    last_width_ = width;
    out_ << '\r' << line << (final_line ? "\n" : "") << std::flush;
    return;
  }
  line = label_ + ": " + pct;
  line += final_line ? " " + outcome + " in " + format_duration(elapsed)
                     : " (elapsed " + format_duration(elapsed) + ", ETA " + format_duration(eta) + ")";
  if (!note.empty()) line += " " + note;
  out_ << line << '\n' << std::flush;
}

}  // namespace sphcut::io
