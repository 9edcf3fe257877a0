#include <array>

#include "deck/keywords/keyword_families.h"

namespace pdamp {
namespace {

FieldSpec node_id(const std::string& name, const std::string& meaning) {
  return required_int(name, Bounds{0, 2147483647.0, true, false}, meaning);
}
FieldSpec dof_field() { return required_int("DOF", between(1, 3), "degree of freedom: 1 x, 2 y, 3 z"); }

}  // namespace

KeywordSpec node_keyword() {
  KeywordSpec k{"NODE", "nodes: structural (with a mass) and particle-centre nodes", {}, {}, false, nullptr};
  k.repeat = {CardSpec{
      {node_id("NID", "node id"), optional_real("X", 0.0, "length", Bounds(), "x coordinate"),
       optional_real("Y", 0.0, "length", Bounds(), "y coordinate"),
       optional_real("Z", 0.0, "length", Bounds(), "z coordinate"),
       optional_int("TC", 0, between(0, 7),
                    "translations held: 0 none, 1 x, 2 y, 3 z, 4 x and y, 5 y and z, 6 z and x, 7 all three"),
       optional_int("RC", 0, between(0, 7),
                    "rotations held, coded as TC: 0 and 7 accepted (pdamp's nodes do not rotate), 1-6 refused")},
      {8, 16, 16, 16, 8, 8}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.claim(IdSpace::Node, c.integer("NID"), c, "NID");
      m.model().nodes.push_back({c.integer("NID"), read_vec3(c, "X", "Y", "Z"), c.where()});
      // LS-DYNA's constraint codes: the translations a code holds (x, y, z).
      static constexpr std::array<std::array<bool, 3>, 8> kHeld{{{false, false, false},
                                                                 {true, false, false},
                                                                 {false, true, false},
                                                                 {false, false, true},
                                                                 {true, true, false},
                                                                 {false, true, true},
                                                                 {true, false, true},
                                                                 {true, true, true}}};
      const int rc = c.integer("RC");
      if (rc != 0 && rc != 7)
        c.fail("RC", "rotations held in part (" + std::to_string(rc) +
                         ") need nodes that rotate, which pdamp's do not yet: every rotation is held (RC 7) or "
                         "none is constrained (RC 0)");
      if (const int tc = c.integer("TC"); tc != 0) {
        FixedDofs f{c.integer("NID"), {}, c.where()};
        for (int d = 0; d < 3; ++d)
          f.fixed[static_cast<size_t>(d)] = kHeld[static_cast<size_t>(tc)][static_cast<size_t>(d)];
        for (int d = 3; d < 6; ++d) f.fixed[static_cast<size_t>(d)] = rc == 7;
        m.model().fixed_dofs.push_back(f);
      }
    }
  };
  return k;
}

KeywordSpec element_mass_keyword() {
  KeywordSpec k{"ELEMENT_MASS", "a lumped mass on a node; a node with mass is a structural node", {}, {}, false,
                nullptr};
  k.repeat = {CardSpec{{node_id("EID", "element id"), node_id("NID", "node id"),
                        required_real("MASS", "mass", non_negative(), "lumped mass (masses on one node add up)"),
                        ignored_field("PID", FieldKind::Integer)},
                       {8, 8, 16, 8}}};  // LS-DYNA's card
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.claim(IdSpace::MassElement, c.integer("EID"), c, "EID");
      m.model().masses.push_back({c.integer("EID"), c.integer("NID"), c.real("MASS"), c.where()});
    }
  };
  return k;
}

KeywordSpec element_spring_ground_keyword() {
  KeywordSpec k{"ELEMENT_SPRING_GROUND",
                "a linear spring and dashpot from a node to ground along one DOF (pdamp)",
                {},
                {},
                false,
                nullptr};
  k.repeat = {CardSpec{{node_id("EID", "element id"), node_id("NID", "node id"), dof_field(),
                        required_real("K", "force/length", non_negative(), "spring stiffness"),
                        optional_real("C", 0.0, "force*time/length", non_negative(), "dashpot coefficient")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.claim(IdSpace::Spring, c.integer("EID"), c, "EID");
      m.model().springs.push_back(
          {c.integer("EID"), c.integer("NID"), 0, c.integer("DOF"), c.real("K"), c.real("C"), c.where()});
    }
  };
  return k;
}

KeywordSpec element_spring_keyword() {
  KeywordSpec k{
      "ELEMENT_SPRING", "a linear spring and dashpot between two structural nodes along one DOF (pdamp)", {}, {}, false,
      nullptr};
  k.repeat = {CardSpec{{node_id("EID", "element id"), node_id("N1", "first node"), node_id("N2", "second node"),
                        dof_field(), required_real("K", "force/length", non_negative(), "spring stiffness"),
                        optional_real("C", 0.0, "force*time/length", non_negative(), "dashpot coefficient")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.claim(IdSpace::Spring, c.integer("EID"), c, "EID");
      m.model().springs.push_back(
          {c.integer("EID"), c.integer("N1"), c.integer("N2"), c.integer("DOF"), c.real("K"), c.real("C"), c.where()});
    }
  };
  return k;
}

KeywordSpec boundary_spc_node_keyword() {
  KeywordSpec k{"BOUNDARY_SPC_NODE", "fixed degrees of freedom of a node", {}, {}, false, nullptr};
  CardSpec card{{node_id("NID", "node id"),
                 optional_int("CID", 0, between(0, 0), "coordinate system (only the global system, 0)")}};
  for (const char* dof : {"DOFX", "DOFY", "DOFZ", "DOFRX", "DOFRY", "DOFRZ"})
    card.fields.push_back(optional_int(dof, 0, between(0, 1), "1: fixed, 0: free"));
  k.repeat = {card};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      FixedDofs f{c.integer("NID"), {}, c.where()};
      int d = 0;
      for (const char* dof : {"DOFX", "DOFY", "DOFZ", "DOFRX", "DOFRY", "DOFRZ"}) f.fixed[d++] = c.integer(dof) == 1;
      m.model().fixed_dofs.push_back(f);
    }
  };
  return k;
}

KeywordSpec boundary_prescribed_motion_node_keyword() {
  KeywordSpec k{"BOUNDARY_PRESCRIBED_MOTION_NODE",
                "a node follows SF times a curve along one DOF (a shaker-driven cavity)",
                {},
                {},
                false,
                nullptr};
  k.repeat = {CardSpec{{node_id("NID", "node id"), dof_field(),
                        optional_int("VAD", 0, between(0, 2), "0 velocity, 1 acceleration, 2 displacement"),
                        node_id("LCID", "curve id"), optional_real("SF", 1.0, "1", Bounds(), "scale on the curve"),
                        optional_int("VID", 0, between(0, 0), "direction vector (only 0: along DOF)"),
                        optional_real("DEATH", 0.0, "time", non_negative(), "time the motion ends (0: never)"),
                        optional_real("BIRTH", 0.0, "time", non_negative(), "time the motion starts")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.model().prescribed_motions.push_back({c.integer("NID"), c.integer("DOF"),
                                              static_cast<MotionKind>(c.integer("VAD")), c.integer("LCID"),
                                              c.real("SF"), c.real("DEATH"), c.real("BIRTH"), c.where()});
    }
  };
  return k;
}

}  // namespace pdamp
