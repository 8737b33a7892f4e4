#pragma once

namespace rehab::dsl {

// The text of scenarios/default.rehab, built into the program at build time
// (dsl/CMakeLists.txt): what `rehabsim run` runs without a file.
const char* embeddedDefaultScenario();

// The name it goes by in diagnostics.
constexpr const char* kEmbeddedDefaultName = "<built-in default.rehab>";

}  // namespace rehab::dsl
