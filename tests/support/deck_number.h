#pragma once
// Numbers written into the decks the tests build.
#include <cstdio>
#include <string>

namespace pdamp::test {

/// `v` as deck text that reads back as the same double ("%.17g").
inline std::string num(double v) {
  char t[40];
  std::snprintf(t, sizeof t, "%.17g", v);
  return t;
}

}  // namespace pdamp::test
