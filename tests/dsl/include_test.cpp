// include: paths relative to the including file, later settings override
// included ones, cycles and unreadable files are errors.
#include <gtest/gtest.h>

#include <map>

#include "test_support.h"

namespace rehab::dsl {
namespace {

namespace fs = std::filesystem;

// A file system in memory, so the tests need no files on disk.
LoadOptions virtualFiles(const std::map<std::string, std::string>& files) {
  LoadOptions options;
  options.read_file = [files](const fs::path& p) -> std::optional<std::string> {
    auto it = files.find(p.lexically_normal().generic_string());
    if (it == files.end()) return std::nullopt;
    return it->second;
  };
  return options;
}

TEST(Include, RelativeToTheIncludingFile) {
  const LoadOptions options = virtualFiles({
      {"plans/main.rehab", "include \"common/subject.rehab\"\ngait.frequency = 0.3 Hz"},
      {"plans/common/subject.rehab", "include \"../../shared/exo.rehab\"\nsubject.mass = 82 kg"},
      {"shared/exo.rehab", "exoskeleton { setup = worn  hip.muscles_per_side = 4 }"},
  });
  const LoadResult r = loadScenarioFile("plans/main.rehab", options);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  ASSERT_EQ(r.runs.size(), 1u);
  const Scenario& s = r.runs[0].scenario;
  EXPECT_DOUBLE_EQ(s.subject.mass_kg, 82.0);
  EXPECT_EQ(s.exoskeleton.setup, Setup::Worn);
  EXPECT_EQ(s.exoskeleton.actuators.hip.muscles_per_side, 4);
  EXPECT_DOUBLE_EQ(s.gait.frequency_Hz, 0.3);
  EXPECT_EQ(r.runs[0].id, "main");
  // Diagnostics name included files by their path from the main file's folder.
  EXPECT_NE(r.sources.text("plans/common/subject.rehab"), nullptr);
  EXPECT_NE(r.sources.text("shared/exo.rehab"), nullptr);
}

TEST(Include, LaterSettingsOverrideIncludedOnes) {
  const LoadOptions options = virtualFiles({
      {"a.rehab", "subject.mass = 60 kg\ninclude \"b.rehab\"\ngait.cycles = 4"},
      {"b.rehab", "subject.mass = 80 kg\ngait.cycles = 2"},
  });
  const LoadResult r = loadScenarioFile("a.rehab", options);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  // In file order: a's 60 kg, then b's 80 kg; a's 4 cycles after b's 2.
  EXPECT_DOUBLE_EQ(r.runs[0].scenario.subject.mass_kg, 80.0);
  EXPECT_DOUBLE_EQ(r.runs[0].scenario.gait.cycles, 4.0);
}

TEST(Include, SameFileTwiceIsNoCycle) {
  const LoadOptions options = virtualFiles({
      {"a.rehab", "include \"b.rehab\"\ninclude \"c.rehab\""},
      {"b.rehab", "include \"d.rehab\""},
      {"c.rehab", "include \"d.rehab\""},
      {"d.rehab", "subject.mass = 65 kg"},
  });
  const LoadResult r = loadScenarioFile("a.rehab", options);
  EXPECT_TRUE(r.ok()) << r.formattedDiagnostics();
}

TEST(Include, CycleIsReportedWithItsChain) {
  const LoadOptions options = virtualFiles({
      {"a.rehab", "include \"sub/b.rehab\""},
      {"sub/b.rehab", "include \"../a.rehab\""},
  });
  const LoadResult r = loadScenarioFile("a.rehab", options);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.formattedDiagnostics(),
            "sub/b.rehab:1:9: error: include cycle: a.rehab -> sub/b.rehab -> a.rehab\n"
            "  include \"../a.rehab\"\n"
            "          ^\n");
}

TEST(Include, SelfInclude) {
  const LoadOptions options = virtualFiles({{"a.rehab", "include \"a.rehab\""}});
  const LoadResult r = loadScenarioFile("a.rehab", options);
  EXPECT_EQ(r.diagnostics.errorCount(), 1);
  EXPECT_NE(r.formattedDiagnostics().find("include cycle: a.rehab -> a.rehab"), std::string::npos);
}

TEST(Include, MissingFile) {
  const LoadOptions options = virtualFiles({{"a.rehab", "gait.cycles = 2\ninclude \"nope.rehab\""}});
  const LoadResult r = loadScenarioFile("a.rehab", options);
  EXPECT_EQ(r.diagnostics.errorCount(), 1);
  EXPECT_NE(r.formattedDiagnostics().find("a.rehab:2:9: error: cannot read included file 'nope.rehab'"),
            std::string::npos);
}

TEST(Include, OnDiskWithTheRealFiles) {
  const fs::path examples = testing::sourceDir() / "scenarios/examples";
  const LoadResult r = loadScenarioFile(examples / "progressive_protocol.rehab");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  ASSERT_EQ(r.runs.size(), 5u);
  EXPECT_DOUBLE_EQ(r.runs[0].scenario.subject.mass_kg, 60.0);  // common/subject_60kg.rehab
  EXPECT_NE(r.sources.text((examples / "common/bench_exoskeleton.rehab").generic_string()), nullptr);
  EXPECT_NEAR(r.runs[4].scenario.load.ramp_to_N, 48.3, 1e-9);  // rated at 60 kg
}

TEST(Include, MainFileThatCannotBeRead) {
  const LoadResult r = loadScenarioFile("/no/such/dir/x.rehab");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.formattedDiagnostics(), "/no/such/dir/x.rehab: error: cannot read the file\n");
}

}  // namespace
}  // namespace rehab::dsl

namespace rehab::dsl {
namespace {

TEST(Include, FanOutIsBounded) {
  // Every file includes two further files: without a bound, 2^32 reads.
  LoadOptions options;
  int reads = 0;
  options.read_file = [&reads](const std::filesystem::path&) -> std::optional<std::string> {
    ++reads;
    return std::string("include \"a/x.rehab\"\ninclude \"b/x.rehab\"\n");
  };
  const LoadResult r = loadScenarioFile("x.rehab", options);
  EXPECT_FALSE(r.ok());
  EXPECT_LE(reads, 258);
  EXPECT_NE(r.formattedDiagnostics().find("more than 256 includes"), std::string::npos);
}

}  // namespace
}  // namespace rehab::dsl
