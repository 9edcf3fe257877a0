#include "deck/keywords/keyword_families.h"

namespace pdamp {
namespace {

FieldSpec positive_id(const std::string& name, const std::string& meaning) {
  return required_int(name, Bounds{0, 2147483647.0, true, false}, meaning);
}

}  // namespace

KeywordSpec particle_sphere_keyword() {
  KeywordSpec k{"PARTICLE_SPHERE", "a spherical particle on a particle-centre node (pdamp)", {}, {}, false, nullptr};
  k.repeat = {CardSpec{{positive_id("NID", "the particle's centre node (defined by *NODE)"),
                        positive_id("PID", "part (its material)"),
                        required_real("RADIUS", "length", positive(), "sphere radius")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      m.claim(IdSpace::Particle, c.integer("NID"), c, "NID");
      ParticleSphere p;
      p.node = c.integer("NID");
      p.part = c.integer("PID");
      p.radius = c.real("RADIUS");
      p.where = c.where();
      m.model().particles.push_back(p);
    }
  };
  return k;
}

KeywordSpec particle_generate_keyword() {
  KeywordSpec k{"PARTICLE_GENERATE",
                "N non-overlapping spheres placed at random in a cavity, reproducible per SEED (pdamp)",
                {},
                {},
                false,
                nullptr};
  k.repeat = {
      CardSpec{{positive_id("PID", "part (its material)"), positive_id("CAVID", "cavity to fill"),
                required_int("N", between(0, 1e8), "number of spheres"),
                required_real("RADIUS", "length", positive(), "sphere radius (the smallest, with RADMAX)"),
                optional_int("SEED", 1, between(0, 2147483647.0), "random seed"),
                optional_int("NID0", 0, between(0, 2147483647.0), "first node id (0: after the largest node id)"),
                optional_real("RADMAX", 0.0, "length", non_negative(),
                              "largest radius: radii uniform in [RADIUS, RADMAX] (0: all RADIUS)")}}};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    for (const auto& group : b.groups()) {
      const ParsedCard& c = group[0];
      ParticleGeneration g;
      g.part = c.integer("PID");
      g.cavity = c.integer("CAVID");
      g.count = c.integer("N");
      g.radius = c.real("RADIUS");
      g.radius_max = c.given("RADMAX") && c.real("RADMAX") > 0 ? c.real("RADMAX") : g.radius;
      g.seed = static_cast<std::uint64_t>(c.integer("SEED"));
      g.first_node = c.integer("NID0");
      g.where = c.where();
      m.model().generations.push_back(g);
    }
  };
  return k;
}

KeywordSpec contact_particle_keyword() {
  KeywordSpec k{"CONTACT_PARTICLE",
                "the contact laws for particle-particle and particle-wall contact (pdamp)",
                {},
                {},
                true,
                nullptr};
  k.head = {CardSpec{
      {optional_real("FRIC", 0.0, "1", non_negative(), "kinetic friction, particle-particle"),
       optional_real("FRICW", 0.0, "1", non_negative(), "kinetic friction, particle-wall (default FRIC)"),
       optional_int("TMODEL", 1, positive(),
                    "1 Coulomb (paper eq. 6), 2 Coulomb with viscous friction GAMT, 3 Mindlin spring"),
       optional_real("GAMT", 0.0, "force*time/length", non_negative(),
                     "viscous friction coefficient for TMODEL 2 (Haff-Werner)"),
       optional_int("NMODEL", 1, positive(),
                    "1 from the material (Hertz or Lee-Radok), 2 Hertz with restitution damping, "
                    "3 linear spring KN"),
       optional_real("COR", 1.0, "1", Bounds{0.0, 1.0, true, false}, "coefficient of restitution for NMODEL 2"),
       optional_real("KN", 0.0, "force/length", non_negative(), "normal stiffness for NMODEL 3"),
       optional_real("SFS", 1.0, "1", positive(),
                     "stiffness scaling: factor on the contact moduli E* and G* (and KN)")}}};
  // Card 2 (like LS-DYNA's THERMAL_FRICTION card of a contact): friction against temperature.
  CardSpec thermal{
      {optional_int("LCFRIC", 0, non_negative(), "curve of FRIC against temperature (*CONTROL_TEMPERATURE); 0: FRIC"),
       optional_int("LCFRICW", 0, non_negative(),
                    "curve of FRICW against temperature; 0: FRICW (or, FRICW empty, the friction at T)")}};
  thermal.optional = true;
  k.head.push_back(thermal);
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    const ParsedCard& c = b.head()[0];
    ContactSettings& s = m.model().contact;
    s.friction = c.real("FRIC");
    s.wall_friction = c.given("FRICW") ? c.real("FRICW") : s.friction;
    s.wall_friction_given = c.given("FRICW");
    s.friction_curve = b.head()[1].integer("LCFRIC");
    s.wall_friction_curve = b.head()[1].integer("LCFRICW");
    s.curves_where = b.head()[1].where();
    // What each law number needs is checked by the contact-law registry (select_contact_laws).
    s.tangential_model = static_cast<int>(c.integer("TMODEL"));
    s.viscous_friction = c.real("GAMT");
    s.normal_model = static_cast<int>(c.integer("NMODEL"));
    s.restitution = c.real("COR");
    s.restitution_given = c.given("COR");
    s.normal_stiffness = c.real("KN");
    s.stiffness_scale = c.real("SFS");
    s.given = true;
    s.where = c.where();
  };
  return k;
}

}  // namespace pdamp
