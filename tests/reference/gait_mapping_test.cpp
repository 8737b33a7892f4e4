#include "engine/reference/gait_mapping.h"

#include <gtest/gtest.h>

#include "engine/model/units.h"

namespace rehab {
namespace {

TEST(GaitMapping, MapsOntoTheRangesWithKneeFlexionNegative) {
  GaitProfile p;
  p.name = "test";
  p.cycle_percent = {0, 25, 50, 75, 100};
  p.hip_flexion_deg = {10, 0, -20, 30, 12};   // 100 % row is not used
  p.knee_flexion_deg = {5, 20, 65, 0, 7};
  GaitSpec gait;
  gait.frequency_Hz = 0.5;
  const GaitSamples s = mapGaitProfile(p, gait);
  ASSERT_EQ(s.time_s.size(), 4u);
  EXPECT_DOUBLE_EQ(s.period_s, 2.0);
  EXPECT_DOUBLE_EQ(s.time_s[3], 1.5);  // 75 % of 2 s
  EXPECT_NEAR(s.angle_rad.hip[2], units::deg(-13.5), 1e-15);   // min hip -> range min
  EXPECT_NEAR(s.angle_rad.hip[3], units::deg(16.5), 1e-15);    // max hip -> range max
  EXPECT_NEAR(s.angle_rad.hip[0], units::deg(-13.5 + 30.0 * 30.0 / 50.0), 1e-12);
  EXPECT_NEAR(s.angle_rad.knee[2], units::deg(-40.0), 1e-15);  // max flexion -> range min
  EXPECT_NEAR(s.angle_rad.knee[3], units::deg(0.0), 1e-15);    // least flexion -> range max
  EXPECT_NEAR(s.angle_rad.knee[1], units::deg(-40.0 * 20.0 / 65.0), 1e-12);

  const GaitSamples half = scaleAmplitude(s, gait.range, 0.5);
  EXPECT_NEAR(half.angle_rad.knee[2], units::deg(-30.0), 1e-12);  // mid -20 + 0.5 (-20)
  EXPECT_NEAR(half.angle_rad.hip[3], units::deg(1.5 + 7.5), 1e-12);
}

TEST(GaitMapping, RejectsUnusableProfiles) {
  GaitProfile p;
  p.cycle_percent = {0, 25, 50, 75};
  p.hip_flexion_deg = {1, 2, 3, 4};
  p.knee_flexion_deg = {1, 2, 3};
  EXPECT_THROW(mapGaitProfile(p, GaitSpec{}), std::invalid_argument);
  p.knee_flexion_deg = {3, 3, 3, 3};
  EXPECT_THROW(mapGaitProfile(p, GaitSpec{}), std::invalid_argument);
}

}  // namespace
}  // namespace rehab
