#pragma once
// FNV-1a, 64 bits: a fingerprint of values in order (restart files, batch rows), not a guard against
// anyone trying to collide it.
#include <cstdint>
#include <cstdio>
#include <string>

namespace pdamp {

class Fnv1a {
 public:
  Fnv1a& bytes(const void* data, size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < n; ++k) h_ = (h_ ^ p[k]) * 1099511628211ull;
    return *this;
  }
  /// The bytes of a plain value (a number).
  template <typename T>
  Fnv1a& add(const T& v) {
    return bytes(&v, sizeof v);
  }
  /// A text and its end, so that "ab" + "c" and "a" + "bc" differ.
  Fnv1a& text(const std::string& s) { return bytes(s.data(), s.size()).bytes("", 1); }
  std::string hex() const {
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h_));
    return out;
  }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace pdamp
