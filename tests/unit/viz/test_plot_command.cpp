// `pdamp plot`: columns of CSV files drawn as a PNG with no display (DISPLAY unset, as in CI); bad
// requests exit 2 and name what is wrong.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/png_image.h"
#include "support/run_binary.h"
#include "support/temp_deck.h"

namespace fs = std::filesystem;
using pdamp::test::PngImage;
using pdamp::test::read_png;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;

namespace {

using Result = pdamp::test::BinaryResult;

// `pdamp` with no display, as in CI.
const pdamp::test::RunOptions kNoDisplay = pdamp::test::with_env("-u DISPLAY");

Result pdamp_plot(const std::string& args, const fs::path& dir) { return run_pdamp("plot " + args, dir, kNoDisplay); }

// Two files of a decaying sine and its square in `tmp`; returns the folder.
fs::path two_tables(const TempDir& tmp) {
  const fs::path& dir = tmp.path();
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  std::ofstream a(dir / "a" / "table.csv"), b(dir / "b" / "table.csv");
  a << "t,u,status\n";
  b << "t,u,status\n";
  for (int k = 0; k < 200; ++k) {
    const double t = 0.01 * k, u = std::exp(-t) * std::sin(20 * t);
    a << t << "," << u << ",ok\n";
    b << t << "," << u * u << ",ok\n";
  }
  return dir;
}

}  // namespace

TEST_CASE("plot command: columns of two CSV files, a text column ignored, PNG of the asked size with both colours",
          "[plot][viz]") {
  const TempDir tmp;
  const fs::path dir = two_tables(tmp);
  const fs::path png = dir / "u.png";
  const Result r =
      pdamp_plot("'" + (dir / "a" / "table.csv").string() + "' '" + (dir / "b" / "table.csv").string() +
                     "' --x t --y u --size 640x400 --legend bottom-left --title decay -o '" + png.string() + "'",
                 dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const PngImage image = read_png(png);
  CHECK(image.width == 640);
  CHECK(image.height == 400);
  // The palette's first two colours (blue, orange) are both drawn.
  int blue = 0, orange = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto* p = image.pixel(x, y);
      blue += p[2] > 150 && p[0] < 60;
      orange += p[0] > 180 && p[2] < 60 && p[1] > 60 && p[1] < 140;
    }
  CHECK(blue > 200);
  CHECK(orange > 200);
}

TEST_CASE("plot command: a missing column, no -o, a bad legend or a value <= 0 on a log axis exit 2", "[plot][viz]") {
  const TempDir tmp;
  const fs::path dir = two_tables(tmp);
  const std::string a = "'" + (dir / "a" / "table.csv").string() + "'";
  const std::string out = " -o '" + (dir / "x.png").string() + "'";
  Result r = pdamp_plot(a + " --x t --y v" + out, dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("v") && Catch::Contains("table.csv"));
  r = pdamp_plot(a + " --x t --y u", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("-o"));
  r = pdamp_plot(a + " --x t --y u --legend middle" + out, dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--legend middle"));
  r = pdamp_plot(a + " --x t --y u --log-y" + out, dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("log"));
  CHECK(!fs::exists(dir / "x.png"));
}

namespace {

// history.csv of node 9 driven by the sweep of sweep.csv (20 Hz then 30 Hz, 1 s each; amplitude
// `a20` then `a30`) and, along y, a free decay at zeta 0.01, 25 Hz; 1 ms samples.
void write_run(const fs::path& dir, double a20, double a30) {
  fs::create_directories(dir);
  std::ofstream h(dir / "history.csv"), s(dir / "sweep.csv");
  s << "step,frequency,t_start,t_end,force_amplitude,node,dof\n0,20,0,1,0.5,9,3\n1,30,1,2,0.5,9,3\n";
  h << "t,9.ux,9.uy,9.uz,9.vx,9.vy,9.vz,9.ax,9.ay,9.az\n";
  h.precision(17);
  const double wn = 2 * M_PI * 25.0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 1e-3;
    const double uy = 1e-3 * std::exp(-0.01 * wn * t) * std::cos(wn * t);
    const double uz = t < 1.0 ? a20 * std::sin(2 * M_PI * 20 * t - 0.5)
                              : a30 * std::sin(2 * M_PI * 20 + 2 * M_PI * 30 * (t - 1.0) - 2.0);
    h << t << ",0," << uy << "," << uz << ",0,0,0,0,0,0\n";
  }
}

// The PNG's size and how many of its pixels are not white.
struct Png {
  int width = 0, height = 0;
  long coloured = 0;
};

Png look(const fs::path& png) {
  Png p;
  if (!fs::exists(png)) return p;
  const PngImage image = read_png(png);
  p.width = image.width;
  p.height = image.height;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto* c = image.pixel(x, y);
      p.coloured += (c[0] < 200 || c[1] < 200 || c[2] < 200);
    }
  return p;
}

}  // namespace

TEST_CASE("plot command: pdamp frf (up, down and measured) and pdamp ringdown write their figures with no display",
          "[plot][viz]") {
  const TempDir tmp;
  const fs::path& dir = tmp.path();
  write_run(dir / "up", 1e-3, 2e-3);
  write_run(dir / "down", 1.1e-3, 1.9e-3);
  tmp.write("measured.csv", "freq,amplitude\n20,0.9e-3\n25,3e-3\n30,2.1e-3\n");
  const auto run = [&](const std::string& args) { return run_pdamp(args, dir, kNoDisplay).status; };
  REQUIRE(run("frf '" + (dir / "up").string() + "' '" + (dir / "down").string() + "' --measured '" +
              (dir / "measured.csv").string() + "'") == 0);
  REQUIRE(run("ringdown '" + (dir / "up").string() + "' --node 9 --dof 2") == 0);
  for (const char* png : {"frf.png", "ringdown.png", "damping_vs_amplitude.png"}) {
    INFO(png);
    const Png p = look(dir / "up" / png);
    CHECK(p.width == 1200);
    CHECK(p.height == 800);
    // Axes, labels, a curve: more than a blank page, far less than a filled one.
    CHECK(p.coloured > 5000);
    CHECK(p.coloured < 1200 * 800 / 2);
  }
}
