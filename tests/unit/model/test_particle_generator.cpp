// The reproducible random numbers (core/random.h) and the *PARTICLE_GENERATE placement
// (model/particle_generator.h).
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/random.h"
#include "model/particle_generator.h"
#include "model/particle_overlap.h"

using pdamp::Cavity;
using pdamp::CavityKind;
using pdamp::ParticleGeneration;
using pdamp::ParticleSphere;
using pdamp::Rng;
using pdamp::Vec3;

namespace {

Cavity box_cavity(int id, const Vec3& lo, const Vec3& hi) {
  Cavity c;
  c.id = id;
  c.kind = CavityKind::Box;
  c.box_min = lo;
  c.box_max = hi;
  return c;
}

Cavity cylinder_cavity(int id, const Vec3& centre, const Vec3& axis, double diameter, double length) {
  Cavity c;
  c.id = id;
  c.kind = CavityKind::Cylinder;
  c.centre = centre;
  c.axis = axis.normalized();
  c.diameter = diameter;
  c.length = length;
  return c;
}

// A closed cube of 12 triangles, all wound outward (so that Cavity::volume's signed sum is right).
Cavity shell_cube(int id, const Vec3& lo, double side) {
  Cavity c;
  c.id = id;
  c.kind = CavityKind::Shell;
  auto corner = [&](int i, int j, int k) { return Vec3(lo + side * Vec3(i, j, k)); };
  // Each face's corners counter-clockwise seen from outside.
  const int faces[6][4][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},   // z = 0
                              {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},   // z = 1
                              {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},   // y = 0
                              {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},   // y = 1
                              {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},   // x = 0
                              {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};  // x = 1
  for (const auto& f : faces) {
    const Vec3 a = corner(f[0][0], f[0][1], f[0][2]), b = corner(f[1][0], f[1][1], f[1][2]),
               d = corner(f[2][0], f[2][1], f[2][2]), e = corner(f[3][0], f[3][1], f[3][2]);
    c.triangles.push_back({a, b, d});
    c.triangles.push_back({a, d, e});
  }
  return c;
}

ParticleGeneration generation(int cavity, int count, double radius, double radius_max, std::uint64_t seed,
                              int first_node = 1000) {
  ParticleGeneration g;
  g.part = 3;
  g.cavity = cavity;
  g.count = count;
  g.radius = radius;
  g.radius_max = radius_max;
  g.seed = seed;
  g.first_node = first_node;
  g.where = {"deck.k", 42};
  return g;
}

// Everything the placement promises, checked independently of its own grid.
void check_placement(const std::vector<ParticleSphere>& spheres, const ParticleGeneration& g, const Cavity& c,
                     const std::vector<ParticleSphere>& obstacles = {}) {
  REQUIRE(spheres.size() == static_cast<size_t>(g.count));
  for (size_t n = 0; n < spheres.size(); ++n) {
    const ParticleSphere& s = spheres[n];
    CHECK(s.node == g.first_node + static_cast<int>(n));
    CHECK(s.part == g.part);
    CHECK(s.cavity == g.cavity);
    CHECK(s.where.line == g.where.line);
    CHECK(s.radius >= g.radius);
    CHECK(s.radius <= g.radius_max);
    if (!c.holds_sphere(s.position, s.radius, 0.0)) FAIL("sphere of node " << s.node << " is not inside the cavity");
  }
  std::vector<ParticleSphere> all = obstacles;
  all.insert(all.end(), spheres.begin(), spheres.end());
  const auto overlap = pdamp::find_overlap(all, 0.0);
  if (overlap) FAIL("spheres " << overlap->first << " and " << overlap->second << " overlap");
}

// |mean - expected| within 5 standard errors; `sd` is one sample's standard deviation.
void check_mean(double sum, size_t n, double expected, double sd) {
  const double mean = sum / static_cast<double>(n);
  CHECK(std::abs(mean - expected) < 5 * sd / std::sqrt(static_cast<double>(n)));
}

// A count out of n with probability 1/2, within 5 binomial standard deviations.
void check_half(size_t count, size_t n) {
  CHECK(std::abs(static_cast<double>(count) - 0.5 * static_cast<double>(n)) <
        5 * std::sqrt(0.25 * static_cast<double>(n)));
}

}  // namespace

