#include "parallel/state_bytes.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/error.h"

namespace pdamp {
namespace {

struct Writer {
  std::vector<unsigned char>& bytes;
  void raw(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), p, p + size);
  }
  template <class T>
  void field(const T& value) {
    if constexpr (is_vector<T>::value) {
      const std::uint64_t n = value.size();
      raw(&n, sizeof n);
      for (const auto& v : value) raw(plain_data(v), sizeof v);
    } else {
      raw(plain_data(value), sizeof value);
    }
  }
};

struct Reader {
  const std::vector<unsigned char>& bytes;
  size_t at = 0;
  void raw(void* data, size_t size) {
    if (size > bytes.size() - at) throw RunError("a state message between ranks ended early");
    std::memcpy(data, bytes.data() + at, size);
    at += size;
  }
  template <class T>
  void field(T& value) {
    if constexpr (is_vector<T>::value) {
      std::uint64_t n = 0;
      raw(&n, sizeof n);
      using V = typename T::value_type;
      if (n > (bytes.size() - at) / sizeof(V)) throw RunError("a state message between ranks ended early");
      value.assign(static_cast<size_t>(n), zero_value<V>());
      for (auto& v : value) raw(plain_data(v), sizeof v);
    } else {
      raw(plain_data(value), sizeof value);
    }
  }
};

/// Every part of the state, in one fixed order, each through its field list.
template <class State, class Stream>
void each_part(State& s, Stream& stream) {
  auto visit = [&](const char*, auto& field) { stream.field(field); };
  std::remove_const_t<State>::fields(s, visit);
  decltype(s.particles)::fields(s.particles, visit);
  decltype(s.structure)::fields(s.structure, visit);
  decltype(s.cavities)::fields(s.cavities, visit);
  decltype(s.lists)::fields(s.lists, visit);
  decltype(s.store)::fields(s.store, visit);
}

}  // namespace

std::vector<unsigned char> state_bytes(const SolverState& s) {
  std::vector<unsigned char> bytes;
  Writer w{bytes};
  each_part(s, w);
  return bytes;
}

SolverState state_from_bytes(const std::vector<unsigned char>& bytes) {
  SolverState s;
  Reader r{bytes};
  each_part(s, r);
  if (r.at != bytes.size()) throw RunError("a state message between ranks is longer than a state");
  return s;
}

}  // namespace pdamp
