// *DATABASE_VTK frames (deck.md section 4, docs/outputs.md), read back with VTK's own XML reader:
// particles in node order with the solver's values, cavity surfaces where their master nodes have
// carried them, and frames.pvd listing every frame with its time.
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "io/vtk_writer.h"
#include "support/run_binary.h"
#include "support/run_deck.h"
#include "support/temp_deck.h"

namespace fs = std::filesystem;
using pdamp::Vec3;
using pdamp::test::DeckRun;
using pdamp::test::read_file;
using pdamp::test::TempDir;

namespace {

vtkSmartPointer<vtkPolyData> read_vtp(const fs::path& path) {
  REQUIRE(fs::exists(path));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  REQUIRE(data != nullptr);
  return data;
}

Vec3 tuple3(vtkDataArray* a, vtkIdType k) {
  double t[3];
  a->GetTuple(k, t);
  return {t[0], t[1], t[2]};
}

Vec3 point(vtkPolyData* d, vtkIdType k) {
  double p[3];
  d->GetPoint(k, p);
  return {p[0], p[1], p[2]};
}

double time_value(vtkPolyData* d) {
  vtkDataArray* t = d->GetFieldData()->GetArray("TimeValue");
  REQUIRE(t != nullptr);
  return t->GetTuple1(0);
}

const char* kMaterials =
    "*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n"
    "*PART\nwalls\n2, 0, 2\n";

// 25 spheres of mixed radii falling in a box, some thrown sideways and spinning.
std::string falling_deck() {
  return pdamp::test::box_deck(
      "*PARTICLE_GENERATE\n1, 1, 25, 0.006, 11, 100, 0.012\n"
      "*INITIAL_VELOCITY_NODE\n103, 0.5, -0.2, 0.1, 0, 0, 30\n107, -0.3, 0.4, 0.0, 10, 0, 0\n"
      "*CONTACT_PARTICLE\n0.3, 0.3, 1, 0.0, 2, 0.7\n*LOAD_BODY_GRAVITY\n0, 0, -9.81\n"
      "*CONTROL_TERMINATION\n1.0\n");
}

}  // namespace

