#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "dsl/diagnostic.h"
#include "dsl/document.h"
#include "dsl/source_set.h"

namespace rehab::dsl {

// Reads a file's text for `include`; nullopt when it cannot be read.
using FileReader = std::function<std::optional<std::string>(const std::filesystem::path&)>;

// Parses `text` (shown as `display_name` in diagnostics; `path` is where it
// lives, for resolving includes), reads its includes recursively (relative
// to the including file; cycles and unreadable files are errors), and
// flattens everything into a Document. Every text read is added to `sources`.
Document flattenScenario(const std::string& text, const std::string& display_name, const std::filesystem::path& path,
                         const FileReader& reader, Diagnostics& diagnostics, SourceSet& sources);

}  // namespace rehab::dsl
