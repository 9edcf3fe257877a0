// Every keyword of deck.md section 2 read into the model with its values (tests/data/every_keyword).
#include <catch2/catch.hpp>
#include <cmath>

#include "core/sphere.h"
#include "deck/deck_reader.h"

namespace {

const pdamp::Model& model() {
  static const pdamp::Model m = pdamp::read_deck(PDAMP_TEST_DATA "/every_keyword/every_keyword.k");
  return m;
}

}  // namespace

TEST_CASE("every keyword: title, units, controls", "[keywords]") {
  const pdamp::Model& m = model();
  CHECK(m.title == "every keyword");
  CHECK(m.units.given);
  CHECK(m.units.length == "m");
  CHECK(m.units.time == "s");
  CHECK(m.controls.end_time == 0.5);
  CHECK(m.controls.end_cycle == 1000);
  CHECK(m.controls.fixed_time_step == 1.0e-7);
  CHECK(m.controls.time_step_scale == 0.8);
  CHECK(m.controls.impact_speed == 2.0);
  CHECK(m.controls.skin == 1.0e-4);
}

TEST_CASE("every keyword: structure", "[keywords]") {
  const pdamp::Model& m = model();
  CHECK(m.node_mass(1) == 0.75);  // two mass elements add up
  CHECK(m.node_mass(2) == 1.0);
  CHECK(m.is_structural(3));  // massless but fixed and prescribed in x, y, z
  REQUIRE(m.springs.size() == 2);
  CHECK(m.springs[0].node2 == 0);
  CHECK(m.springs[0].dof == 3);
  CHECK(m.springs[0].stiffness == 4.0e4);
  CHECK(m.springs[0].damping == 2.0);
  CHECK(m.springs[1].node1 == 1);
  CHECK(m.springs[1].node2 == 2);
  REQUIRE(m.fixed_dofs.size() == 2);
  CHECK(m.fixed_dofs[0].fixed == std::array<bool, 6>{true, true, false, true, true, true});
  CHECK(m.fixed_dofs[1].fixed == std::array<bool, 6>{true, true, true, false, false, false});
  REQUIRE(m.prescribed_motions.size() == 1);
  const pdamp::PrescribedMotion& p = m.prescribed_motions[0];
  CHECK(p.kind == pdamp::MotionKind::Displacement);
  CHECK(p.curve == 8);
  CHECK(p.scale == 1.5);
  CHECK(p.death == 0.4);
  CHECK(p.birth == 0.01);
}

TEST_CASE("every keyword: materials and parts", "[keywords]") {
  const pdamp::Model& m = model();
  REQUIRE(m.material(1));
  CHECK(m.material(1)->kind == pdamp::MaterialKind::Elastic);
  CHECK(m.material(1)->density == 7800.0);
  CHECK(m.material(1)->poisson_ratio == 0.3);
  const pdamp::Material& v = *m.material(2);
  CHECK(v.kind == pdamp::MaterialKind::ViscoelasticMaxwell3);
  CHECK(v.youngs_modulus == 3.0e9);
  CHECK(v.long_term_modulus == 1.0e9);
  CHECK(v.relaxation_time == 1.0e-5);
  CHECK(m.material(3)->kind == pdamp::MaterialKind::Rigid);
  CHECK(m.material(3)->youngs_modulus == 0.0);
  REQUIRE(m.parts.size() == 4);  // two in one *PART block
  CHECK(m.part(2)->heading == "viscoelastic spheres");
  CHECK(m.part(2)->material == 2);
}

