#include "viz/render.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "viz/frame_series.h"
#include "viz/headless_display.h"
#include "viz/movie.h"
#include "viz/scene.h"
#include "viz/vtk_errors.h"

namespace pdamp::viz {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

vtkSmartPointer<vtkPolyData> read_polydata(const std::string& path) {
  if (!fs::exists(path)) throw RunError("render: " + path + " is listed in frames.pvd but missing");
  vtkNew<vtkXMLPolyDataReader> reader;
  ErrorCatcher errors(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (errors.failed()) throw RunError("render: cannot read " + path + ": " + errors.message());
  return reader->GetOutput();
}

/// Adds point array `speed` (|velocity|) and returns its largest value.
double add_speed(vtkPolyData* particles, const std::string& path) {
  vtkPointData* pd = particles->GetPointData();
  vtkDataArray* v = pd->GetArray("velocity");
  if (!v || v->GetNumberOfComponents() != 3 || !pd->GetArray("radius"))
    throw RunError("render: " + path + " lacks the point arrays radius and velocity");
  const vtkIdType n = v->GetNumberOfTuples();
  vtkNew<vtkFloatArray> speed;
  speed->SetName("speed");
  speed->SetNumberOfTuples(n);
  double top = 0.0;
  for (vtkIdType i = 0; i < n; ++i) {
    double t[3];
    v->GetTuple(i, t);
    const double s = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    speed->SetValue(i, static_cast<float>(s));
    top = std::max(top, s);
  }
  pd->AddArray(speed);
  return top;
}

void grow(Bounds& into, const double* b) {
  if (b[0] > b[1]) return;  // empty
  for (int k = 0; k < 3; ++k) {
    into[2 * k] = std::min(into[2 * k], b[2 * k]);
    into[2 * k + 1] = std::max(into[2 * k + 1], b[2 * k + 1]);
  }
}

constexpr Bounds kEmpty = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};

/// `p` moved to each corner of the box of shifts from `first` to `swept` (8 points).
std::vector<Point> corners(const Bounds& swept, const Bounds& first, const Point& p) {
  std::vector<Point> out;
  for (int corner = 0; corner < 8; ++corner) {
    Point q;
    for (size_t i = 0; i < 3; ++i) {
      const bool high = (corner >> i) & 1;
      q[i] = p[i] + (high ? swept[2 * i + 1] - first[2 * i + 1] : swept[2 * i] - first[2 * i]);
    }
    out.push_back(q);
  }
  return out;
}

/// Points that hold every place the cavity reaches over the series. It moves rigidly, so the first
/// frame's surface shifted to the corners of the box its bounds sweep is enough. Empty with no cavity.
std::vector<Point> cavity_reach(const std::vector<FrameFiles>& series) {
  Bounds first = {0, 0, 0, 0, 0, 0}, swept = kEmpty;
  vtkSmartPointer<vtkPolyData> first_cavity;
  for (const FrameFiles& f : series) {
    if (f.cavity.empty()) continue;
    auto cavity = read_polydata(f.cavity);
    if (cavity->GetNumberOfCells() == 0) continue;
    if (!first_cavity) {
      first_cavity = cavity;
      cavity->GetBounds(first.data());
    }
    grow(swept, cavity->GetBounds());
  }
  std::vector<Point> reach;
  if (!first_cavity) return reach;
  for (vtkIdType k = 0; k < first_cavity->GetNumberOfPoints(); ++k) {
    Point p;
    first_cavity->GetPoint(k, p.data());
    for (const Point& q : corners(swept, first, p)) reach.push_back(q);
  }
  return reach;
}

std::string png_name(size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.png", index);
  return name;
}

}  // namespace

bool parse_size(const std::string& text, int& width, int& height) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 == text.size()) return false;
  const std::string w = text.substr(0, x), h = text.substr(x + 1);
  auto whole = [](const std::string& s, int& out) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoi(s);
    return out >= 16 && out <= 16384;
  };
  return whole(w, width) && whole(h, height);
}

