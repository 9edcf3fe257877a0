#include "io/vtk_writer.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <regex>
#include <vector>

#include "core/error.h"
#include "io/csv_writers.h"
#include "io/output_rows.h"
#include "model/model.h"
#include "solver/run_view.h"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr int kCylinderSegments = 96;  // around the axis: smooth at 1280x720 for a cavity that fills the frame
constexpr int kCylinderMaxRows = 64;   // along the axis

std::string frame_name(const char* stem, long long index) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s_%06lld.vtp", stem, index);
  return buffer;
}

/// Renames `tmp` onto `path` (atomic on POSIX within one folder).
void commit(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw RunError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

void write_polydata(vtkPolyData* data, const fs::path& path) {
  const fs::path tmp = path.string() + ".tmp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(tmp.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();  // block sizes beyond 4 GiB
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw RunError("writing " + path.string() + " failed (disk full?)");
  }
  commit(tmp, path);
}

vtkNew<vtkDoubleArray> vector_array(const char* name, size_t n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  return a;
}

void set_tuple(vtkDoubleArray* a, vtkIdType k, const Vec3& v) { a->SetTuple3(k, v.x(), v.y(), v.z()); }

/// Field data `TimeValue`, which ParaView reads as the time of a lone file.
void add_time(vtkPolyData* data, double time) {
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue");
  t->SetNumberOfTuples(1);
  t->SetValue(0, time);
  data->GetFieldData()->AddArray(t);
}

/// Appends the surface of one cavity, shifted by `offset`, with outward-facing cells.
class SurfaceBuilder {
 public:
  SurfaceBuilder() {
    points_->SetDataTypeToDouble();
    cavity_ids_->SetName("cavity");
  }

  void add(const Cavity& cavity, const Vec3& offset) {
    id_ = cavity.id;
    switch (cavity.kind) {
      case CavityKind::Box:
        add_box(cavity.box_min + offset, cavity.box_max + offset);
        break;
      case CavityKind::Cylinder:
        add_cylinder(cavity, cavity.centre + offset);
        break;
      case CavityKind::Shell:
        for (const auto& tri : cavity.triangles)
          cell({point(tri[0] + offset), point(tri[1] + offset), point(tri[2] + offset)});
        break;
    }
  }

  vtkNew<vtkPolyData> take() {
    vtkNew<vtkPolyData> data;
    data->SetPoints(points_);
    data->SetPolys(polys_);
    data->GetCellData()->AddArray(cavity_ids_);
    return data;
  }

