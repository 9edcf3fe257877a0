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
#include <cstring>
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

/// The bytes of one plain value: a number, or a Vec3's three doubles.
template <class T>
auto* plain_data(T& value) {
  if constexpr (std::is_same_v<std::remove_const_t<T>, Vec3>) {
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 is its three doubles");
    return value.data();
  } else {
    static_assert(std::is_trivially_copyable_v<T>, "a packed field must be plain data");
    return &value;
  }
}

/// Entry k of every per-entry field appended to `bytes`, field after field, as raw bytes: one
/// particle (or node) in a message to another process. unpack_entry reads it back.
template <class State>
void pack_entry(const State& s, size_t k, std::vector<unsigned char>& bytes) {
  State::fields(s, [&](const char*, const auto& field) {
    using Field = std::decay_t<decltype(field)>;
    if constexpr (is_vector<Field>::value) {
      const auto* p = reinterpret_cast<const unsigned char*>(plain_data(field[k]));
      bytes.insert(bytes.end(), p, p + sizeof(field[k]));
    }
  });
}

/// Appends one entry to every per-entry field from `bytes` at `at` (advanced past it), as
/// pack_entry wrote it.
template <class State>
void unpack_entry(State& s, const std::vector<unsigned char>& bytes, size_t& at) {
  State::fields(s, [&](const char*, auto& field) {
    using Field = std::decay_t<decltype(field)>;
    if constexpr (is_vector<Field>::value) {
      using T = typename Field::value_type;
      T value = zero_value<T>();
      std::memcpy(plain_data(value), bytes.data() + at, sizeof(T));
      at += sizeof(T);
      field.push_back(value);
    }
  });
}

/// Appends entry k of every per-entry field of `from` to `to` (through pack_entry and unpack_entry).
template <class State>
void append_entry(const State& from, size_t k, State& to) {
  thread_local std::vector<unsigned char> bytes;
  bytes.clear();
  pack_entry(from, k, bytes);
  size_t at = 0;
  unpack_entry(to, bytes, at);
}

}  // namespace pdamp
