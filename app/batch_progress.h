#pragma once
#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace rehab::app {

// Progress of a batch, called from the worker threads (thread-safe).
// On a terminal: one bar redrawn in place (at most 10 times a second), the
// simulated fraction of all runs together, with failures printed above it
// as they happen. Otherwise: one plain line per finished run,
//   [3/8] paper/paper-frequency-0.2hz: ok (1.2 s)
class BatchProgress {
 public:
  BatchProgress(std::ostream& out, std::size_t run_count, bool interactive);
  // Simulated fraction 0..1 of the run in `slot` (0 .. run_count-1).
  void update(std::size_t slot, double fraction);
  enum class Outcome { Ok, Failed, Skipped };
  void finished(std::size_t slot, const std::string& name, Outcome outcome, const std::string& reason,
                double seconds);
  void finish();  // clears the bar

 private:
  void drawBar();  // mutex held

  std::ostream& out_;
  bool interactive_;
  std::vector<double> fraction_;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
  bool bar_shown_ = false;
  std::chrono::steady_clock::time_point last_draw_{};
  std::mutex mutex_;
};

}  // namespace rehab::app