TEST_CASE("every keyword: particles and cavities", "[keywords]") {
  const pdamp::Model& m = model();
  REQUIRE(m.particles.size() == 12);  // two explicit, then the ten generated
  CHECK(m.particles[0].position == pdamp::Vec3(0.001, 0.002, 0.003));
  CHECK(m.particles[0].cavity == 1);
  CHECK(m.particles[1].cavity == 1);
  REQUIRE(m.generations.size() == 1);
  const pdamp::ParticleGeneration& g = m.generations[0];
  CHECK(g.count == 10);
  CHECK(g.seed == 42);
  CHECK(g.first_node == 5000);
  CHECK(g.radius_max == 0.0006);
  CHECK(m.particle_count(1) == 11);
  double volume = pdamp::sphere_volume(5e-4);
  for (size_t k = 2; k < 12; ++k) {
    const pdamp::ParticleSphere& s = m.particles[k];
    CHECK(s.node == 5000 + static_cast<int>(k) - 2);
    CHECK(s.cavity == 2);
    CHECK(s.radius >= 4e-4);
    CHECK(s.radius <= 6e-4);
    CHECK(m.cavity(2)->holds_sphere(s.position, s.radius, 0.0));
    REQUIRE(m.node(s.node));  // generated spheres get nodes of their own
    volume += pdamp::sphere_volume(s.radius);
  }
  CHECK(m.particle_mass(1) == Approx(7800.0 * volume).epsilon(1e-12));
  const pdamp::Cavity& cyl = *m.cavity(2);
  CHECK(cyl.kind == pdamp::CavityKind::Cylinder);
  CHECK(cyl.axis == pdamp::Vec3::UnitX());
  CHECK(cyl.diameter == 0.02);
  CHECK(cyl.length == 0.03);
  CHECK(cyl.volume() == Approx(M_PI / 4 * 0.02 * 0.02 * 0.03));
  const pdamp::Cavity& shell = *m.cavity(3);
  CHECK(shell.kind == pdamp::CavityKind::Shell);
  CHECK(shell.triangles.size() == 12);
  CHECK(shell.volume() == Approx(8e-9));
  CHECK(shell.holds_sphere(pdamp::Vec3(0.101, 0, 0), 0.0009, 0.0));
  CHECK_FALSE(shell.holds_sphere(pdamp::Vec3(0.101, 0, 0), 0.0011, 0.0));
  CHECK_FALSE(shell.holds_sphere(pdamp::Vec3(0.0, 0, 0), 0.0001, 0.0));
}

TEST_CASE("every keyword: contact, loads, curves, initial conditions", "[keywords]") {
  const pdamp::Model& m = model();
  CHECK(m.contact.friction == 0.3);
  CHECK(m.contact.wall_friction == 0.2);
  CHECK(m.contact.tangential_model == 3);
  CHECK(m.contact.normal_model == 2);
  CHECK(m.contact.restitution == 0.6);
  REQUIRE(m.gravity);
  CHECK(m.gravity->acceleration.z() == -9.81);
  REQUIRE(m.centrifugal);
  CHECK(m.centrifugal->omega == Approx(2 * M_PI * 50));
  CHECK(m.centrifugal->axis == pdamp::Vec3::UnitY());
  CHECK(m.centrifugal->coriolis);
  REQUIRE(m.sine_loads.size() == 1);
  CHECK(m.sine_loads[0].phase_deg == 90.0);
  CHECK(m.sine_loads[0].t_end == 0.4);
  REQUIRE(m.sweep_loads.size() == 2);
  CHECK(m.sweep_loads[0].mode == pdamp::SweepMode::Stepped);
  CHECK(m.sweep_loads[0].steps == 7);
  CHECK(m.sweep_loads[0].duration() == Approx(0.35));
  CHECK(m.sweep_loads[1].mode == pdamp::SweepMode::Logarithmic);
  CHECK(m.sweep_loads[1].duration() == 0.3);
  REQUIRE(m.curve_loads.size() == 1);
  CHECK(m.curve_loads[0].scale == 2.5);
  // Curve 7: SFA 2, SFO 3 -> value(t) = 3 * f(t / 2); f linear from (0, 0) to (1, 10), held after.
  const pdamp::Curve& c7 = *m.curve(7);
  CHECK(c7.value(1.0) == Approx(15.0));
  CHECK(c7.value(5.0) == Approx(30.0));
  CHECK(c7.value(-1.0) == Approx(0.0));
  const pdamp::Curve& c8 = *m.curve(8);
  CHECK(c8.is_function);
  CHECK(c8.value(1.0 / 200.0) == Approx(5.0e-4));  // a quarter period at 50 Hz
  REQUIRE(m.initial_velocities.size() == 1);
  CHECK(m.initial_velocities[0].angular_velocity == pdamp::Vec3(1, 2, 3));
  REQUIRE(m.initial_displacements.size() == 1);
  CHECK(m.initial_displacements[0].displacement.z() == 0.001);
}

TEST_CASE("every keyword: output requests", "[keywords]") {
  const pdamp::Model& m = model();
  REQUIRE(m.outputs.history_nodes.size() == 2);
  CHECK(m.outputs.history_nodes[1].node == 100);
  CHECK(m.outputs.history_interval == 1.0e-4);
  CHECK(m.outputs.energy_interval == 2.0e-4);
  CHECK(m.outputs.vtk_interval == 1.0e-3);
  CHECK(m.outputs.hdf5_interval == 2.0e-3);
  CHECK(m.outputs.restart_interval == 0.1);
}
