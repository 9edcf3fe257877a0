// *DATABASE_HDF5: results.h5 (deck.md section 4, docs/outputs.md section 4), read back with the HDF5
// C API: /history and /energy hold exactly the numbers of history.csv and energy.csv, the frames the
// solver's particles in node order, the root the deck's text; h5dump reads the file.
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "io/hdf5_writer.h"
#include "support/csv_file.h"
#include "support/run_binary.h"
#include "support/run_deck.h"
#include "support/temp_deck.h"

namespace fs = std::filesystem;
using pdamp::test::CsvNumbers;
using pdamp::test::read_csv_numbers;
using pdamp::test::read_file;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;

namespace {

// Ten spheres dropped into a box on a spring; every output at the same interval, so that the
// rows of results.h5 and of the CSV files are the same outputs.
std::string drop_deck(const std::string& timestep = "0.0", const std::string& gravity = "-9.81") {
  return "*KEYWORD\n*TITLE\nh5 drop\n*UNITS\nm, kg, s\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 0.05\n"
         "*ELEMENT_SPRING_GROUND\n1, 1, 3, 2.0e4, 1.0\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n"
         "*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n"
         "*PART\nwalls\n2, 0, 2\n*CAVITY_BOX\n1, 1, 2, 0, 0, 0, 0.01, 0.01, 0.02\n*PARTICLE_GENERATE\n1, 1, 10, 0.001, "
         "7\n"
         "*CONTACT_PARTICLE\n0.3, 0.3, 1, 0.0, 2, 0.7\n*LOAD_BODY_GRAVITY\n0, 0, " +
         gravity +
         "\n"
         "*CONTROL_TERMINATION\n0.01\n*CONTROL_TIMESTEP\n" +
         timestep +
         "\n*DATABASE_HISTORY_NODE\n1, 2\n"
         "*DATABASE_NODOUT\n5.0e-4\n*DATABASE_GLSTAT\n5.0e-4\n*DATABASE_HDF5\n5.0e-4\n*END\n";
}

/// Owns an HDF5 id for the test's reads.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
};

bool exists(hid_t loc, const std::string& path) { return H5Lexists(loc, path.c_str(), H5P_DEFAULT) > 0; }