// Reference values: the published xoshiro256** outputs for the state {1, 2, 3, 4} (those of the
// reference C implementation, as checked in the rand_xoshiro crate's tests), and the published first
// splitmix64 outputs from 0. The other values were computed with an independent Python transcription,
// run when these tests were written (Python 3.11; its Rng(42) first output, 1546998764402558742, also
// matches rand_xoshiro's Xoshiro256StarStar::seed_from_u64(42)):
//
//   M = (1 << 64) - 1
//   def splitmix64(x):
//       x = (x + 0x9E3779B97F4A7C15) & M; z = x
//       z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
//       z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
//       return x, z ^ (z >> 31)
//   def rotl(x, k): return ((x << k) | (x >> (64 - k))) & M
//   class Rng:
//       def __init__(self, seed):
//           self.s, x = [], seed
//           for _ in range(4): x, z = splitmix64(x); self.s.append(z)
//       def next(self):
//           s = self.s; r = (rotl((s[1] * 5) & M, 7) * 9) & M; t = (s[1] << 17) & M
//           s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45)
//           return r
//       def uniform(self): return (self.next() >> 11) * 2.0**-53
//   def fma(x, y, z): return float(Fraction(x) * Fraction(y) + Fraction(z))  # one rounding
//   def uniform_ab(rng, a, b): return fma(b - a, rng.uniform(), a)
//
// and, for the pinned centres, the generator's sampling formulas transcribed the same way (box:
// uniform_ab(lo + r, hi - r) per axis; cylinder: the basis and fma chain of particle_generator.cpp).
TEST_CASE("Rng: xoshiro256** reference outputs from the state {1, 2, 3, 4}", "[generator]") {
  Rng rng(0);
  rng.set_state({1, 2, 3, 4});
  const std::uint64_t expected[] = {11520ULL,
                                    0ULL,
                                    1509978240ULL,
                                    1215971899390074240ULL,
                                    1216172134540287360ULL,
                                    607988272756665600ULL,
                                    16172922978634559625ULL,
                                    8476171486693032832ULL,
                                    10595114339597558777ULL,
                                    2904607092377533576ULL};
  for (std::uint64_t e : expected) CHECK(rng.next() == e);
}

TEST_CASE("Rng: splitmix64 seeding and the first outputs of fixed seeds", "[generator]") {
  std::uint64_t x = 0;
  CHECK(pdamp::splitmix64(x) == 0xe220a8397b1dcdafULL);
  CHECK(pdamp::splitmix64(x) == 0x6e789e6aa1b965f4ULL);
  CHECK(pdamp::splitmix64(x) == 0x06c45d188009454fULL);
  CHECK(pdamp::splitmix64(x) == 0xf88bb8a8724c81ecULL);

  CHECK(Rng(0).state() ==
        Rng::State{0xe220a8397b1dcdafULL, 0x6e789e6aa1b965f4ULL, 0x06c45d188009454fULL, 0xf88bb8a8724c81ecULL});
  Rng zero(0);
  CHECK(zero.next() == 0x99ec5f36cb75f2b4ULL);
  CHECK(zero.next() == 0xbf6e1f784956452aULL);

  Rng one(1);
  CHECK(one.state() ==
        Rng::State{0x910a2dec89025cc1ULL, 0xbeeb8da1658eec67ULL, 0xf893a2eefb32555eULL, 0x71c18690ee42c90bULL});
  const std::uint64_t expected_one[] = {0xb3f2af6d0fc710c5ULL, 0x853b559647364ceaULL, 0x92f89756082a4514ULL,
                                        0x642e1c7bc266a3a7ULL, 0xb27a48e29a233673ULL};
  for (std::uint64_t e : expected_one) CHECK(one.next() == e);

  Rng answer(42);
  CHECK(answer.next() == 1546998764402558742ULL);
  CHECK(answer.next() == 0x6104d9866d113a7eULL);

  Rng big(12345);
  CHECK(big.next() == 0xbe6a36374160d49bULL);
}

