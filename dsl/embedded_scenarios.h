#pragma once

namespace rehab::dsl {

// Scenario files built into the program at build time (dsl/CMakeLists.txt,
// one generated source per file from embedded_scenario.cpp.in), so that the
// program runs them without the source tree and the text is the file's.

// scenarios/default.rehab: what `rehabsim run` runs without a file.
const char* embeddedDefaultScenario();
constexpr const char* kEmbeddedDefaultName = "<built-in default.rehab>";

// scenarios/paper.rehab: the paper's experiment, `rehabsim protocol paper`
// and the benchmarks.
const char* embeddedPaperScenario();
constexpr const char* kEmbeddedPaperName = "<built-in paper.rehab>";

}  // namespace rehab::dsl
