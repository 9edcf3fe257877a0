#include "app/command_line.h"

#include "core/error.h"

namespace pdamp {
namespace {

// Options that stand alone (no value follows).
bool is_flag(const std::string& name) {
  return name == "--help" || name == "--version" || name == "--log-x" || name == "--log-y" || name == "--points";
}

}  // namespace

CommandLine CommandLine::parse(int argc, char** argv) {
  CommandLine cl;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-D" || (arg.rfind("-D", 0) == 0 && arg.size() > 2)) {
      std::string assignment = arg.size() > 2 ? arg.substr(2) : std::string();
      if (arg.size() == 2) {
        if (i + 1 >= argc) throw InputError("-D needs name=value");
        assignment = argv[++i];
      }
      const size_t eq = assignment.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
        throw InputError("-D " + assignment + ": expected name=value");
      cl.overrides.emplace_back(assignment.substr(0, eq), assignment.substr(eq + 1));
    } else if (arg.size() > 1 && arg[0] == '-') {
      if (is_flag(arg)) {
        cl.options.emplace_back(arg, "");
      } else {
        if (i + 1 >= argc) throw InputError(arg + " needs a value");
        cl.options.emplace_back(arg, argv[++i]);
      }
    } else if (cl.command.empty()) {
      cl.command = arg;
    } else {
      cl.positional.push_back(arg);
    }
  }
  return cl;
}

void CommandLine::accept_only(const std::vector<std::string>& allowed) const {
  for (const auto& [name, value] : options) {
    bool known = false;
    for (const std::string& a : allowed) known = known || a == name;
    if (!known) throw InputError(command + ": unknown option '" + name + "' (see pdamp --help)");
  }
}

bool CommandLine::has_option(const std::string& name) const {
  for (const auto& [n, v] : options)
    if (n == name) return true;
  return false;
}

std::string CommandLine::option(const std::string& name, const std::string& fallback) const {
  for (const auto& [n, v] : options)
    if (n == name) return v;
  return fallback;
}

}  // namespace pdamp
