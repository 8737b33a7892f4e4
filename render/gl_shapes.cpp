#include "render/gl_shapes.h"

#include <GL/gl.h>

#include <cmath>

namespace rehab::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Vec {
  double x, y, z;
};
Vec sub(Point3 a, Point3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(Vec a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
Vec scaled(Vec a, double s) { return {a.x * s, a.y * s, a.z * s}; }

// Two unit vectors perpendicular to `axis` (unit) and to each other.
void basis(Vec axis, Vec& u, Vec& v) {
  const Vec helper = std::fabs(axis.z) < 0.9 ? Vec{0, 0, 1} : Vec{1, 0, 0};
  u = cross(axis, helper);
  u = scaled(u, 1.0 / norm(u));
  v = cross(axis, u);
}

void vertex(Point3 p) { glVertex3d(p.x, p.y, p.z); }
void normal(Vec n) { glNormal3d(n.x, n.y, n.z); }
Point3 offset(Point3 p, Vec d, double s) { return {p.x + d.x * s, p.y + d.y * s, p.z + d.z * s}; }

}  // namespace

void setMaterial(Rgb c, double alpha, double specular, double shininess) {
  const GLfloat diffuse[] = {static_cast<GLfloat>(c.r), static_cast<GLfloat>(c.g), static_cast<GLfloat>(c.b),
                             static_cast<GLfloat>(alpha)};
  const GLfloat spec[] = {static_cast<GLfloat>(specular), static_cast<GLfloat>(specular),
                          static_cast<GLfloat>(specular), 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, static_cast<GLfloat>(shininess));
  glColor4fv(diffuse);
}

void drawCylinder(Point3 a, Point3 b, double ra, double rb, int slices) {
  const Vec d = sub(b, a);
  const double length = norm(d);
  if (length <= 0.0) return;
  const Vec axis = scaled(d, 1.0 / length);
  Vec u, v;
  basis(axis, u, v);
  // The side's normal tilts along the axis by the taper: n = radial + k axis,
  // k = (ra - rb) / length.
  const double k = (ra - rb) / length;
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= slices; ++i) {
    const double t = 2 * kPi * i / slices;
    const Vec radial{u.x * std::cos(t) + v.x * std::sin(t), u.y * std::cos(t) + v.y * std::sin(t),
                     u.z * std::cos(t) + v.z * std::sin(t)};
    Vec n{radial.x + k * axis.x, radial.y + k * axis.y, radial.z + k * axis.z};
    normal(scaled(n, 1.0 / norm(n)));
    vertex(offset(a, radial, ra));
    vertex(offset(b, radial, rb));
  }
  glEnd();
  for (int end = 0; end < 2; ++end) {
    const Point3 centre = end == 0 ? a : b;
    const double r = end == 0 ? ra : rb;
    const double s = end == 0 ? -1.0 : 1.0;
    glBegin(GL_TRIANGLE_FAN);
    normal(scaled(axis, s));
    vertex(centre);
    for (int i = 0; i <= slices; ++i) {
      const double t = 2 * kPi * i / slices * s;
      vertex(offset(offset(centre, u, r * std::cos(t)), v, r * std::sin(t)));
    }
    glEnd();
  }
}

void drawSphere(Point3 c, double r, int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    const double p0 = kPi * i / stacks - kPi / 2, p1 = kPi * (i + 1) / stacks - kPi / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double t = 2 * kPi * j / slices;
      for (double p : {p1, p0}) {
        const Vec n{std::cos(p) * std::cos(t), std::sin(p), std::cos(p) * std::sin(t)};
        normal(n);
        vertex(offset(c, n, r));
      }
    }
    glEnd();
  }
}

void drawDisc(Point3 c, double r, int slices) {
  glBegin(GL_TRIANGLE_FAN);
  glNormal3d(0, 0, 1);
  vertex(c);
  for (int i = 0; i <= slices; ++i) {
    const double t = 2 * kPi * i / slices;
    glVertex3d(c.x + r * std::cos(t), c.y + r * std::sin(t), c.z);
  }
  glEnd();
}

void drawBar(Point3 a, Point3 b, double width, double depth) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length = std::hypot(dx, dy);
  if (length <= 0.0) return;
  const double nx = -dy / length * width / 2, ny = dx / length * width / 2;
  const std::vector<Xy> outline{{a.x - nx, a.y - ny}, {b.x - nx, b.y - ny}, {b.x + nx, b.y + ny}, {a.x + nx, a.y + ny}};
  drawPrism(outline, a.z - depth / 2, a.z + depth / 2);
}

void drawPrism(const std::vector<Xy>& polygon, double z0, double z1) {
  const std::size_t n = polygon.size();
  if (n < 3) return;
  for (double z : {z1, z0}) {
    glBegin(GL_POLYGON);
    glNormal3d(0, 0, z == z1 ? 1.0 : -1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const Xy& p = polygon[z == z1 ? i : n - 1 - i];
      glVertex3d(p.x, p.y, z);
    }
    glEnd();
  }
  glBegin(GL_QUADS);
  for (std::size_t i = 0; i < n; ++i) {
    const Xy& p = polygon[i];
    const Xy& q = polygon[(i + 1) % n];
    const double ex = q.x - p.x, ey = q.y - p.y, len = std::hypot(ex, ey);
    if (len <= 0.0) continue;
    glNormal3d(ey / len, -ex / len, 0.0);  // outward for a counter-clockwise polygon
    glVertex3d(p.x, p.y, z0);
    glVertex3d(q.x, q.y, z0);
    glVertex3d(q.x, q.y, z1);
    glVertex3d(p.x, p.y, z1);
  }
  glEnd();
}

}  // namespace rehab::render
