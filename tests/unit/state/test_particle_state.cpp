// The particles' one field list: resize, reorder and message packing reach every field, so a new
// field cannot be left out of any of them.
#include <catch2/catch.hpp>
#include <cstring>
#include <string>
#include <vector>

#include "state/particle_state.h"

using namespace pdamp;

namespace {

/// A state whose entry k holds values that tell k and the field apart.
ParticleState numbered(size_t n) {
  ParticleState p;
  p.resize(n);
  int field_no = 0;
  ParticleState::fields(p, [&](const char*, auto& field) {
    ++field_no;
    for (size_t k = 0; k < n; ++k) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      if constexpr (std::is_same_v<T, Vec3>)
        field[k] = Vec3(field_no, static_cast<double>(k), 0.5 * field_no + k);
      else
        field[k] = static_cast<T>(100 * field_no + static_cast<int>(k));
    }
  });
  return p;
}

/// Whether entry a of p equals entry b of q in every field.
bool same_entry(const ParticleState& p, size_t a, const ParticleState& q, size_t b) {
  std::vector<unsigned char> x, y;
  pack_entry(p, a, x);
  pack_entry(q, b, y);
  return x == y;
}

}  // namespace

TEST_CASE("particle state: every field is listed once, and resize gives each the same length", "[state]") {
  ParticleState p;
  p.resize(7);
  std::vector<std::string> names;
  ParticleState::fields(p, [&](const char* name, const auto& field) {
    names.emplace_back(name);
    CHECK(field.size() == 7);
  });
  CHECK(names.size() == 15);
  CHECK(field_of_other_size(p, 7).empty());
  p.radius.pop_back();
  CHECK(field_of_other_size(p, 7) == "radius");
  CHECK(p.x[3] == Vec3::Zero());  // new entries are zero, not Eigen's uninitialised memory
}

TEST_CASE("particle state: reorder applies one permutation to every field", "[state]") {
  const ParticleState before = numbered(5);
  ParticleState after = before;
  const std::vector<size_t> order{3, 0, 4, 1, 2};
  after.reorder(order);
  for (size_t k = 0; k < order.size(); ++k) CHECK(same_entry(after, k, before, order[k]));
  CHECK(!same_entry(after, 0, before, 0));
}

TEST_CASE("particle state: a packed particle unpacks bit for bit, every field", "[state]") {
  const ParticleState p = numbered(4);
  std::vector<unsigned char> message;
  pack_entry(p, 2, message);
  pack_entry(p, 0, message);
  // 7 Vec3 fields, 5 doubles, 3 ints
  CHECK(message.size() == 2 * (7 * sizeof(Vec3) + 5 * sizeof(double) + 3 * sizeof(int)));
  ParticleState q;
  size_t at = 0;
  unpack_entry(q, message, at);
  unpack_entry(q, message, at);
  CHECK(at == message.size());
  REQUIRE(q.size() == 2);
  CHECK(same_entry(q, 0, p, 2));
  CHECK(same_entry(q, 1, p, 0));
  CHECK(q.node_id[0] == p.node_id[2]);
  CHECK(q.applied[1] == p.applied[0]);
}
