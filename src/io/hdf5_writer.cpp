#include "io/hdf5_writer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <optional>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "io/hdf5_handle.h"
#include "io/output_rows.h"
#include "model/model.h"
#include "solver/explicit_solver.h"

namespace pdamp {
namespace {

constexpr unsigned kGzipLevel = 4;
constexpr hsize_t kSeriesChunk = 512;     // rows per chunk of a /history or /energy column
constexpr hsize_t kFrameChunk = 16384;    // particles per chunk of a frame dataset
constexpr std::chrono::milliseconds kFlushEvery{1000};  // wall time between flushes, at most (one per output)

/// The unit labels of the deck (`*UNITS`), or the words length, mass, time when it has none.
struct UnitLabels {
  std::string length, mass, time;
  explicit UnitLabels(const Units& u)
      : length(u.given ? u.length : "length"), mass(u.given ? u.mass : "mass"), time(u.given ? u.time : "time") {}
  std::string of(Quantity q) const {
    switch (q) {
      case Quantity::Time: return time;
      case Quantity::Length: return length;
      case Quantity::Velocity: return length + "/" + time;
      case Quantity::Acceleration: return length + "/" + time + "^2";
      case Quantity::Force: return mass + "*" + length + "/" + time + "^2";
      case Quantity::Energy: return mass + "*" + length + "^2/" + time + "^2";
    }
    return "";
  }
};

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw RunError("results.h5: " + what + " failed (disk full?)");
  return id;
}

void checked(herr_t status, const char* what, const std::string& name) {
  if (status < 0) throw RunError("results.h5: " + std::string(what) + " " + name + " failed (disk full?)");
}

/// A variable-length UTF-8 string attribute (no 64 KiB object-header limit: the deck fits whatever its size).
void string_attribute(hid_t loc, const char* name, const std::string& value) {
  h5::Handle type = h5::datatype(checked(H5Tcopy(H5T_C_S1), "string type"));
  checked(H5Tset_size(type.get(), H5T_VARIABLE), "set size of", name);
  checked(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set cset of", name);
  h5::Handle space = h5::dataspace(checked(H5Screate(H5S_SCALAR), "scalar space"));
  h5::Handle attr =
      h5::attribute(checked(H5Acreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), name));
  const char* text = value.c_str();
  checked(H5Awrite(attr.get(), type.get(), &text), "write attribute", name);
}

/// Sets a string attribute, replacing any earlier value.
void set_string_attribute(hid_t loc, const char* name, const std::string& value) {
  if (H5Aexists(loc, name) > 0) checked(H5Adelete(loc, name), "replace attribute", name);
  string_attribute(loc, name, value);
}

void double_attribute(hid_t loc, const char* name, double value) {
  h5::Handle space = h5::dataspace(checked(H5Screate(H5S_SCALAR), "scalar space"));
  h5::Handle attr = h5::attribute(
      checked(H5Acreate2(loc, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), name));
  checked(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), "write attribute", name);
}

/// A chunked, shuffled and gzip-compressed dataset of `rank` (1 or 2) with an unlimited first dimension.
h5::Handle extendable(hid_t loc, const std::string& name, hid_t file_type, int rank, const hsize_t* dims,
                      const hsize_t* chunk) {
  const hsize_t maxdims[2] = {H5S_UNLIMITED, rank > 1 ? dims[1] : 0};
  h5::Handle space = h5::dataspace(checked(H5Screate_simple(rank, dims, maxdims), "dataspace of " + name));
  h5::Handle dcpl = h5::plist(checked(H5Pcreate(H5P_DATASET_CREATE), "properties of " + name));
  checked(H5Pset_chunk(dcpl.get(), rank, chunk), "chunk", name);
  checked(H5Pset_shuffle(dcpl.get()), "shuffle", name);
  checked(H5Pset_deflate(dcpl.get(), kGzipLevel), "deflate", name);
  return h5::dataset(checked(
      H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), "create " + name));
}

/// A growing 1-D Float64 dataset: one value appended per output.
class Series {
 public:
  Series(hid_t loc, const std::string& name, const std::string& units) : name_(name) {
    const hsize_t dims[1] = {0}, chunk[1] = {kSeriesChunk};
    dataset_ = extendable(loc, name, H5T_IEEE_F64LE, 1, dims, chunk);
    string_attribute(dataset_.get(), "units", units);
  }
  /// An existing series of a stopped run, cut back to its first `keep_rows` values (a restart).
  Series(hid_t loc, const std::string& name, hsize_t keep_rows) : name_(name), rows_(keep_rows) {
    const hid_t id = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
    if (id < 0) throw RunError("restart: results.h5 has no dataset " + name);
    dataset_ = h5::dataset(id);
    h5::Handle space = h5::dataspace(checked(H5Dget_space(id), "space of " + name));
    hsize_t dims[1] = {0};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    if (dims[0] < keep_rows)
      throw RunError("restart: results.h5 " + name + " has " + std::to_string(dims[0]) +
                     " rows, the restart file expects " + std::to_string(keep_rows));
    const hsize_t size[1] = {keep_rows};
    checked(H5Dset_extent(id, size), "cut back", name);
  }
  void append(double value) {
    const hsize_t size[1] = {rows_ + 1}, start[1] = {rows_}, count[1] = {1};
    checked(H5Dset_extent(dataset_.get(), size), "extend", name_);
    h5::Handle file_space = h5::dataspace(checked(H5Dget_space(dataset_.get()), "space of " + name_));
    checked(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "select in", name_);
    h5::Handle mem_space = h5::dataspace(checked(H5Screate_simple(1, count, nullptr), "memory space"));
    checked(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, &value),
            "write", name_);
    ++rows_;
  }

 private:
  std::string name_;
  h5::Handle dataset_;
  hsize_t rows_ = 0;
};

