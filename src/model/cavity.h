#pragma once
// Cavities: rigid contact surfaces linked to a master node and moving rigidly with it.
#include <array>
#include <vector>

#include "core/source_location.h"
#include "core/vec3.h"

namespace pdamp {

enum class CavityKind { Cylinder, Box, Shell };

/// *ELEMENT_SHELL: a facet (a triangle when n4 == n3).
struct ShellElement {
  int id = 0;
  int part = 0;
  std::array<int, 4> nodes{};
  SourceLocation where;
  bool is_triangle() const { return nodes[3] == nodes[2]; }
};

struct Cavity {
  int id = 0;
  CavityKind kind = CavityKind::Box;
  int master_node = 0;
  int wall_part = 0;
  Vec3 centre = Vec3::Zero();  ///< cylinder: centre of the axis; box: its centre; shell: the facets' centroid
  // Cylinder: closed at both ends, centred on `centre`, unit `axis`.
  Vec3 axis = Vec3::UnitZ();
  double diameter = 0.0;
  double length = 0.0;
  // Box: axis-aligned.
  Vec3 box_min = Vec3::Zero();
  Vec3 box_max = Vec3::Zero();
  // Shell: the triangles (node positions) of its shell part, split from quads.
  std::vector<std::array<Vec3, 3>> triangles;
  SourceLocation where;

  const char* kind_name() const;
  double volume() const;
  /// Inner extent that limits the largest sphere: the smallest of diameter/length or box edges.
  double smallest_inner_dimension() const;
  /// Whether a sphere of `radius` at `p` lies inside the cavity, touching at most (within `tolerance`).
  bool holds_sphere(const Vec3& p, double radius, double tolerance) const;
};

}  // namespace pdamp
