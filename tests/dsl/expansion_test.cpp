// Sweeps and protocols expand to the right runs, in a fixed order, with
// unique ids; command-line overrides apply on top.
#include <gtest/gtest.h>

#include <set>

#include "test_support.h"

namespace rehab::dsl {
namespace {

using testing::loadText;
using testing::sourceDir;

TEST(Expansion, PaperFileGivesEightRunsInOrder) {
  const LoadResult r = loadScenarioFile(sourceDir() / "scenarios/paper.rehab");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  ASSERT_EQ(r.runs.size(), 8u);
  // The first sweep (frequency) varies slowest, the last (controller) fastest.
  EXPECT_EQ(r.runs[0].id, "paper_frequency-0.2hz_load-none_controller-bsmc");
  EXPECT_EQ(r.runs[1].id, "paper_frequency-0.2hz_load-none_controller-smc");
  EXPECT_EQ(r.runs[2].id, "paper_frequency-0.2hz_load-ramp_controller-bsmc");
  EXPECT_EQ(r.runs[7].id, "paper_frequency-0.5hz_load-ramp_controller-smc");
  EXPECT_EQ(r.runs[7].scenario.name, "paper [frequency = 0.5 Hz, load = ramp, controller = smc]");
  ASSERT_EQ(r.runs[2].settings.size(), 3u);
  EXPECT_EQ(r.runs[2].settings[0], std::make_pair(std::string("gait.frequency"), std::string("0.2 Hz")));
  EXPECT_EQ(r.runs[2].settings[1], std::make_pair(std::string("load"), std::string("ramp")));
  EXPECT_EQ(r.runs[2].settings[2], std::make_pair(std::string("controller"), std::string("bsmc")));
  EXPECT_EQ(r.runs[2].scenario.load.kind, LoadKind::Ramp);
  EXPECT_EQ(r.runs[1].scenario.controller.kind, ControllerKind::Smc);
  EXPECT_DOUBLE_EQ(r.runs[5].scenario.gait.frequency_Hz, 0.5);
  std::set<std::string> ids;
  for (const ScenarioRun& run : r.runs) {
    EXPECT_TRUE(run.valid);
    ids.insert(run.id);
    EXPECT_EQ(run.scenario.source_text, testing::readText(sourceDir() / "scenarios/paper.rehab"));
  }
  EXPECT_EQ(ids.size(), 8u);
}

TEST(Expansion, ProtocolSessionsTimesSweeps) {
  const LoadResult r = loadText(R"(
    scenario "plan" { load = none }
    protocol "weeks" {
      session "week 1" { gait.frequency = 0.2 Hz }
      session "week 2" { gait.frequency = 0.3 Hz  load = 10 N }
      session "week 3" { gait.frequency = 0.4 Hz  load = 20 N }
    }
    sweep controller = [bsmc, smc]
  )");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  ASSERT_EQ(r.runs.size(), 6u);
  EXPECT_EQ(r.runs[0].id, "plan_s01-week-1_controller-bsmc");
  EXPECT_EQ(r.runs[1].id, "plan_s01-week-1_controller-smc");
  EXPECT_EQ(r.runs[4].id, "plan_s03-week-3_controller-bsmc");
  EXPECT_EQ(r.runs[4].scenario.name, "plan: week 3 [controller = bsmc]");
  EXPECT_DOUBLE_EQ(r.runs[0].scenario.gait.frequency_Hz, 0.2);
  EXPECT_DOUBLE_EQ(r.runs[3].scenario.gait.frequency_Hz, 0.3);
  EXPECT_EQ(r.runs[0].scenario.load.kind, LoadKind::None);
  EXPECT_DOUBLE_EQ(r.runs[5].scenario.load.constant_N, 20.0);
  EXPECT_EQ(r.runs[3].settings.front(), std::make_pair(std::string("session"), std::string("week 2")));
}

TEST(Expansion, ProductOfThreeSweeps) {
  const LoadResult r = loadText(R"(
    sweep gait.frequency = [0.2 Hz, 0.3 Hz, 0.4 Hz]
    sweep subject.mass = [60 kg, 70 kg]
    sweep exoskeleton.muscles = [ideal, S1, E1, S2]
  )");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  EXPECT_EQ(r.runs.size(), 24u);
  EXPECT_DOUBLE_EQ(r.runs[23].scenario.subject.mass_kg, 70.0);
  EXPECT_DOUBLE_EQ(r.runs[23].scenario.gait.frequency_Hz, 0.4);
}

TEST(Expansion, TooManyRunsIsAnError) {
  // 10 x 10 x 10 x 11 = 11000 runs.
  const std::string text = "sweep gait.frequency = [0.1 Hz, 0.2 Hz, 0.3 Hz, 0.4 Hz, 0.5 Hz, 0.6 Hz, 0.7 Hz, 0.8 Hz, 0.9 Hz, 1 Hz]\n"
         "sweep subject.mass = [50 kg, 51 kg, 52 kg, 53 kg, 54 kg, 55 kg, 56 kg, 57 kg, 58 kg, 59 kg]\n"
         "sweep subject.height = [1.6 m, 1.61 m, 1.62 m, 1.63 m, 1.64 m, 1.65 m, 1.66 m, 1.67 m, 1.68 m, 1.69 m]\n"
         "sweep gait.cycles = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]\n";
  const LoadResult r = loadText(text);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.runs.empty());
  EXPECT_NE(r.formattedDiagnostics().find("expand to more than 10000 runs"), std::string::npos);
}

TEST(Expansion, BadSweepValueInvalidatesOnlyItsRuns) {
  const LoadResult r = loadText("sweep gait.frequency = [0.2 Hz, 3 Hz, 0.5 Hz]\nsweep controller = [bsmc, smc]");
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.runs.size(), 6u);
  EXPECT_TRUE(r.runs[0].valid);
  EXPECT_FALSE(r.runs[2].valid);
  EXPECT_FALSE(r.runs[3].valid);
  EXPECT_TRUE(r.runs[5].valid);
  EXPECT_EQ(r.runs[2].diagnostics.errorCount(), 1);
  EXPECT_EQ(r.diagnostics.errorCount(), 1);  // reported once, not once per run
}

