#pragma once
#include <string>
#include <utility>
#include <vector>

namespace pdamp {

/// `pdamp COMMAND ARGS...`, split into the command, its positional arguments, -D overrides and
/// --options. Throws InputError for malformed arguments.
struct CommandLine {
  std::string command;
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> overrides;  // -D name=value
  std::vector<std::pair<std::string, std::string>> options;    // --name value / -o value

  static CommandLine parse(int argc, char** argv);
  bool has_option(const std::string& name) const;
  /// Throws InputError naming the first option that `allowed` does not list (a typo must not pass).
  void accept_only(const std::vector<std::string>& allowed) const;
  std::string option(const std::string& name, const std::string& fallback = "") const;
  /// Option `name` (given) as a whole number; throws InputError "NAME VALUE: expected a whole number".
  int whole_number(const std::string& name) const;
  /// Option `name` (given) as a finite real number, > 0 when `positive`; throws InputError.
  double real_number(const std::string& name, bool positive) const;
  /// Option `name` as yes (true) or no (false), `fallback` when not given; throws InputError.
  bool yes_no(const std::string& name, bool fallback) const;
};

}  // namespace pdamp
