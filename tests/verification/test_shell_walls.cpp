// Faceted cavity walls (*ELEMENT_SHELL + *CONSTRAINED_RIGID_SURFACE): a sphere dropped on the shared
// diagonal of the two triangles of a quad touches both at one point; pdamp keeps one contact, so
// the impact is the flat-wall Hertz impact (compare with the same drop in a *CAVITY_BOX). Without
// the de-duplication the stiffness would double (peak force x 2^(2/5)); a drop just off the diagonal
// has a face contact on one triangle and an edge contact on the other, and the edge one must go.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/text.h"
#include "core/vec3.h"
#include "support/run_deck.h"

using pdamp::test::DeckRun;

namespace {

// A closed cube [0, 0.02]^3 of six quads, normals consistently outward.
const char* kCube =
    "*NODE\n11, 0, 0, 0\n12, 0.02, 0, 0\n13, 0.02, 0.02, 0\n14, 0, 0.02, 0\n"
    "15, 0, 0, 0.02\n16, 0.02, 0, 0.02\n17, 0.02, 0.02, 0.02\n18, 0, 0.02, 0.02\n"
    "*ELEMENT_SHELL\n1, 3, 11, 14, 13, 12\n2, 3, 15, 16, 17, 18\n3, 3, 11, 12, 16, 15\n"
    "4, 3, 12, 13, 17, 16\n5, 3, 13, 14, 18, 17\n6, 3, 14, 11, 15, 18\n"
    "*PART\nshell walls\n3, 0, 2\n*CONSTRAINED_RIGID_SURFACE\n1, 3, 1\n";

std::string deck(bool shell, double x, double y) {
  std::string d =
      "*KEYWORD\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 1.0\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 1, 1, 1, 1\n"
      "*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n";
  d += shell ? kCube : "*PART\nwalls\n2, 0, 2\n*CAVITY_BOX\n1, 1, 2, 0, 0, 0, 0.02, 0.02, 0.02\n";
  d += "*NODE\n2, " + std::to_string(x) + ", " + std::to_string(y) +
       ", 0.0015\n*PARTICLE_SPHERE\n2, 1, 0.001\n*INITIAL_VELOCITY_NODE\n2, 0.0, 0.0, -0.5\n"
       "*CONTROL_PARTICLE\n0.5\n*CONTROL_TERMINATION\n1.0\n*END\n";
  return d;
}

struct Drop {
  double peak_force = 0, rebound = 0;
};

Drop drop(bool shell, double x, double y) {
  DeckRun run(deck(shell, x, y));
  Drop r;
  bool touched = false;
  for (int k = 0; k < 1000000; ++k) {
    run->step();
    const double f = run.force(2).norm();
    r.peak_force = std::max(r.peak_force, f);
    if (f > 0) touched = true;
    if (touched && f == 0.0) break;
  }
  r.rebound = run.v(2).z();
  return r;
}

}  // namespace

TEST_CASE("shell walls: a drop on a shared facet edge is one flat-wall contact", "[verification][shell]") {
  const Drop box = drop(false, 0.01, 0.01);
  const Drop diagonal = drop(true, 0.01, 0.01);     // the floor quad 11-14-13-12 splits along 11-13
  const Drop face = drop(true, 0.015, 0.005);       // inside one triangle
  const Drop near = drop(true, 0.01 + 3e-6, 0.01);  // just off the diagonal: one face, one edge in reach
  CHECK(diagonal.peak_force == Approx(box.peak_force).epsilon(1e-9));
  CHECK(face.peak_force == Approx(box.peak_force).epsilon(1e-9));
  CHECK(near.peak_force == Approx(box.peak_force).epsilon(1e-9));
  CHECK(diagonal.rebound == Approx(box.rebound).epsilon(1e-9));
  CHECK(box.rebound == Approx(0.5).epsilon(1e-4));
}

TEST_CASE("shell walls: a particle that leaves a faceted cavity stops the run", "[verification][shell]") {
  // Fired at 400 m/s through the wall (the time step is set for 0.5 m/s): it must be caught.
  std::string d = deck(true, 0.01, 0.01);
  d.replace(d.find("0.0, 0.0, -0.5"), 14, "0.0, 0.0, -400");
  DeckRun run(d);
  bool stopped = false;
  try {
    for (int k = 0; k < 100000; ++k) run->step();
  } catch (const pdamp::RunError& e) {
    stopped = true;
    CHECK_THAT(e.what(), Catch::Contains("particle 2") && Catch::Contains("cavity 1"));
  }
  CHECK(stopped);
}

namespace {

// A sphere of radius 0.001 in the cube of kCube, fired from `start` at `velocity`; the step is set
// for VMAX 0.5 (the automatic step's design speed).
std::string fired_deck(const pdamp::Vec3& start, const pdamp::Vec3& velocity) {
  auto text = [](const pdamp::Vec3& v) {
    return pdamp::format_real(v.x()) + ", " + pdamp::format_real(v.y()) + ", " + pdamp::format_real(v.z());
  };
  return std::string(
             "*KEYWORD\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 1.0\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 1, 1, 1, 1\n"
             "*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n") +
         kCube + "*NODE\n2, " + text(start) + "\n*PARTICLE_SPHERE\n2, 1, 0.001\n*INITIAL_VELOCITY_NODE\n2, " +
         text(velocity) + "\n*CONTROL_PARTICLE\n0.5\n*CONTROL_TERMINATION\n1.0\n*END\n";
}

}  // namespace

TEST_CASE("shell walls: at speeds up to 4 x VMAX no impact tunnels, on a face, a shared edge, a cube edge or a corner",
          "[verification][shell]") {
  using pdamp::Vec3;
  struct Target {
    const char* name;
    Vec3 point, from;  // the wall point aimed at; the direction the sphere comes from
  };
  const Target targets[] = {
      {"face, head on", {0.015, 0.005, 0.0}, {0, 0, 1}},
      {"face, 60 degrees off the normal", {0.008, 0.005, 0.0}, {std::sqrt(3.0), 0, 1}},
      {"shared diagonal of two triangles", {0.01, 0.01, 0.0}, {1, 1, 1}},
      {"cube edge", {0.01, 0.0, 0.0}, {0, 1, 1}},
      {"cube corner", {0.0, 0.0, 0.0}, {1, 1, 1}},
      {"cube corner, glancing", {0.0, 0.0, 0.0}, {1, 0.35, 0.3}},
  };
  constexpr double kRadius = 0.001;
  for (const Target& t : targets)
    for (double speed : {0.5, 2.0}) {
      INFO(t.name << " at " << speed << " m/s");
      const Vec3 from = t.from.normalized();
      DeckRun run(fired_deck(t.point + 6.0 * kRadius * from, -speed * from));
      double closest = 1.0;  // the centre's least distance to any of the cube's planes
      bool touched = false;
      // Long enough to travel 14 radii: the 5 to the wall, the impacts, and away again.
      const double duration = 14.0 * kRadius / speed;
      while (run->time() < duration) {
        run->step();
        const Vec3& x = run.x(2);
        for (int d = 0; d < 3; ++d) closest = std::min({closest, x[d], 0.02 - x[d]});
        touched = touched || run.force(2).norm() > 0.0;
      }
      CHECK(touched);
      // Hertz at 4 x VMAX overlaps by about 1 % of the radius: the centre stays a radius inside.
      CHECK(closest > 0.95 * kRadius);
    }
}
