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
  // The first includes read the input itself, so include chains and cycles
  // are exercised without touching the file system; later ones fail (the
  // library's own include limits are tested by the unit tests), which keeps
  // a self-including input cheap enough for many runs per second.
  int reads = 0;
  options.read_file = [&text, &reads](const std::filesystem::path&) -> std::optional<std::string> {
    if (++reads > 8) return std::nullopt;
    return text;
  };
  // The first line doubles as a command-line override.
  options.overrides.push_back(text.substr(0, text.find('\n')));
  const rehab::dsl::LoadResult result = rehab::dsl::loadScenarioText(text, "fuzz.rehab", "/nonexistent", options);
  const std::string printed = result.formattedDiagnostics();
  return printed.empty() && !result.ok() ? 1 : 0;
}
