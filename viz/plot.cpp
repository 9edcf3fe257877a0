#include "viz/plot.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRect.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <unordered_set>

#include "core/error.h"
#include "viz/headless_display.h"
#include "viz/png_file.h"
#include "viz/vtk_errors.h"

namespace pdamp::viz {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Okabe-Ito, colour-blind safe, yellow left out (it vanishes on white).
constexpr unsigned char kPalette[][3] = {{0, 114, 178}, {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                                         {230, 159, 0}, {86, 180, 233}, {0, 0, 0}};
constexpr size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];

std::string name_of(const PlotSeries& s, size_t k) {
  return "series " + std::to_string(k + 1) + (s.label.empty() ? std::string() : " (" + s.label + ")");
}

/// The finite points of a series, checked against the log axes.
struct Points {
  std::vector<double> x, y;
};

Points finite_points(const PlotSeries& s, size_t k, const PlotSpec& spec) {
  if (s.x.size() != s.y.size())
    throw InputError("plot: " + name_of(s, k) + " has " + std::to_string(s.x.size()) + " x values and " +
                     std::to_string(s.y.size()) + " y values");
  Points p;
  p.x.reserve(s.x.size());
  p.y.reserve(s.y.size());
  for (size_t i = 0; i < s.x.size(); ++i) {
    const double x = s.x[i], y = s.y[i];
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    if (spec.log_x && !(x > 0.0))
      throw InputError("plot: " + name_of(s, k) + ": x[" + std::to_string(i) + "] = " + std::to_string(x) +
                       " on a log x axis (values must be > 0)");
    if (spec.log_y && !(y > 0.0))
      throw InputError("plot: " + name_of(s, k) + ": y[" + std::to_string(i) + "] = " + std::to_string(y) +
                       " on a log y axis (values must be > 0)");
    p.x.push_back(x);
    p.y.push_back(y);
  }
  if (p.x.empty())
    throw InputError("plot: " + name_of(s, k) + " has no finite point" + (s.x.empty() ? " (it is empty)" : ""));
  return p;
}

void check_range(const std::optional<std::array<double, 2>>& r, bool log, const char* axis) {
  if (!r) return;
  const double lo = (*r)[0], hi = (*r)[1];
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw InputError(std::string("plot: the ") + axis + " range must be two finite values, low < high");
  if (log && !(lo > 0.0)) throw InputError(std::string("plot: the ") + axis + " range of a log axis must be > 0");
}

/// An axis range in plotted units (log10 of the value on a log axis).
struct Span {
  double lo, hi;
};

double to_axis(double v, bool log) { return log ? std::log10(v) : v; }

/// The range shown: the explicit one, else the data's with 3% margins (in plotted units).
Span axis_span(const std::optional<std::array<double, 2>>& explicit_range, const std::vector<Points>& data, bool log,
               bool want_x) {
  if (explicit_range) return {to_axis((*explicit_range)[0], log), to_axis((*explicit_range)[1], log)};
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Points& p : data)
    for (double v : want_x ? p.x : p.y) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  lo = to_axis(lo, log);
  hi = to_axis(hi, log);
  if (!(hi > lo)) {  // one value: a window around it
    const double half = log ? 0.5 : (lo != 0.0 ? 0.1 * std::abs(lo) : 1.0);
    return {lo - half, hi + half};
  }
  const double margin = 0.03 * (hi - lo);
  return {lo - margin, hi + margin};
}

bool monotonic(const std::vector<double>& x) {
  bool up = true, down = true;
  for (size_t i = 1; i < x.size() && (up || down); ++i) {
    if (x[i] < x[i - 1]) up = false;
    if (x[i] > x[i - 1]) down = false;
  }
  return up || down;
}

/// A line with x in order: per bucket of x (half a pixel column), its first, lowest, highest and
/// last points, in their original order. The polyline through them covers the same pixels.
Points decimate_line(const Points& p, Span xs, bool log_x, int columns) {
  Points out;
  const double scale = columns / (xs.hi - xs.lo);
  // Points left or right of the range share one bucket each side: the chart clips them anyway.
  auto bucket = [&](size_t i) {
    const double u = std::floor((to_axis(p.x[i], log_x) - xs.lo) * scale);
    return static_cast<long long>(std::clamp(u, -1.0, static_cast<double>(columns)));
  };
  size_t begin = 0;
  while (begin < p.x.size()) {
    const long long b = bucket(begin);
    size_t end = begin + 1, lo = begin, hi = begin;
    while (end < p.x.size() && bucket(end) == b) {
      if (p.y[end] < p.y[lo]) lo = end;
      if (p.y[end] > p.y[hi]) hi = end;
      ++end;
    }
    size_t keep[4] = {begin, lo, hi, end - 1};
    std::sort(keep, keep + 4);
    for (size_t j = 0; j < 4; ++j) {
      if (j > 0 && keep[j] == keep[j - 1]) continue;
      out.x.push_back(p.x[keep[j]]);
      out.y.push_back(p.y[keep[j]]);
    }
    begin = end;
  }
  return out;
}

