// Line plots (viz/plot.h) on a machine with no display (DISPLAY unset, as in CI): write_plot_png
// starts its own Xvfb and writes a PNG of the requested size; the PNG is read back with VTK and its
// pixels inspected. Set PDAMP_PLOT_KEEP=FOLDER to keep the PNGs there and look at them.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <string>

#include "core/error.h"
#include "support/png_image.h"
#include "support/temp_deck.h"
#include "viz/headless_display.h"
#include "viz/plot.h"

namespace fs = std::filesystem;
using pdamp::test::PngImage;
using pdamp::test::read_png;
using pdamp::test::TempDir;
using pdamp::viz::PlotReport;
using pdamp::viz::PlotSeries;
using pdamp::viz::PlotSpec;
using pdamp::viz::write_plot_png;

namespace {

constexpr double kPi = 3.14159265358979323846;

// As in CI: no display, so write_plot_png has to start Xvfb. Restores DISPLAY afterwards.
class NoDisplay {
 public:
  NoDisplay() {
    const char* d = std::getenv("DISPLAY");
    if (d) had_ = true, saved_ = d;
    ::unsetenv("DISPLAY");
  }
  ~NoDisplay() {
    if (had_) ::setenv("DISPLAY", saved_.c_str(), 1);
  }

 private:
  bool had_ = false;
  std::string saved_;
};

void keep(const fs::path& png) {
  if (const char* dir = std::getenv("PDAMP_PLOT_KEEP")) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    fs::copy_file(png, fs::path(dir) / png.filename(), fs::copy_options::overwrite_existing, ec);
  }
}

using Rgb = std::array<int, 3>;
constexpr Rgb kBlue = {0, 114, 178}, kVermillion = {213, 94, 0}, kGreen = {0, 158, 115};

struct Box {  // a part of the image, as fractions of its width and height from the top left
  double left = 0, top = 0, right = 1, bottom = 1;
};

struct Census {
  int width = 0, height = 0;
  std::set<int> colours;
  double ink = 0.0;  // fraction of pixels that are not white
  int near(const Rgb& c, Box box = {}) const {
    int n = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const double fx = (x + 0.5) / width, fy = 1.0 - (y + 0.5) / height;  // VTK's row 0 is the bottom
        if (fx < box.left || fx > box.right || fy < box.top || fy > box.bottom) continue;
        const unsigned char* p = &pixels[3 * (static_cast<size_t>(y) * width + x)];
        if (std::abs(p[0] - c[0]) + std::abs(p[1] - c[1]) + std::abs(p[2] - c[2]) < 40) ++n;
      }
    return n;
  }
  // Text-dark grey to black (anti-aliased small text is seldom pure black).
  int dark(Box box = {}) const {
    int n = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const double fx = (x + 0.5) / width, fy = 1.0 - (y + 0.5) / height;
        if (fx < box.left || fx > box.right || fy < box.top || fy > box.bottom) continue;
        const unsigned char* p = &pixels[3 * (static_cast<size_t>(y) * width + x)];
        if (p[0] < 130 && p[1] < 130 && p[2] < 130 && std::abs(p[0] - p[2]) < 30) ++n;
      }
    return n;
  }
  std::vector<unsigned char> pixels;  // RGB, row 0 at the bottom
};

Census census(const fs::path& png) {
  REQUIRE(fs::exists(png));
  keep(png);
  const PngImage image = read_png(png);
  Census c;
  c.width = image.width;
  c.height = image.height;
  const int components = image.components;
  REQUIRE(components >= 3);
  long ink = 0;
  c.pixels.reserve(static_cast<size_t>(c.width) * c.height * 3);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const auto* p = image.pixel(x, y);
      c.colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
      if (p[0] < 250 || p[1] < 250 || p[2] < 250) ++ink;
      c.pixels.insert(c.pixels.end(), p, p + 3);
    }
  c.ink = static_cast<double>(ink) / (static_cast<double>(c.width) * c.height);
  return c;
}

