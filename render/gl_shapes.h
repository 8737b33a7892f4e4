#pragma once
#include <vector>

#include "render/image.h"

namespace rehab::render {

// A point of the 3-D scene: x, y in the sagittal plane, z lateral (towards
// the camera, which looks along -z at the subject's right side).
struct Point3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// Fixed-function GL primitives with normals for the lighting. Each draws in
// the current colour / material.
// A closed, possibly tapered cylinder (a truncated cone) from a to b.
void drawCylinder(Point3 a, Point3 b, double radius_a, double radius_b, int slices = 20);
void drawSphere(Point3 centre, double radius, int slices = 20, int stacks = 12);
// A flat disc facing the camera (+z), at depth centre.z.
void drawDisc(Point3 centre, double radius, int slices = 32);
// A straight bar of rectangular section from a to b in a plane z = const:
// `width` across in the xy plane, `depth` along z.
void drawBar(Point3 a, Point3 b, double width, double depth);
// A prism: a convex polygon of the xy plane (counter-clockwise) extruded
// from z0 to z1.
struct Xy {
  double x = 0.0, y = 0.0;
};
void drawPrism(const std::vector<Xy>& polygon, double z0, double z1);

// Sets the colour used for ambient and diffuse lighting, with alpha, and
// the specular highlight (0: matte skin and fabric, ~0.6: metal).
void setMaterial(Rgb colour, double alpha = 1.0, double specular = 0.0, double shininess = 40.0);

}  // namespace rehab::render
