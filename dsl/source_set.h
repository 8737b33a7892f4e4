#pragma once
#include <map>
#include <string>
#include <vector>

#include "dsl/diagnostic.h"

namespace rehab::dsl {

// The texts diagnostics point into, by the file name they carry, so that each
// diagnostic can be printed with its source line.
class SourceSet {
 public:
  void add(const std::string& file, std::string text);
  const std::string* text(const std::string& file) const;
  // Line `line` (1-based) of `file` without its line break; empty if unknown.
  std::string line(const std::string& file, int line) const;
  // Every diagnostic through formatDiagnostic, in order.
  std::string format(const Diagnostics& diagnostics) const;

 private:
  std::map<std::string, std::string> texts_;
};

}  // namespace rehab::dsl
