#include "render/frame_overlay.h"

#include <cairo.h>

#include <cmath>
#include <cstdio>

#include "engine/model/units.h"
#include "render/palette.h"

namespace rehab::render {

namespace {

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

void setColour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

// Text with its right edge at x (for numeric columns).
void showRight(cairo_t* cr, double x, double y, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, x - e.x_advance, y);
  cairo_show_text(cr, text.c_str());
}

void roundedRectangle(cairo_t* cr, double x, double y, double w, double h, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -M_PI / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, M_PI / 2);
  cairo_arc(cr, x + r, y + h - r, r, M_PI / 2, M_PI);
  cairo_arc(cr, x + r, y + r, r, M_PI, 3 * M_PI / 2);
  cairo_close_path(cr);
}

// Top right, in front of the hip: the leg never swings there.
void drawStatePanel(cairo_t* cr, const Image& f, const OverlayText& t, double em) {
  const double x0 = f.width - 18.4 * em, y0 = 0.6 * em;
  const double col[] = {x0 + 0.6 * em, x0 + 8.2 * em, x0 + 12.6 * em, x0 + 17.0 * em};
  const double line = 1.35 * em;
  roundedRectangle(cr, x0, y0, 17.8 * em, 5.9 * line, 0.4 * em);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.82);
  cairo_fill_preserve(cr);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.25);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);

  double y = y0 + 1.15 * em;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_move_to(cr, col[0], y);
  cairo_show_text(cr, ("t = " + format("%.2f", t.time_s) + " s").c_str());
  y += line;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  showRight(cr, col[1], y, "angle");
  showRight(cr, col[2], y, "ref.");
  showRight(cr, col[3], y, "error");
  for (Joint j : kJoints) {
    y += line;
    const double angle = t.angle_rad[j] * units::kRadToDeg;
    const double ref = t.reference_rad[j] * units::kRadToDeg;
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, col[0], y);
    cairo_show_text(cr, j == Joint::Hip ? "hip" : "knee");
    showRight(cr, col[1], y, format("%.1f\u00b0", angle));
    showRight(cr, col[2], y, format("%.1f\u00b0", ref));
    showRight(cr, col[3], y, format("%+.2f\u00b0", angle - ref));
  }
  y += line;
  cairo_move_to(cr, col[0], y);
  cairo_show_text(cr, "load");
  showRight(cr, col[1], y, format("%.1f N", t.load_N));
}

void drawGhostLegend(cairo_t* cr, const Image& f, double em) {
  (void)f;  // top left, beside the stand's bracket
  const double x = 0.8 * em, y = 1.6 * em;
  cairo_rectangle(cr, x, y - 0.8 * em, 1.6 * em, 0.9 * em);
  setColour(cr, palette::kGhost, 0.45);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_move_to(cr, x + 2.1 * em, y);
  cairo_show_text(cr, "reference pose");
}

void drawPressureScale(cairo_t* cr, const Image& f, double em, double max_pressure_Pa) {
  const double w = 0.9 * em, h = 7.0 * em;
  const double x = f.width - 5.2 * em, y = f.height - h - 2.0 * em;
  cairo_pattern_t* ramp = cairo_pattern_create_linear(0, y + h, 0, y);
  for (int i = 0; i <= 8; ++i) {
    const Rgb c = pressureColour(i / 8.0);
    cairo_pattern_add_color_stop_rgb(ramp, i / 8.0, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, x, y, w, h);
  cairo_set_source(cr, ramp);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(ramp);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  const double max_kPa = max_pressure_Pa * units::kPaToKpa;
  for (int i = 0; i <= 2; ++i) {
    const double ty = y + h - h * i / 2.0;
    cairo_move_to(cr, x + w, ty);
    cairo_line_to(cr, x + w + 0.3 * em, ty);
    cairo_stroke(cr);
    cairo_move_to(cr, x + w + 0.45 * em, ty + 0.35 * em);
    cairo_show_text(cr, format("%.0f", max_kPa * i / 2.0).c_str());
  }
  showRight(cr, x + 4.2 * em, y - 0.6 * em, "PAM pressure [kPa]");
}

}  // namespace

void drawOverlay(Image& frame, const OverlayText& t) {
  cairo_surface_t* surface = cairo_image_surface_create_for_data(frame.bgra.data(), CAIRO_FORMAT_ARGB32, frame.width,
                                                                 frame.height, frame.stride());
  cairo_t* cr = cairo_create(surface);
  const double em = std::max(8.0, frame.height / 34.0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, em);

  drawStatePanel(cr, frame, t, em);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  drawGhostLegend(cr, frame, em);
  drawPressureScale(cr, frame, em, t.max_pressure_Pa);
  if (t.load_N > 0.5) {
    // Left of the arrow's tip (the foot points forward, to the right), with
    // a white halo so that it stays readable over the heel or the stand.
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    const std::string label = format("%.0f N", t.load_N);
    cairo_text_extents_t e;
    cairo_text_extents(cr, label.c_str(), &e);
    cairo_move_to(cr, t.load_label_px.x - e.x_advance - 0.5 * em, t.load_label_px.y);
    cairo_text_path(cr, label.c_str());
    cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
    cairo_set_line_width(cr, 0.25 * em);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke_preserve(cr);
    setColour(cr, palette::kLoad);
    cairo_fill(cr);
  }
  if (!t.title.empty()) {
    // The scenario name along the bottom edge, on the floor.
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(cr, 0.30, 0.30, 0.30);
    cairo_set_font_size(cr, 0.8 * em);
    showRight(cr, frame.width - 0.8 * em, frame.height - 0.35 * em, t.title);
    cairo_set_font_size(cr, em);
  }
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
}

}  // namespace rehab::render
