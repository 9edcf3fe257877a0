#include "model/cavity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.h"

namespace pdamp {
namespace {

double distance_to_triangle(const Vec3& p, const std::array<Vec3, 3>& t) {
  bool boundary = false;
  return (p - closest_on_triangle(p, t[0], t[1], t[2], boundary)).norm();
}

// Parity of crossings of a ray from p with the closed surface (a slightly skewed direction
// keeps the ray off edges and vertices of axis-aligned meshes).
bool inside_closed_surface(const Vec3& p, const std::vector<std::array<Vec3, 3>>& triangles) {
  const Vec3 dir = Vec3(0.5773, 0.5774, 0.5776).normalized();
  int crossings = 0;
  for (const auto& t : triangles) {  // Moller-Trumbore
    const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
    const Vec3 h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const double inv = 1.0 / det;
    const Vec3 s = p - t[0];
    const double u = s.dot(h) * inv;
    if (u < 0 || u > 1) continue;
    const Vec3 q = s.cross(e1);
    const double v = dir.dot(q) * inv;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) * inv > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace

const char* Cavity::kind_name() const {
  switch (kind) {
    case CavityKind::Cylinder:
      return "cylinder";
    case CavityKind::Box:
      return "box";
    case CavityKind::Shell:
      return "shell";
  }
  return "?";
}

double Cavity::volume() const {
  switch (kind) {
    case CavityKind::Cylinder:
      return M_PI / 4.0 * diameter * diameter * length;
    case CavityKind::Box:
      return (box_max - box_min).prod();
    case CavityKind::Shell: {
      double six_v = 0.0;  // divergence theorem over the closed surface
      for (const auto& t : triangles) six_v += t[0].dot(t[1].cross(t[2]));
      return std::abs(six_v) / 6.0;
    }
  }
  return 0.0;
}

double Cavity::smallest_inner_dimension() const {
  switch (kind) {
    case CavityKind::Cylinder:
      return std::min(diameter, length);
    case CavityKind::Box:
      return (box_max - box_min).minCoeff();
    case CavityKind::Shell:
      return std::numeric_limits<double>::infinity();  // checked per sphere instead
  }
  return 0.0;
}

bool Cavity::holds_sphere(const Vec3& p, double radius, double tolerance) const {
  switch (kind) {
    case CavityKind::Cylinder: {
      const Vec3 d = p - centre;
      const double axial = d.dot(axis);
      const double radial = (d - axial * axis).norm();
      return std::abs(axial) + radius <= length / 2 + tolerance && radial + radius <= diameter / 2 + tolerance;
    }
    case CavityKind::Box:
      return ((p.array() - radius) >= (box_min.array() - tolerance)).all() &&
             ((p.array() + radius) <= (box_max.array() + tolerance)).all();
    case CavityKind::Shell: {
      if (!inside_closed_surface(p, triangles)) return false;
      for (const auto& t : triangles)
        if (distance_to_triangle(p, t) < radius - tolerance) return false;
      return true;
    }
  }
  return false;
}

}  // namespace pdamp
