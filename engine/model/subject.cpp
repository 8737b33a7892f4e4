#include "engine/model/subject.h"

namespace rehab {

WinterSegments winterSegments(const Subject& s) {
  const double m = s.mass_kg;
  const double H = s.height_m;
  WinterSegments w;
  w.thigh.mass_kg = 0.100 * m;
  w.thigh.length_m = 0.245 * H;
  w.thigh.com_from_proximal_m = 0.433 * w.thigh.length_m;
  w.thigh.gyration_radius_about_com_m = 0.323 * w.thigh.length_m;

  w.shank.mass_kg = 0.0465 * m;
  w.shank.length_m = 0.246 * H;
  w.shank.com_from_proximal_m = 0.433 * w.shank.length_m;
  w.shank.gyration_radius_about_com_m = 0.302 * w.shank.length_m;

  w.foot.mass_kg = 0.0145 * m;
  w.foot.length_m = 0.152 * H;
  w.foot.com_from_proximal_m = 0.50 * w.foot.length_m;
  w.foot.gyration_radius_about_com_m = 0.475 * w.foot.length_m;
  w.ankle_height_m = 0.039 * H;
  return w;
}

double ratedLoad_N(const Subject& s) {
  constexpr double kLegMassFraction = 0.161;      // paper section 4
  constexpr double kPaperGravity_m_s2 = 10.0;     // the paper rounds g to 10
  return 0.5 * kLegMassFraction * s.mass_kg * kPaperGravity_m_s2;
}

}  // namespace rehab
