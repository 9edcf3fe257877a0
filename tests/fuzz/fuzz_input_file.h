#pragma once
// The readers fuzzed here take a path, not bytes: each input is written to one file in a temporary
// folder of its own, which holds nothing else, so that a deck's *INCLUDE of a relative name finds
// nothing but the deck itself (a cycle) and the fuzzer never reads the repository's files.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace pdamp::fuzz {

/// The folder, made once per process (libFuzzer runs many inputs in one process).
inline const std::string& input_folder() {
  static const std::string folder = [] {
    char name[] = "/tmp/pdamp_fuzz_XXXXXX";
    if (!mkdtemp(name)) std::abort();
    return std::string(name);
  }();
  return folder;
}

/// Writes `data` to input_folder()/`file_name`, replacing the last input, and returns its path.
inline std::string write_input(const uint8_t* data, size_t size, const std::string& file_name) {
  const std::string path = input_folder() + "/" + file_name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
  return path;
}

}  // namespace pdamp::fuzz
