#pragma once
// A whole file as a string, for comparing outputs and reading captured streams.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pdamp::test {

/// The bytes of `path`; empty when it cannot be opened.
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace pdamp::test
