// `rehabsim fit [SCENARIO]`: the reference stage alone. Maps the scenario's
// gait profile onto the subject, fits the periodic reference with Ipopt under
// the range, velocity, acceleration and torque limits, and prints the fit
// summary with the torque margin. With --output, writes reference.csv.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/scenario_options.h"
#include "engine/reference/fit_reference.h"
#include "engine/reference/sample_reference.h"
#include "io/gait_loader.h"
#include "io/reference_csv.h"
#include "io/staged_output.h"

namespace rehab::app {

namespace {

struct FitOptions {
  ScenarioOptions scenario;
  std::string profile;      // --profile NAME: a built-in gait profile
  std::string feasibility;  // --feasibility strict|relax
  std::string output;       // folder for reference.csv; empty: none
};

void printSummary(const Scenario& s, const FitResult& fit) {
  std::printf("scenario: %s\n", s.name.c_str());
  std::printf("gait: %s at %.3g Hz (period %.3g s), load peak %.2f N\n", s.gait.profile.c_str(), s.gait.frequency_Hz,
              s.gait.period_s(), s.load.peak_N());
  std::printf("fit: %s\n", fit.feasible ? "feasible" : "INFEASIBLE");
  size_t width = 0;
  const std::vector<SummaryRow> rows = fitSummaryRows(fit.summary);
  for (const SummaryRow& row : rows) width = std::max(width, row.label.size());
  for (const SummaryRow& row : rows) {
    std::printf("  %-*s  %s\n", static_cast<int>(width), row.label.c_str(), row.value.c_str());
  }
}

int runFit(const FitOptions& o) {
  ScenarioOptions scenario_options = o.scenario;
  if (!o.profile.empty()) scenario_options.sets.push_back("gait.profile=" + o.profile);
  if (!o.feasibility.empty()) scenario_options.sets.push_back("reference.feasibility=" + o.feasibility);
  ScenarioLoad load = loadScenario(scenario_options);
  std::cerr << load.error;
  if (!load.ok) return kExitFailure;
  const Scenario& scenario = load.scenario;

  GaitProfile profile;
  try {
    // The scenario language resolves gait files to absolute paths.
    profile = io::resolveGaitProfile(scenario.gait, ".", io::gaitDataDirectory(REHABSIM_GAIT_DATA_DIR));
  } catch (const io::GaitFileError& e) {
    std::cerr << e.what() << "\n";
    return kExitFailure;
  }
  const FitResult fit = fitReference(scenario, profile);
  printSummary(scenario, fit);
  if (!fit.message.empty()) (fit.feasible ? std::cout : std::cerr) << "note: " << fit.message << "\n";
  if (!fit.feasible) {
    std::cerr << "rehabsim fit: " << scenario.name << ": no feasible reference\n";
    return kExitFailure;
  }
  if (!o.output.empty()) {
    io::StagedOutput out(o.output);
    const ReferenceSamples samples =
        sampleReference(*fit.reference, scenario.duration_s(), scenario.simulation.sample_time_s);
    out.writeText("reference.csv", io::referenceCsv(samples));
    out.commit();
    std::cout << "wrote " << (std::filesystem::path(o.output) / "reference.csv").string() << "\n";
  }
  return kExitOk;
}

}  // namespace

void addFitCommand(CLI::App& root, Action& action) {
  auto options = std::make_shared<FitOptions>();
  CLI::App* sub = root.add_subcommand(
      "fit", "Fit the scenario's reference alone (Ipopt) and print the fit summary with the torque margin");
  addScenarioOptions(*sub, options->scenario);
  sub->add_option("--profile", options->profile, "Built-in gait profile (opensim_subject01, schwartz2008_children)")
      ->check(CLI::IsMember(io::builtinGaitProfileNames()));
  sub->add_option("--feasibility", options->feasibility,
                  "strict: fail when the gait does not fit the limits; relax: shrink its amplitude until it does")
      ->check(CLI::IsMember({"strict", "relax"}));
  sub->add_option("-o,--output", options->output, "Folder to write reference.csv to");
  sub->callback([&action, options] { action = [options] { return runFit(*options); }; });
}

}  // namespace rehab::app
