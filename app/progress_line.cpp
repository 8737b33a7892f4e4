#include "app/progress_line.h"

#include <algorithm>
#include <cmath>

namespace rehab::app {

ProgressLine::ProgressLine(std::ostream& out, std::string label, bool interactive)
    : out_(out), label_(std::move(label)), interactive_(interactive) {}

void ProgressLine::update(double fraction) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  const int percent = static_cast<int>(std::floor(100.0 * std::clamp(fraction, 0.0, 1.0)));
  if (percent == last_percent_) return;
  if (interactive_) {
    const auto now = std::chrono::steady_clock::now();
    if (percent < 100 && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    out_ << "\r" << label_ << " [" << std::string(filled, '#') << std::string(kWidth - filled, ' ') << "] "
         << percent << " %" << std::flush;
  } else if (percent / 25 != last_percent_ / 25) {
    out_ << label_ << ": " << (percent / 25) * 25 << " %\n" << std::flush;
  }
  last_percent_ = percent;
}

void ProgressLine::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (interactive_ && last_percent_ >= 0) out_ << "\r" << std::string(label_.size() + 45, ' ') << "\r" << std::flush;
}

}  // namespace rehab::app
