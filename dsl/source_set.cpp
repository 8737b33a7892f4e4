#include "dsl/source_set.h"

namespace rehab::dsl {

void SourceSet::add(const std::string& file, std::string text) { texts_[file] = std::move(text); }

const std::string* SourceSet::text(const std::string& file) const {
  auto it = texts_.find(file);
  return it == texts_.end() ? nullptr : &it->second;
}

std::string SourceSet::line(const std::string& file, int line) const {
  const std::string* t = text(file);
  if (!t || line < 1) return {};
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) {
    start = t->find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  std::size_t end = t->find('\n', start);
  if (end == std::string::npos) end = t->size();
  if (end > start && (*t)[end - 1] == '\r') --end;
  return t->substr(start, end - start);
}

std::string SourceSet::format(const Diagnostics& diagnostics) const {
  std::string out;
  for (const Diagnostic& d : diagnostics.all()) out += formatDiagnostic(d, line(d.location.file, d.location.line));
  return out;
}

}  // namespace rehab::dsl