/// A dataset's values (doubles, or ints converted) and its dimensions.
template <typename T>
std::vector<T> read_dataset(hid_t file, const std::string& path, std::vector<hsize_t>* dims_out = nullptr) {
  INFO(path);
  REQUIRE(exists(file, path));
  Id d{H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose};
  REQUIRE(d.id >= 0);
  Id space{H5Dget_space(d.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> dims(static_cast<size_t>(rank)), maxdims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.id, dims.data(), maxdims.data());
  CHECK(maxdims[0] == H5S_UNLIMITED);  // extendable
  Id dcpl{H5Dget_create_plist(d.id), H5Pclose};
  CHECK(H5Pget_layout(dcpl.id) == H5D_CHUNKED);
  bool gzip = false;
  for (int k = 0; k < H5Pget_nfilters(dcpl.id); ++k) {
    unsigned flags = 0;
    size_t nelmts = 0;
    gzip = gzip || H5Pget_filter2(dcpl.id, static_cast<unsigned>(k), &flags, &nelmts, nullptr, 0, nullptr, nullptr) ==
                       H5Z_FILTER_DEFLATE;
  }
  CHECK(gzip);
  hsize_t n = 1;
  for (hsize_t v : dims) n *= v;
  std::vector<T> values(n);
  const hid_t mem = std::is_same<T, int>::value ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
  if (n > 0) REQUIRE(H5Dread(d.id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
  if (dims_out) *dims_out = dims;
  return values;
}

std::string string_attribute(hid_t loc, const std::string& object, const char* name) {
  INFO(object << " @" << name);
  REQUIRE(H5Aexists_by_name(loc, object.c_str(), name, H5P_DEFAULT) > 0);
  Id a{H5Aopen_by_name(loc, object.c_str(), name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  Id type{H5Aget_type(a.id), H5Tclose};
  REQUIRE(H5Tis_variable_str(type.id) > 0);
  Id mem{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(mem.id, H5T_VARIABLE);
  H5Tset_cset(mem.id, H5T_CSET_UTF8);
  char* text = nullptr;
  REQUIRE(H5Aread(a.id, mem.id, &text) >= 0);
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

double double_attribute(hid_t loc, const std::string& object, const char* name) {
  Id a{H5Aopen_by_name(loc, object.c_str(), name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  REQUIRE(a.id >= 0);
  double v = 0.0;
  REQUIRE(H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) >= 0);
  return v;
}

/// /GROUP holds one dataset per CSV column, named as in the CSV header, with the CSV's values exactly.
void check_table(hid_t file, const std::string& group, const CsvNumbers& csv) {
  REQUIRE(!csv.rows.empty());
  for (size_t c = 0; c < csv.columns.size(); ++c) {
    const std::string path = "/" + group + "/" + csv.columns[c];
    INFO(path);
    const std::vector<double> values = read_dataset<double>(file, path);
    REQUIRE(values.size() == csv.rows.size());
    for (size_t r = 0; r < csv.rows.size(); ++r) CHECK(values[r] == csv.rows[r][c]);
    CHECK(!string_attribute(file, path, "units").empty());
  }
  H5G_info_t info;
  REQUIRE(H5Gget_info_by_name(file, ("/" + group).c_str(), &info, H5P_DEFAULT) >= 0);
  CHECK(info.nlinks == csv.columns.size());
}

/// Number of /frames/NNNNNN groups.
hsize_t frame_count(hid_t file) {
  H5G_info_t info;
  REQUIRE(H5Gget_info_by_name(file, "/frames", &info, H5P_DEFAULT) >= 0);
  return info.nlinks - 1;  // less the dataset /frames/time
}

std::string frame(long long k) {
  char name[32];
  std::snprintf(name, sizeof name, "/frames/%06lld", k);
  return name;
}

}  // namespace

TEST_CASE("hdf5: results.h5 holds the CSV histories and energies, the frames and the deck", "[hdf5][io]") {
  TempDir dir;
  const std::string deck_text = drop_deck();
  const std::string deck = dir.write("drop.k", deck_text);
  const auto r = run_pdamp("run " + deck, dir.path());
  REQUIRE(r.status == 0);
  const fs::path out = dir.path() / "drop", h5 = out / "results.h5";
  REQUIRE(fs::exists(h5));

  Id file{H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(file.id >= 0);
  CHECK(string_attribute(file.id, "/", "deck") == deck_text);
  CHECK(string_attribute(file.id, "/", "title") == "h5 drop");
  CHECK(string_attribute(file.id, "/", "units") == "length m, mass kg, time s");
  CHECK(string_attribute(file.id, "/", "units_length") == "m");
  CHECK(!string_attribute(file.id, "/", "pdamp_version").empty());
  CHECK(string_attribute(file.id, "/history/1.vz", "units") == "m/s");
  CHECK(string_attribute(file.id, "/history/1.rz", "units") == "kg*m/s^2");
  CHECK(string_attribute(file.id, "/energy/e_balance", "units") == "kg*m^2/s^2");

  const CsvNumbers history = read_csv_numbers(out / "history.csv"), energy = read_csv_numbers(out / "energy.csv");
  CHECK(history.rows.size() == 21);  // t = 0, 20 outputs
  check_table(file.id, "history", history);
  check_table(file.id, "energy", energy);

  // One frame per output, at the outputs' times; the same particles, in ascending id, in each.
  const hsize_t frames = frame_count(file.id);
  CHECK(frames == energy.rows.size());
  const std::vector<double> times = read_dataset<double>(file.id, "/frames/time");
  REQUIRE(times.size() == frames);
  const std::vector<int> ids0 = read_dataset<int>(file.id, frame(0) + "/id");
  const std::vector<double> radius0 = read_dataset<double>(file.id, frame(0) + "/radius");
  REQUIRE(ids0.size() == 10);
  CHECK(std::is_sorted(ids0.begin(), ids0.end()));
  for (double rad : radius0) CHECK(rad == 0.001);
  for (hsize_t k = 0; k < frames; ++k) {
    const std::string g = frame(static_cast<long long>(k));
    INFO(g);
    CHECK(double_attribute(file.id, g, "time") == energy.rows[k][0]);
    CHECK(times[k] == energy.rows[k][0]);
    CHECK(read_dataset<int>(file.id, g + "/id") == ids0);
    CHECK(read_dataset<double>(file.id, g + "/radius") == radius0);
    for (const char* v : {"position", "velocity", "angular_velocity", "force"}) {
      std::vector<hsize_t> dims;
      read_dataset<double>(file.id, g + "/" + v, &dims);
      CHECK(dims == std::vector<hsize_t>{10, 3});
    }
  }
  CHECK(string_attribute(file.id, frame(0) + "/position", "units") == "m");
  CHECK(string_attribute(file.id, frame(0) + "/angular_velocity", "units") == "rad/s");

  const std::string dump = "h5dump -H '" + h5.string() + "' > '" + (dir.path() / "dump.txt").string() + "' 2>&1";
  CHECK(std::system(dump.c_str()) == 0);
  CHECK_THAT(read_file(dir.path() / "dump.txt"), Catch::Contains("GROUP \"000000\""));
}

TEST_CASE("hdf5: a frame holds the solver's particles in node order", "[hdf5][io]") {
  pdamp::test::DeckRun run(drop_deck());
  TempDir dir;
  {
    auto writer = pdamp::make_hdf5_writer(*run.model, dir.path().string(), "test");
    writer->write(*run);
    for (int k = 0; k < 50; ++k) run->step();
    writer->write(*run);
  }  // the writer closes the file when it goes
  Id file{H5Fopen((dir.path() / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(file.id >= 0);
  CHECK(frame_count(file.id) == 2);
  CHECK(string_attribute(file.id, "/", "pdamp_version") == "test");
  const std::string g = frame(1);
  CHECK(double_attribute(file.id, g, "time") == run->time());
  const std::vector<int> ids = read_dataset<int>(file.id, g + "/id");
  const std::vector<double> radius = read_dataset<double>(file.id, g + "/radius"),
                            x = read_dataset<double>(file.id, g + "/position"),
                            v = read_dataset<double>(file.id, g + "/velocity"),
                            w = read_dataset<double>(file.id, g + "/angular_velocity"),
                            f = read_dataset<double>(file.id, g + "/force");
  REQUIRE(ids.size() == run->particles().size());
  for (size_t k = 0; k < ids.size(); ++k) {
    const size_t i = static_cast<size_t>(run->particle_index(ids[k]));
    CHECK(radius[k] == run->particles().radius[i]);
    for (int d = 0; d < 3; ++d) {
      const size_t at = 3 * k + static_cast<size_t>(d);
      CHECK(x[at] == run.x(ids[k])[d]);
      CHECK(v[at] == run.v(ids[k])[d]);
      CHECK(w[at] == run.omega(ids[k])[d]);
      CHECK(f[at] == run.force(ids[k])[d]);
    }
  }
}

TEST_CASE("hdf5: a failing run leaves a whole, readable results.h5", "[hdf5][io]") {
  TempDir dir;
  // A step hundreds of times too large at 1000 g: the overlap check stops the run.
  const std::string deck = dir.write("drop.k", drop_deck("3.0e-4", "-9810.0"));
  REQUIRE(run_pdamp("run " + deck, dir.path()).status == 1);
  const fs::path h5 = dir.path() / "drop" / "results.h5";
  const std::string dump = "h5dump -H '" + h5.string() + "' > /dev/null 2>&1";
  CHECK(std::system(dump.c_str()) == 0);
  Id file{H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(file.id >= 0);
  const hsize_t frames = frame_count(file.id);
  CHECK(frames >= 1);
  CHECK(read_dataset<double>(file.id, "/energy/t").size() == frames);
  CHECK(read_dataset<double>(file.id, "/history/t").size() ==
        read_csv_numbers(dir.path() / "drop" / "history.csv").rows.size());
}
