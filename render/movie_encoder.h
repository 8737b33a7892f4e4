#pragma once
#include <cstdio>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace rehab::render {

// The first executable `name` in the folders of $PATH; empty when none.
std::filesystem::path findOnPath(const std::string& name);

// Assembles an MP4 from frames by piping them, raw, into the `ffmpeg`
// program when it is on $PATH. Optional by design: without ffmpeg, or when
// it fails, ok() / finish() say so and nothing else happens.
class MovieEncoder {
 public:
  MovieEncoder(const std::filesystem::path& file, int width_px, int height_px, double frame_rate_Hz);
  ~MovieEncoder();
  MovieEncoder(const MovieEncoder&) = delete;
  MovieEncoder& operator=(const MovieEncoder&) = delete;

  bool ok() const { return pipe_ != nullptr; }
  void addFrame(const Image& frame);
  // Closes the pipe; true when ffmpeg wrote the file.
  bool finish();

 private:
  std::FILE* pipe_ = nullptr;
  bool failed_ = false;
  void (*previous_sigpipe_)(int) = nullptr;
};

}  // namespace rehab::render
