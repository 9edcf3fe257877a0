#pragma once
// One list of fields per state struct. A state struct names each of its fields once, in
//
//   template <class Self, class Visit> static void fields(Self& s, Visit&& visit) {
//     visit("x", s.x);
//     visit("v", s.v);
//   }
//
// (Self is the struct or const struct), and everything that must touch every field (resize, reorder,
// size checks, restart files, messages between processes) goes through that list, so a new field
// is one line. Fields are std::vector (one entry per particle, node, ...) or single values.
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "core/vec3.h"

namespace pdamp {

template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};

/// The value a new entry starts with: zero (Eigen leaves a default Vec3 uninitialised).
template <class T>
T zero_value() {
  if constexpr (std::is_same_v<T, Vec3>)
    return Vec3::Zero();
  else
    return T{};
}

/// Every per-entry field resized to n; new entries are zero.
template <class State>
void resize_fields(State& s, size_t n) {
  State::fields(s, [n](const char*, auto& field) {
    using Field = std::decay_t<decltype(field)>;
    if constexpr (is_vector<Field>::value) field.resize(n, zero_value<typename Field::value_type>());
  });
}

/// Every per-entry field permuted: new index k holds old index order[k].
template <class State>
void permute_fields(State& s, const std::vector<size_t>& order) {
  State::fields(s, [&order](const char*, auto& field) {
    using Field = std::decay_t<decltype(field)>;
    if constexpr (is_vector<Field>::value) {
      Field out(field.size());
      for (size_t k = 0; k < order.size(); ++k) out[k] = field[order[k]];
      field.swap(out);
    }
  });
}

/// The name of the first per-entry field whose size is not n, or "" when all are n.
template <class State>
std::string field_of_other_size(const State& s, size_t n) {
  std::string name;
  State::fields(s, [&](const char* field_name, const auto& field) {
    using Field = std::decay_t<decltype(field)>;
    if constexpr (is_vector<Field>::value)
      if (name.empty() && field.size() != n) name = field_name;
  });
  return name;
}

}  // namespace pdamp
