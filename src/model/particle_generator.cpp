#include "model/particle_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/random.h"
#include "core/sphere.h"
#include "core/text.h"

namespace pdamp {
namespace {

constexpr const char* kKeyword = "PARTICLE_GENERATE";
// Below this fill random placement does not jam, so a failure has another cause.
constexpr double kLowFill = 0.15;

struct Bounds3 {
  Vec3 lo;
  Vec3 hi;
};

// The axis-aligned box that contains the cavity's inside: every accepted centre lies in it.
Bounds3 cavity_bounds(const Cavity& c) {
  switch (c.kind) {
    case CavityKind::Box:
      return {c.box_min, c.box_max};
    case CavityKind::Cylinder: {
      // Per axis: the half length along the axis plus the disk's half extent across it.
      const Vec3 a = c.axis.normalized();
      Vec3 half;
      for (int i = 0; i < 3; ++i)
        half[i] = c.length / 2 * std::abs(a[i]) + c.diameter / 2 * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
      return {c.centre - half, c.centre + half};
    }
    case CavityKind::Shell: {
      Bounds3 b{c.triangles.empty() ? Vec3::Zero() : c.triangles[0][0],
                c.triangles.empty() ? Vec3::Zero() : c.triangles[0][0]};
      for (const auto& t : c.triangles)
        for (const Vec3& v : t) {
          b.lo = b.lo.cwiseMin(v);
          b.hi = b.hi.cwiseMax(v);
        }
      return b;
    }
  }
  return {Vec3::Zero(), Vec3::Zero()};
}

// Spheres binned in a dense grid of cubic cells at least as wide as the largest diameter, so that
// any sphere overlapping a given one has its centre in the 27 cells around it. A dense grid over the
// cavity's box (rather than a hash map) keeps the lookups cheap, and since it only answers "is there
// an overlap", the order within a cell cannot change any result.
class SphereGrid {
 public:
  SphereGrid(const Bounds3& region, double min_cell, size_t expected) : origin_(region.lo), cell_(min_cell) {
    const Vec3 extent = (region.hi - region.lo).cwiseMax(0.0);
    // Tiny spheres in a huge cavity would ask for more cells than spheres; wider cells stay correct.
    const double cap = 8.0 * static_cast<double>(expected) + 64.0;
    for (;;) {
      double total = 1.0;
      for (int i = 0; i < 3; ++i) total *= std::floor(extent[i] / cell_) + 1.0;
      if (total <= cap) break;
      cell_ *= 1.25;
    }
    for (int i = 0; i < 3; ++i) n_[i] = static_cast<long long>(std::floor(extent[i] / cell_)) + 1;
    head_.assign(static_cast<size_t>(n_[0] * n_[1] * n_[2]), -1);
    next_.reserve(expected);
    centres_.reserve(expected);
    radii_.reserve(expected);
  }

  void insert(const Vec3& p, double r) {
    const size_t c = flat(index(p));
    next_.push_back(head_[c]);
    head_[c] = static_cast<int>(centres_.size());
    centres_.push_back(p);
    radii_.push_back(r);
  }

  // The same test as find_overlap with tolerance 0, so that what we accept it accepts.
  bool overlaps(const Vec3& p, double r) const {
    const std::array<long long, 3> c = index(p);
    for (long long i = std::max(0LL, c[0] - 1); i <= std::min(n_[0] - 1, c[0] + 1); ++i)
      for (long long j = std::max(0LL, c[1] - 1); j <= std::min(n_[1] - 1, c[1] + 1); ++j)
        for (long long k = std::max(0LL, c[2] - 1); k <= std::min(n_[2] - 1, c[2] + 1); ++k)
          for (int m = head_[flat({i, j, k})]; m >= 0; m = next_[static_cast<size_t>(m)])
            if ((p - centres_[static_cast<size_t>(m)]).norm() - (r + radii_[static_cast<size_t>(m)]) < 0) return true;
    return false;
  }

 private:
  std::array<long long, 3> index(const Vec3& p) const {
    std::array<long long, 3> c{};
    for (int d = 0; d < 3; ++d) {
      const double f = std::floor((p[d] - origin_[d]) / cell_);
      // Clamped so that a point a rounding error outside the region still lands in a real cell.
      c[d] = f < 0 ? 0 : f >= static_cast<double>(n_[d]) ? n_[d] - 1 : static_cast<long long>(f);
    }
    return c;
  }
  size_t flat(const std::array<long long, 3>& c) const {
    return static_cast<size_t>((c[0] * n_[1] + c[1]) * n_[2] + c[2]);
  }