/// Scattered points: the first point in each cell of a columns x rows grid over the plotted area
/// (points outside it are kept as they are: the chart clips them).
Points decimate_points(const Points& p, Span xs, Span ys, bool log_x, bool log_y, int columns, int rows) {
  Points out;
  std::unordered_set<long long> seen;
  const double sx = columns / (xs.hi - xs.lo), sy = rows / (ys.hi - ys.lo);
  for (size_t i = 0; i < p.x.size(); ++i) {
    const double u = (to_axis(p.x[i], log_x) - xs.lo) * sx, v = (to_axis(p.y[i], log_y) - ys.lo) * sy;
    if (u >= 0.0 && u < columns && v >= 0.0 && v < rows) {
      const long long cell = static_cast<long long>(v) * columns + static_cast<long long>(u);
      if (!seen.insert(cell).second) continue;
    }
    out.x.push_back(p.x[i]);
    out.y.push_back(p.y[i]);
  }
  return out;
}

/// Tick marks in the axis' plotted units (log10 of the value on a log axis); an empty label is an
/// unlabelled (minor) tick.
struct Ticks {
  std::vector<double> at;
  std::vector<std::string> text;
  size_t labelled() const {
    return static_cast<size_t>(
        std::count_if(text.begin(), text.end(), [](const std::string& t) { return !t.empty(); }));
  }
};

double floor_log10(double v) { return std::floor(std::log10(v) + 1e-9); }

/// `v` written to the resolution `step`: plain decimals from 1e-4 to 1e5, else "2.5e-6" (not
/// "2.5e-06").
std::string format_tick(double v, double step, bool plain) {
  char text[64];
  if (plain || v == 0.0) {
    std::snprintf(text, sizeof text, "%.*f", std::max(0, static_cast<int>(-floor_log10(step))), v);
    return text;
  }
  const int digits = std::clamp(static_cast<int>(floor_log10(std::abs(v)) - floor_log10(step)) + 1, 1, 15);
  std::snprintf(text, sizeof text, "%.*e", digits - 1, v);
  std::string label = text;
  size_t e = label.find('e');
  // 1.0e-05 -> 1e-5
  size_t z = e;
  while (z > 0 && label[z - 1] == '0') --z;
  if (z > 0 && label[z - 1] == '.') --z;
  label.erase(z, e - z);
  e = z;
  size_t d = e + 1;
  if (label[d] == '+')
    label.erase(d, 1);
  else if (label[d] == '-')
    ++d;
  while (d + 1 < label.size() && label[d] == '0') label.erase(d, 1);
  return label;
}

bool plain_band(double v) { return v == 0.0 || (std::abs(v) >= 1e-4 && std::abs(v) < 1e5); }

/// The smallest step of 1, 2 or 5 times a power of ten that is at least `rough`.
double nice_step(double rough) {
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= rough * (1 - 1e-9)) return m * decade;
  return 10.0 * decade;
}

/// A linear axis: labels on multiples of a nice step, at least `min_gap` pixels apart. (vtkAxis's
/// own choice crowds large labels.)
Ticks linear_ticks(Span span, double pixels, double min_gap) {
  const double step = nice_step((span.hi - span.lo) / std::max(2.0, std::floor(pixels / min_gap)));
  const double top = std::max(std::abs(span.lo), std::abs(span.hi));
  Ticks t;
  for (double k = std::ceil(span.lo / step - 1e-9); k * step <= span.hi + 1e-9 * step; k += 1.0) {
    const double v = std::abs(k) < 0.5 ? 0.0 : k * step;
    t.at.push_back(v);
    t.text.push_back(format_tick(v, step, plain_band(top)));
  }
  return t;
}

