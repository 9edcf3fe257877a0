// core/geometry.h: the closest point on a triangle, against hand-worked points inside the face, on
// each edge's region and each vertex's, for a right triangle in the z = 0 plane and for an inclined
// one; and, for points all around, never farther than the nearest of a dense sample of the triangle.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/geometry.h"

using pdamp::Vec3;

namespace {

struct Closest {
  Vec3 point;
  bool boundary = false;
};

Closest closest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  Closest r;
  r.point = pdamp::closest_on_triangle(p, a, b, c, r.boundary);
  return r;
}

void check_point(const Vec3& got, const Vec3& expected) {
  INFO("got (" << got.x() << ", " << got.y() << ", " << got.z() << "), expected (" << expected.x() << ", "
               << expected.y() << ", " << expected.z() << ")");
  CHECK((got - expected).norm() < 1e-12);
}

}  // namespace

TEST_CASE("geometry: closest point on a right triangle, inside, on the edges and at the vertices", "[core][geometry]") {
  // a = (0, 0, 0), b = (2, 0, 0), c = (0, 2, 0): the face is x, y >= 0, x + y <= 2 in z = 0.
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  struct Case {
    Vec3 p, expected;
    bool boundary;
    const char* where;
  };
  const Case cases[] = {
      {{0.5, 0.5, 3.0}, {0.5, 0.5, 0.0}, false, "above the face: straight down"},
      {{0.5, 0.25, -1.0}, {0.5, 0.25, 0.0}, false, "below the face"},
      {{1.0, 0.5, 0.0}, {1.0, 0.5, 0.0}, false, "in the face itself"},
      {{-1.0, -1.0, 1.0}, {0.0, 0.0, 0.0}, true, "vertex a's region"},
      {{3.0, -0.5, 0.0}, {2.0, 0.0, 0.0}, true, "vertex b's region"},
      {{-0.5, 3.0, 2.0}, {0.0, 2.0, 0.0}, true, "vertex c's region"},
      {{1.0, -1.0, 2.0}, {1.0, 0.0, 0.0}, true, "edge ab's region"},
      {{-1.0, 1.5, 0.0}, {0.0, 1.5, 0.0}, true, "edge ac's region"},
      {{2.0, 2.0, 1.0}, {1.0, 1.0, 0.0}, true, "edge bc's region: onto x + y = 2"},
      {{2.5, 0.5, 0.0}, {2.0, 0.0, 0.0}, true, "beyond b, nearer b than edge bc's interior"},
      {{1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, true, "on edge ab"},
  };
  for (const Case& k : cases) {
    INFO(k.where);
    const Closest r = closest(k.p, a, b, c);
    check_point(r.point, k.expected);
    CHECK(r.boundary == k.boundary);
  }
}

TEST_CASE("geometry: closest point on an inclined triangle", "[core][geometry]") {
  // The triangle x + y + z = 1 cut by the positive axes; its normal is (1, 1, 1) / sqrt 3.
  const Vec3 a(1, 0, 0), b(0, 1, 0), c(0, 0, 1);
  Closest r = closest({1, 1, 1}, a, b, c);  // straight onto the centroid
  check_point(r.point, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  CHECK_FALSE(r.boundary);
  r = closest({0, 0, 0}, a, b, c);  // from the other side: the centroid too
  check_point(r.point, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  CHECK_FALSE(r.boundary);
  r = closest({2, -1, -1}, a, b, c);  // beyond a
  check_point(r.point, a);
  CHECK(r.boundary);
  r = closest({1, 1, -1}, a, b, c);  // beside edge ab, at its middle
  check_point(r.point, {0.5, 0.5, 0.0});
  CHECK(r.boundary);
  // The order of the vertices does not matter.
  check_point(closest({1, 1, -1}, c, b, a).point, {0.5, 0.5, 0.0});
  check_point(closest({0.6, 0.6, 0.6}, b, c, a).point, {1.0 / 3, 1.0 / 3, 1.0 / 3});
}

TEST_CASE("geometry: the closest point is on the triangle and no sampled point of it is closer", "[core][geometry]") {
  const Vec3 a(0.3, -0.2, 0.1), b(1.7, 0.4, -0.5), c(-0.4, 1.1, 0.8);
  const int n = 200;  // barycentric grid: points a + (b - a) i/n + (c - a) j/n, i + j <= n
  for (double px : {-1.0, 0.2, 0.9, 2.0})
    for (double py : {-1.0, 0.3, 1.5})
      for (double pz : {-1.0, 0.2, 1.2}) {
        const Vec3 p(px, py, pz);
        const Closest r = closest(p, a, b, c);
        double nearest = 1e300;
        for (int i = 0; i <= n; ++i)
          for (int j = 0; i + j <= n; ++j)
            nearest = std::min(nearest, (a + (b - a) * (i / double(n)) + (c - a) * (j / double(n)) - p).norm());
        INFO("p = (" << px << ", " << py << ", " << pz << ")");
        CHECK((r.point - p).norm() <= nearest + 1e-12);
        // The point is on the triangle: its barycentric coordinates are in [0, 1].
        const Vec3 n_abc = (b - a).cross(c - a);
        const double area = n_abc.norm();
        CHECK(std::abs((r.point - a).dot(n_abc)) / area < 1e-12);  // in the plane
        const double u = (c - b).cross(r.point - b).dot(n_abc) / (area * area);
        const double v = (a - c).cross(r.point - c).dot(n_abc) / (area * area);
        CHECK(u >= -1e-12);
        CHECK(v >= -1e-12);
        CHECK(1 - u - v >= -1e-12);
      }
}