TEST(Expansion, LabelsNameTheRuns) {
  const LoadResult r = loadText("sweep load = [\"light\": 10 N, \"heavy\": 40 N, 0 N -> 20 N over 5 s]");
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  ASSERT_EQ(r.runs.size(), 3u);
  EXPECT_EQ(r.runs[0].id, "test_load-light");
  EXPECT_EQ(r.runs[1].id, "test_load-heavy");
  EXPECT_EQ(r.runs[2].id, "test_load-0n-20n-over-5s");
}

TEST(Expansion, CollidingIdsAreNumbered) {
  const LoadResult r = loadText("sweep gait.frequency = [0.5 Hz, 0.5Hz]");
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.runs[0].id, "test_frequency-0.5hz");
  EXPECT_EQ(r.runs[1].id, "test_frequency-0.5hz-2");
}

TEST(Overrides, ApplyOnTopOfTheFile) {
  LoadOptions options;
  options.overrides = {"gait.frequency=0.5Hz", "controller.hip.rho = 0.05", "load=0N->10N over 2s"};
  const LoadResult r = loadText("gait { frequency = 0.2 Hz  cycles = 2 }\ncontroller { rho = 0.025 }", options);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  ASSERT_EQ(r.runs.size(), 1u);
  const Scenario& s = r.runs[0].scenario;
  EXPECT_DOUBLE_EQ(s.gait.frequency_Hz, 0.5);
  EXPECT_DOUBLE_EQ(s.gait.cycles, 2.0);
  EXPECT_DOUBLE_EQ(s.controller.gains.hip.rho, 0.05);
  EXPECT_DOUBLE_EQ(s.controller.gains.knee.rho, 0.025);
  EXPECT_EQ(s.load.kind, LoadKind::Ramp);
  EXPECT_DOUBLE_EQ(s.load.ramp_to_N, 10.0);
}

TEST(Overrides, ReplaceASweepOfTheSameKey) {
  LoadOptions options;
  options.overrides = {"gait.frequency=0.5Hz"};
  const LoadResult r = loadScenarioFile(sourceDir() / "scenarios/paper.rehab", options);
  ASSERT_TRUE(r.ok()) << r.formattedDiagnostics();
  ASSERT_EQ(r.runs.size(), 4u);
  for (const ScenarioRun& run : r.runs) EXPECT_DOUBLE_EQ(run.scenario.gait.frequency_Hz, 0.5);
  // An alias replaces the sweep too: controller.kind and controller share a slot.
  options.overrides = {"controller.kind=pid", "controller.kp=100kPa/rad"};
  const LoadResult pid = loadScenarioFile(sourceDir() / "scenarios/paper.rehab", options);
  ASSERT_TRUE(pid.ok()) << pid.formattedDiagnostics();
  EXPECT_EQ(pid.runs.size(), 4u);
  EXPECT_EQ(pid.runs[0].scenario.controller.kind, ControllerKind::Pid);
}

TEST(Overrides, MistakesAreReportedOnTheCommandLine) {
  LoadOptions options;
  options.overrides = {"gait.frequncy=0.5Hz", "subject.mass=5 m", "gait.cycles"};
  const LoadResult r = loadText("", options);
  EXPECT_EQ(r.formattedDiagnostics(),
            "<command line>:1:1: error: unknown key 'gait.frequncy'; did you mean 'gait.frequency'?\n"
            "  gait.frequncy=0.5Hz\n"
            "  ^\n"
            "<command line>:2:16: error: expected a mass (kg) for 'subject.mass', got 'm'\n"
            "  subject.mass=5 m\n"
            "                 ^\n"
            "<command line>:3:12: error: expected '=' after the key (write key=value), got the end of the file\n"
            "  gait.cycles\n"
            "             ^\n");
}

}  // namespace
}  // namespace rehab::dsl