PlotSeries line(const std::string& label, size_t n, double (*f)(double), double x0, double x1,
                PlotSeries::Style style = PlotSeries::Style::Line) {
  PlotSeries s;
  s.label = label;
  s.style = style;
  for (size_t i = 0; i < n; ++i) {
    const double x = x0 + (x1 - x0) * static_cast<double>(i) / static_cast<double>(n - 1);
    s.x.push_back(x);
    s.y.push_back(f(x));
  }
  return s;
}

// A single-degree-of-freedom receptance |H| (m/N) at f (Hz): resonance at 100 Hz, zeta 0.05.
double receptance(double f) {
  const double r = f / 100.0, z = 0.05;
  return 1e-6 / std::sqrt((1 - r * r) * (1 - r * r) + (2 * z * r) * (2 * z * r));
}

}  // namespace

TEST_CASE("plot: with no display, a PNG of the requested size with axes, text and the series colour", "[plot][viz]") {
  TempDir s;
  NoDisplay none;
  PlotSpec spec;
  spec.title = "displacement";
  spec.x_label = "time (s)";
  spec.y_label = "x (mm)";
  spec.series.push_back(line(
      "x", 1000, [](double t) { return std::sin(2 * kPi * 3 * t) * std::exp(-t); }, 0, 2));
  const fs::path png = s / "one.png";
  const PlotReport r = write_plot_png(spec, png.string());
  std::printf("plot timing: 1000 points with a fresh Xvfb, %.3f s (draw %.3f s)\n", r.seconds, r.draw_seconds);
  CHECK(r.started_xvfb);
  CHECK(r.points_given == 1000);
  CHECK(r.points_drawn == 1000);
  CHECK(r.seconds >= r.draw_seconds);
  CHECK(std::getenv("DISPLAY") == nullptr);  // the private Xvfb is gone and DISPLAY unset again
  CHECK_FALSE(fs::exists(s / "one.png.tmp"));
  const Census c = census(png);
  INFO("colours " << c.colours.size() << ", ink " << c.ink);
  CHECK(c.width == 1200);
  CHECK(c.height == 800);
  CHECK(c.colours.size() > 30);  // anti-aliased text, grid, axes and the line: not blank
  CHECK(c.ink > 0.01);
  CHECK(c.ink < 0.30);          // a white background
  CHECK(c.near(kBlue) > 1500);  // the first palette colour: a 2.5 px line over most of the width
  // One series: no legend, so the top-right corner of the plot area holds no blue (the curve has
  // decayed by then and is near zero, in the middle).
  CHECK(c.near(kBlue, {0.75, 0.08, 0.98, 0.25}) == 0);
  // Text: the title at the top centre, the x-axis title at the bottom centre, tick labels at the left.
  CHECK(c.near({0, 0, 0}, {0.3, 0.0, 0.7, 0.08}) > 100);
  CHECK(c.near({0, 0, 0}, {0.3, 0.92, 0.7, 1.0}) > 100);
  CHECK(c.near({0, 0, 0}, {0.0, 0.1, 0.12, 0.9}) > 100);
}

TEST_CASE("plot: log-log FRF with up and down sweeps and measured points, with a legend", "[plot][viz]") {
  TempDir s;
  NoDisplay none;
  PlotSpec spec;
  spec.title = "frequency response";
  spec.x_label = "frequency (Hz)";
  spec.y_label = "|X/F| (m/N)";
  spec.log_x = true;
  spec.log_y = true;
  spec.series.push_back(line("sweep up", 400, receptance, 20, 500));
  PlotSeries down = line(
      "sweep down", 400, [](double f) { return 0.8 * receptance(f * 1.02); }, 500, 20);
  spec.series.push_back(down);
  PlotSeries measured = line(
      "measured", 25, [](double f) { return 1.1 * receptance(f); }, 30, 400, PlotSeries::Style::Points);
  measured.y[3] = std::numeric_limits<double>::quiet_NaN();  // dropped, not an error
  spec.series.push_back(measured);
  const fs::path png = s / "frf_loglog.png";
  const PlotReport r = write_plot_png(spec, png.string());
  CHECK(r.points_drawn == 400 + 400 + 24);
  const Census c = census(png);
  INFO("colours " << c.colours.size() << ", ink " << c.ink);
  CHECK(c.width == 1200);
  CHECK(c.height == 800);
  CHECK(c.colours.size() > 30);
  CHECK(c.ink > 0.01);
  CHECK(c.ink < 0.35);
  CHECK(c.near(kBlue) > 1000);
  CHECK(c.near(kVermillion) > 1000);
  CHECK(c.near(kGreen) > 300);  // 24 markers
  // The legend, top right, over a region the curves (low at 500 Hz) do not reach.
  const Box legend = {0.72, 0.0, 1.0, 0.30};
  CHECK(c.near(kBlue, legend) > 20);
  CHECK(c.near(kVermillion, legend) > 20);
  CHECK(c.near(kGreen, legend) > 10);
}