RenderReport render_frames(const RenderOptions& options) {
  const auto start = Clock::now();
  if (options.every < 1) throw InputError("render: --every must be a whole number >= 1");
  if (!(options.fps > 0.0)) throw InputError("render: --fps must be > 0");
  std::string ffmpeg;
  if (!options.movie.empty()) {
    ffmpeg = find_on_path("ffmpeg");
    if (ffmpeg.empty())
      throw InputError(
          "render: --movie needs ffmpeg, which is not installed (apt-get install ffmpeg); "
          "the PNG frames alone need nothing more");
  }
  const std::vector<FrameFiles> series = read_frame_series(options.out_dir);
  std::vector<size_t> chosen;
  for (size_t k = 0; k < series.size(); k += static_cast<size_t>(options.every)) chosen.push_back(k);

  // One pass over the data first: the colour scale and the camera must be the same in every frame.
  std::vector<Point> view = cavity_reach(series);
  double speed_max = 0.0;
  Bounds particles_box = kEmpty;
  for (size_t k : chosen) {
    auto particles = read_polydata(series[k].particles);
    speed_max = std::max(speed_max, add_speed(particles, series[k].particles));
    if (view.empty() && particles->GetNumberOfPoints() > 0) {
      double b[6], r[2];
      particles->GetBounds(b);
      particles->GetPointData()->GetArray("radius")->GetRange(r);
      for (int i = 0; i < 3; ++i) b[2 * i] -= r[1], b[2 * i + 1] += r[1];
      grow(particles_box, b);
    }
  }
  // No cavity: the corners of the box the spheres fill.
  if (view.empty() && particles_box[0] <= particles_box[1])
    view = corners(particles_box, {0, 0, 0, 0, 0, 0}, {0, 0, 0});
  if (!(speed_max > 0.0)) speed_max = 1.0;  // all at rest: any scale shows them alike

  RenderReport report;
  HeadlessDisplay display(options.width, options.height);  // before any VTK window exists
  const fs::path folder = fs::path(options.out_dir) / "render";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw RunError("render: cannot create " + folder.string() + ": " + ec.message());
  report.display = display.display();
  report.started_xvfb = display.started_xvfb();
  Scene scene(options.width, options.height, speed_max, view);
  std::vector<std::string> written;
  double draw = 0.0, first_frame = 0.0, first_draw = 0.0;
  const auto loop = Clock::now();
  for (size_t k : chosen) {
    if (written.size() == 1) first_frame = since(loop), first_draw = draw;
    const FrameFiles& f = series[k];
    auto particles = read_polydata(f.particles);
    add_speed(particles, f.particles);
    vtkSmartPointer<vtkPolyData> cavity = f.cavity.empty() ? nullptr : read_polydata(f.cavity);
    scene.show(particles, cavity, f.time);
    const std::string path = (folder / png_name(k)).string();
    const auto t0 = Clock::now();
    scene.write_png(path);
    draw += since(t0);
    written.push_back(path);
  }
  const double looped = since(loop);
  if (written.size() == 1) first_frame = looped, first_draw = draw;
  report.frames = static_cast<int>(written.size());
  report.folder = folder.string();
  report.first_frame_seconds = first_frame;
  // The first frame also compiles the shaders: the steady rate is the mean over the others.
  if (written.size() > 1) {
    const double rest = static_cast<double>(written.size() - 1);
    report.seconds_per_frame = (looped - first_frame) / rest;
    report.draw_seconds_per_frame = (draw - first_draw) / rest;
  } else {
    report.seconds_per_frame = first_frame;
    report.draw_seconds_per_frame = first_draw;
  }
  if (!options.movie.empty()) assemble_movie(ffmpeg, written, options.fps, options.movie);
  report.seconds = since(start);
  return report;
}

}  // namespace pdamp::viz
