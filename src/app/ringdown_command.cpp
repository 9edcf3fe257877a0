#include "app/ringdown_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "core/text.h"
#include "io/whole_file.h"
#include "post/csv_table.h"
#include "post/history_signal.h"
#include "post/ringdown.h"
#include "viz/headless_display.h"
#include "viz/plot.h"

namespace pdamp {
namespace fs = std::filesystem;

namespace {

void write_ringdown_csv(const std::string& path, const post::RingdownResult& r) {
  std::ostringstream out;
  out << "t,signal,envelope,envelope_db,fit_db,in_fit,phase\n";
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const bool in_fit = i >= r.fit_first && i < r.fit_last;
    out << format_real(r.t[i]) << "," << format_real(r.signal[i]) << "," << format_real(r.envelope[i]) << ","
        << format_real(r.envelope_db[i]) << "," << format_real(r.fit.intercept + r.fit.slope * r.t[i]) << ","
        << (in_fit ? 1 : 0) << "," << format_real(r.phase[i]) << "\n";
  }
  write_whole_file(path, out.str());
}

void write_damping_csv(const std::string& path, const post::RingdownResult& r) {
  std::ostringstream out;
  out << "amplitude,zeta,amplitude_db,frequency,t_start,t_end,r_squared\n";
  for (const post::LocalDamping& w : r.local)
    out << format_real(w.amplitude) << "," << format_real(w.zeta) << "," << format_real(w.amplitude_db) << ","
        << format_real(w.frequency) << "," << format_real(w.t_start) << "," << format_real(w.t_end) << ","
        << format_real(w.r_squared) << "\n";
  write_whole_file(path, out.str());
}

}  // namespace

