// `pdamp plot`: columns of CSV files drawn as a PNG with no display (DISPLAY unset, as in CI); bad
// requests exit 2 and name what is wrong.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string err;
};

Result pdamp_plot(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string command = "env -u DISPLAY '" + std::string(PDAMP_BINARY) + "' plot " + args + " > /dev/null 2> '" +
                              err.string() + "' < /dev/null";
  const int raw = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, s.str()};
}

// Two files of a decaying sine and its square; returns the folder.
fs::path two_tables() {
  const fs::path dir = fs::temp_directory_path() / ("pdamp_plot_command_" + std::to_string(::getpid()));
  fs::remove_all(dir);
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
  const fs::path dir = two_tables();
  const fs::path png = dir / "u.png";
  const Result r = pdamp_plot("'" + (dir / "a" / "table.csv").string() + "' '" + (dir / "b" / "table.csv").string() +
                                  "' --x t --y u --size 640x400 --legend bottom-left --title decay -o '" + png.string() + "'",
                              dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  CHECK(dims[0] == 640);
  CHECK(dims[1] == 400);
  // The palette's first two colours (blue, orange) are both drawn.
  int blue = 0, orange = 0;
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const auto* p = static_cast<unsigned char*>(reader->GetOutput()->GetScalarPointer(x, y, 0));
      blue += p[2] > 150 && p[0] < 60;
      orange += p[0] > 180 && p[2] < 60 && p[1] > 60 && p[1] < 140;
    }
  CHECK(blue > 200);
  CHECK(orange > 200);
  fs::remove_all(dir);
}

TEST_CASE("plot command: a missing column, no -o, a bad legend or a value <= 0 on a log axis exit 2",
          "[plot][viz]") {
  const fs::path dir = two_tables();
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
  fs::remove_all(dir);
}