/// A group of Series, one per column, appended row by row.
class Table {
 public:
  Table(hid_t file, const char* name, const std::vector<ColumnName>& columns, const UnitLabels& units) {
    group_ = h5::group(checked(H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name));
    series_.reserve(columns.size());
    for (const ColumnName& c : columns) series_.emplace_back(group_.get(), c.name, units.of(c.quantity));
  }
  /// The table of a stopped run, cut back to `keep_rows` rows (a restart).
  Table(hid_t file, const char* name, const std::vector<ColumnName>& columns, hsize_t keep_rows) {
    const hid_t id = H5Gopen2(file, name, H5P_DEFAULT);
    if (id < 0) throw RunError(std::string("restart: results.h5 has no group ") + name);
    group_ = h5::group(id);
    series_.reserve(columns.size());
    for (const ColumnName& c : columns) series_.emplace_back(group_.get(), c.name, keep_rows);
  }
  void append(const std::vector<double>& row) {
    for (size_t k = 0; k < series_.size(); ++k) series_[k].append(row[k]);
  }

 private:
  h5::Handle group_;  // closed after the datasets (members go in reverse order)
  std::vector<Series> series_;
};

/// `/frames/NNNNNN`'s name for frame k.
std::string frame_name(long long k) {
  char name[32];
  std::snprintf(name, sizeof name, "%06lld", k);
  return name;
}

