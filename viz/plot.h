#pragma once
// Line plots as PNG files (frf.png, ringdown.png, ...), drawn off-screen with VTK's charts on a
// machine with or without a display. The header has no VTK in it.
//
// Input rules (write_plot_png):
//  - Points where x or y is not finite (NaN, +-inf: e.g. the dB of a zero amplitude) are dropped;
//    a line joins the points either side of them. A series left with no point is an InputError.
//  - On a log axis every (finite) value must be > 0, and so must an explicit range: InputError.
//  - Many points: a Line or LineAndPoints series whose x only rises (or only falls) with more than
//    kDecimateAbove points is reduced, per half pixel of the image's width, to its first, lowest,
//    highest and last points (so at most 8 * width points), and the drawn curve, its envelope
//    included, looks the same (test_plot.cpp compares the two images). A Points series with more than kDecimateAbove
//    points keeps one point per cell of 1/2 x 1/2 pixel. Lines whose x goes back and forth are drawn in full (slower,
//    not wrong).
//  - A plot needs a whole X display (Xvfb when there is none): writing several plots in a row is
//    quicker with one pdamp::viz::HeadlessDisplay held around them (write_plot_png then uses it).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace pdamp::viz {

struct PlotSeries {
  std::string label;         ///< legend entry
  std::vector<double> x, y;  ///< same length
  enum class Style { Line, Points, LineAndPoints } style = Style::Line;
  /// Red, green, blue in [0, 1]; unset: the next colour of a colour-blind-safe palette.
  std::optional<std::array<double, 3>> colour;
  bool dashed = false;  ///< dashed line (e.g. a fit), for Line and LineAndPoints
};

struct PlotSpec {
  std::string title;
  std::string x_label;  ///< with its unit, e.g. "frequency (Hz)"
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  std::vector<PlotSeries> series;
  int width = 1200;  ///< pixels, 16 to 16384
  int height = 800;
  /// Axis ranges {low, high} in data units (low < high, both > 0 on a log axis); unset: the data's
  /// range with a small margin.
  std::optional<std::array<double, 2>> x_range, y_range;
  /// Where the legend goes inside the plot area; a legend is drawn when there is more than one series.
  enum class Corner { TopRight, TopLeft, BottomRight, BottomLeft } legend = Corner::TopRight;
};

/// Series with more points than this are decimated (see the top of this file).
constexpr std::size_t kDecimateAbove = 20000;

struct PlotReport {
  double seconds = 0.0;          ///< the whole call, an X server start included
  double draw_seconds = 0.0;     ///< building the chart, rendering and writing the PNG
  std::size_t points_given = 0;  ///< over all series
  std::size_t points_drawn = 0;  ///< after dropping non-finite points and decimating
  bool started_xvfb = false;
};

/// Draws `spec` and writes it to `png_path` (temporary name, then rename). Starts a private Xvfb
/// when there is no display. Throws InputError for an empty or inconsistent spec (no series, x and y
/// of different lengths, non-positive values on a log axis, a bad size, range or colour) and
/// RunError when it cannot write.
PlotReport write_plot_png(const PlotSpec& spec, const std::string& png_path);

}  // namespace pdamp::viz
