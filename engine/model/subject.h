#pragma once

namespace rehab {

// The person the session is planned for.
struct Subject {
  double mass_kg = 70.0;    // assumed default: adult of the paper's 60-80 kg range
  double height_m = 1.72;   // assumed default
};

// Mass and geometry of one body segment.
struct SegmentGeometry {
  double mass_kg = 0.0;
  double length_m = 0.0;
  double com_from_proximal_m = 0.0;      // along the segment, from its proximal joint
  double gyration_radius_about_com_m = 0.0;
  double inertiaAboutCom_kg_m2() const {
    return mass_kg * gyration_radius_about_com_m * gyration_radius_about_com_m;
  }
};

// Winter, Biomechanics and Motor Control of Human Movement, Table 4.1
// (SPEC section 5): fractions of body mass and height.
struct WinterSegments {
  SegmentGeometry thigh;
  SegmentGeometry shank;
  SegmentGeometry foot;
  double ankle_height_m = 0.0;  // foot: 0.039 H, ankle joint above the sole
};
WinterSegments winterSegments(const Subject& subject);

// The paper's rated load per leg: 0.5 * 0.161 * m * 10 m/s^2 (SPEC section 6),
// 48.3 N at 60 kg and 64.44 N at 80 kg.
double ratedLoad_N(const Subject& subject);

}  // namespace rehab
