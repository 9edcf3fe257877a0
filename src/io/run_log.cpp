#include "io/run_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/text.h"
#include "solver/run_view.h"

namespace pdamp {

RunLog::RunLog(const std::string& path, bool append) : out_(path, append ? std::ios::app : std::ios::trunc) {
  if (!out_) throw RunError("cannot write " + path);
}

void RunLog::section(const std::string& title, const std::string& body) {
  out_ << "== " << title << " ==\n" << body << std::flush;
}

void RunLog::line(const std::string& text) { out_ << text << "\n" << std::flush; }

void RunLog::energy_balance(const EnergyLedger& e) {
  out_ << "== Energy at the end ==\n";
  auto row = [&](const char* name, double v) { out_ << "  " << name << " = " << format_significant(v, 8) << "\n"; };
  row("ke_particles", e.ke_particles);
  row("ke_structure", e.ke_structure);
  row("pe_springs", e.pe_springs);
  row("pe_contact", e.pe_contact);
  row("pe_body", e.pe_body);
  row("w_external", e.w_external);
  row("e_dashpot", e.e_dashpot);
  row("e_pp_normal", e.e_pp_normal);
  row("e_pp_friction", e.e_pp_friction);
  row("e_pw_normal", e.e_pw_normal);
  row("e_pw_friction", e.e_pw_friction);
  row("initial stored", e.initial_stored);
  const double scale = std::max(std::abs(e.w_external), std::abs(e.initial_stored));
  out_ << "  e_balance = " << format_significant(e.balance(), 6);
  if (scale > 0) out_ << " (" << format_significant(e.balance() / scale, 3) << " of max(w_external, initial stored))";
  out_ << "\n" << std::flush;
}

void RunLog::performance(const RunView& run, double wall_seconds) {
  const double particle_steps = static_cast<double>(run.particles().size()) * static_cast<double>(run.steps());
  out_ << "== Performance ==\n";
  out_ << "  wall time: " << format_significant(wall_seconds, 4) << " s\n";
  out_ << "  steps: " << run.steps() << " of dt " << format_real(run.dt());
  // An adaptive step (DTADAPT 1) changed along the way: its mean too.
  const double mean = run.steps() > 0 ? run.time() / static_cast<double>(run.steps()) : run.dt();
  if (std::abs(mean - run.dt()) > 1e-6 * run.dt()) out_ << " at the end, " << format_significant(mean) << " on average";
  out_ << "\n";
  out_ << "  particles: " << run.particles().size() << "\n";
  out_ << "  particle-steps per second: "
       << format_significant(wall_seconds > 0 ? particle_steps / wall_seconds : 0.0, 4) << "\n";
  out_ << "  neighbour-list builds: " << run.neighbour_builds() << "\n";
  out_ << "  contacts at the end: " << run.active_contacts() << " (listed: " << run.listed_pairs() << " pairs, "
       << run.listed_walls() << " particle-wall)\n";
  out_ << "  time per phase:\n";
  const double total = std::max(run.timer().total(), 1e-300);
  for (int k = 0; k < static_cast<int>(Phase::Count); ++k) {
    const Phase p = static_cast<Phase>(k);
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "    %-28s %10.4f s  %5.1f %%\n", phase_name(p), run.timer().seconds(p),
                  100.0 * run.timer().seconds(p) / total);
    out_ << buffer;
  }
  out_ << std::flush;
}

}  // namespace pdamp
