// libFuzzer target: the whole scenario front end (lexer, parser, includes,
// checker, expansion, diagnostic formatting) on arbitrary bytes. Built with
// clang by tests/dsl/tests.cmake; any crash, sanitizer report or hang fails.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dsl/load_scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rehab::dsl::LoadOptions options;
  // Every include reads the input itself, so include chains, cycles and the
  // include limits are exercised without touching the file system.
  options.read_file = [&text](const std::filesystem::path&) { return std::optional<std::string>(text); };
  // The first line doubles as a command-line override.
  options.overrides.push_back(text.substr(0, text.find('\n')));
  const rehab::dsl::LoadResult result = rehab::dsl::loadScenarioText(text, "fuzz.rehab", "/nonexistent", options);
  const std::string printed = result.formattedDiagnostics();
  return printed.empty() && !result.ok() ? 1 : 0;
}
