#include "app/batch_progress.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace rehab::app {

namespace {

constexpr int kBarWidth = 30;
constexpr int kBarLineWidth = kBarWidth + 50;  // what one clear must cover

std::string seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f s", s);
  return buffer;
}

}  // namespace

BatchProgress::BatchProgress(std::ostream& out, std::size_t run_count, bool interactive)
    : out_(out), interactive_(interactive), fraction_(run_count, 0.0) {}

void BatchProgress::update(std::size_t slot, double fraction) {
  if (!interactive_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  fraction_.at(slot) = std::clamp(fraction, 0.0, 1.0);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  drawBar();
}

void BatchProgress::finished(std::size_t slot, const std::string& name, Outcome outcome, const std::string& reason,
                             double run_seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  fraction_.at(slot) = 1.0;
  ++done_;
  if (outcome == Outcome::Failed) ++failed_;
  const std::string count = "[" + std::to_string(done_) + "/" + std::to_string(fraction_.size()) + "] ";
  std::string line;
  switch (outcome) {
    case Outcome::Ok: line = name + ": ok (" + seconds(run_seconds) + ")"; break;
    case Outcome::Failed: line = name + ": FAILED: " + reason; break;
    case Outcome::Skipped: line = name + ": complete, skipped (--resume)"; break;
  }
  if (!interactive_) {
    out_ << count << line << "\n" << std::flush;
    return;
  }
  // On a terminal only failures get a line of their own; the bar says the rest.
  if (outcome == Outcome::Failed) {
    out_ << "\r" << std::string(kBarLineWidth, ' ') << "\r" << count << line << "\n";
    bar_shown_ = false;
  }
  last_draw_ = std::chrono::steady_clock::now();
  drawBar();
}

void BatchProgress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (interactive_ && bar_shown_) out_ << "\r" << std::string(kBarLineWidth, ' ') << "\r" << std::flush;
  bar_shown_ = false;
}

void BatchProgress::drawBar() {
  const double total = fraction_.empty() ? 1.0 : static_cast<double>(fraction_.size());
  const double fraction = std::accumulate(fraction_.begin(), fraction_.end(), 0.0) / total;
  const int filled = static_cast<int>(fraction * kBarWidth);
  out_ << "\rbatch [" << std::string(filled, '#') << std::string(kBarWidth - filled, ' ') << "] "
       << static_cast<int>(100.0 * fraction) << " %  " << done_ << "/" << fraction_.size() << " runs";
  if (failed_ > 0) out_ << ", " << failed_ << " failed";
  out_ << std::flush;
  bar_shown_ = true;
}

}  // namespace rehab::app
