#pragma once
// The whole content of a file, byte for byte ("" when it cannot be read: the
// test's own assertions on the text then fail).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rehab::testing {

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace rehab::testing
