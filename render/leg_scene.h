#pragma once
#include "render/leg_pose.h"

namespace rehab::render {

// What one frame shows, in world coordinates.
struct SceneState {
  LegPose pose;        // recorded (true) angles
  LegPose reference;   // the reference pose, drawn as a translucent ghost
  double load_N = 0.0;
  double max_pressure_Pa = 600.0e3;  // pressure that maps to the top of the colour scale
};

// Radii and depths of the drawn parts, in metres (assumed proportions of a
// 1.75 m adult, scaled with the leg's reach).
struct LimbSizes {
  double thigh_radius_hip_m, thigh_radius_knee_m;
  double shank_radius_knee_m, shank_radius_ankle_m;
  double foot_width_m;
};
LimbSizes limbSizes(const SceneLayout& layout);

// Length of the load arrow: 0.3 reach per 100 N.
double loadArrowLength_m(const SceneLayout& layout, double load_N);

// Draws the scene with fixed-function GL into the current context's whole
// viewport: background, floor and stand, the ghost, the leg, the exoskeleton
// links, pulleys and muscles, the load arrow. Orthographic side view.
void drawScene(const SceneLayout& layout, const SceneState& state);

}  // namespace rehab::render