/// A log axis over [10^lo, 10^hi]. vtkAxis's own log ticks leave a range of less than a decade
/// with one or two labels and crowd a wide one; the labels here, at least `min_gap` pixels apart,
/// are the most of: every n-th decade (n = 1, 2, 5, 10, ...); 1, 2 and 5 times each decade; or,
/// within about a decade, linear steps (95, 100, 105). Decades, or the 1..9 multiples of each
/// decade where there is room, get unlabelled ticks.
Ticks log_ticks(Span span, double pixels, double min_gap) {
  const double per_decade = pixels / (span.hi - span.lo);
  const double eps = 1e-9;
  auto inside = [&](double v) {
    const double l = std::log10(v);
    return l >= span.lo - eps && l <= span.hi + eps;
  };
  auto fits = [&](const std::vector<double>& v) {
    for (size_t i = 1; i < v.size(); ++i)
      if ((std::log10(v[i]) - std::log10(v[i - 1])) * per_decade < min_gap) return false;
    return true;
  };
  const int k0 = static_cast<int>(std::floor(span.lo)) - 1, k1 = static_cast<int>(std::ceil(span.hi)) + 1;
  std::vector<double> best;
  double best_step = 0.0;  // 0: one significant digit per label
  bool decades = false;
  for (int n : {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000}) {
    std::vector<double> v;
    for (int k = k0; k <= k1; ++k)
      if (k % n == 0 && inside(std::pow(10.0, k))) v.push_back(std::pow(10.0, k));
    if (fits(v)) {
      best = v, decades = n == 1;
      break;
    }
  }
  {
    std::vector<double> v;
    for (int k = k0; k <= k1; ++k)
      for (double m : {1.0, 2.0, 5.0})
        if (inside(m * std::pow(10.0, k))) v.push_back(m * std::pow(10.0, k));
    if (fits(v) && v.size() > best.size()) best = v, decades = true;
  }
  if (span.hi - span.lo < 1.2) {
    // Linear steps: the narrowest gap is at the top, between the top value and the one below it.
    const double top = std::pow(10.0, span.hi), bottom = std::pow(10.0, span.lo);
    double step = nice_step((top - bottom) / 40.0);
    while ((std::log10(top) - std::log10(top - step)) * per_decade < min_gap) step = nice_step(step * 1.01);
    std::vector<double> v;
    for (double k = std::ceil(bottom / step - eps); k * step <= top * (1 + eps); k += 1.0) v.push_back(k * step);
    if (v.size() > best.size()) best = v, best_step = step, decades = false;
  }
  Ticks t;
  for (double v : best) {
    t.at.push_back(std::log10(v));
    t.text.push_back(format_tick(v, best_step > 0.0 ? best_step : v, plain_band(v)));
  }
  // Unlabelled ticks: each decade, and its 2..9 multiples where there are 8 pixels between 9 and 10.
  const bool multiples = decades && per_decade * std::log10(10.0 / 9.0) >= 8.0;
  if (best_step == 0.0 && per_decade >= 8.0)
    for (int k = k0; k <= k1; ++k)
      for (int m = 1; m <= (multiples ? 9 : 1); ++m) {
        const double v = m * std::pow(10.0, k);
        if (!inside(v)) continue;
        if (std::any_of(best.begin(), best.end(), [&](double b) { return std::abs(b / v - 1.0) < 1e-9; })) continue;
        t.at.push_back(std::log10(v));
        t.text.emplace_back();
      }
  return t;
}

void style_text(vtkTextProperty* t, int size, bool bold) {
  t->SetFontFamilyToArial();
  t->SetFontSize(size);
  t->SetColor(0.0, 0.0, 0.0);
  t->SetBold(bold);
  t->ItalicOff();
  t->ShadowOff();
}

void set_up_axis(vtkAxis* axis, const std::string& title, bool log, Span span, double scale, double pixels,
                 double min_gap) {
  axis->SetTitle(title);
  style_text(axis->GetTitleProperties(), static_cast<int>(std::lround(22 * scale)), false);
  style_text(axis->GetLabelProperties(), static_cast<int>(std::lround(18 * scale)), false);
  axis->SetLogScale(log);
  axis->SetBehavior(vtkAxis::FIXED);
  // Set in data units: vtkAxis takes log10 itself where the log scale is active.
  if (log)
    axis->SetUnscaledRange(std::pow(10.0, span.lo), std::pow(10.0, span.hi));
  else
    axis->SetUnscaledRange(span.lo, span.hi);
  axis->SetNotation(vtkAxis::STANDARD_NOTATION);
  const Ticks ticks = log ? log_ticks(span, pixels, min_gap * scale) : linear_ticks(span, pixels, min_gap * scale);
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> labels;
  for (size_t i = 0; i < ticks.at.size(); ++i) {
    positions->InsertNextValue(ticks.at[i]);
    labels->InsertNextValue(ticks.text[i]);
  }
  axis->SetCustomTickPositions(positions, labels);
  axis->GetPen()->SetColor(0, 0, 0, 255);
  axis->GetPen()->SetWidth(static_cast<float>(1.5 * scale));
  axis->GetGridPen()->SetColor(215, 215, 215, 255);
  axis->GetGridPen()->SetWidth(static_cast<float>(std::max(1.0, scale)));
  axis->SetGridVisible(true);
}