/// The main deck file's text as read now (an *INCLUDEd file is not expanded).
std::string deck_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Hdf5Writer : public OutputWriter {
 public:
  /// `resume_count` >= 0: a restart; the stopped run's file is reopened and cut back to that
  /// many outputs.
  Hdf5Writer(const Model& model, const std::string& out_dir, const std::string& version, long long resume_count)
      : model_(model), path_(out_dir + "/results.h5"), units_(model.units), columns_(history_columns(model)) {
    h5::Handle fapl = h5::plist(checked(H5Pcreate(H5P_FILE_ACCESS), "file access properties"));
#if H5_VERSION_GE(1, 10, 7)
    // No lock held while the run writes: h5dump and h5py may open the file between outputs.
    checked(H5Pset_file_locking(fapl.get(), false, true), "disable file locking of", path_);
#endif
    if (resume_count >= 0)
      reopen(fapl.get(), static_cast<hsize_t>(resume_count));
    else
      create(fapl.get(), version);
    set_string_attribute(file_.get(), "run_status", "running");
    flush();
  }

  void create(hid_t fapl, const std::string& version) {
    const hid_t id = H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    if (id < 0) throw RunError("cannot create " + path_);
    file_ = h5::file(id);
    const hid_t root = file_.get();
    string_attribute(root, "title", model_.title);
    string_attribute(root, "units", "length " + units_.length + ", mass " + units_.mass + ", time " + units_.time);
    string_attribute(root, "units_length", units_.length);
    string_attribute(root, "units_mass", units_.mass);
    string_attribute(root, "units_time", units_.time);
    string_attribute(root, "pdamp_version", version);
    string_attribute(root, "deck_path", model_.deck_path);
    string_attribute(root, "deck", deck_text(model_.deck_path));
    history_.emplace(root, "/history", history_column_names(columns_), units_);
    energy_.emplace(root, "/energy", energy_column_names(), units_);
    frames_ = h5::group(checked(H5Gcreate2(root, "/frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "/frames"));
    frame_times_.emplace(frames_.get(), "time", units_.time);
  }

  void reopen(hid_t fapl, hsize_t keep) {
    const hid_t id = H5Fopen(path_.c_str(), H5F_ACC_RDWR, fapl);
    if (id < 0) throw RunError("restart: cannot open " + path_ + " (the stopped run's results.h5) for writing");
    file_ = h5::file(id);
    const hid_t root = file_.get();
    history_.emplace(root, "/history", history_column_names(columns_), keep);
    energy_.emplace(root, "/energy", energy_column_names(), keep);
    const hid_t frames = H5Gopen2(root, "/frames", H5P_DEFAULT);
    if (frames < 0) throw RunError("restart: results.h5 has no group /frames");
    frames_ = h5::group(frames);
    frame_times_.emplace(frames_.get(), "time", keep);
    // Frames written after the restart point go; the continued run writes them again.
    for (hsize_t k = keep;; ++k) {
      const std::string name = frame_name(static_cast<long long>(k));
      if (H5Lexists(frames_.get(), name.c_str(), H5P_DEFAULT) <= 0) break;
      checked(H5Ldelete(frames_.get(), name.c_str(), H5P_DEFAULT), "delete frame", name);
    }
    frame_count_ = static_cast<long long>(keep);
  }

  ~Hdf5Writer() override {
    // Datasets and groups first, then the file (the optional members reset explicitly, the file last).
    frame_times_.reset();
    frames_.reset();
    energy_.reset();
    history_.reset();
    if (file_.valid()) H5Fflush(file_.get(), H5F_SCOPE_GLOBAL);
    file_.reset();
  }

  double interval() const override { return model_.outputs.hdf5_interval; }

  void write(const ExplicitSolver& run) override {
    history_row(run, columns_, row_);
    history_->append(row_);
    energy_row(run, row_);
    energy_->append(row_);
    write_frame(run);
    // Flushed now unless the last flush is under a second old: a file rewritten every few
    // milliseconds is almost never whole when a reader opens it. flush() (the end of the run, a
    // failure) always flushes.
    if (std::chrono::steady_clock::now() - last_flush_ >= kFlushEvery) flush();
  }

  void flush() override {
    checked(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flush", path_);
    last_flush_ = std::chrono::steady_clock::now();
  }

  void close(RunEnd end) override {
    set_string_attribute(file_.get(), "run_status",
                         end == RunEnd::Finished ? "finished" : end == RunEnd::Failed ? "failed" : "interrupted");
    flush();
  }

 private:
  void write_frame(const ExplicitSolver& run) {
    const std::string name = frame_name(frame_count_);
    h5::Handle g = h5::group(checked(H5Gcreate2(frames_.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                     "/frames/" + name));
    double_attribute(g.get(), "time", run.time());

    const ParticleState& p = run.particles();
    const size_t n = p.size();
    frame_order(p, order_);

    std::vector<int> ids(n);
    std::vector<double> radius(n);
    for (size_t k = 0; k < n; ++k) {
      ids[k] = p.node_id[order_[k]];
      radius[k] = p.radius[order_[k]];
    }
    write_array(g.get(), "id", H5T_STD_I32LE, H5T_NATIVE_INT, 1, ids.data(), n, "");
    write_array(g.get(), "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, radius.data(), n, units_.of(Quantity::Length));
    write_vectors(g.get(), "position", p.x, n, units_.of(Quantity::Length));
    write_vectors(g.get(), "velocity", p.v, n, units_.of(Quantity::Velocity));
    write_vectors(g.get(), "angular_velocity", p.omega, n, "rad/" + units_.time);
    write_vectors(g.get(), "force", p.force, n, units_.of(Quantity::Force));
    frame_times_->append(run.time());
    ++frame_count_;
  }

  void write_vectors(hid_t loc, const char* name, const std::vector<Vec3>& values, size_t n, const std::string& units) {
    buffer_.resize(3 * n);
    for (size_t k = 0; k < n; ++k)
      for (int d = 0; d < 3; ++d) buffer_[3 * k + static_cast<size_t>(d)] = values[order_[k]][d];
    write_array(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, buffer_.data(), n, units);
  }

  /// An n (x components) dataset, written whole; `units` empty: no attribute.
  static void write_array(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, hsize_t components,
                          const void* data, size_t n, const std::string& units) {
    const int rank = components > 1 ? 2 : 1;
    const hsize_t dims[2] = {n, components};
    const hsize_t chunk[2] = {std::clamp<hsize_t>(n, 1, kFrameChunk), components};
    h5::Handle d = extendable(loc, name, file_type, rank, dims, chunk);
    if (n > 0) checked(H5Dwrite(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write", name);
    if (!units.empty()) string_attribute(d.get(), "units", units);
  }

  const Model& model_;
  std::string path_;
  UnitLabels units_;
  std::vector<HistoryColumn> columns_;
  h5::Handle file_;
  std::optional<Table> history_, energy_;
  h5::Handle frames_;
  std::optional<Series> frame_times_;
  long long frame_count_ = 0;
  std::chrono::steady_clock::time_point last_flush_;
  std::vector<double> row_, buffer_;
  std::vector<size_t> order_;
};

}  // namespace

std::unique_ptr<OutputWriter> make_hdf5_writer(const Model& model, const std::string& out_dir,
                                               const std::string& pdamp_version, long long resume_count) {
  return std::make_unique<Hdf5Writer>(model, out_dir, pdamp_version, resume_count);
}

}  // namespace pdamp
