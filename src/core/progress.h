// Progress on stderr for long work: percent done and estimated time left, at most a few
// times a second, then cleared by done(). Thread-safe: update() may be called from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace entropic {

class ProgressReporter;

// A rate for a summary line: "1.71 M", "640.2 k" or "12 " (then the unit: "rays/s").
std::string si_rate(double per_second);

// A job that is part of a larger one (a render inside a regression suite): its progress also
// moves `parent` by `share` units of the parent's work in all, in proportion.
struct ProgressShare {
  ProgressReporter* parent = nullptr;
  long long share = 0;
};

class ProgressReporter {
 public:
  ProgressReporter(long long total_work, std::string title, bool quiet, ProgressShare share = {});
  ~ProgressReporter();
  void update(long long work = 1);
  // Blanks the progress line, if one is shown, so that other output can take its place; the
  // next update() draws it again.
  void clear_line();
  // Ends the job: the final line if a progress line was shown; the parent gets the rest of its
  // share.
  void done();
  double elapsed_seconds() const;
  long long work_done() const { return done_.load(); }

 private:
  void print(long long done_work, bool final);
  void forward(long long done_work);  // to the parent, up to its share

  long long total_;
  std::string title_;
  bool quiet_;
  std::atomic<long long> done_{0};
  ProgressShare share_;
  std::atomic<long long> forwarded_{0};  // of share_.share
  std::atomic<bool> finished_{false};
  std::chrono::steady_clock::time_point start_;
  std::atomic<long long> last_print_ms_{0};
  std::mutex print_mutex_;
  size_t shown_width_ = 0;  // characters of the progress line now on screen
};

}  // namespace entropic
