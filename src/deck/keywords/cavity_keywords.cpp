#include "core/text.h"
#include "deck/keywords/keyword_families.h"

namespace pdamp {
namespace {

FieldSpec positive_id(const std::string& name, const std::string& meaning) {
  return required_int(name, Bounds{0, 2147483647.0, true, false}, meaning);
}

void add_cavity(ModelBuilder& m, const ParsedCard& c, Cavity cavity) {
  m.claim(IdSpace::Cavity, cavity.id, c, "CAVID");
  cavity.where = c.where();
  m.model().cavities.push_back(std::move(cavity));
}

}  // namespace

KeywordSpec cavity_cylinder_keyword() {
  KeywordSpec k{"CAVITY_CYLINDER",
                "a closed cylindrical cavity on a master node, with true curvature (pdamp)",
                {},
                {},
                false,
                nullptr};
  CardSpec card1{{positive_id("CAVID", "cavity id"), positive_id("NID", "master node (with mass)"),
                  positive_id("PID", "wall part (its material)"),
                  optional_real("XC", 0.0, "length", Bounds(), "centre x"),
                  optional_real("YC", 0.0, "length", Bounds(), "centre y"),
                  optional_real("ZC", 0.0, "length", Bounds(), "centre z"),
                  optional_real("AX", 0.0, "1", Bounds(), "axis x"), optional_real("AY", 0.0, "1", Bounds(), "axis y"),
                  optional_real("AZ", 1.0, "1", Bounds(), "axis z (the axis defaults to z)")}};
  // Nine fields make a 90-column card in fixed format; free format is the easier way to write it.
  CardSpec card2{{required_real("D", "length", positive(), "inner diameter"),
                  required_real("L", "length", positive(), "inner length")}};
  k.repeat = {card1, card2};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      Cavity cav;
      cav.id = c.integer("CAVID");
      cav.kind = CavityKind::Cylinder;
      cav.master_node = c.integer("NID");
      cav.wall_part = c.integer("PID");
      cav.centre = read_vec3(c, "XC", "YC", "ZC");
      const Vec3 axis = read_vec3(c, "AX", "AY", "AZ");
      if (axis.norm() == 0.0) c.fail("AX", "the axis (AX, AY, AZ) must not be zero");
      cav.axis = axis.normalized();
      cav.diameter = group[1].real("D");
      cav.length = group[1].real("L");
      add_cavity(m, c, cav);
    }
  };
  return k;
}

KeywordSpec cavity_box_keyword() {
  KeywordSpec k{"CAVITY_BOX", "an axis-aligned box cavity on a master node (pdamp)", {}, {}, false, nullptr};
  CardSpec card{{positive_id("CAVID", "cavity id"), positive_id("NID", "master node (with mass)"),
                 positive_id("PID", "wall part (its material)")}};
  for (const char* name : {"XMIN", "YMIN", "ZMIN", "XMAX", "YMAX", "ZMAX"})
    card.fields.push_back(required_real(name, "length", Bounds(), "inner wall position"));
  k.repeat = {card};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      Cavity cav;
      cav.id = c.integer("CAVID");
      cav.kind = CavityKind::Box;
      cav.master_node = c.integer("NID");
      cav.wall_part = c.integer("PID");
      cav.box_min = read_vec3(c, "XMIN", "YMIN", "ZMIN");
      cav.box_max = read_vec3(c, "XMAX", "YMAX", "ZMAX");
      cav.centre = 0.5 * (cav.box_min + cav.box_max);
      for (int d = 0; d < 3; ++d)
        if (cav.box_max[d] <= cav.box_min[d])
          c.fail(std::string(1, "XYZ"[d]) + "MAX",
                 "must be greater than " + std::string(1, "XYZ"[d]) + "MIN (" + format_real(cav.box_min[d]) + ")");
      add_cavity(m, c, cav);
    }
  };
  return k;
}

KeywordSpec element_shell_keyword() {
  KeywordSpec k{"ELEMENT_SHELL", "a facet of a faceted cavity wall (N4 = N3: a triangle)", {}, {}, false, nullptr};
  k.repeat = {CardSpec{{positive_id("EID", "element id"), positive_id("PID", "part"), positive_id("N1", "node 1"),
                        positive_id("N2", "node 2"), positive_id("N3", "node 3"),
                        optional_int("N4", 0, non_negative(), "node 4 (0 or N3: a triangle)"),
                        ignored_field("N5", FieldKind::Integer), ignored_field("N6", FieldKind::Integer),
                        ignored_field("N7", FieldKind::Integer), ignored_field("N8", FieldKind::Integer)},
                       {8, 8, 8, 8, 8, 8, 8, 8, 8, 8}}};  // LS-DYNA's card: ten fields of 8
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.claim(IdSpace::Shell, c.integer("EID"), c, "EID");
      ShellElement s;
      s.id = c.integer("EID");
      s.part = c.integer("PID");
      s.nodes = {c.integer("N1"), c.integer("N2"), c.integer("N3"), c.integer("N4")};
      if (s.nodes[3] == 0) s.nodes[3] = s.nodes[2];
      s.where = c.where();
      m.model().shells.push_back(s);
    }
  };
  return k;
}

KeywordSpec constrained_rigid_surface_keyword() {
  KeywordSpec k{"CONSTRAINED_RIGID_SURFACE",
                "a faceted cavity: a closed shell part linked to a master node (pdamp)",
                {},
                {},
                false,
                nullptr};
  k.repeat = {CardSpec{{positive_id("CAVID", "cavity id"), positive_id("PID", "shell part"),
                        positive_id("NID", "master node (with mass)")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      Cavity cav;
      cav.id = c.integer("CAVID");
      cav.kind = CavityKind::Shell;
      cav.wall_part = c.integer("PID");
      cav.master_node = c.integer("NID");
      add_cavity(m, c, cav);
    }
  };
  return k;
}

}  // namespace pdamp
