#include "render/movie_encoder.h"

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <sstream>

namespace rehab::render {

namespace {

// A path as one single-quoted shell word.
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::filesystem::path findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::stringstream folders(path);
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(folder) / name;
    if (::access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) return candidate;
  }
  return {};
}

MovieEncoder::MovieEncoder(const std::filesystem::path& file, int width_px, int height_px, double frame_rate_Hz) {
  const std::filesystem::path ffmpeg = findOnPath("ffmpeg");
  if (ffmpeg.empty()) return;
  // Raw BGRA frames on stdin; H.264 (or ffmpeg's default MP4 codec) in
  // yuv420p, which needs even sizes, hence the pad filter.
  std::ostringstream command;
  command << shellQuoted(ffmpeg.string()) << " -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt bgra -s "
          << width_px << "x" << height_px << " -r " << frame_rate_Hz
          << " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p -movflags +faststart -f mp4 "
          << shellQuoted(file.string());
  // A dying ffmpeg must not kill this process with SIGPIPE: writes then
  // fail with EPIPE instead, and finish() reports the failure.
  previous_sigpipe_ = std::signal(SIGPIPE, SIG_IGN);
  pipe_ = ::popen(command.str().c_str(), "w");
  if (pipe_ == nullptr) std::signal(SIGPIPE, previous_sigpipe_);
}

MovieEncoder::~MovieEncoder() {
  if (pipe_ != nullptr) finish();
}

void MovieEncoder::addFrame(const Image& frame) {
  if (pipe_ == nullptr || failed_) return;
  if (std::fwrite(frame.bgra.data(), 1, frame.bgra.size(), pipe_) != frame.bgra.size()) failed_ = true;
}

bool MovieEncoder::finish() {
  if (pipe_ == nullptr) return false;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  std::signal(SIGPIPE, previous_sigpipe_);
  return !failed_ && status == 0;
}

}  // namespace rehab::render