TEST_CASE("Rng: uniform values are exact", "[generator]") {
  Rng a(1);
  CHECK(a.uniform() == 0.7029218331588505);
  CHECK(a.uniform() == 0.5204366199388569);
  CHECK(a.uniform() == 0.5741057000197225);
  Rng b(2024);
  CHECK(b.uniform() == 0.055792889110163335);
  CHECK(b.uniform() == 0.782103772866755);
  Rng c(2024);
  CHECK(c.uniform(-2.0, 3.0) == -1.7210355544491833);
  CHECK(c.uniform(-2.0, 3.0) == 1.9105188643337752);  // fma(5, u, -2), rounded once
  CHECK(c.uniform(0.25, 0.25) == 0.25);
}

TEST_CASE("Rng: state and set_state resume the stream", "[generator]") {
  Rng a(99);
  for (int i = 0; i < 10; ++i) a.next();
  const Rng::State saved = a.state();
  std::vector<std::uint64_t> first;
  for (int i = 0; i < 5; ++i) first.push_back(a.next());
  Rng b(7);
  b.set_state(saved);
  for (std::uint64_t v : first) CHECK(b.next() == v);
  CHECK_THROWS_AS(b.set_state({0, 0, 0, 0}), std::invalid_argument);
}

TEST_CASE("Rng: uniform() mean and variance over 1e6 draws", "[generator]") {
  Rng rng(31415);
  const size_t n = 1000000;
  double sum = 0.0, sum_sq = 0.0, lowest = 1.0, highest = 0.0;
  size_t below_half = 0;
  for (size_t i = 0; i < n; ++i) {
    const double u = rng.uniform();
    sum += u;
    sum_sq += (u - 0.5) * (u - 0.5);
    lowest = std::min(lowest, u);
    highest = std::max(highest, u);
    below_half += u < 0.5;
  }
  CHECK(lowest >= 0.0);
  CHECK(highest < 1.0);
  // Mean 1/2 with sd sqrt(1/12); variance 1/12, whose estimate has sd sqrt(1/80 - 1/144) per draw.
  check_mean(sum, n, 0.5, std::sqrt(1.0 / 12));
  check_mean(sum_sq, n, 1.0 / 12, std::sqrt(1.0 / 80 - 1.0 / 144));
  check_half(below_half, n);
  // uniform(a, b) stays in [a, b].
  for (int i = 0; i < 1000; ++i) {
    const double v = rng.uniform(-3.0, -1.0);
    CHECK((v >= -3.0 && v <= -1.0));
  }
}

TEST_CASE("generator: a box, one radius; the first centres are pinned", "[generator]") {
  const Cavity c = box_cavity(1, Vec3(0, 0, 0), Vec3(2, 1, 1));
  const ParticleGeneration g = generation(1, 500, 0.03, 0.03, 7);
  const std::vector<ParticleSphere> s = pdamp::generate_particles(g, c, {});
  check_placement(s, g, c);
  for (const ParticleSphere& p : s) CHECK(p.radius == 0.03);
  // From the Python transcription: x = fma((hi - r) - (lo + r), uniform(), lo + r), rounded once (exact
  // rational arithmetic, then float()), axes x, y, z in turn, first sphere first. A deliberate change of the draw order
  // changes every deck's placement.
  CHECK(s[0].position.x() == 1.3891183754285978);
  CHECK(s[0].position.y() == 0.2920261557053572);
  CHECK(s[0].position.z() == 0.8192498141638346);
  CHECK(s[1].position.x() == 1.933329586528974);
  CHECK(s[1].position.y() == 0.9614086621030841);
  CHECK(s[1].position.z() == 0.8504075024204241);
}

