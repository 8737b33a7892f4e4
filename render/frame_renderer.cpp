#include "render/frame_renderer.h"

#include "render/frame_overlay.h"
#include "render/leg_scene.h"

namespace rehab::render {

namespace {
constexpr double kDefaultMaxPressure_Pa = 600.0e3;  // ValveParameters default
}

FrameRenderer::FrameRenderer(const RunRecord& record, int width_px, int height_px)
    : record_(record),
      context_(width_px, height_px),
      layout_(sceneLayout(record, width_px, height_px)),
      max_pressure_Pa_(record.max_pressure_Pa > 0 ? record.max_pressure_Pa : kDefaultMaxPressure_Pa) {}

const Image& FrameRenderer::render(const RunSample& sample) {
  context_.makeCurrent();
  SceneState scene;
  scene.pose = legPose(record_, sample);
  scene.reference = referencePose(record_, sample);
  scene.load_N = sample.load_N;
  scene.max_pressure_Pa = max_pressure_Pa_;
  drawScene(layout_, scene);
  context_.finish();

  Image& frame = context_.image();
  OverlayText text;
  text.title = record_.scenario_name;
  text.time_s = sample.time_s;
  for (Joint j : kJoints) {
    text.angle_rad[j] = sample.joint[j].angle_rad;
    text.reference_rad[j] = sample.joint[j].reference_rad;
  }
  text.load_N = sample.load_N;
  const Point2 tip{scene.pose.load_point.x, scene.pose.load_point.y - loadArrowLength_m(layout_, sample.load_N)};
  text.load_label_px = worldToPixel(layout_, frame.width, frame.height, tip);
  text.max_pressure_Pa = max_pressure_Pa_;
  drawOverlay(frame, text);
  return frame;
}

}  // namespace rehab::render