TEST_CASE("plot: log-y amplitude, linear x, explicit ranges, own colours and a dashed fit", "[plot][viz]") {
  TempDir s;
  NoDisplay none;
  PlotSpec spec;
  spec.title = "ring-down";
  spec.x_label = "time (s)";
  spec.y_label = "envelope (m)";
  spec.log_y = true;
  spec.x_range = std::array<double, 2>{0.0, 1.0};
  spec.y_range = std::array<double, 2>{1e-5, 2e-3};
  spec.legend = PlotSpec::Corner::TopRight;
  spec.series.push_back(line(
      "envelope", 2000, [](double t) { return 1e-3 * std::exp(-4 * t) * (1 + 0.05 * std::sin(80 * t)); }, 0, 1));
  PlotSeries fit = line(
      "fit", 2, [](double t) { return 1e-3 * std::exp(-4 * t); }, 0, 1);
  fit.dashed = true;
  fit.colour = std::array<double, 3>{0.0, 0.0, 0.0};
  spec.series.push_back(fit);
  const fs::path png = s / "ringdown_logy.png";
  write_plot_png(spec, png.string());
  const Census c = census(png);
  CHECK(c.near(kBlue) > 1000);
  CHECK(c.colours.size() > 30);
  CHECK(c.ink < 0.30);
}

TEST_CASE("plot: log axes over less than a decade and over twelve decades, and a small image", "[plot][viz]") {
  TempDir s;
  NoDisplay none;
  pdamp::viz::HeadlessDisplay display(1200, 800);
  PlotSpec narrow;
  narrow.title = "narrow";
  narrow.x_label = "frequency (Hz)";
  narrow.y_label = "|X/F| (m/N)";
  narrow.log_x = true;
  narrow.log_y = true;
  narrow.series.push_back(line("near resonance", 300, receptance, 92, 108));
  PlotSpec wide;
  wide.title = "wide";
  wide.x_label = "frequency (Hz)";
  wide.y_label = "power (W)";
  wide.log_x = true;
  wide.log_y = true;
  wide.series.push_back(line(
      "f^-4", 300, [](double f) { return std::pow(f, -4.0); }, 0.1, 1000));
  PlotSpec small = narrow;
  small.title = "small";
  small.log_x = small.log_y = false;
  small.width = 400;
  small.height = 300;
  small.series.push_back(line(
      "second", 50, [](double f) { return 0.5 * receptance(f); }, 92, 108, PlotSeries::Style::LineAndPoints));
  for (const auto& [spec, name] : {std::pair{narrow, "log_narrow.png"}, {wide, "log_wide.png"}, {small, "small.png"}}) {
    INFO(name);
    write_plot_png(spec, (s / name).string());
    const Census c = census(s / name);
    CHECK(c.width == spec.width);
    CHECK(c.height == spec.height);
    CHECK(c.near(kBlue) > (spec.width < 1000 ? 200 : 1000));
    CHECK(c.dark({0.0, 0.1, 0.12, 0.9}) > 30);    // y tick labels
    CHECK(c.dark({0.1, 0.85, 1.0, 0.955}) > 30);  // x tick labels
  }
}

