#include "render/leg_scene.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "render/gl_shapes.h"
#include "render/palette.h"

namespace rehab::render {

namespace {

// Depth layers (z, towards the camera). The ghost lies behind the leg so the
// real leg always covers it; the exoskeleton is on the leg's lateral side.
constexpr double kStandZ = -0.16;
constexpr double kGhostZ = -0.36;
constexpr double kLinkZ = 0.095;
constexpr double kPulleyZ = 0.115;
constexpr double kMuscleZ = 0.135;
constexpr double kLoadZ = 0.20;

Point3 at(Point2 p, double z) { return {p.x, p.y, z}; }
Point2 lerp(Point2 a, Point2 b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }

void drawBackground(const SceneLayout& s) {
  glDisable(GL_LIGHTING);
  glDepthMask(GL_FALSE);
  glBegin(GL_QUADS);
  glColor3d(palette::kBackgroundBottom.r, palette::kBackgroundBottom.g, palette::kBackgroundBottom.b);
  glVertex3d(s.x_min_m, s.floor_y_m, -5);
  glVertex3d(s.x_max_m, s.floor_y_m, -5);
  glColor3d(palette::kBackgroundTop.r, palette::kBackgroundTop.g, palette::kBackgroundTop.b);
  glVertex3d(s.x_max_m, s.y_max_m, -5);
  glVertex3d(s.x_min_m, s.y_max_m, -5);
  // The floor: a band with a lighter top edge.
  glColor3d(palette::kFloor.r, palette::kFloor.g, palette::kFloor.b);
  glVertex3d(s.x_min_m, s.y_min_m, -5);
  glVertex3d(s.x_max_m, s.y_min_m, -5);
  glColor3d(palette::kFloor.r * 1.12, palette::kFloor.g * 1.12, palette::kFloor.b * 1.12);
  glVertex3d(s.x_max_m, s.floor_y_m, -5);
  glVertex3d(s.x_min_m, s.floor_y_m, -5);
  glEnd();
  glDepthMask(GL_TRUE);
  glEnable(GL_LIGHTING);
}

void drawStand(const SceneLayout& s) {
  const double r = s.reach_m;
  setMaterial(palette::kStand, 1.0, 0.3);
  // Base plate, post, the arm carrying the hip axis, the bracket of the hip muscles.
  drawBar({s.stand_x_m - 0.16 * r, s.floor_y_m + 0.012 * r, kStandZ}, {s.stand_x_m + 0.16 * r, s.floor_y_m + 0.012 * r, kStandZ},
          0.024 * r, 0.30);
  drawBar({s.stand_x_m, s.floor_y_m, kStandZ}, {s.stand_x_m, s.hip_anchor_y_m + 0.02 * r, kStandZ}, 0.045 * r, 0.05);
  drawBar({s.stand_x_m, 0.0, kStandZ}, {0.0, 0.0, kStandZ}, 0.04 * r, 0.04);
  drawBar({s.stand_x_m, s.hip_anchor_y_m, kMuscleZ - 0.03}, {0.09 * r, s.hip_anchor_y_m, kMuscleZ - 0.03}, 0.022 * r, 0.03);
  drawCylinder({0.0, 0.0, kStandZ}, {0.0, 0.0, kPulleyZ}, 0.012 * r, 0.012 * r);  // hip axle
}

// `ghost`: keep the current colour (the caller set the ghost's tint).
void drawLimbs(const LegPose& p, const LimbSizes& z, double shift, bool ghost) {
  if (!ghost) setMaterial(palette::kShorts, 1.0, 0.05);
  drawSphere(at(p.hip, shift), z.thigh_radius_hip_m);
  drawCylinder(at(p.hip, shift), at(p.knee, shift), z.thigh_radius_hip_m, z.thigh_radius_knee_m);
  if (!ghost) setMaterial(palette::kSkin);
  drawSphere(at(p.knee, shift), z.shank_radius_knee_m);
  drawCylinder(at(p.knee, shift), at(p.ankle, shift), z.shank_radius_knee_m, z.shank_radius_ankle_m);
  drawSphere(at(p.ankle, shift), z.shank_radius_ankle_m);
  // The shoe, a convex outline in the foot's frame: `forward` along the
  // sole, `up` towards the ankle, from the sole point below the ankle;
  // lengths in foot lengths (L) and ankle heights (h).
  if (!ghost) setMaterial(palette::kShoe, 1.0, 0.15);
  const double foot_m = std::hypot(p.toe.x - p.heel.x, p.toe.y - p.heel.y);
  if (foot_m <= 0.0) return;
  const Point2 forward{(p.toe.x - p.heel.x) / foot_m, (p.toe.y - p.heel.y) / foot_m};
  const Point2 up{-forward.y, forward.x};
  const Point2 sole = lerp(p.heel, p.toe, 0.25);
  const double h = std::hypot(p.ankle.x - sole.x, p.ankle.y - sole.y);
  auto point = [&](double along_L, double up_h) {
    return Xy{sole.x + along_L * foot_m * forward.x + up_h * h * up.x,
              sole.y + along_L * foot_m * forward.y + up_h * h * up.y};
  };
  const std::vector<Xy> shoe{point(-0.25, 0.0), point(0.75, 0.0),  point(0.78, 0.3), point(0.68, 0.62),
                             point(0.25, 1.2),  point(0.08, 1.65), point(-0.2, 1.7), point(-0.28, 0.4)};
  drawPrism(shoe, shift - z.foot_width_m / 2, shift + z.foot_width_m / 2);
}

void drawLinks(const LegPose& p, const LimbSizes& z, double reach) {
  const double w = 0.022 * reach;
  setMaterial(palette::kAluminium, 1.0, 0.6, 60.0);
  drawBar(at(p.hip, kLinkZ), at(p.knee, kLinkZ), w, 0.012);
  drawBar(at(p.knee, kLinkZ), at(lerp(p.knee, p.ankle, 0.8), kLinkZ), w, 0.012);
  // Cuffs strapping the links to the thigh and the shank.
  setMaterial(palette::kStrap, 1.0, 0.1);
  auto cuff = [&](Point2 a, Point2 b, double t, double radius) {
    const Point2 c = lerp(a, b, t);
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    const Point2 n{-dy / len * radius * 1.08, dx / len * radius * 1.08};
    drawBar({c.x - n.x, c.y - n.y, kLinkZ - 0.012}, {c.x + n.x, c.y + n.y, kLinkZ - 0.012}, 0.035 * reach, 0.012);
  };
  cuff(p.hip, p.knee, 0.55, z.thigh_radius_hip_m * 0.55 + z.thigh_radius_knee_m * 0.45);
  cuff(p.knee, p.ankle, 0.55, z.shank_radius_knee_m * 0.5 + z.shank_radius_ankle_m * 0.5);
}

void drawPulley(Point2 centre, double radius) {
  setMaterial(palette::kAluminium, 1.0, 0.7, 60.0);
  drawCylinder(at(centre, kPulleyZ - 0.008), at(centre, kPulleyZ + 0.008), radius, radius, 32);
  setMaterial(palette::kStand, 1.0, 0.3);
  drawDisc(at(centre, kPulleyZ + 0.0085), 0.3 * radius);
}

void drawMuscle(const PamPlacement& m, double max_pressure_Pa, double reach) {
  const double r = m.diameter_m / 2;
  // Cable from the moving end to the pulley.
  setMaterial(palette::kCable);
  drawBar(at(m.moving_end, kMuscleZ), at(m.cable_end, kMuscleZ), 0.0035 * reach, 0.003);
  // Bladder: a cylinder closed by half spheres, tapered into the end fittings.
  const Rgb colour = pressureColour(max_pressure_Pa > 0 ? m.pressure_Pa / max_pressure_Pa : 0.0);
  setMaterial(colour, 1.0, 0.35, 30.0);
  const double dx = m.moving_end.x - m.fixed_end.x, dy = m.moving_end.y - m.fixed_end.y;
  const double len = std::hypot(dx, dy);
  if (len <= 2.2 * r) {
    drawSphere(at(lerp(m.fixed_end, m.moving_end, 0.5), kMuscleZ), std::max(r, len / 2));
  } else {
    const double cap = std::min(r, 0.25 * len);
    const Point2 a = lerp(m.fixed_end, m.moving_end, cap / len);
    const Point2 b = lerp(m.fixed_end, m.moving_end, 1.0 - cap / len);
    drawCylinder(at(m.fixed_end, kMuscleZ), at(a, kMuscleZ), 0.35 * r, r);
    drawCylinder(at(a, kMuscleZ), at(b, kMuscleZ), r, r);
    drawCylinder(at(b, kMuscleZ), at(m.moving_end, kMuscleZ), r, 0.35 * r);
  }
  // Metal end fittings.
  setMaterial(palette::kAluminium, 1.0, 0.7, 60.0);
  const double fitting = 0.007 * reach;
  drawSphere(at(m.fixed_end, kMuscleZ), fitting, 12, 8);
  drawSphere(at(m.moving_end, kMuscleZ), fitting, 12, 8);
}

void drawLoad(Point2 point, double length_m, double reach) {
  if (length_m <= 0.0) return;
  setMaterial(palette::kLoad, 1.0, 0.3);
  const double head = std::min(0.06 * reach, 0.5 * length_m);
  const Point2 tip{point.x, point.y - length_m};
  const Point2 head_base{point.x, tip.y + head};
  drawSphere(at(point, kLoadZ), 0.011 * reach, 12, 8);
  drawCylinder(at(point, kLoadZ), at(head_base, kLoadZ), 0.0065 * reach, 0.0065 * reach, 12);
  drawCylinder(at(head_base, kLoadZ), at(tip, kLoadZ), 0.022 * reach, 0.0005, 16);
}

void setUpLighting() {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  const GLfloat direction[] = {-0.35f, 0.55f, 1.0f, 0.0f};  // from the front, above, left
  const GLfloat ambient[] = {0.38f, 0.38f, 0.40f, 1.0f};
  const GLfloat diffuse[] = {0.72f, 0.72f, 0.70f, 1.0f};
  const GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  const GLfloat no_ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
}

}  // namespace

LimbSizes limbSizes(const SceneLayout& layout) {
  const double k = layout.reach_m / 0.93;  // 0.93 m: thigh + shank + ankle height at 1.75 m (Winter)
  return {0.070 * k, 0.050 * k, 0.048 * k, 0.032 * k, 0.085 * k};
}

double loadArrowLength_m(const SceneLayout& layout, double load_N) {
  return std::max(0.0, load_N) / 100.0 * 0.3 * layout.reach_m;
}

void drawScene(const SceneLayout& layout, const SceneState& state) {
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(layout.x_min_m, layout.x_max_m, layout.y_min_m, layout.y_max_m, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glShadeModel(GL_SMOOTH);
  setUpLighting();

  const LimbSizes sizes = limbSizes(layout);
  drawBackground(layout);
  drawStand(layout);
  drawLimbs(state.pose, sizes, 0.0, false);
  drawLinks(state.pose, sizes, layout.reach_m);
  drawPulley(state.pose.hip, state.pose.pams.hip[0].cable_end.x - state.pose.hip.x);
  drawPulley(state.pose.knee, std::hypot(state.pose.pams.knee[0].cable_end.x - state.pose.knee.x,
                                         state.pose.pams.knee[0].cable_end.y - state.pose.knee.y));
  for (Joint j : kJoints) {
    for (const PamPlacement& m : state.pose.pams[j]) drawMuscle(m, state.max_pressure_Pa, layout.reach_m);
  }
  drawLoad(state.pose.load_point, loadArrowLength_m(layout, state.load_N), layout.reach_m);

  // The ghost last, blended over what lies behind it: a flat, unlit
  // silhouette (z squashed onto one plane behind the leg). With depth writes
  // on and GL_LESS, where its parts overlap only the first one blends, so the
  // ghost has one even tint. Alpha is not written: the frame stays opaque.
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glDepthFunc(GL_LESS);
  glPushMatrix();
  glTranslated(0.0, 0.0, kGhostZ);
  glScaled(1.0, 1.0, 0.0);
  glColor4d(palette::kGhost.r, palette::kGhost.g, palette::kGhost.b, 0.40);
  drawLimbs(state.reference, sizes, 0.0, true);
  glPopMatrix();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace rehab::render