TEST_CASE("vtk: a particle frame holds every particle in node order with the solver's values", "[vtk][io]") {
  DeckRun run(falling_deck());
  TempDir dir;
  auto writer = pdamp::make_vtk_writer(*run.model, dir.path().string());
  writer->write(*run);
  for (int k = 0; k < 400; ++k) run->step();
  writer->write(*run);
  writer->flush();

  const auto frame = read_vtp(dir.path() / "frames" / "particles_000001.vtp");
  const pdamp::ParticleState& p = run->particles();
  REQUIRE(frame->GetNumberOfPoints() == static_cast<vtkIdType>(p.size()));
  CHECK(frame->GetNumberOfVerts() == frame->GetNumberOfPoints());
  CHECK(time_value(frame) == run->time());
  vtkPointData* pd = frame->GetPointData();
  vtkDataArray* id = pd->GetArray("id");
  vtkDataArray* radius = pd->GetArray("radius");
  vtkDataArray* velocity = pd->GetArray("velocity");
  vtkDataArray* spin = pd->GetArray("angular_velocity");
  vtkDataArray* force = pd->GetArray("force");
  REQUIRE(id);
  REQUIRE(radius);
  REQUIRE(velocity);
  REQUIRE(spin);
  REQUIRE(force);
  CHECK(id->GetDataType() == VTK_INT);
  CHECK(velocity->GetNumberOfComponents() == 3);
  CHECK(spin->GetNumberOfComponents() == 3);
  CHECK(force->GetNumberOfComponents() == 3);

  int moving = 0;
  for (vtkIdType k = 0; k < frame->GetNumberOfPoints(); ++k) {
    const int node = static_cast<int>(id->GetTuple1(k));
    CHECK(node == 100 + static_cast<int>(k));  // ascending ids, whatever order the solver keeps
    const size_t i = static_cast<size_t>(run->particle_index(node));
    CHECK(radius->GetTuple1(k) == p.radius[i]);
    CHECK(point(frame, k) == p.x[i]);  // Float64 throughout: exact
    CHECK(tuple3(velocity, k) == p.v[i]);
    CHECK(tuple3(spin, k) == p.omega[i]);
    CHECK(tuple3(force, k) == p.force[i]);
    if (p.v[i].norm() > 0.0) ++moving;
  }
  CHECK(moving == static_cast<int>(p.size()));  // gravity has moved them all: the values are not trivial
  // Radii span the generated range and the thrown sphere keeps its spin.
  double range[2];
  radius->GetRange(range);
  CHECK(range[0] >= 0.006);
  CHECK(range[1] <= 0.012);
  CHECK(range[1] - range[0] > 0.002);
  CHECK(tuple3(spin, 3).z() != 0.0);  // node 103

  // Binary appended, zlib compressed.
  const std::string text = read_file(dir.path() / "frames" / "particles_000001.vtp");
  CHECK(text.find("format=\"appended\"") != std::string::npos);
  CHECK(text.find("encoding=\"raw\"") != std::string::npos);
  CHECK(text.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
}

TEST_CASE("vtk: the cavity surface moves with its master node under prescribed motion", "[vtk][io]") {
  // The box's master node follows ux = 2 mm sin(2 pi 50 t) (*BOUNDARY_PRESCRIBED_MOTION_NODE, VAD 2).
  const std::string deck = std::string(
                               "*KEYWORD\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 1.0\n"
                               "*BOUNDARY_SPC_NODE\n1, 0, 0, 1, 1, 1, 1, 1\n") +
                           kMaterials +
                           "*CAVITY_BOX\n1, 1, 2, -0.05, -0.04, -0.03, 0.05, 0.04, 0.03\n"
                           "*PARTICLE_GENERATE\n1, 1, 8, 0.005, 3\n"
                           "*BOUNDARY_PRESCRIBED_MOTION_NODE\n1, 1, 2, 10, 1.0\n"
                           "*DEFINE_CURVE_FUNCTION\n10\n0.002*sin(2*pi*50*TIME)\n"
                           "*CONTROL_TERMINATION\n1.0\n*END\n";
  DeckRun run(deck);
  TempDir dir;
  auto writer = pdamp::make_vtk_writer(*run.model, dir.path().string());
  writer->write(*run);
  const double quarter = 0.005;  // a quarter period: the displacement peaks
  while (run->time() < quarter) run->step();
  writer->write(*run);

  const pdamp::Structure& s = run->structure();
  const double ux = s.nodes[static_cast<size_t>(s.index_of(1))].u.x();
  CHECK(ux == Approx(0.002 * std::sin(2 * 3.14159265358979323846 * 50 * run->time())).margin(1e-9));
  CHECK(ux > 0.0019);

  const auto at_rest = read_vtp(dir.path() / "frames" / "cavity_000000.vtp");
  const auto moved = read_vtp(dir.path() / "frames" / "cavity_000001.vtp");
  CHECK(moved->GetNumberOfCells() == 6);  // six quads
  CHECK(moved->GetNumberOfPoints() == 8);
  double b0[6], b1[6];
  at_rest->GetBounds(b0);
  moved->GetBounds(b1);
  CHECK(b0[0] == Approx(-0.05).margin(1e-15));
  CHECK(b0[1] == Approx(0.05).margin(1e-15));
  CHECK(b1[0] == Approx(-0.05 + ux).margin(1e-15));
  CHECK(b1[1] == Approx(0.05 + ux).margin(1e-15));
  for (int k = 2; k < 6; ++k) CHECK(b1[k] == b0[k]);  // y and z held
  vtkDataArray* cavity = moved->GetCellData()->GetArray("cavity");
  REQUIRE(cavity);
  CHECK(cavity->GetTuple1(0) == 1.0);
  CHECK(time_value(moved) == run->time());
}

TEST_CASE("vtk: cylinder and shell cavities are drawn on their walls", "[vtk][io]") {
  // A cylinder on an oblique axis (D 40 mm, L 60 mm) and a shell cube, on two master nodes; the
  // cube's node starts displaced (*INITIAL_DISPLACEMENT_NODE) and its surface with it.
  const std::string deck = std::string(
                               "*KEYWORD\n*NODE\n1\n2\n*ELEMENT_MASS\n1, 1, 1.0\n2, 2, 1.0\n"
                               "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 1, 1, 1, 1\n2, 0, 1, 1, 0, 1, 1, 1\n") +
                           kMaterials +
                           "*CAVITY_CYLINDER\n1, 1, 2, 0.1, 0.2, 0.3, 1.0, 1.0, 0.5\n0.04, 0.06\n"
                           "*NODE\n11, 0, 0, 0\n12, 0.02, 0, 0\n13, 0.02, 0.02, 0\n14, 0, 0.02, 0\n"
                           "15, 0, 0, 0.02\n16, 0.02, 0, 0.02\n17, 0.02, 0.02, 0.02\n18, 0, 0.02, 0.02\n"
                           "*ELEMENT_SHELL\n1, 3, 11, 14, 13, 12\n2, 3, 15, 16, 17, 18\n3, 3, 11, 12, 16, 15\n"
                           "4, 3, 12, 13, 17, 16\n5, 3, 13, 14, 18, 17\n6, 3, 14, 11, 15, 18\n"
                           "*PART\nshell walls\n3, 0, 2\n*CONSTRAINED_RIGID_SURFACE\n2, 3, 2\n"
                           "*INITIAL_DISPLACEMENT_NODE\n2, 0.0, 0.0, 0.001\n"
                           "*PARTICLE_GENERATE\n1, 1, 5, 0.004, 5, 100\n*PARTICLE_GENERATE\n1, 2, 3, 0.003, 6, 200\n"
                           "*CONTROL_TERMINATION\n1.0\n*END\n";
  DeckRun run(deck);
  TempDir dir;
  auto writer = pdamp::make_vtk_writer(*run.model, dir.path().string());
  writer->write(*run);
  const auto surface = read_vtp(dir.path() / "frames" / "cavity_000000.vtp");
  vtkDataArray* cavity = surface->GetCellData()->GetArray("cavity");
  REQUIRE(cavity);

  const Vec3 c(0.1, 0.2, 0.3), a = Vec3(1.0, 1.0, 0.5).normalized();
  int cylinder_cells = 0, shell_cells = 0;
  for (vtkIdType cell = 0; cell < surface->GetNumberOfCells(); ++cell) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    surface->GetCellPoints(cell, n, ids);
    for (vtkIdType j = 0; j < n; ++j) {
      const Vec3 p = point(surface, ids[j]);
      if (cavity->GetTuple1(cell) == 1.0) {
        const double axial = (p - c).dot(a), radial = ((p - c) - axial * a).norm();
        // On the side (r = 20 mm) or on an end cap (|axial| = 30 mm, r <= 20 mm).
        const bool side = std::abs(radial - 0.02) < 1e-12 && std::abs(axial) <= 0.03 + 1e-12;
        const bool cap = std::abs(std::abs(axial) - 0.03) < 1e-12 && radial <= 0.02 + 1e-12;
        CHECK((side || cap));
      } else {
        // The cube [0, 0.02]^3 lifted by 1 mm: every vertex on a face of the lifted cube.
        CHECK(p.x() >= -1e-15);
        CHECK(p.x() <= 0.02 + 1e-15);
        CHECK(p.z() >= 0.001 - 1e-15);
        CHECK(p.z() <= 0.021 + 1e-15);
      }
    }
    (cavity->GetTuple1(cell) == 1.0 ? cylinder_cells : shell_cells) += 1;
  }
  CHECK(shell_cells == 12);              // six quads split into triangles
  CHECK(cylinder_cells >= 96 + 2 * 96);  // a fine mesh around, and the two end caps
}

