#pragma once
#include "engine/model/run_record.h"
#include "render/image.h"
#include "render/leg_pose.h"
#include "render/offscreen_context.h"

namespace rehab::render {

// Draws frames of one recorded run: the GL scene (render/leg_scene.h), then
// the cairo overlay (render/frame_overlay.h), into one off-screen buffer.
// The same sample always gives the same pixels.
class FrameRenderer {
 public:
  FrameRenderer(const RunRecord& record, int width_px, int height_px);

  // The frame of one sample; the reference stays valid until the next call.
  const Image& render(const RunSample& sample);
  const SceneLayout& layout() const { return layout_; }

 private:
  const RunRecord& record_;
  OffscreenContext context_;
  SceneLayout layout_;
  double max_pressure_Pa_;
};

}  // namespace rehab::render
