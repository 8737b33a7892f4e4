#pragma once
#include <string>

#include "render/image.h"
#include "render/leg_pose.h"

namespace rehab::render {

// The text and legends drawn with cairo over a rendered frame.
struct OverlayText {
  std::string title;      // scenario name
  double time_s = 0.0;
  PerJoint<double> angle_rad;
  PerJoint<double> reference_rad;
  double load_N = 0.0;
  Point2 load_label_px;   // where the load arrow ends, in pixels
  double max_pressure_Pa = 0.0;
};

// Draws into the frame (in place): a panel with the time, each joint's
// angle, reference and error in degrees and the load; the legend of the
// reference ghost; the colour scale of the muscle pressures; the load value
// beside its arrow. Text uses cairo's toy text API with a sans-serif face.
void drawOverlay(Image& frame, const OverlayText& text);

}  // namespace rehab::render
