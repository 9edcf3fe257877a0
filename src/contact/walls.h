#pragma once
// Cavity walls as contact primitives: planes (box faces, cylinder end caps), the inside of a
// cylinder, and triangles (faceted shells). Each is stored where it is at the start and moves
// rigidly with its cavity's master node (a translation).
#include <vector>

#include "core/geometry.h"
#include "core/vec3.h"

namespace pdamp {

class Model;

enum class WallKind { Plane, CylinderInside, Triangle };

struct WallPrimitive {
  WallKind kind = WallKind::Plane;
  int cavity = 0;              ///< index into the run's cavities
  int material = 0;            ///< index into the run's material table
  Vec3 point = Vec3::Zero();   ///< plane: a point on it; cylinder: the centre of the axis
  Vec3 normal = Vec3::Zero();  ///< plane: unit normal pointing into the cavity; cylinder: unit axis
  double radius = 0.0;         ///< cylinder: inner radius
  double half_length = 0.0;    ///< cylinder: half its inner length
  Vec3 a = Vec3::Zero(), b = Vec3::Zero(), c = Vec3::Zero();  ///< triangle vertices
};

/// Where a sphere meets a wall.
struct WallContact {
  double overlap = 0.0;            ///< > 0 when touching, length
  Vec3 normal = Vec3::Zero();      ///< unit, from the sphere's centre towards the wall
  double curvature_radius = 0.0;   ///< > 0 for the concave inside of a cylinder, 0 for flat
  double depth = 0.0;              ///< how far the centre lies inside the wall's free side (< 0: escaped)
  bool on_facet_boundary = false;  ///< triangle: the closest point is on an edge or vertex, not inside
};

/// Where sphere (centre x in the cavity's starting frame, radius r) meets wall w. Inline: the force
/// kernel calls it for every wall candidate at every step.
inline WallContact wall_contact(const WallPrimitive& w, const Vec3& x, double r) {
  WallContact contact;
  switch (w.kind) {
    case WallKind::Plane: {
      contact.depth = (x - w.point).dot(w.normal);
      contact.overlap = r - contact.depth;
      contact.normal = -w.normal;
      break;
    }
    case WallKind::CylinderInside: {
      const Vec3 d = x - w.point;
      const Vec3 radial = d - d.dot(w.normal) * w.normal;
      const double rho = radial.norm();
      contact.depth = w.radius - rho;
      contact.overlap = r - contact.depth;
      // On the axis every direction is radial; any unit vector normal to the axis will do.
      contact.normal = rho > 0.0 ? Vec3(radial / rho) : Vec3(w.normal.unitOrthogonal());
      contact.curvature_radius = w.radius;
      break;
    }
    case WallKind::Triangle: {
      const Vec3 q = closest_on_triangle(x, w.a, w.b, w.c, contact.on_facet_boundary);
      const Vec3 d = q - x;
      const double dist = d.norm();
      contact.depth = dist;  // a facet cannot tell inside from outside; the cavity check does that
      contact.overlap = r - dist;
      contact.normal = dist > 0.0 ? Vec3(d / dist) : Vec3((w.b - w.a).cross(w.c - w.a).normalized());
      break;
    }
  }
  return contact;
}

/// The primitives of every cavity of the model, with `cavity` set to the cavity's index and
/// `material` to the index `material_index` gives for the cavity's wall material id.
std::vector<WallPrimitive> build_walls(const Model& model, const std::vector<int>& material_ids);

}  // namespace pdamp
