#pragma once
// Runs the built `pdamp` binary with arguments and captures its exit status, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/file_text.h"
#include "support/shell_quote.h"

namespace pdamp::test {

struct BinaryResult {
  int status = -1;
  std::string out, err;
};

/// How the binary is started, beyond its arguments.
struct RunOptions {
  std::string env;                    ///< for env(1) before the binary ("-u DISPLAY", "DISPLAY=:1"); empty: none
  std::filesystem::path working_dir;  ///< the folder it runs in; empty: the test's own
};

/// Run under `env ENV`.
inline RunOptions with_env(const std::string& env) {
  RunOptions how;
  how.env = env;
  return how;
}

/// `arguments` is passed to the shell as written; `scratch` is a folder for the captured streams
/// (stdout.txt, stderr.txt). stdin is /dev/null.
inline BinaryResult run_pdamp(const std::string& arguments, const std::filesystem::path& scratch,
                              const RunOptions& how = {}) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  std::string command;
  if (!how.working_dir.empty()) command += "cd " + quoted(how.working_dir.string()) + " && ";
  if (!how.env.empty()) command += "env " + how.env + " ";
  command += quoted(PDAMP_BINARY) + " " + arguments + " > " + quoted(out.string()) + " 2> " + quoted(err.string()) +
             " < /dev/null";
  const int raw = std::system(command.c_str());
  BinaryResult r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace pdamp::test
