#pragma once
// Runs the built `pdamp` binary in the background and stops it with a signal once it is under way.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/file_text.h"
#include "support/shell_quote.h"

namespace pdamp::test {

/// Starts `pdamp ARGS`, sends `signal` (TERM, KILL, ...) once `wait_for` exists (the run is under
/// way however loaded the machine is; 60 s at most) and `pause_seconds` more have passed, and
/// returns the exit status (-1 when the shell failed). stdout and stderr go to `scratch`'s
/// stdout.txt and stderr.txt.
inline int run_and_signal(const std::string& args, const std::string& signal, const std::filesystem::path& wait_for,
                          const std::filesystem::path& scratch, double pause_seconds = 0.0) {
  const std::string pause = pause_seconds > 0.0 ? "sleep " + std::to_string(pause_seconds) + "; " : "";
  const std::string command = quoted(PDAMP_BINARY) + " " + args + " > " + quoted((scratch / "stdout.txt").string()) +
                              " 2> " + quoted((scratch / "stderr.txt").string()) +
                              " & p=$!; for i in $(seq 6000); do [ -e " + quoted(wait_for.string()) +
                              " ] && break; sleep 0.01; done; " + pause + "kill -" + signal +
                              " $p; wait $p; echo $? > " + quoted((scratch / "status.txt").string());
  if (std::system(command.c_str()) != 0) return -1;
  return std::stoi(read_file(scratch / "status.txt"));
}

}  // namespace pdamp::test
