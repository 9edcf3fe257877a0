#pragma once
// Line plots as PNG files (frf.png, ringdown.png, ...), drawn off-screen with VTK's charts on a
// machine with or without a display. The header has no VTK in it.
#include <string>
#include <vector>

namespace pdamp::viz {

struct PlotSeries {
  std::string label;            ///< legend entry
  std::vector<double> x, y;     ///< same length
  enum class Style { Line, Points, LineAndPoints } style = Style::Line;
};

struct PlotSpec {
  std::string title;
  std::string x_label;          ///< with its unit, e.g. "frequency (Hz)"
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  std::vector<PlotSeries> series;
  int width = 1200;             ///< pixels
  int height = 800;
};

/// Draws `spec` and writes it to `png_path` (temporary name, then rename). Starts a private Xvfb
/// when there is no display. Throws InputError for an empty or inconsistent spec (no series, x and y
/// of different lengths, non-positive values on a log axis) and RunError when it cannot write.
void write_plot_png(const PlotSpec& spec, const std::string& png_path);

}  // namespace pdamp::viz
