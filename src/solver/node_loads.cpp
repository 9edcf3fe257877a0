#include "solver/node_loads.h"

#include <algorithm>
#include <cmath>

namespace pdamp {

std::vector<double> stepped_dwell_start_phases(const SweepLoad& s) {
  const int n = std::max(1, s.steps);
  std::vector<double> start(static_cast<size_t>(n), 0.0);
  double phase = 0.0;
  for (int m = 0; m < n; ++m) {
    start[static_cast<size_t>(m)] = phase;
    phase += 2.0 * M_PI * stepped_sweep_frequency(s, m) * s.dwell;  // continuous at each step
  }
  return start;
}

double sweep_phase(const SweepLoad& s, double t, double& frequency, bool& active,
                   const std::vector<double>* dwell_start) {
  active = t >= 0.0 && t < s.duration();
  const double span = s.f2 - s.f1;
  switch (s.mode) {
    case SweepMode::Stepped: {
      // NSTEP frequencies, F1 and F2 included, equally spaced; each held for DWELL.
      const int n = std::max(1, s.steps);
      const int k = std::clamp(static_cast<int>(std::floor(t / s.dwell)), 0, n - 1);
      auto f_of = [&](int m) { return stepped_sweep_frequency(s, m); };
      double phase = 0.0;
      if (dwell_start != nullptr && dwell_start->size() == static_cast<size_t>(n))
        phase = (*dwell_start)[static_cast<size_t>(k)];
      else
        for (int m = 0; m < k; ++m) phase += 2.0 * M_PI * f_of(m) * s.dwell;  // continuous at each step
      frequency = f_of(k);
      return phase + 2.0 * M_PI * frequency * (t - k * s.dwell);
    }
    case SweepMode::Linear: {
      const double tau = std::clamp(t, 0.0, s.dwell);
      frequency = s.f1 + span * tau / s.dwell;
      return 2.0 * M_PI * (s.f1 * tau + 0.5 * span * tau * tau / s.dwell);
    }
    case SweepMode::Logarithmic: {
      const double tau = std::clamp(t, 0.0, s.dwell);
      const double ratio = s.f2 / s.f1;
      if (ratio == 1.0) {
        frequency = s.f1;
        return 2.0 * M_PI * s.f1 * tau;
      }
      const double rate = std::log(ratio) / s.dwell;  // f = F1 exp(rate t)
      frequency = s.f1 * std::exp(rate * tau);
      return 2.0 * M_PI * s.f1 * std::expm1(rate * tau) / rate;
    }
  }
  frequency = s.f1;
  return 0.0;
}

double sine_force(const SineLoad& l, double t) {
  if (t < l.t_start || (l.t_end > 0.0 && t > l.t_end)) return 0.0;
  return l.amplitude * std::sin(2.0 * M_PI * l.frequency * (t - l.t_start) + l.phase_deg * M_PI / 180.0);
}

NodeLoads::NodeLoads(const Model& model, const std::vector<int>& structural_ids) : model_(&model) {
  auto index_of = [&](int id) {
    const auto it = std::find(structural_ids.begin(), structural_ids.end(), id);
    return it == structural_ids.end() ? -1 : static_cast<int>(it - structural_ids.begin());
  };
  for (const SineLoad& l : model.sine_loads) sines_.push_back({&l, index_of(l.node)});
  for (const SweepLoad& l : model.sweep_loads)
    sweeps_.push_back({{&l, index_of(l.node)}, stepped_dwell_start_phases(l)});
  for (const CurveLoad& l : model.curve_loads) curves_.push_back({&l, index_of(l.node)});
}

}  // namespace pdamp