 private:
  vtkIdType point(const Vec3& p) { return points_->InsertNextPoint(p.x(), p.y(), p.z()); }
  void cell(std::initializer_list<vtkIdType> ids) {
    polys_->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.begin());
    cavity_ids_->InsertNextValue(id_);
  }

  void add_box(const Vec3& lo, const Vec3& hi) {
    vtkIdType c[8];
    for (int k = 0; k < 8; ++k)  // VTK hexahedron order: x fastest, then y (0 1 1 0), then z
      c[k] = point(Vec3((k == 1 || k == 2 || k == 5 || k == 6) ? hi.x() : lo.x(), (k % 4 >= 2) ? hi.y() : lo.y(),
                        k >= 4 ? hi.z() : lo.z()));
    cell({c[0], c[4], c[7], c[3]});  // x-
    cell({c[1], c[2], c[6], c[5]});  // x+
    cell({c[0], c[1], c[5], c[4]});  // y-
    cell({c[3], c[7], c[6], c[2]});  // y+
    cell({c[0], c[3], c[2], c[1]});  // z-
    cell({c[4], c[5], c[6], c[7]});  // z+
  }

  void add_cylinder(const Cavity& cav, const Vec3& centre) {
    const Vec3 a = cav.axis.normalized();
    // e1, e2, a right-handed: quads ordered (+theta, +axis) then face outwards (e_theta x a = e_r).
    const Vec3 e1 = (std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(a).normalized();
    const Vec3 e2 = a.cross(e1);
    const double r = 0.5 * cav.diameter, half = 0.5 * cav.length;
    const int n = kCylinderSegments;
    const int rows = std::clamp(static_cast<int>(std::ceil(cav.length / (2.0 * kPi * r / n))), 1, kCylinderMaxRows);
    std::vector<vtkIdType> ring(static_cast<size_t>((rows + 1) * n));
    for (int k = 0; k <= rows; ++k) {
      const double s = -half + cav.length * k / rows;
      for (int i = 0; i < n; ++i) {
        const double th = 2.0 * kPi * i / n;
        ring[static_cast<size_t>(k * n + i)] = point(centre + s * a + r * (std::cos(th) * e1 + std::sin(th) * e2));
      }
    }
    auto at = [&](int k, int i) { return ring[static_cast<size_t>(k * n + (i % n))]; };
    for (int k = 0; k < rows; ++k)
      for (int i = 0; i < n; ++i) cell({at(k, i), at(k, i + 1), at(k + 1, i + 1), at(k + 1, i)});
    const vtkIdType bottom = point(centre - half * a), top = point(centre + half * a);
    for (int i = 0; i < n; ++i) {
      cell({bottom, at(0, i + 1), at(0, i)});     // normal -a
      cell({top, at(rows, i), at(rows, i + 1)});  // normal +a
    }
  }

  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> polys_;
  vtkNew<vtkIntArray> cavity_ids_;
  int id_ = 0;
};

class VtkWriter : public OutputWriter {
 public:
  /// `resume_count` >= 0: a restart; the stopped run's first `resume_count` frames stay (and
  /// frames.pvd keeps their entries), the later ones go.
  VtkWriter(const Model& model, const std::string& out_dir, long long resume_count) : model_(model), out_dir_(out_dir) {
    std::error_code ec;
    fs::create_directories(out_dir_ / "frames", ec);
    if (ec) throw RunError("cannot create " + (out_dir_ / "frames").string() + ": " + ec.message());
    if (resume_count >= 0) read_index(resume_count);
    // Frames of an earlier run into the same folder would mix with this run's in a file-series view.
    const std::regex ours("(particles|cavity)_([0-9]{6})\\.vtp(\\.tmp)?");
    std::smatch m;
    for (const auto& entry : fs::directory_iterator(out_dir_ / "frames", ec)) {
      const std::string name = entry.path().filename().string();
      if (std::regex_match(name, m, ours) && (std::stoll(m[2].str()) >= resume_count || m[3].matched))
        fs::remove(entry.path(), ec);
    }
  }

  double interval() const override { return model_.outputs.vtk_interval; }

  void write(const RunView& run) override {
    const long long index = static_cast<long long>(frames_.size());
    const std::string particles = frame_name("particles", index), cavity = frame_name("cavity", index);
    write_polydata(particle_frame(run), out_dir_ / "frames" / particles);
    write_polydata(cavity_frame(run), out_dir_ / "frames" / cavity);
    frames_.push_back({run.time(), particles, cavity});
    write_index();
  }

  void flush() override {}  // every frame and the index are complete on disk once write() returns

 private:
  struct Frame {
    double time;
    std::string particles, cavity;
  };

