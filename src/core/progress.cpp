#include "core/progress.h"

#include <fmt/core.h>

#include <cstdio>

namespace entropic {

namespace {
std::string format_duration(double s) {
  if (s < 60) return fmt::format("{:.1f}s", s);
  int m = int(s / 60);
  if (m < 60) return fmt::format("{}m{:02d}s", m, int(s) % 60);
  return fmt::format("{}h{:02d}m", m / 60, m % 60);
}
}  // namespace

ProgressReporter::ProgressReporter(long long total_work, std::string title, bool quiet,
                                   ProgressShare share)
    : total_(std::max(1LL, total_work)), title_(std::move(title)), quiet_(quiet), share_(share),
      start_(std::chrono::steady_clock::now()) {}

ProgressReporter::~ProgressReporter() { done(); }

double ProgressReporter::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressReporter::update(long long work) {
  long long now_done = done_.fetch_add(work) + work;
  if (share_.parent) forward(now_done);
  if (quiet_) return;
  long long ms = (long long)(elapsed_seconds() * 1000);
  long long last = last_print_ms_.load();
  // At most four updates a second, and none in the first half second (short renders stay quiet).
  if (ms < 500 || ms - last < 250) return;
  if (!last_print_ms_.compare_exchange_strong(last, ms)) return;
  print(now_done, false);
}

void ProgressReporter::print(long long done_work, bool final) {
  std::lock_guard lock(print_mutex_);
  double frac = double(done_work) / total_;
  double elapsed = elapsed_seconds();
  if (final) {
    fmt::print(stderr, "\r{}: 100.0% ({})          \n", title_, format_duration(elapsed));
    shown_width_ = 0;
  } else {
    double eta = frac > 0 ? elapsed * (1 - frac) / frac : 0;
    const std::string line = fmt::format("{}: {:5.1f}% ({} elapsed, ETA {})   ", title_,
                                         100 * frac, format_duration(elapsed),
                                         format_duration(eta));
    fmt::print(stderr, "\r{}", line);
    shown_width_ = line.size();
  }
  std::fflush(stderr);
}

void ProgressReporter::clear_line() {
  std::lock_guard lock(print_mutex_);
  if (shown_width_ == 0) return;
  fmt::print(stderr, "\r{:{}}\r", "", shown_width_);
  std::fflush(stderr);
  shown_width_ = 0;
}

void ProgressReporter::forward(long long done_work) {
  const long long target =
      std::min(share_.share, (long long)(double(share_.share) * double(done_work) / double(total_)));
  long long previous = forwarded_.load();
  while (target > previous && !forwarded_.compare_exchange_weak(previous, target)) {
  }
  if (target > previous) share_.parent->update(target - previous);
}

void ProgressReporter::done() {
  if (finished_.exchange(true)) return;
  if (share_.parent) forward(total_);
  // Only close the line if something was printed.
  if (!quiet_ && last_print_ms_.load() > 0) print(total_, true);
}

std::string si_rate(double per_second) {
  if (per_second >= 1e6) return fmt::format("{:.2f} M", per_second / 1e6);
  if (per_second >= 1e3) return fmt::format("{:.1f} k", per_second / 1e3);
  return fmt::format("{:.0f} ", per_second);
}

}  // namespace entropic
