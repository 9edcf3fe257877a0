// `pdamp render` on a machine with no display (DISPLAY unset, as in CI): it starts its own Xvfb,
// writes PNGs of the requested size, and the spheres are there in the speed colours. The PNGs are
// read back with VTK and their pixels inspected. These tests run in their own binary under one
// ctest RESOURCE_LOCK (tests/CMakeLists.txt).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "support/png_image.h"
#include "support/run_binary.h"
#include "support/temp_deck.h"

namespace fs = std::filesystem;
using pdamp::test::PngImage;
using pdamp::test::read_file;
using pdamp::test::read_png;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;
using pdamp::test::with_env;

namespace {

using Result = pdamp::test::BinaryResult;

// Runs `env ENV pdamp ARGS` with stdout and stderr captured in `dir`.
Result run_in_env(const std::string& env, const std::string& args, const fs::path& dir) {
  return run_pdamp(args, dir, with_env(env));
}

// 30 spheres in a box, no gravity: 26 at rest (the bottom of the speed scale) and 4 thrown at
// 0.5 m/s (its top). Three frames, 0.1 ms apart.
const char* kDeck =
    "*KEYWORD\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 1.0\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 1, 1, 1, 1\n"
    "*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n"
    "*PART\nwalls\n2, 0, 2\n*CAVITY_BOX\n1, 1, 2, 0, 0, 0, 0.03, 0.03, 0.03\n"
    "*PARTICLE_GENERATE\n1, 1, 30, 0.002, 5, 100\n"
    "*INITIAL_VELOCITY_NODE\n100, 0.5, 0, 0\n101, 0, 0.5, 0\n102, 0, 0, 0.5\n103, -0.5, 0, 0\n"
    "*CONTROL_TERMINATION\n2.0e-4\n*DATABASE_VTK\n1.0e-4\n*END\n";

// Runs the deck; returns its output folder.
fs::path frames(const TempDir& s) {
  s.write("box.k", kDeck);
  const Result r = run_in_env("", "run '" + (s.path() / "box.k").string() + "'", s.path());
  REQUIRE(r.status == 0);
  REQUIRE(fs::exists(s.path() / "box" / "frames.pvd"));
  return s.path() / "box";
}

struct Census {
  int width = 0, height = 0, components = 0;
  int low = 0, high = 0;  // pixels in the colours of the bottom (purple) and top (yellow) of the scale
  std::set<int> colours;
};

// Counts sphere colours left of the colour bar (which holds every colour of the scale itself).
Census census(const fs::path& png) {
  REQUIRE(fs::exists(png));
  const PngImage image = read_png(png);
  Census c;
  c.width = image.width;
  c.height = image.height;
  c.components = image.components;
  REQUIRE(c.components >= 3);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width * 8 / 10; ++x) {
      const auto* p = image.pixel(x, y);
      const int r = p[0], g = p[1], b = p[2];
      c.colours.insert(r << 16 | g << 8 | b);
      if (r > 35 && b > 45 && g * 2 < r) ++c.low;     // viridis 0: (0.27, 0.00, 0.33), shaded
      if (r > 110 && g > 110 && b * 2 < g) ++c.high;  // viridis 1: (0.99, 0.91, 0.14), shaded
    }
  return c;
}

}  // namespace

TEST_CASE("render: with no display, PNGs of the requested size with spheres in the speed colours", "[render][viz]") {
  TempDir s;
  const fs::path out = frames(s);
  const Result r = run_in_env("-u DISPLAY", "render '" + out.string() + "' --size 400x300", s.path());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("frames: 3") && Catch::Contains("size: 400x300") && Catch::Contains("(Xvfb)") &&
                        Catch::Contains("seconds_per_frame: "));
  for (const char* name : {"frame_000000.png", "frame_000001.png", "frame_000002.png"}) {
    INFO(name);
    const Census c = census(out / "render" / name);
    INFO("colours " << c.colours.size() << ", low " << c.low << ", high " << c.high);
    CHECK(c.width == 400);
    CHECK(c.height == 300);
    CHECK(c.colours.size() > 200);  // shaded spheres and walls over a gradient: not blank
    CHECK(c.low > 2000);            // 26 spheres at rest
    CHECK(c.high > 150);            // 4 fast ones
  }
  for (const auto& e : fs::directory_iterator(out / "render")) CHECK(e.path().extension() == ".png");
  // The private Xvfb is gone with the command: its display's lock file is removed.
  const size_t at = r.out.find("display: :");
  REQUIRE(at != std::string::npos);
  const std::string number = r.out.substr(at + 10, r.out.find(' ', at + 10) - (at + 10));
  CHECK_FALSE(fs::exists("/tmp/.X" + number + "-lock"));
}

TEST_CASE("render: --every K renders every K-th frame, named by its frame number", "[render][viz]") {
  TempDir s;
  const fs::path out = frames(s);
  // A DISPLAY that does not answer is as good as none.
  const Result r = run_in_env("DISPLAY=:4711", "render '" + out.string() + "' --every 2 --size 320x180", s.path());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(out / "render" / "frame_000000.png"));
  CHECK_FALSE(fs::exists(out / "render" / "frame_000001.png"));
  CHECK(fs::exists(out / "render" / "frame_000002.png"));
  const Census c = census(out / "render" / "frame_000002.png");
  CHECK(c.width == 320);
  CHECK(c.height == 180);
  CHECK(c.low > 500);
}

TEST_CASE("render: bad requests exit 2 with a clear message and render nothing", "[render][viz]") {
  TempDir s;
  const fs::path out = frames(s);
  const std::string dir = "'" + out.string() + "'";
  Result r = run_in_env("-u DISPLAY", "render '" + (s.path() / "nowhere").string() + "'", s.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("frames.pvd") && Catch::Contains("not found"));
  r = run_in_env("-u DISPLAY", "render " + dir + " --size 1280", s.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--size"));
  r = run_in_env("-u DISPLAY", "render " + dir + " --every 0", s.path());
  CHECK(r.status == 2);
  r = run_in_env("-u DISPLAY", "render " + dir + " --bogus 1", s.path());
  CHECK(r.status == 2);
  // No ffmpeg on PATH: --movie is refused before anything is drawn.
  r = run_in_env("-u DISPLAY PATH=/nonexistent", "render " + dir + " --movie " + (s.path() / "m.mp4").string(),
                 s.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("ffmpeg"));
  // No display and no Xvfb either: said so, and VTK never opens a window (which would abort).
  r = run_in_env("-u DISPLAY PATH=/nonexistent", "render " + dir, s.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("no X display") && Catch::Contains("Xvfb is not installed"));
  CHECK_FALSE(fs::exists(out / "render"));
}

TEST_CASE("render: --movie assembles the frames with ffmpeg where it is installed", "[render][viz][movie]") {
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
    WARN("ffmpeg is not installed: --movie not exercised (the PNG tests above need nothing of it)");
    return;
  }
  TempDir s;
  // A quote in the folder's name: ffmpeg's frame list must quote the PNG paths.
  const fs::path out = s.path() / "it's here";
  fs::copy(frames(s), out, fs::copy_options::recursive);
  const fs::path movie = out / "movie.mp4";
  const Result r = run_in_env(
      "-u DISPLAY", "render \"" + out.string() + "\" --size 321x181 --movie \"" + movie.string() + "\" --fps 10",
      s.path());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("movie: "));
  const std::string bytes = read_file(movie);
  REQUIRE(bytes.size() > 1000);
  CHECK(bytes.substr(4, 4) == "ftyp");  // an MP4 file
  CHECK_FALSE(fs::exists(movie.string() + ".tmp"));
}