  Vec3 origin_;
  double cell_;
  std::array<long long, 3> n_{};
  std::vector<int> head_;  // first sphere of each cell, -1 when empty
  std::vector<int> next_;  // next sphere in the same cell
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
};

// Draws one candidate centre for a sphere of radius r, uniform over the region where it could fit.
// Each coordinate is drawn in its own statement: the order in which the arguments of one call are
// evaluated is unspecified in C++, and it must not decide which draw goes to which axis.
class CentreSampler {
 public:
  explicit CentreSampler(const Cavity& c) : cavity_(c), bounds_(cavity_bounds(c)) {
    if (c.kind == CavityKind::Cylinder) {
      // The axis as holds_sphere uses it (the deck stores it normalised). A basis of the cross-section
      // built from the axis alone: start from the coordinate axis least aligned with it (the first on
      // ties), so the same axis always gives the same basis.
      axis_ = c.axis;
      int least = 0;
      for (int i = 1; i < 3; ++i)
        if (std::abs(axis_[i]) < std::abs(axis_[least])) least = i;
      // w = e - (e . a) a for the unit vector e; then u = w / |w| and v = a x u. Every a * b + c is an
      // explicit fma: left to the compiler, whether it fuses them depends on the target and flags
      // (-march=native does), and the centres would then differ in their last bits between builds.
      const double al = axis_[least];
      Vec3 w;
      for (int i = 0; i < 3; ++i) w[i] = i == least ? std::fma(-al, al, 1.0) : -(al * axis_[i]);
      u_ = w / std::sqrt(std::fma(w[0], w[0], std::fma(w[1], w[1], w[2] * w[2])));
      v_ = Vec3(std::fma(axis_[1], u_[2], -(axis_[2] * u_[1])), std::fma(axis_[2], u_[0], -(axis_[0] * u_[2])),
                std::fma(axis_[0], u_[1], -(axis_[1] * u_[0])));
    }
  }

  // False when the draw fell outside the sampled region (cylinder cross-section); the caller counts
  // it as a failed attempt.
  bool draw(Rng& rng, double r, Vec3& p) const {
    switch (cavity_.kind) {
      case CavityKind::Box:
      case CavityKind::Shell: {
        // The box exactly; for a shell, the box around its facets, then holds_sphere rejects what
        // lies outside (rejection keeps the accepted centres uniform).
        const double x = rng.uniform(bounds_.lo.x() + r, bounds_.hi.x() - r);
        const double y = rng.uniform(bounds_.lo.y() + r, bounds_.hi.y() - r);
        const double z = rng.uniform(bounds_.lo.z() + r, bounds_.hi.z() - r);
        p = Vec3(x, y, z);
        return true;
      }
      case CavityKind::Cylinder: {
        const double half = cavity_.length / 2 - r;
        const double radius = cavity_.diameter / 2 - r;
        const double t = rng.uniform(-half, half);
        // The disk by rejection from its square: only + and *, whereas sqrt-area sampling would
        // need sin and cos, whose last bits differ between maths libraries.
        const double x = rng.uniform(-radius, radius);
        const double y = rng.uniform(-radius, radius);
        if (std::fma(x, x, y * y) > radius * radius) return false;
        for (int i = 0; i < 3; ++i)  // centre + t a + x u + y v, with fixed roundings (see the constructor)
          p[i] = std::fma(y, v_[i], std::fma(x, u_[i], std::fma(t, axis_[i], cavity_.centre[i])));
        return true;
      }
    }
    return false;
  }

  const Bounds3& bounds() const { return bounds_; }