TEST_CASE("vtk: pdamp run writes frames.pvd listing every frame with its time", "[vtk][io][app]") {
  TempDir dir;
  const std::string deck =
      dir.write("drop.k",
                "*KEYWORD\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 0.05\n*ELEMENT_SPRING_GROUND\n1, 1, 3, 2.0e4, 1.0\n"
                "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n" +
                    std::string(kMaterials) +
                    "*CAVITY_BOX\n1, 1, 2, 0, 0, 0, 0.01, 0.01, 0.02\n*PARTICLE_GENERATE\n1, 1, 10, 0.001, 7\n"
                    "*CONTACT_PARTICLE\n0.3, 0.3, 1, 0.0, 2, 0.7\n*LOAD_BODY_GRAVITY\n0, 0, -9.81\n"
                    "*CONTROL_TERMINATION\n0.01\n*DATABASE_VTK\n1.0e-3\n*END\n");
  // A frame left by an earlier, longer run into the same folder (marked as pdamp's): gone once
  // this run starts.
  dir.write("drop/pdamp.outputs", "an earlier run's marker");
  dir.write("drop/frames/particles_000099.vtp", "stale");
  const auto r = pdamp::test::run_pdamp("run " + deck, dir.path());
  REQUIRE(r.status == 0);
  const fs::path out = dir.path() / "drop";
  CHECK_FALSE(fs::exists(out / "frames" / "particles_000099.vtp"));
  const std::string pvd = read_file(out / "frames.pvd");
  CHECK(pvd.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\"", 0) == 0);
  CHECK(pvd.find("</Collection>\n</VTKFile>\n") != std::string::npos);

  const std::regex entry(
      "<DataSet timestep=\"([^\"]+)\" group=\"\" part=\"([01])\" name=\"(particles|cavity)\" "
      "file=\"(frames/[a-z]+_[0-9]{6}\\.vtp)\"/>");
  std::vector<double> times;
  int index = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it, ++index) {
    const std::smatch& m = *it;
    const double t = std::stod(m[1].str());
    const bool particles = m[3] == "particles";
    char expected[64];
    std::snprintf(expected, sizeof expected, "frames/%s_%06d.vtp", particles ? "particles" : "cavity", index / 2);
    CHECK(m[4].str() == expected);
    CHECK(m[2].str() == (particles ? "0" : "1"));
    CHECK(particles == (index % 2 == 0));
    const auto frame = read_vtp(out / m[4].str());
    CHECK(time_value(frame) == t);  // the index and the file agree to the last bit
    if (particles) {
      CHECK(frame->GetNumberOfPoints() == 10);
      times.push_back(t);
    } else {
      CHECK(frame->GetNumberOfCells() == 6);
    }
  }
  // t = 0, every 1 ms to the end (the last at t_end): 11 frames, or 12 if the final state follows
  // a frame that came half a step early.
  REQUIRE(times.size() >= 11);
  REQUIRE(times.size() <= 12);
  for (size_t k = 0; k < 11; ++k) CHECK(times[k] == Approx(1.0e-3 * static_cast<double>(k)).margin(1e-5));
  CHECK(times.back() == Approx(0.01).margin(1e-5));
  // Every file whole: nothing left under a temporary name.
  for (const auto& e : fs::recursive_directory_iterator(out)) CHECK(e.path().extension() != ".tmp");
  size_t vtp = 0;
  for (const auto& e : fs::directory_iterator(out / "frames")) vtp += e.path().extension() == ".vtp";
  CHECK(vtp == 2 * times.size());
}