int ringdown_command(const CommandLine& cl) {
  cl.accept_only({"--node", "--dof", "--signal", "--g", "--t0", "--trim", "--window", "--plot"});
  if (cl.positional.size() != 1) throw InputError("ringdown: give exactly one output folder (pdamp ringdown OUTDIR)");
  const std::string dir = cl.positional[0];
  const std::string signal = cl.option("--signal", "u");
  if (signal != "u" && signal != "v" && signal != "a")
    throw InputError("--signal " + signal + ": expected u (displacement), v (velocity) or a (acceleration)");
  post::RingdownOptions options;
  // What 0 dB is, for the plots' labels: 1 in the deck's units of the signal, or 1 g.
  std::string db_reference = signal == "u" ? "1 length unit" : signal == "v" ? "1 length/time" : "1 length/time^2";
  double g = 0.0;
  if (cl.has_option("--g")) {
    g = cl.real_number("--g", true);
    options.reference = g;
    db_reference = signal == "a" ? "1 g" : "1 g of the mode's acceleration";
  }
  if (cl.has_option("--t0")) options.start_time = cl.real_number("--t0", false);
  if (cl.has_option("--trim")) {
    options.trim_periods = cl.real_number("--trim", false);
    if (options.trim_periods < 0.0)
      throw InputError("--trim " + cl.option("--trim") + ": expected a number of periods >= 0");
  }
  if (cl.has_option("--window")) options.window_periods = cl.real_number("--window", true);
  const bool plot = cl.yes_no("--plot", true);
  if (cl.has_option("--node") && cl.whole_number("--node") <= 0)
    throw InputError("--node " + cl.option("--node") + ": expected a node id > 0");
  if (cl.has_option("--dof")) {
    const int d = cl.whole_number("--dof");
    if (d < 1 || d > 3) throw InputError("--dof " + cl.option("--dof") + ": expected 1, 2 or 3");
  }

  if (!fs::is_directory(dir)) throw InputError(dir + ": no such output folder");
  const std::string history = (fs::path(dir) / "history.csv").string();
  if (!fs::exists(history))
    throw InputError(history +
                     ": not found: pdamp ringdown needs a run with *DATABASE_HISTORY_NODE and *DATABASE_NODOUT");
  int node = 0;
  if (cl.has_option("--node")) {
    node = cl.whole_number("--node");
  } else {
    const std::vector<int> nodes = post::history_nodes(post::read_csv_header(history));
    if (nodes.empty()) throw InputError(history + ": no history node columns (N.ux ...)");
    node = nodes.front();
  }
  const int dof = cl.has_option("--dof") ? cl.whole_number("--dof") : post::most_moving_dof(history, node);
  const post::HistorySignal h = post::read_history_signal(history, node, dof, signal[0]);
  post::RingdownResult r = post::analyse_ringdown(h.t, h.x, options);
  if (g > 0.0 && signal != "a") {
    // Amplitudes as the mode's acceleration, w^2 |u| or w |v| in g, from a signal that the impacts'
    // spikes leave clean (an accelerometer's trace of a particle damper is mostly those spikes).
    const double w = 2.0 * M_PI * r.natural_frequency;
    options.reference = signal == "u" ? g / (w * w) : g / w;
    r = post::analyse_ringdown(h.t, h.x, options);
  }

  const std::string ringdown_csv = (fs::path(dir) / "ringdown.csv").string();
  const std::string damping_csv = (fs::path(dir) / "damping_vs_amplitude.csv").string();
  write_ringdown_csv(ringdown_csv, r);
  write_damping_csv(damping_csv, r);

  std::cout << "zeta: " << format_significant(r.zeta, 8) << "\n"
            << "frequency: " << format_significant(r.frequency, 10) << "\n"
            << "natural_frequency: " << format_significant(r.natural_frequency, 10) << "\n"
            << "slope_db: " << format_significant(r.fit.slope, 8) << "\n"
            << "r_squared: " << format_significant(r.fit.r_squared, 8) << "\n"
            << "signal: " << h.column << "\n"
            << "node: " << node << "\n"
            << "dof: " << dof << "\n"
            << "db_reference: " << db_reference << "\n"
            << "offset: " << format_significant(r.offset, 8) << "\n"
            << "resampled: " << (r.resampled ? "yes" : "no") << "\n"
            << "trim_periods: " << format_significant(options.trim_periods, 6) << "\n"
            << "trimmed_start: " << format_significant(r.t.front(), 10) << " to "
            << format_significant(r.t[r.valid_first], 10) << "\n"
            << "trimmed_end: " << format_significant(r.valid_last < r.t.size() ? r.t[r.valid_last] : r.t.back(), 10)
            << " to " << format_significant(r.t.back(), 10) << "\n"
            << "fit_start: " << format_significant(r.t[r.fit_first], 10) << "\n"
            << "fit_end: " << format_significant(r.t[r.fit_last - 1], 10) << "\n"
            << "fit_points: " << r.fit.points << "\n"
            << "fit_decay_db: " << format_significant(-r.fit.slope * (r.t[r.fit_last - 1] - r.t[r.fit_first]), 6)
            << "\n"
            << "noise_floor_db: " << (r.floor_reached ? format_significant(r.floor_db, 6) : std::string("not reached"))
            << "\n"
            << "window_periods: " << format_significant(options.window_periods, 6) << "\n"
            << "windows: " << r.local.size() << "\n"
            << "ringdown_csv: " << ringdown_csv << "\n"
            << "damping_csv: " << damping_csv << "\n";

  if (plot) {
    viz::PlotSpec envelope_plot;
    envelope_plot.title = "Ring-down of " + h.column + ": zeta = " + format_significant(r.zeta, 4) +
                          ", f = " + format_significant(r.frequency, 5) + " Hz";
    envelope_plot.x_label = "time";
    envelope_plot.y_label = "envelope (dB re " + db_reference + ")";
    // One X display for both plots (viz/plot.h): a second Xvfb start would double the time.
    const viz::HeadlessDisplay display(envelope_plot.width, envelope_plot.height);
    viz::PlotSeries env;
    env.label = "Hilbert envelope";
    env.x = r.t;  // write_plot_png thins a long series itself
    env.y = r.envelope_db;
    viz::PlotSeries line;
    line.label = "straight-line fit";
    line.dashed = true;
    for (std::size_t i : {r.fit_first, r.fit_last - 1}) {
      line.x.push_back(r.t[i]);
      line.y.push_back(r.fit.intercept + r.fit.slope * r.t[i]);
    }
    envelope_plot.series = {env, line};
    const std::string png = (fs::path(dir) / "ringdown.png").string();
    viz::write_plot_png(envelope_plot, png);
    std::cout << "ringdown_png: " << png << "\n";
    if (!r.local.empty()) {
      viz::PlotSpec damping_plot;
      damping_plot.title = "Damping against amplitude (" + h.column + ", windows of " +
                           format_significant(options.window_periods, 4) + " periods)";
      damping_plot.x_label = "amplitude (dB re " + db_reference + ")";
      damping_plot.y_label = "damping ratio zeta";
      viz::PlotSeries local;
      local.label = "local damping";
      local.style = viz::PlotSeries::Style::LineAndPoints;
      for (auto w = r.local.rbegin(); w != r.local.rend(); ++w) {  // amplitude rising, left to right
        local.x.push_back(w->amplitude_db);
        local.y.push_back(w->zeta);
      }
      // The damping axis starts at zero: the size of the damping reads off it directly, and a
      // linear decay (a flat line) is not blown up into noise.
      const auto [lo, hi] = std::minmax_element(local.y.begin(), local.y.end());
      if (*hi > 0.0) damping_plot.y_range = std::array<double, 2>{std::min(0.0, 1.15 * *lo), 1.15 * *hi};
      damping_plot.series = {local};
      const std::string png2 = (fs::path(dir) / "damping_vs_amplitude.png").string();
      viz::write_plot_png(damping_plot, png2);
      std::cout << "damping_png: " << png2 << "\n";
    } else {
      fs::remove(fs::path(dir) / "damping_vs_amplitude.png");  // not an earlier run's plot beside an empty table
    }
  }
  return 0;
}

}  // namespace pdamp
