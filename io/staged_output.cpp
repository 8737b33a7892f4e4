#include "io/staged_output.h"

#include <fstream>
#include <stdexcept>

namespace rehab::io {

namespace fs = std::filesystem;

StagedOutput::StagedOutput(fs::path directory) : directory_(std::move(directory)) {}

StagedOutput::~StagedOutput() {
  if (committed_) return;
  std::error_code ignored;
  for (const std::string& name : staged_) fs::remove(directory_ / (name + ".partial"), ignored);
}

fs::path StagedOutput::stage(const std::string& file_name) {
  fs::create_directories(directory_);
  staged_.push_back(file_name);
  return directory_ / (file_name + ".partial");
}

void StagedOutput::writeText(const std::string& file_name, const std::string& text) {
  const fs::path path = stage(file_name);
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void StagedOutput::commit() {
  for (const std::string& name : staged_) {
    fs::rename(directory_ / (name + ".partial"), directory_ / name);
  }
  committed_ = true;
}

}  // namespace rehab::io
