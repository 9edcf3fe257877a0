#include "app/command_line.h"

#include <cmath>

#include "core/error.h"
#include "core/text.h"

namespace pdamp {
namespace {

// Options that stand alone (no value follows).
bool is_flag(const std::string& name) {
  return name == "--help" || name == "--version" || name == "--log-x" || name == "--log-y" || name == "--points" ||
         name == "--thread-every-phase" || name == "--force";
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

int CommandLine::whole_number(const std::string& name) const {
  const auto v = parse_real(option(name));
  if (!v || *v != static_cast<double>(static_cast<long long>(*v)) || std::abs(*v) > 1e9)
    throw InputError(name + " " + option(name) + ": expected a whole number");
  return static_cast<int>(*v);
}

double CommandLine::real_number(const std::string& name, bool positive) const {
  const auto v = parse_real(option(name));
  if (!v || !std::isfinite(*v) || (positive && !(*v > 0.0)))
    throw InputError(name + " " + option(name) + (positive ? ": expected a number > 0" : ": expected a number"));
  return *v;
}

bool CommandLine::yes_no(const std::string& name, bool fallback) const {
  if (!has_option(name)) return fallback;
  const std::string v = option(name);
  if (v != "yes" && v != "no") throw InputError(name + " " + v + ": expected yes or no");
  return v == "yes";
}

std::string CommandLine::option(const std::string& name, const std::string& fallback) const {
  for (const auto& [n, v] : options)
    if (n == name) return v;
  return fallback;
}

}  // namespace pdamp