 private:
  const Cavity& cavity_;
  Bounds3 bounds_;
  Vec3 axis_ = Vec3::UnitZ(), u_ = Vec3::UnitX(), v_ = Vec3::UnitY();
};

std::string percent(double fraction) { return format_real(std::round(fraction * 1000) / 10) + " %"; }

}  // namespace

std::vector<ParticleSphere> generate_particles(const ParticleGeneration& g, const Cavity& cavity,
                                               const std::vector<ParticleSphere>& obstacles, int max_attempts) {
  if (g.cavity != cavity.id)
    throw std::invalid_argument("generate_particles: generation for cavity " + std::to_string(g.cavity) +
                                " given cavity " + std::to_string(cavity.id));
  if (!(g.radius > 0)) throw InputError(g.where, kKeyword, "RADIUS", "must be positive");
  if (g.radius_max < g.radius) throw InputError(g.where, kKeyword, "RADMAX", "must be >= RADIUS");
  std::vector<ParticleSphere> spheres;
  if (g.count <= 0) return spheres;
  const size_t count = static_cast<size_t>(g.count);

  Rng rng(g.seed);
  spheres.resize(count);
  for (size_t n = 0; n < count; ++n) {
    ParticleSphere& s = spheres[n];
    s.node = g.first_node + static_cast<int>(n);
    s.part = g.part;
    s.cavity = g.cavity;
    s.where = g.where;
    s.radius = g.radius_max > g.radius ? rng.uniform(g.radius, g.radius_max) : g.radius;
  }

  // Largest first: big spheres find room more easily in an empty cavity, so a mixed generation
  // jams later. The sort is stable, so equal radii keep node order and the order is fully defined.
  std::vector<size_t> order(count);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return spheres[a].radius > spheres[b].radius; });

  const CentreSampler sampler(cavity);
  const Bounds3 bounds = sampler.bounds();
  // Only obstacles whose sphere can reach a sphere centred in the cavity's box matter; skipping the
  // rest keeps a large sphere elsewhere from widening the grid's cells.
  std::vector<size_t> near;
  double largest = g.radius_max;
  double obstacle_volume = 0.0;
  for (size_t n = 0; n < obstacles.size(); ++n) {
    const ParticleSphere& o = obstacles[n];
    if (o.cavity == cavity.id) obstacle_volume += sphere_volume(o.radius);
    const double reach = o.radius + g.radius_max;
    if (((o.position.array() + reach) >= bounds.lo.array()).all() &&
        ((o.position.array() - reach) <= bounds.hi.array()).all()) {
      near.push_back(n);
      largest = std::max(largest, o.radius);
    }
  }
  const double pad = largest + g.radius_max;
  SphereGrid grid({bounds.lo - Vec3::Constant(pad), bounds.hi + Vec3::Constant(pad)}, 2 * largest, count + near.size());
  for (size_t n : near) grid.insert(obstacles[n].position, obstacles[n].radius);

  double volume_in_cavity = obstacle_volume;
  size_t placed = 0;
  for (size_t n : order) {
    ParticleSphere& s = spheres[n];
    bool done = false;
    for (int attempt = 0; attempt < max_attempts && !done; ++attempt) {
      Vec3 p;
      if (!sampler.draw(rng, s.radius, p)) continue;
      // holds_sphere also guards the box and cylinder draws against a bound rounded one ulp outward.
      if (!cavity.holds_sphere(p, s.radius, 0.0) || grid.overlaps(p, s.radius)) continue;
      s.position = p;
      grid.insert(p, s.radius);
      done = true;
    }
    if (!done) {
      const double volume = cavity.volume();
      const double fill = volume > 0 ? volume_in_cavity / volume : 0.0;
      std::string message = "placed only " + std::to_string(placed) + " of " + std::to_string(g.count) +
                            " spheres: no free place for the sphere of node " + std::to_string(s.node) + " (radius " +
                            format_real(s.radius) + ") in " + std::to_string(max_attempts) +
                            " random tries; the particles fill " + percent(fill) + " of cavity " +
                            std::to_string(cavity.id) + ".";
      if (placed == 0 && volume_in_cavity == 0.0)
        message += " A sphere of this radius may not fit in the cavity at all.";
      else if (fill < kLowFill && obstacle_volume > 0.0)
        // The same seed replays the same draws, each onto a sphere of the earlier generation.
        message +=
            " So low a fill suggests an earlier *PARTICLE_GENERATE in this cavity with the same SEED: give "
            "each its own SEED.";
      message += " Ask for fewer or smaller spheres, or a larger cavity: random placement jams near 30 % fill.";
      throw InputError(g.where, kKeyword, "N", message);
    }
    volume_in_cavity += sphere_volume(s.radius);
    ++placed;
  }
  return spheres;
}

}  // namespace pdamp
