#pragma once
#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace rehab::app {

// Progress of a long run on one line of a terminal ("name [#####    ] 42 %"),
// redrawn in place; when the stream is not a terminal, a plain line every
// 25 %. Thread-safe.
class ProgressLine {
 public:
  ProgressLine(std::ostream& out, std::string label, bool interactive);
  void update(double fraction);
  void finish();

 private:
  std::ostream& out_;
  std::string label_;
  bool interactive_;
  int last_percent_ = -1;
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_draw_{};
  std::mutex mutex_;
};

}  // namespace rehab::app
