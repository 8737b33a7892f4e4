#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace rehab::io {

// Writes a set of result files so that none is left half-written: each file
// is written to "<name>.partial" in the target folder, and commit() renames
// them all to their final names once every one is complete. A StagedOutput
// destroyed without commit() removes its partial files.
class StagedOutput {
 public:
  explicit StagedOutput(std::filesystem::path directory);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  // Path to write `file_name` to now (the partial name). Creates the folder.
  std::filesystem::path stage(const std::string& file_name);
  // Writes text to a staged file in one go; throws std::runtime_error on failure.
  void writeText(const std::string& file_name, const std::string& text);
  void commit();
  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
  std::vector<std::string> staged_;
  bool committed_ = false;
};

}  // namespace rehab::io