  vtkNew<vtkPolyData> particle_frame(const RunView& run) {
    const ParticleState& p = run.particles();
    const size_t n = p.size();
    frame_order(p, order_);

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(n));
    vtkNew<vtkIntArray> id;
    id->SetName("id");
    id->SetNumberOfTuples(static_cast<vtkIdType>(n));
    vtkNew<vtkDoubleArray> radius;
    radius->SetName("radius");
    radius->SetNumberOfTuples(static_cast<vtkIdType>(n));
    auto velocity = vector_array("velocity", n), spin = vector_array("angular_velocity", n),
         force = vector_array("force", n);
    vtkNew<vtkCellArray> verts;  // one vertex cell per point, so that ParaView's Surface view shows them
    verts->AllocateExact(static_cast<vtkIdType>(n), static_cast<vtkIdType>(n));
    for (size_t k = 0; k < n; ++k) {
      const size_t i = order_[k];
      const auto kk = static_cast<vtkIdType>(k);
      points->SetPoint(kk, p.x[i].x(), p.x[i].y(), p.x[i].z());
      id->SetValue(kk, p.node_id[i]);
      radius->SetValue(kk, p.radius[i]);
      set_tuple(velocity, kk, p.v[i]);
      set_tuple(spin, kk, p.omega[i]);
      set_tuple(force, kk, p.force[i]);
      verts->InsertNextCell(1, &kk);
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetVerts(verts);
    vtkPointData* pd = data->GetPointData();
    pd->AddArray(id);
    pd->AddArray(radius);
    pd->AddArray(velocity);
    pd->AddArray(spin);
    pd->AddArray(force);
    pd->SetActiveScalars("radius");
    add_time(data, run.time());
    return data;
  }

  vtkNew<vtkPolyData> cavity_frame(const RunView& run) {
    SurfaceBuilder surface;
    const Structure& s = run.structure();
    for (const Cavity& cav : model_.cavities) {
      const int k = s.index_of(cav.master_node);
      surface.add(cav, k >= 0 ? s.nodes[static_cast<size_t>(k)].u : Vec3::Zero());
    }
    vtkNew<vtkPolyData> data = surface.take();
    add_time(data, run.time());
    return data;
  }

  /// The first `count` frames of the stopped run's frames.pvd (its lines are ours: one DataSet per
  /// line, the particles then the cavity of each frame).
  void read_index(long long count) {
    std::ifstream in(out_dir_ / "frames.pvd");
    const std::regex dataset(
        "\\s*<DataSet timestep=\"([^\"]*)\" group=\"\" part=\"([01])\" name=\"[a-z]*\" file=\"frames/([^\"]*)\"/>");
    std::string line;
    std::smatch m;
    auto complete = [&] {
      return static_cast<long long>(frames_.size()) >= count && (count == 0 || !frames_.back().cavity.empty());
    };
    while (!complete() && std::getline(in, line)) {
      if (!std::regex_match(line, m, dataset)) continue;
      if (m[2] == "0")
        frames_.push_back({std::strtod(m[1].str().c_str(), nullptr), m[3].str(), ""});
      else if (!frames_.empty())
        frames_.back().cavity = m[3].str();
    }
    if (!complete())
      throw RunError("restart: " + (out_dir_ / "frames.pvd").string() + " lists " + std::to_string(frames_.size()) +
                     " frames, the restart file expects " + std::to_string(count));
  }

  /// frames.pvd, rewritten whole after every frame: part 0 the particles, part 1 the cavity.
  void write_index() const {
    const fs::path path = out_dir_ / "frames.pvd", tmp = out_dir_ / "frames.pvd.tmp";
    {
      std::ofstream out(tmp);
      out << "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
      for (const Frame& f : frames_) {
        const std::string t = csv_number(f.time);
        out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" name=\"particles\" file=\"frames/"
            << f.particles << "\"/>\n";
        out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"1\" name=\"cavity\" file=\"frames/" << f.cavity
            << "\"/>\n";
      }
      out << "  </Collection>\n</VTKFile>\n";
      out.flush();
      if (!out) throw RunError("writing " + path.string() + " failed (disk full?)");
    }
    commit(tmp, path);
  }

  const Model& model_;
  fs::path out_dir_;
  std::vector<Frame> frames_;
  std::vector<size_t> order_;
};

}  // namespace

std::unique_ptr<OutputWriter> make_vtk_writer(const Model& model, const std::string& out_dir, long long resume_count) {
  return std::make_unique<VtkWriter>(model, out_dir, resume_count);
}

}  // namespace pdamp
