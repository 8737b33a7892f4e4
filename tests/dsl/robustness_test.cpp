// Whatever the input, loading reports diagnostics and never crashes, hangs or
// throws; the parser keeps places of things for diagnostics.
#include <gtest/gtest.h>

#include <random>

#include "dsl/parser.h"
#include "test_support.h"

namespace rehab::dsl {
namespace {

using testing::loadText;

TEST(Robustness, DeepNestingIsAnErrorNotAStackOverflow) {
  const std::string lists = "load.steps = " + std::string(100000, '[');
  const LoadResult a = loadText(lists);
  EXPECT_FALSE(a.ok());
  EXPECT_NE(a.formattedDiagnostics().find("nesting is too deep"), std::string::npos);
  std::string sections;
  for (int i = 0; i < 20000; ++i) sections += "gait {";
  EXPECT_FALSE(loadText(sections).ok());
}

TEST(Robustness, RandomBytesAndTokenSoup) {
  std::mt19937 random(12345);
  const std::vector<std::string> pieces = {"gait",  "{",  "}",   "[",  "]",    "=",  "..",    "->",  "over", "at",
                                           "0.2",   "Hz", "-",   "\"", "x\"",  ",",  "sweep", "protocol",
                                           "session", "include", "scenario", "load", "rated", "/", "*", "^", "%",
                                           "\n", "#", ":", "1e400", "kPa", "controller", "bsmc", "."};
  for (int round = 0; round < 300; ++round) {
    std::string text;
    const int n = static_cast<int>(random() % 60);
    for (int i = 0; i < n; ++i) {
      if (random() % 7 == 0) {
        text += static_cast<char>(random() % 256);
      } else {
        text += pieces[random() % pieces.size()] + " ";
      }
    }
    LoadResult r;
    EXPECT_NO_THROW(r = loadText(text)) << text;
    // Formatting every diagnostic must work too (columns past line ends etc.).
    EXPECT_NO_THROW((void)r.formattedDiagnostics());
  }
}

TEST(Robustness, SyntaxRecoveryFindsLaterErrors) {
  const LoadResult r = loadText("gait { frequency = = 2 }\nsubject { mass = 70 }\nload { constant = [ }\n");
  EXPECT_EQ(r.diagnostics.errorCount(), 3) << r.formattedDiagnostics();
}

TEST(Parser, KeepsPlacesAndStructure) {
  Diagnostics d;
  const FileSyntax f = parseFile("scenario \"s\" {\n  gait { hip.range = -13.5 deg .. 16.5 deg }\n"
                                 "  controller bsmc { rho = 0.025 }\n}\n", "f.rehab", d);
  ASSERT_FALSE(d.hasErrors());
  ASSERT_EQ(f.items.size(), 1u);
  const Item& scenario = f.items[0];
  EXPECT_EQ(scenario.kind, ItemKind::Scenario);
  EXPECT_EQ(scenario.label, "s");
  ASSERT_EQ(scenario.items.size(), 2u);
  const Item& gait = scenario.items[0];
  EXPECT_EQ(gait.kind, ItemKind::Section);
  ASSERT_EQ(gait.items.size(), 1u);
  const Item& range = gait.items[0];
  EXPECT_EQ(range.path.text(), "hip.range");
  EXPECT_EQ(range.location.line, 2);
  EXPECT_EQ(range.location.column, 10);
  EXPECT_EQ(range.value.kind, ValueKind::Range);
  EXPECT_EQ(range.value.source, "-13.5 deg .. 16.5 deg");
  EXPECT_DOUBLE_EQ(range.value.items[0].number, -13.5);
  EXPECT_EQ(range.value.items[1].unit.text, "deg");
  EXPECT_EQ(range.value.items[1].location.column, 35);
  const Item& controller = scenario.items[1];
  EXPECT_TRUE(controller.has_label);
  EXPECT_EQ(controller.label, "bsmc");
  EXPECT_EQ(controller.label_location.column, 14);
}

TEST(Parser, NumbersAndUnits) {
  Diagnostics d;
  const FileSyntax f = parseFile("a = 0..5\nb = 1e-3 N*s/mm/kPa\nc = 2.5e+2\nd = 5 e\n", "f.rehab", d);
  ASSERT_EQ(f.items.size(), 4u) << d.errorCount();
  EXPECT_EQ(f.items[0].value.kind, ValueKind::Range);
  const Value& b = f.items[1].value;
  EXPECT_DOUBLE_EQ(b.number, 1e-3);
  ASSERT_EQ(b.unit.factors.size(), 4u);
  EXPECT_EQ(b.unit.factors[1].symbol, "s");
  EXPECT_EQ(b.unit.factors[1].power, 1);
  EXPECT_EQ(b.unit.factors[2].power, -1);
  EXPECT_EQ(b.unit.factors[3].power, -1);
  EXPECT_DOUBLE_EQ(f.items[2].value.number, 250.0);
  EXPECT_EQ(f.items[3].value.unit.text, "e");  // a misspelt unit, reported by the checker
}

}  // namespace
}  // namespace rehab::dsl