TEST_CASE("generator: a cylinder's radii and first centre are pinned", "[generator]") {
  // Axis (0.36, -0.48, 0.8) (unit up to rounding) so that the cross-section basis is not trivial.
  Cavity c = cylinder_cavity(1, Vec3(1, 2, 3), Vec3(0, 0, 1), 1.0, 2.0);
  c.axis = Vec3(0.36, -0.48, 0.8);
  const ParticleGeneration g = generation(1, 5, 0.02, 0.04, 9);
  const std::vector<ParticleSphere> s = pdamp::generate_particles(g, c, {});
  check_placement(s, g, c);
  // From the Python transcription (see the top of this file): radii first, in node order; then the
  // largest sphere (index 4) first, t along the axis then x, y across it, accepted at its first draw.
  CHECK(s[0].radius == 0.020051668793714273);
  CHECK(s[1].radius == 0.02502978744831715);
  CHECK(s[2].radius == 0.02264924500225791);
  CHECK(s[3].radius == 0.034653888507417484);
  CHECK(s[4].radius == 0.0384117003644937);
  CHECK(s[4].position.x() == 1.3267216856073905);
  CHECK(s[4].position.y() == 1.80881124849534);
  CHECK(s[4].position.z() == 3.3258133822397222);
}

TEST_CASE("generator: a box, radii in [RADIUS, RADMAX]", "[generator]") {
  const Cavity c = box_cavity(2, Vec3(-1, -0.5, 2), Vec3(0, 0.5, 3));
  const ParticleGeneration g = generation(2, 400, 0.02, 0.06, 11, 1);
  const std::vector<ParticleSphere> s = pdamp::generate_particles(g, c, {});
  check_placement(s, g, c);
  double smallest = 1, largest = 0, sum = 0;
  for (const ParticleSphere& p : s) {
    smallest = std::min(smallest, p.radius);
    largest = std::max(largest, p.radius);
    sum += p.radius;
  }
  CHECK(smallest < 0.025);  // spread over the range, not all at one end
  CHECK(largest > 0.055);
  check_mean(sum, s.size(), 0.04, 0.04 / std::sqrt(12.0));
}

TEST_CASE("generator: a cylinder with a tilted axis", "[generator]") {
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  const Vec3 centre(1, 2, 3);
  const Cavity c = cylinder_cavity(3, centre, axis, 1.0, 2.0);
  const ParticleGeneration g = generation(3, 2000, 0.02, 0.04, 5);
  const std::vector<ParticleSphere> s = pdamp::generate_particles(g, c, {});
  check_placement(s, g, c);
  // Uniform: half the centres on each side of the mid-plane; half inside radius R/sqrt(2) of the
  // disk the centres may use (R = D/2 - r for each sphere).
  size_t upper = 0, inner = 0;
  double axial_sum = 0;
  for (const ParticleSphere& p : s) {
    const Vec3 d = p.position - centre;
    const double t = d.dot(axis);
    const double rho = (d - t * axis).norm();
    const double reach = 0.5 - p.radius;
    upper += t > 0;
    inner += rho * rho < reach * reach / 2;
    axial_sum += t;
  }
  check_half(upper, s.size());
  check_half(inner, s.size());
  check_mean(axial_sum, s.size(), 0.0, (2.0 - 0.04) / std::sqrt(12.0));
}

TEST_CASE("generator: a closed shell cube of 12 triangles", "[generator]") {
  const Vec3 lo(-1, 0.5, 2);
  const Cavity c = shell_cube(4, lo, 2.0);
  REQUIRE(c.volume() == Approx(8.0));
  const ParticleGeneration g = generation(4, 1000, 0.04, 0.04, 123);
  const std::vector<ParticleSphere> s = pdamp::generate_particles(g, c, {});
  check_placement(s, g, c);
  const Vec3 mid = lo + Vec3::Constant(1.0);
  Vec3 sum = Vec3::Zero();
  std::array<size_t, 3> upper{};
  for (const ParticleSphere& p : s) {
    sum += p.position;
    for (int d = 0; d < 3; ++d) upper[static_cast<size_t>(d)] += p.position[d] > mid[d];
  }
  for (int d = 0; d < 3; ++d) {
    check_mean(sum[d], s.size(), mid[d], (2.0 - 0.08) / std::sqrt(12.0));
    check_half(upper[static_cast<size_t>(d)], s.size());
  }
}

