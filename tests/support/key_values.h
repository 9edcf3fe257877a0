#pragma once
// The `key: value` lines that `pdamp frf` and `pdamp ringdown` print.
#include <map>
#include <sstream>
#include <string>

namespace pdamp::test {

/// Each line of `out` holding ": " as key (before it) and value (after it); other lines are skipped.
inline std::map<std::string, std::string> key_values(const std::string& out) {
  std::map<std::string, std::string> k;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) k[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return k;
}

}  // namespace pdamp::test
