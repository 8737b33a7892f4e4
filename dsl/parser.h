#pragma once
#include <string>

#include "dsl/ast.h"
#include "dsl/diagnostic.h"

namespace rehab::dsl {

// Parses one scenario file (grammar: dsl/GRAMMAR.md). Syntax errors become
// diagnostics; after one, the parser skips to the next line that can start an
// entry, so independent mistakes are all reported in one run. Never throws
// for any input.
FileSyntax parseFile(const std::string& text, const std::string& file, Diagnostics& diagnostics);

// Parses one command-line override "key.path=value" (value as in a file).
// `file` and `line` place its diagnostics. False on a syntax error.
bool parseOverride(const std::string& text, const std::string& file, int line, Diagnostics& diagnostics,
                   KeyPath& path, Value& value);

}  // namespace rehab::dsl