void write_png(vtkRenderWindow* window, const std::string& path) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();  // rendered just before (environment.md)
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  write_png_file(png, path, "plot");
}

/// The spec's size, series and ranges (the series' points are checked by finite_points).
void check_spec(const PlotSpec& spec, const std::string& png_path) {
  if (png_path.empty()) throw InputError("plot: no PNG file name");
  if (spec.width < 16 || spec.width > 16384 || spec.height < 16 || spec.height > 16384)
    throw InputError("plot: the size must be 16 to 16384 pixels each way, not " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height));
  if (spec.series.empty())
    throw InputError("plot: no series to draw" + (spec.title.empty() ? "" : " in '" + spec.title + "'"));
  check_range(spec.x_range, spec.log_x, "x");
  check_range(spec.y_range, spec.log_y, "y");
}

void check_colour(const PlotSeries& s, size_t k) {
  if (!s.colour) return;
  for (double c : *s.colour)
    if (!(c >= 0.0 && c <= 1.0)) throw InputError("plot: " + name_of(s, k) + ": colour components must be in [0, 1]");
}

/// Each series' finite points, checked; counts the points given into `report`.
std::vector<Points> checked_points(const PlotSpec& spec, PlotReport& report) {
  std::vector<Points> data;
  for (size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    check_colour(s, k);
    report.points_given += s.x.size();
    data.push_back(finite_points(s, k, spec));
  }
  return data;
}

void check_folder(const std::string& png_path) {
  const fs::path parent = fs::absolute(png_path).parent_path();
  if (!fs::is_directory(parent)) throw RunError("plot: cannot write " + png_path + ": no folder " + parent.string());
}

/// Thins the series with more than kDecimateAbove points (see plot.h) to half-pixel resolution.
void decimate(std::vector<Points>& data, const PlotSpec& spec, Span xs, Span ys) {
  const int columns = 2 * spec.width, rows = 2 * spec.height;
  for (size_t k = 0; k < data.size(); ++k) {
    if (data[k].x.size() <= kDecimateAbove) continue;
    if (spec.series[k].style == PlotSeries::Style::Points)
      data[k] = decimate_points(data[k], xs, ys, spec.log_x, spec.log_y, columns, rows);
    else if (monotonic(data[k].x))
      data[k] = decimate_line(data[k], xs, spec.log_x, columns);
  }
}

/// What vtkContextView does, less its interactor (never used off-screen): an off-screen window
/// whose scene holds one chart.
struct ChartWindow {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartXY> chart;

  ChartWindow(int width, int height) {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(width, height);
    renderer->SetBackground(1.0, 1.0, 1.0);
    window->AddRenderer(renderer);
    renderer->AddActor(actor);
    actor->GetScene()->SetRenderer(renderer);
    actor->GetScene()->AddItem(chart);
  }
};

/// The chart's size, title and axes.
void set_up_chart(vtkChartXY* chart, const PlotSpec& spec, Span xs, Span ys, double scale) {
  // A margin above the title (vtkChartXY sets it against the top edge).
  chart->SetAutoSize(false);
  chart->SetSize(
      vtkRectf(0.0f, 0.0f, static_cast<float>(spec.width), static_cast<float>(spec.height - std::lround(10 * scale))));
  chart->SetTitle(spec.title);
  style_text(chart->GetTitleProperties(), static_cast<int>(std::lround(26 * scale)), true);
  // Tick labels: ~110 px apart along x (up to 8 characters), ~60 px along y; the plot area is
  // about 85% of the width and 80% of the height.
  set_up_axis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_label, spec.log_x, xs, scale, 0.85 * spec.width, 110.0);
  set_up_axis(chart->GetAxis(vtkAxis::LEFT), spec.y_label, spec.log_y, ys, scale, 0.80 * spec.height, 60.0);
}

/// The points as a table of two columns, x and y.
vtkSmartPointer<vtkTable> xy_table(const Points& p) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("x");  // the label goes to the plot: a column named like the other breaks SetInputData
  y->SetName("y");
  x->SetNumberOfTuples(static_cast<vtkIdType>(p.x.size()));
  y->SetNumberOfTuples(static_cast<vtkIdType>(p.y.size()));
  for (size_t i = 0; i < p.x.size(); ++i) {
    x->SetValue(static_cast<vtkIdType>(i), p.x[i]);
    y->SetValue(static_cast<vtkIdType>(i), p.y[i]);
  }
  table->AddColumn(x);
  table->AddColumn(y);
  return table;
}