TEST_CASE("generator: uniform over a box", "[generator]") {
  const Cavity c = box_cavity(1, Vec3(0, 0, 0), Vec3(1, 1, 1));
  const ParticleGeneration g = generation(1, 3000, 0.01, 0.01, 2718);
  const std::vector<ParticleSphere> s = pdamp::generate_particles(g, c, {});
  check_placement(s, g, c);
  Vec3 sum = Vec3::Zero();
  std::array<size_t, 3> upper{};
  for (const ParticleSphere& p : s) {
    sum += p.position;
    for (int d = 0; d < 3; ++d) upper[static_cast<size_t>(d)] += p.position[d] > 0.5;
  }
  for (int d = 0; d < 3; ++d) {
    check_mean(sum[d], s.size(), 0.5, 0.98 / std::sqrt(12.0));
    check_half(upper[static_cast<size_t>(d)], s.size());
  }
}

TEST_CASE("generator: spheres already there are avoided, whatever their order", "[generator]") {
  const Cavity c = box_cavity(5, Vec3(0, 0, 0), Vec3(1, 1, 1));
  std::vector<ParticleSphere> obstacles;
  // A large explicit sphere in the middle, a few small ones, and one in another cavity far away.
  for (const auto& [x, r] : {std::pair{0.5, 0.3}, std::pair{0.1, 0.05}, std::pair{0.9, 0.05}}) {
    ParticleSphere o;
    o.node = static_cast<int>(obstacles.size()) + 1;
    o.radius = r;
    o.position = Vec3(x, 0.5, 0.5);
    o.cavity = 5;
    obstacles.push_back(o);
  }
  ParticleSphere far;
  far.node = 9;
  far.radius = 5.0;
  far.position = Vec3(100, 0, 0);
  far.cavity = 6;
  obstacles.push_back(far);

  const ParticleGeneration first = generation(5, 300, 0.03, 0.03, 1, 100);
  const std::vector<ParticleSphere> a = pdamp::generate_particles(first, c, obstacles);
  check_placement(a, first, c, obstacles);

  std::vector<ParticleSphere> reversed(obstacles.rbegin(), obstacles.rend());
  const std::vector<ParticleSphere> b = pdamp::generate_particles(first, c, reversed);
  REQUIRE(a.size() == b.size());
  for (size_t n = 0; n < a.size(); ++n) CHECK(a[n].position == b[n].position);

  // A second generation in the same cavity avoids the first as well.
  std::vector<ParticleSphere> all = obstacles;
  all.insert(all.end(), a.begin(), a.end());
  const ParticleGeneration second = generation(5, 300, 0.02, 0.04, 2, 400);
  const std::vector<ParticleSphere> s2 = pdamp::generate_particles(second, c, all);
  check_placement(s2, second, c, all);
}

TEST_CASE("generator: the same seed gives the same spheres, another seed others", "[generator]") {
  const Cavity box = box_cavity(1, Vec3(0, 0, 0), Vec3(1, 2, 1));
  const Cavity cylinder = cylinder_cavity(1, Vec3(0, 0, 0), Vec3(1, 1, 0), 1.0, 1.5);
  const Cavity shell = shell_cube(1, Vec3(0, 0, 0), 1.0);
  for (const Cavity* c : {&box, &cylinder, &shell}) {
    const ParticleGeneration g = generation(1, 300, 0.02, 0.05, 77);
    const std::vector<ParticleSphere> a = pdamp::generate_particles(g, *c, {});
    const std::vector<ParticleSphere> b = pdamp::generate_particles(g, *c, {});
    REQUIRE(a.size() == b.size());
    bool identical = true;
    for (size_t n = 0; n < a.size(); ++n)
      identical = identical && a[n].position == b[n].position && a[n].radius == b[n].radius;
    CHECK(identical);

    ParticleGeneration other = g;
    other.seed = 78;
    const std::vector<ParticleSphere> d = pdamp::generate_particles(other, *c, {});
    size_t same = 0;
    for (size_t n = 0; n < a.size(); ++n) same += a[n].position == d[n].position;
    CHECK(same == 0);
  }
}

TEST_CASE("generator: no spheres asked, none made", "[generator]") {
  const Cavity c = box_cavity(1, Vec3(0, 0, 0), Vec3(1, 1, 1));
  CHECK(pdamp::generate_particles(generation(1, 0, 0.1, 0.1, 1), c, {}).empty());
}

