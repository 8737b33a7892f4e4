// Eq. 29's bracket gamma - gamma^2 beta^2 / 4 - alpha^2 gamma^2 / (4 (1 - Ts^2)) - Ts^2.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/model/controller_config.h"

namespace rehab {
namespace {

constexpr double kTs = 0.005;

TEST(StabilityBracket, Table1ValueByHand) {
  // gamma = 0.5, beta = 1, alpha = 0.1, Ts = 0.005:
  //   0.5 - 0.25 / 4 = 0.4375
  //   0.01 * 0.25 / (4 * 0.999975) = 0.0025 / 3.9999 = 6.2501562539e-4
  //   Ts^2 = 2.5e-5
  //   0.4375 - 6.2501562539e-4 - 2.5e-5 = 0.43684998437461 (= 698942501 / 1599960000)
  ControllerGains g;  // defaults are Table 1
  ASSERT_EQ(g.gamma, 0.5);
  ASSERT_EQ(g.beta, 1.0);
  ASSERT_EQ(g.alpha, 0.1);
  EXPECT_NEAR(bsmcStabilityBracket(g, kTs), 698942501.0 / 1599960000.0, 1e-15);
  EXPECT_NEAR(bsmcStabilityBracket(g, kTs), 0.43684998437461, 1e-13);
}

TEST(StabilityBracket, SignChangesAtTheRootsInGamma) {
  // With beta = 1, alpha = 0.1 the bracket is -a gamma^2 + gamma - Ts^2,
  // a = 1/4 + alpha^2 / (4 (1 - Ts^2)): positive strictly between the roots
  // (1 -+ sqrt(1 - 4 a Ts^2)) / (2 a), about 2.5e-5 and 3.96.
  ControllerGains g;
  const double a = 0.25 + g.alpha * g.alpha / (4.0 * (1.0 - kTs * kTs));
  const double root = std::sqrt(1.0 - 4.0 * a * kTs * kTs);
  const double low = (1.0 - root) / (2.0 * a), high = (1.0 + root) / (2.0 * a);
  EXPECT_NEAR(low, 2.50001578e-5, 1e-12);
  EXPECT_NEAR(high, 3.96037006, 1e-8);
  for (double gamma : {low, high}) {
    g.gamma = gamma;
    EXPECT_NEAR(bsmcStabilityBracket(g, kTs), 0.0, 1e-12);
  }
  for (double gamma : {0.0, 1e-5, 0.99 * low, 1.01 * high, 5.0}) {
    g.gamma = gamma;
    EXPECT_LT(bsmcStabilityBracket(g, kTs), 0.0) << "gamma = " << gamma;
  }
  for (double gamma : {1.01 * low, 0.5, 2.0, 0.99 * high}) {
    g.gamma = gamma;
    EXPECT_GT(bsmcStabilityBracket(g, kTs), 0.0) << "gamma = " << gamma;
  }
}

TEST(StabilityBracket, TooLargeBetaOrAlphaInvalidates) {
  ControllerGains g;
  // gamma = 0.5: beta^2 / 16 must stay under 0.5 - ...: beta = 3 gives 0.5 - 0.5625 < 0.
  g.beta = 3.0;
  EXPECT_LT(bsmcStabilityBracket(g, kTs), 0.0);
  g.beta = 2.5;  // 0.5 - 0.390625 - 0.000625... - 2.5e-5 > 0
  EXPECT_GT(bsmcStabilityBracket(g, kTs), 0.0);
  g.beta = 1.0;
  g.alpha = 3.0;  // alpha^2 gamma^2 / 4 = 0.5625 alone exceeds gamma
  EXPECT_LT(bsmcStabilityBracket(g, kTs), 0.0);
}

TEST(StabilityBracket, SampleTimeEntersAsTsSquared) {
  const ControllerGains g;
  // d/d(Ts^2) of the bracket = -1 - alpha^2 gamma^2 / (4 (1 - Ts^2)^2) ~ -1.000625.
  const double slope = (bsmcStabilityBracket(g, 0.01) - bsmcStabilityBracket(g, 0.0)) / 1e-4;
  EXPECT_NEAR(slope, -1.000625, 1e-5);
}

}  // namespace
}  // namespace rehab
