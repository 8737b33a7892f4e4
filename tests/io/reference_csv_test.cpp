#include "io/reference_csv.h"

#include <sstream>

#include <gtest/gtest.h>

#include "engine/model/units.h"

namespace rehab::io {
namespace {

// y(t) = t^2 rad on the hip, -t on the knee: easy to check by hand.
class Parabola final : public Reference {
 public:
  ReferencePoint at(Joint joint, double t) const override {
    return joint == Joint::Hip ? ReferencePoint{t * t, 2 * t, 2.0} : ReferencePoint{-t, -1.0, 0.0};
  }
  double period_s() const override { return 1.0; }
};

TEST(ReferenceCsv, OneRowPerSampleInDegrees) {
  const std::string csv = referenceCsv(Parabola{}, 0.01, 0.005);
  std::istringstream in(csv);
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header,
            "time_s,hip_angle_deg,hip_velocity_deg_s,hip_acceleration_deg_s2,knee_angle_deg,knee_velocity_deg_s,"
            "knee_acceleration_deg_s2");
  int rows = 0;
  std::string last;
  while (std::getline(in, row)) {
    ++rows;
    last = row;
  }
  EXPECT_EQ(rows, 3);  // t = 0, 0.005, 0.01
  double t, a, v, acc, ka, kv, kacc;
  char comma;
  std::istringstream fields(last);
  fields >> t >> comma >> a >> comma >> v >> comma >> acc >> comma >> ka >> comma >> kv >> comma >> kacc;
  EXPECT_DOUBLE_EQ(t, 0.01);
  EXPECT_NEAR(a, 1e-4 * units::kRadToDeg, 1e-10);  // 9 significant digits
  EXPECT_NEAR(v, 0.02 * units::kRadToDeg, 1e-9);
  EXPECT_NEAR(acc, 2.0 * units::kRadToDeg, 1e-6);
  EXPECT_NEAR(ka, -0.01 * units::kRadToDeg, 1e-9);
  EXPECT_NEAR(kv, -units::kRadToDeg, 1e-6);
  EXPECT_EQ(kacc, 0.0);
}

TEST(ReferenceCsv, RejectsAZeroSampleTime) {
  EXPECT_THROW(referenceCsv(Parabola{}, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rehab::io