TEST_CASE("generator: a cavity too full for random placement", "[generator]") {
  const Cavity c = box_cavity(1, Vec3(0, 0, 0), Vec3(1, 1, 1));
  // 150 spheres of radius 0.1 would fill 63 % of the box, far past random jamming.
  const ParticleGeneration g = generation(1, 150, 0.1, 0.1, 3);
  try {
    pdamp::generate_particles(g, c, {});
    FAIL("no InputError");
  } catch (const pdamp::InputError& e) {
    CHECK(e.keyword() == "PARTICLE_GENERATE");
    CHECK(e.field() == "N");
    CHECK(e.where().line == 42);
    const std::string what = e.what();
    CHECK(what.rfind("deck.k:42: *PARTICLE_GENERATE: field N: placed only ", 0) == 0);
    CHECK(what.find(" of 150 spheres") != std::string::npos);
    CHECK(what.find(" % of cavity 1") != std::string::npos);
    CHECK(what.find("fewer or smaller spheres, or a larger cavity") != std::string::npos);
    CHECK(what.find("30 %") != std::string::npos);
  }
}

TEST_CASE("generator: a second generation with the same SEED replays the first one's places", "[generator]") {
  // A known pitfall rather than a wish: the same seed draws the same centres, each onto a sphere of
  // the first generation, so the second fails at a low fill; the message says why.
  const Cavity c = box_cavity(1, Vec3(0, 0, 0), Vec3(1, 1, 1));
  const ParticleGeneration first = generation(1, 300, 0.01, 0.01, 5, 1);
  const std::vector<ParticleSphere> a = pdamp::generate_particles(first, c, {});
  const ParticleGeneration second = generation(1, 300, 0.01, 0.01, 5, 301);
  try {
    pdamp::generate_particles(second, c, a, 200);
    FAIL("no InputError");
  } catch (const pdamp::InputError& e) {
    CHECK(e.field() == "N");
    CHECK(std::string(e.what()).find("same SEED") != std::string::npos);
  }
  ParticleGeneration other = second;
  other.seed = 6;
  check_placement(pdamp::generate_particles(other, c, a, 200), other, c, a);
}

TEST_CASE("generator: a sphere too large for a shell cavity, and bad radii", "[generator]") {
  const Cavity c = shell_cube(1, Vec3(0, 0, 0), 1.0);
  try {
    pdamp::generate_particles(generation(1, 1, 0.6, 0.6, 1), c, {}, 200);
    FAIL("no InputError");
  } catch (const pdamp::InputError& e) {
    CHECK(e.field() == "N");
    CHECK(std::string(e.what()).find("placed only 0 of 1 spheres") != std::string::npos);
    CHECK(std::string(e.what()).find("may not fit") != std::string::npos);
  }
  try {
    pdamp::generate_particles(generation(1, 1, 0.2, 0.1, 1), c, {});
    FAIL("no InputError");
  } catch (const pdamp::InputError& e) {
    CHECK(e.field() == "RADMAX");
  }
  try {
    pdamp::generate_particles(generation(1, 1, 0.0, 0.0, 1), c, {});
    FAIL("no InputError");
  } catch (const pdamp::InputError& e) {
    CHECK(e.field() == "RADIUS");
  }
}

TEST_CASE("generator: 100 000 small spheres at 10 % fill in a box", "[generator]") {
  const Cavity c = box_cavity(1, Vec3(0, 0, 0), Vec3(1, 1, 1));
  const double r = std::cbrt(0.10 / 100000 * 3 / (4 * M_PI));  // 10 % of the box's volume
  const ParticleGeneration g = generation(1, 100000, r, r, 20240601, 1);
  const std::vector<ParticleSphere> s = pdamp::generate_particles(g, c, {});
  REQUIRE(s.size() == 100000);
  CHECK(s.back().node == 100000);
  CHECK_FALSE(pdamp::find_overlap(s, 0.0).has_value());
  size_t inside = 0;
  for (const ParticleSphere& p : s) inside += c.holds_sphere(p.position, p.radius, 0.0);
  CHECK(inside == s.size());
}
