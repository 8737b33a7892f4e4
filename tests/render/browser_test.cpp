// report.html opens in headless Chromium without console errors and draws
// a non-blank page. Skipped when Chromium is not installed.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/movie_encoder.h"
#include "render/png_codec.h"
#include "render/run_visuals.h"
#include "tests/render/run_folder_fixture.h"

namespace rehab::render {
namespace {

namespace fs = std::filesystem;

TEST(ReportInBrowser, OpensWithoutConsoleErrorsAndIsNotBlank) {
  fs::path chromium = findOnPath("chromium");
  if (chromium.empty()) chromium = findOnPath("chromium-browser");
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/install_deps.sh installs it)";

  testing::ScratchFolder scratch;
  const RunRecord r = testing::syntheticRun(3.0);
  testing::writeRunFolder(scratch.path(), r, testing::syntheticMetrics(r), "scenario \"browser\" {}\n");
  {
    RunVisualsInput in;
    in.record = r;
    in.metrics = testing::syntheticMetrics(r);
    in.scenario_text = "scenario \"browser\" {}\n";
    in.output.report = true;
    in.output.plots = true;
    io::StagedOutput out(scratch.path());
    writeRunVisuals(in, out);
    out.commit();
  }
  const fs::path screenshot = scratch.path() / "screenshot.png";
  const fs::path log = scratch.path() / "chromium.log";
  const fs::path profile = scratch.path() / "profile";
  const std::string command =
      "timeout 120 '" + chromium.string() +
      "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --disable-extensions --hide-scrollbars "
      "--enable-logging=stderr --v=0 --user-data-dir='" + profile.string() +
      "' --window-size=1000,1400 --screenshot='" + screenshot.string() + "' 'file://" +
      (scratch.path() / "report.html").string() + "' >'" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  const std::string output = testing::readText(log);
  ASSERT_EQ(status, 0) << output;
  EXPECT_EQ(output.find("Uncaught"), std::string::npos) << output;
  // Chromium logs every console message of the page as "...:CONSOLE:<line>]"
  // (INFO for console.log, ERROR for errors); the report has none.
  EXPECT_EQ(output.find(":CONSOLE"), std::string::npos) << output;

  const Image shot = readPng(screenshot);
  ASSERT_EQ(shot.width, 1000);
  // Non-blank: the grey levels vary (text, tables, plots on white).
  double sum = 0, sum2 = 0;
  int dark = 0;
  const std::size_t n = shot.bgra.size() / 4;
  for (std::size_t i = 0; i < shot.bgra.size(); i += 4) {
    const double grey = (shot.bgra[i] + shot.bgra[i + 1] + shot.bgra[i + 2]) / 3.0;
    sum += grey;
    sum2 += grey * grey;
    dark += grey < 100;
  }
  const double variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_GT(variance, 200.0);
  EXPECT_GT(dark, 2000);
}

}  // namespace
}  // namespace rehab::render
