#include "dsl/diagnostic.h"

namespace rehab::dsl {

void Diagnostics::error(const SourceLocation& where, std::string message) {
  diagnostics_.push_back({Severity::Error, where, std::move(message)});
  ++error_count_;
}

void Diagnostics::warning(const SourceLocation& where, std::string message) {
  diagnostics_.push_back({Severity::Warning, where, std::move(message)});
  ++warning_count_;
}

void Diagnostics::note(const SourceLocation& where, std::string message) {
  diagnostics_.push_back({Severity::Note, where, std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  for (const Diagnostic& d : other.diagnostics_) diagnostics_.push_back(d);
  error_count_ += other.error_count_;
  warning_count_ += other.warning_count_;
}

namespace {
const char* label(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}
}  // namespace

std::string formatDiagnostic(const Diagnostic& d, const std::string& source_line) {
  // Line 0 is a diagnostic about a whole file (e.g. one that cannot be read).
  const std::string place = d.location.line > 0 ? d.location.file + ":" + std::to_string(d.location.line) + ":" +
                                                      std::to_string(d.location.column)
                                                : d.location.file;
  std::string out = place + ": " + label(d.severity) + ": " + d.message + "\n";
  if (!source_line.empty()) {
    out += "  " + source_line + "\n  ";
    // Keep tabs so the caret lines up under the same column.
    for (int i = 1; i < d.location.column && i - 1 < static_cast<int>(source_line.size()); ++i) {
      out += source_line[static_cast<std::size_t>(i - 1)] == '\t' ? '\t' : ' ';
    }
    out += "^\n";
  }
  return out;
}

}  // namespace rehab::dsl