TEST_CASE("plot: 1e5-point ring-down in dB with a fitted line is decimated and quick", "[plot][viz][timing]") {
  TempDir s;
  NoDisplay none;
  // One display for several plots: each plot then reuses it.
  pdamp::viz::HeadlessDisplay display(1200, 800);
  auto ringdown = [](size_t n) {
    PlotSpec spec;
    spec.title = "ring-down envelope";
    spec.x_label = "time (s)";
    spec.y_label = "amplitude (dB re first peak)";
    PlotSeries env;
    env.label = "envelope";
    PlotSeries fit;
    fit.label = "fit: zeta = 0.0120";
    fit.dashed = true;
    fit.colour = std::array<double, 3>{0.0, 0.0, 0.0};
    for (size_t i = 0; i < n; ++i) {
      const double t = 2.0 * static_cast<double>(i) / static_cast<double>(n);
      const double a = std::exp(-7.5 * t) * std::abs(std::cos(2 * kPi * 40 * t)) + 1e-9;
      env.x.push_back(t);
      env.y.push_back(20 * std::log10(a));
    }
    env.y[n / 2] = -std::numeric_limits<double>::infinity();  // dB of a zero: dropped
    fit.x = {0.0, 2.0};
    fit.y = {0.0, 20 * std::log10(std::exp(-15.0))};
    spec.series = {env, fit};
    spec.y_range = std::array<double, 2>{-150.0, 5.0};
    return spec;
  };
  for (size_t n : {size_t(1000), size_t(1000), size_t(100000), size_t(100000), size_t(1000000)}) {
    const fs::path png = s / ("ringdown_" + std::to_string(n) + ".png");
    const PlotReport r = write_plot_png(ringdown(n), png.string());
    std::printf("plot timing: %zu points -> %zu drawn, %.3f s (draw %.3f s, display already there)\n", n + 2,
                r.points_drawn, r.seconds, r.draw_seconds);
    CHECK_FALSE(r.started_xvfb);
    CHECK(r.points_given == n + 2);
    if (n > pdamp::viz::kDecimateAbove) {
      CHECK(r.points_drawn < 8 * 2 * 1200 + 10);
    } else {
      CHECK(r.points_drawn == n + 1);
    }
    const Census c = census(png);
    CHECK(c.near(kBlue) > 3000);
    CHECK(c.near({0, 0, 0}) > 1000);
    if (n != 100000 || fs::exists(s / "ringdown_100000_full.png")) continue;
    // The same curve drawn in full (its first two points swapped: x no longer in order, so it is
    // not decimated) looks the same as the decimated one.
    PlotSpec full = ringdown(n);
    std::swap(full.series[0].x[0], full.series[0].x[1]);
    std::swap(full.series[0].y[0], full.series[0].y[1]);
    const fs::path full_png = s / "ringdown_100000_full.png";
    const PlotReport f = write_plot_png(full, full_png.string());
    std::printf("plot timing: %zu points drawn in full, %.3f s (draw %.3f s)\n", f.points_drawn, f.seconds,
                f.draw_seconds);
    CHECK(f.points_drawn == n + 1);
    const Census d = census(full_png);
    size_t differ = 0;
    for (size_t i = 0; i < c.pixels.size(); i += 3)
      if (std::abs(c.pixels[i] - d.pixels[i]) + std::abs(c.pixels[i + 1] - d.pixels[i + 1]) +
              std::abs(c.pixels[i + 2] - d.pixels[i + 2]) >
          60)
        ++differ;
    const double share = static_cast<double>(differ) / (c.pixels.size() / 3);
    std::printf("plot: decimated and full 1e5-point images differ in %.3f%% of pixels\n", 100 * share);
    CHECK(share < 0.01);
  }
}

