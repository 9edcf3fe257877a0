// core/random.h: a seed gives the same stream every time, different seeds different streams, and
// the stream is xoshiro256** seeded by splitmix64 as published. The reference values were computed
// for this test with a Python transcription of the published definitions (Vigna's splitmix64.c and
// Blackman and Vigna's xoshiro256starstar.c), not with pdamp:
//
//   M = (1 << 64) - 1
//   def splitmix64(x):
//       x = (x + 0x9E3779B97F4A7C15) & M; z = x
//       z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
//       z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
//       return x, z ^ (z >> 31)
//   def rotl(x, k): return ((x << k) | (x >> (64 - k))) & M
//   def seeded(seed):             # the state: four splitmix64 outputs from the seed
//       s, x = [], seed
//       for _ in range(4): x, z = splitmix64(x); s.append(z)
//       return s
//   def next(s):
//       r = (rotl((s[1] * 5) & M, 7) * 9) & M; t = (s[1] << 17) & M
//       s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45)
//       return r
//
// (tests/unit/model/test_particle_generator.cpp pins further seeds and the reference outputs of
// the state {1, 2, 3, 4}.)
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/random.h"

using pdamp::Rng;

namespace {

std::vector<std::uint64_t> stream(Rng rng, int n) {
  std::vector<std::uint64_t> v;
  for (int i = 0; i < n; ++i) v.push_back(rng.next());
  return v;
}

}  // namespace

TEST_CASE("random: the same seed gives the same stream, another seed another", "[core][random]") {
  CHECK(stream(Rng(12345), 1000) == stream(Rng(12345), 1000));
  const std::vector<std::uint64_t> a = stream(Rng(12345), 100), b = stream(Rng(12346), 100);
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += a[i] == b[i];
  CHECK(equal == 0);
  // A copy carries on with the same stream, independently of the original.
  Rng original(99);
  original.next();
  Rng copy = original;
  const std::uint64_t next = original.next();
  CHECK(copy.next() == next);
}

TEST_CASE("random: splitmix64 steps its counter by the golden-ratio increment, modulo 2^64", "[core][random]") {
  std::uint64_t x = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t out = pdamp::splitmix64(x);
  CHECK(x == 0x9E3779B97F4A7C14ULL);  // 2^64 - 1 + 0x9E3779B97F4A7C15 wraps round
  CHECK(out == 0xe4d971771b652c20ULL);
}

TEST_CASE("random: seeding and first outputs match the published definitions", "[core][random]") {
  CHECK(Rng(7).state() ==
        Rng::State{0x63cbe1e459320dd7ULL, 0x044c3cd7f43c661cULL, 0xe6984080bab12a02ULL, 0x953aeb70673e29cbULL});
  CHECK(stream(Rng(7), 3) ==
        std::vector<std::uint64_t>{0xb358faf74ef9765aULL, 0x475c3d964f482cd2ULL, 0xd6f1d349952c7996ULL});
  CHECK(stream(Rng(std::numeric_limits<std::uint64_t>::max()), 3) ==
        std::vector<std::uint64_t>{0x8f5520d52a7ead08ULL, 0xc476a018caa1802dULL, 0x81de31c0d260469eULL});
  CHECK(stream(Rng(1000003), 3) ==
        std::vector<std::uint64_t>{0x7dba0c931848c6c1ULL, 0x52936f600d1be91fULL, 0xc1290389276594acULL});
  // Further on, where every word of the state has fed the output many times over.
  const std::vector<std::uint64_t> long_run = stream(Rng(7), 1000);
  CHECK(long_run[9] == 0x26dd6ba0018e0163ULL);
  CHECK(long_run[999] == 0xd8df721ab4271195ULL);
  // The same state set by hand gives the same stream.
  Rng r(0);
  r.set_state(Rng(7).state());
  CHECK(r.next() == 0xb358faf74ef9765aULL);
}

TEST_CASE("random: uniform() is the top 53 bits of next() times 2^-53", "[core][random]") {
  Rng bits(2718), real(2718);
  for (int i = 0; i < 1000; ++i) {
    const double u = real.uniform();
    CHECK(u == static_cast<double>(bits.next() >> 11) / 9007199254740992.0);  // 2^53
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
    CHECK(std::ldexp(u, 53) == std::floor(std::ldexp(u, 53)));  // a multiple of 2^-53
  }
  // Seed 7's first two values (Python: (next(s) >> 11) * 2.0**-53).
  Rng seven(7);
  CHECK(seven.uniform() == 0.7005764821796896);
  CHECK(seven.uniform() == 0.2787512294737843);
}

TEST_CASE("random: uniform(a, b) is a + (b - a) u rounded once, a == b gives a", "[core][random]") {
  // A width of 5, not a power of two: (b - a) u is inexact, and rounding it before adding a would
  // give another last bit about one time in five.
  Rng ab(31), u(31);
  for (int i = 0; i < 1000; ++i) {
    const double v = ab.uniform(-2.0, 3.0);
    CHECK(v == std::fma(5.0, u.uniform(), -2.0));
    CHECK(v >= -2.0);
    CHECK(v <= 3.0);
  }
  // Seed 31's first three (Python, exactly: float(Fraction(5) * Fraction(u) + Fraction(-2))).
  Rng first(31);
  CHECK(first.uniform(-2.0, 3.0) == 1.5436840219295447);
  CHECK(first.uniform(-2.0, 3.0) == 0.6003494246659431);
  CHECK(first.uniform(-2.0, 3.0) == 0.4449819804290368);
  Rng same(4);
  CHECK(same.uniform(0.25, 0.25) == 0.25);
  CHECK(same.uniform(-1e300, -1e300) == -1e300);
}