/// Series k's points on the chart, in its style and colour (the palette's k-th unless it has its own).
void add_series(vtkChartXY* chart, const PlotSeries& s, size_t k, const Points& p, double scale) {
  const vtkSmartPointer<vtkTable> table = xy_table(p);
  const bool points_only = s.style == PlotSeries::Style::Points;
  vtkPlot* plot = chart->AddPlot(points_only ? vtkChart::POINTS : vtkChart::LINE);
  plot->SetInputData(table, 0, 1);
  plot->SetLabel(s.label);
  plot->SetLegendVisibility(!s.label.empty());
  unsigned char rgb[3];
  if (s.colour)
    for (int c = 0; c < 3; ++c) rgb[c] = static_cast<unsigned char>(std::lround(255.0 * (*s.colour)[c]));
  else
    std::copy(kPalette[k % kPaletteSize], kPalette[k % kPaletteSize] + 3, rgb);
  plot->SetColor(rgb[0], rgb[1], rgb[2], 255);
  plot->SetWidth(static_cast<float>((points_only ? 1.0 : 2.5) * scale));
  if (!points_only && s.dashed) plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
  auto* marks = vtkPlotPoints::SafeDownCast(plot);  // vtkPlotLine is one too
  if (marks && s.style != PlotSeries::Style::Line) {
    marks->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    marks->SetMarkerSize(static_cast<float>(9.0 * scale));
  }
}

/// The legend (shown for more than one series) in the spec's corner.
void set_up_legend(vtkChartXY* chart, const PlotSpec& spec, double scale) {
  chart->SetShowLegend(spec.series.size() > 1);
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetLabelSize(static_cast<int>(std::lround(18 * scale)));
  legend->SetSymbolWidth(static_cast<int>(std::lround(40 * scale)));
  legend->SetPadding(static_cast<int>(std::lround(12 * scale)));
  const bool right = spec.legend == PlotSpec::Corner::TopRight || spec.legend == PlotSpec::Corner::BottomRight;
  const bool top = spec.legend == PlotSpec::Corner::TopRight || spec.legend == PlotSpec::Corner::TopLeft;
  legend->SetHorizontalAlignment(right ? vtkChartLegend::RIGHT : vtkChartLegend::LEFT);
  legend->SetVerticalAlignment(top ? vtkChartLegend::TOP : vtkChartLegend::BOTTOM);
  legend->GetBrush()->SetColor(255, 255, 255, 235);
  legend->GetPen()->SetColor(120, 120, 120, 255);
}

/// Draws the chart of `data` (the spec's series, checked and thinned) into a window and writes it
/// to `png_path`; a display must be there.
void draw_chart(const PlotSpec& spec, const std::vector<Points>& data, Span xs, Span ys, const std::string& png_path) {
  // Sizes (fonts, lines, markers) are for 1200x800, scaled with the image but never below half.
  const double scale = std::max(0.5, std::min(spec.width / 1200.0, spec.height / 800.0));
  ChartWindow w(spec.width, spec.height);
  set_up_chart(w.chart, spec, xs, ys, scale);
  for (size_t k = 0; k < spec.series.size(); ++k) add_series(w.chart, spec.series[k], k, data[k], scale);
  set_up_legend(w.chart, spec, scale);
  ErrorCatcher window_errors(w.window);
  w.window->Render();
  if (window_errors.failed()) throw RunError("plot: rendering failed: " + window_errors.message());
  write_png(w.window, png_path);
}

}  // namespace

PlotReport write_plot_png(const PlotSpec& spec, const std::string& png_path) {
  const auto start = Clock::now();
  // Everything is checked before an X server or a window is started.
  check_spec(spec, png_path);
  PlotReport report;
  std::vector<Points> data = checked_points(spec, report);
  check_folder(png_path);

  const Span xs = axis_span(spec.x_range, data, spec.log_x, true);
  const Span ys = axis_span(spec.y_range, data, spec.log_y, false);
  decimate(data, spec, xs, ys);
  for (const Points& p : data) report.points_drawn += p.x.size();

  HeadlessDisplay display(spec.width, spec.height);  // before any VTK window exists
  report.started_xvfb = display.started_xvfb();
  const auto draw = Clock::now();
  draw_chart(spec, data, xs, ys, png_path);
  report.draw_seconds = since(draw);
  report.seconds = since(start);
  return report;
}

}  // namespace pdamp::viz
