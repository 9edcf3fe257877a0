#include "contact/walls.h"

#include <algorithm>
#include <cmath>

#include "model/model.h"

namespace pdamp {
namespace {

int material_index(const std::vector<int>& material_ids, int id) {
  return static_cast<int>(std::find(material_ids.begin(), material_ids.end(), id) - material_ids.begin());
}

}  // namespace

std::vector<WallPrimitive> build_walls(const Model& model, const std::vector<int>& material_ids) {
  std::vector<WallPrimitive> walls;
  for (size_t k = 0; k < model.cavities.size(); ++k) {
    const Cavity& cav = model.cavities[k];
    WallPrimitive base;
    base.cavity = static_cast<int>(k);
    base.material = material_index(material_ids, model.part(cav.wall_part)->material);
    switch (cav.kind) {
      case CavityKind::Box:
        for (int d = 0; d < 3; ++d) {
          WallPrimitive lo = base, hi = base;
          lo.point = cav.box_min;
          hi.point = cav.box_max;
          lo.normal = Vec3::Unit(d);
          hi.normal = -Vec3::Unit(d);
          walls.push_back(lo);
          walls.push_back(hi);
        }
        break;
      case CavityKind::Cylinder: {
        WallPrimitive side = base;
        side.kind = WallKind::CylinderInside;
        side.point = cav.centre;
        side.normal = cav.axis;
        side.radius = cav.diameter / 2;
        side.half_length = cav.length / 2;
        walls.push_back(side);
        WallPrimitive bottom = base, top = base;
        bottom.point = cav.centre - cav.axis * (cav.length / 2);
        bottom.normal = cav.axis;
        top.point = cav.centre + cav.axis * (cav.length / 2);
        top.normal = -cav.axis;
        walls.push_back(bottom);
        walls.push_back(top);
        break;
      }
      case CavityKind::Shell:
        for (const auto& t : cav.triangles) {
          WallPrimitive tri = base;
          tri.kind = WallKind::Triangle;
          tri.a = t[0];
          tri.b = t[1];
          tri.c = t[2];
          walls.push_back(tri);
        }
        break;
    }
  }
  return walls;
}

}  // namespace pdamp
