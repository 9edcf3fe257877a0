#pragma once
// pdamp.log: the model summary, the time step and why, warnings, the energy balance at the end and
// the performance summary (deck.md section 4). Flushed line by line so a failed run keeps it.
#include <fstream>
#include <string>

namespace pdamp {

class RunView;
struct EnergyLedger;

class RunLog {
 public:
  /// `append`: a restarted run adds to the stopped run's log instead of starting it afresh.
  explicit RunLog(const std::string& path, bool append = false);
  void section(const std::string& title, const std::string& body);
  void line(const std::string& text);
  void energy_balance(const EnergyLedger& e);
  /// Wall time, steps, particle-steps per second and the time per phase.
  void performance(const RunView& run, double wall_seconds);

 private:
  std::ofstream out_;
};

}  // namespace pdamp
