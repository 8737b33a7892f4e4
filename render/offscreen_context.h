#pragma once
#include "render/image.h"

// Forward declaration of OSMesa's context handle (GL/osmesa.h).
struct osmesa_context;

namespace rehab::render {

// An in-process OpenGL context rendering into memory (OSMesa): no X server,
// no window, no GLUT. The colour buffer is the Image itself (BGRA, rows top
// to bottom), with a 24-bit depth buffer. One context per thread; a context
// is made current by makeCurrent() before drawing.
class OffscreenContext {
 public:
  OffscreenContext(int width_px, int height_px);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  void makeCurrent();
  // Waits for GL to finish; after it the image holds the frame.
  void finish();
  Image& image() { return image_; }
  const Image& image() const { return image_; }

 private:
  osmesa_context* context_ = nullptr;
  Image image_;
};

}  // namespace rehab::render