TEST_CASE("plot: a many-point scatter is thinned to one point per half pixel", "[plot][viz]") {
  TempDir s;
  NoDisplay none;
  PlotSpec spec;
  spec.title = "damping against amplitude";
  spec.x_label = "amplitude (mm)";
  spec.y_label = "zeta (-)";
  spec.width = 600;
  spec.height = 400;
  PlotSeries cloud;
  cloud.label = "zeta";
  cloud.style = PlotSeries::Style::Points;
  for (int i = 0; i < 50000; ++i) {
    const double a = 0.1 + 0.00002 * i;
    cloud.x.push_back(a);
    cloud.y.push_back(0.01 + 0.002 * std::sin(i * 0.37) + 0.01 * a);
  }
  spec.series.push_back(cloud);
  const fs::path png = s / "scatter.png";
  const PlotReport r = write_plot_png(spec, png.string());
  CHECK(r.points_drawn < 50000);
  const Census c = census(png);
  CHECK(c.width == 600);
  CHECK(c.height == 400);
  CHECK(c.near(kBlue) > 2000);
}

TEST_CASE("plot: bad input is an InputError and nothing is written, an unwritable path a RunError", "[plot][viz]") {
  TempDir s;
  NoDisplay none;
  const std::string png = (s / "bad.png").string();
  PlotSpec ok;
  ok.series.push_back(line(
      "a", 10, [](double x) { return x + 1; }, 0, 1));

  PlotSpec spec = ok;
  spec.series.clear();
  CHECK_THROWS_AS(write_plot_png(spec, png), pdamp::InputError);
  CHECK_THROWS_WITH(write_plot_png(spec, png), Catch::Contains("no series"));

  spec = ok;
  spec.series[0].y.pop_back();
  CHECK_THROWS_WITH(write_plot_png(spec, png), Catch::Contains("10 x values and 9 y values"));
  CHECK_THROWS_AS(write_plot_png(spec, png), pdamp::InputError);

  spec = ok;
  spec.log_x = true;  // x starts at 0
  CHECK_THROWS_AS(write_plot_png(spec, png), pdamp::InputError);
  CHECK_THROWS_WITH(write_plot_png(spec, png), Catch::Contains("log x axis"));

  spec = ok;
  spec.log_y = true;
  spec.series[0].y[4] = -1.0;
  CHECK_THROWS_WITH(write_plot_png(spec, png), Catch::Contains("y[4]") && Catch::Contains("log y axis"));

  spec = ok;
  spec.log_y = true;
  spec.y_range = std::array<double, 2>{0.0, 10.0};
  CHECK_THROWS_AS(write_plot_png(spec, png), pdamp::InputError);

  spec = ok;
  spec.x_range = std::array<double, 2>{1.0, 1.0};
  CHECK_THROWS_AS(write_plot_png(spec, png), pdamp::InputError);

  spec = ok;
  for (double& y : spec.series[0].y) y = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(write_plot_png(spec, png), Catch::Contains("no finite point"));

  spec = ok;
  spec.series[0].x.clear();
  spec.series[0].y.clear();
  CHECK_THROWS_AS(write_plot_png(spec, png), pdamp::InputError);

  spec = ok;
  spec.series[0].colour = std::array<double, 3>{0.0, 1.5, 0.0};
  CHECK_THROWS_AS(write_plot_png(spec, png), pdamp::InputError);

  spec = ok;
  spec.width = 0;
  CHECK_THROWS_AS(write_plot_png(spec, png), pdamp::InputError);
  CHECK_THROWS_AS(write_plot_png(ok, ""), pdamp::InputError);
  CHECK_FALSE(fs::exists(png));

  CHECK_THROWS_AS(write_plot_png(ok, (s / "no" / "such" / "folder.png").string()), pdamp::RunError);
  CHECK_THROWS_WITH(write_plot_png(ok, (s / "no" / "such" / "folder.png").string()), Catch::Contains("cannot write"));
  // A folder where the PNG should go: drawn, then the rename fails; no temporary file is left.
  fs::create_directories(s / "taken.png" / "inside");
  CHECK_THROWS_AS(write_plot_png(ok, (s / "taken.png").string()), pdamp::RunError);
  CHECK_THROWS_WITH(write_plot_png(ok, (s / "taken.png").string()), Catch::Contains("cannot rename"));
  CHECK_FALSE(fs::exists(s / "taken.png.tmp"));
  CHECK(std::getenv("DISPLAY") == nullptr);
}
