#include "io/hdf5_writer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "io/hdf5_handle.h"
#include "io/output_rows.h"
#include "io/whole_file.h"
#include "model/model.h"
#include "solver/run_view.h"

namespace pdamp {
namespace {

constexpr unsigned kGzipLevel = 4;
constexpr hsize_t kSeriesChunk = 512;                   // rows per chunk of a /history or /energy column
constexpr hsize_t kFrameChunk = 16384;                  // particles per chunk of a frame dataset
constexpr std::chrono::milliseconds kFlushEvery{1000};  // wall time between updates of results.h5, at least

/// The unit labels of the deck (`*UNITS`), or the words length, mass, time when it has none.
struct UnitLabels {
  std::string length, mass, time;
  explicit UnitLabels(const Units& u)
      : length(u.given ? u.length : "length"), mass(u.given ? u.mass : "mass"), time(u.given ? u.time : "time") {}
  std::string of(Quantity q) const {
    switch (q) {
      case Quantity::Time:
        return time;
      case Quantity::Length:
        return length;
      case Quantity::Velocity:
        return length + "/" + time;
      case Quantity::Acceleration:
        return length + "/" + time + "^2";
      case Quantity::Force:
        return mass + "*" + length + "/" + time + "^2";
      case Quantity::Energy:
        return mass + "*" + length + "^2/" + time + "^2";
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
  h5::Handle attr =
      h5::attribute(checked(H5Acreate2(loc, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), name));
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

/// A growing 1-D Float64 dataset, appended to a block of values at a time.
class Series {
 public:
  Series(hid_t loc, const std::string& name, const std::string& units) : name_(name) {
    const hsize_t dims[1] = {0}, chunk[1] = {kSeriesChunk};
    dataset_ = extendable(loc, name, H5T_IEEE_F64LE, 1, dims, chunk);
    string_attribute(dataset_.get(), "units", units);
  }
  /// An existing series; `keep_rows` >= 0 cuts it back to its first keep_rows values (a restart).
  Series(hid_t loc, const std::string& name, long long keep_rows) : name_(name) {
    const hid_t id = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
    if (id < 0) throw RunError("results.h5 has no dataset " + name);
    dataset_ = h5::dataset(id);
    h5::Handle space = h5::dataspace(checked(H5Dget_space(id), "space of " + name));
    hsize_t dims[1] = {0};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    rows_ = dims[0];
    if (keep_rows < 0) return;
    if (rows_ < static_cast<hsize_t>(keep_rows))
      throw RunError("restart: results.h5 " + name + " has " + std::to_string(rows_) +
                     " rows, the restart file expects " + std::to_string(keep_rows));
    rows_ = static_cast<hsize_t>(keep_rows);
    const hsize_t size[1] = {rows_};
    checked(H5Dset_extent(id, size), "cut back", name);
  }
  void append(const std::vector<double>& values) {
    if (values.empty()) return;
    const hsize_t size[1] = {rows_ + values.size()}, start[1] = {rows_}, count[1] = {values.size()};
    checked(H5Dset_extent(dataset_.get(), size), "extend", name_);
    h5::Handle file_space = h5::dataspace(checked(H5Dget_space(dataset_.get()), "space of " + name_));
    checked(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "select in", name_);
    h5::Handle mem_space = h5::dataspace(checked(H5Screate_simple(1, count, nullptr), "memory space"));
    checked(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, values.data()),
            "write", name_);
    rows_ += values.size();
  }

 private:
  std::string name_;
  h5::Handle dataset_;
  hsize_t rows_ = 0;
};

/// A group of Series, one per column.
class Table {
 public:
  Table(hid_t file, const char* name, const std::vector<ColumnName>& columns, const UnitLabels& units) {
    group_ = h5::group(checked(H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name));
    series_.reserve(columns.size());
    for (const ColumnName& c : columns) series_.emplace_back(group_.get(), c.name, units.of(c.quantity));
  }
  /// An existing table; `keep_rows` >= 0 cuts it back to keep_rows rows (a restart).
  Table(hid_t file, const char* name, const std::vector<ColumnName>& columns, long long keep_rows) {
    const hid_t id = H5Gopen2(file, name, H5P_DEFAULT);
    if (id < 0) throw RunError(std::string("results.h5 has no group ") + name);
    group_ = h5::group(id);
    series_.reserve(columns.size());
    for (const ColumnName& c : columns) series_.emplace_back(group_.get(), c.name, keep_rows);
  }
  /// Appends `rows` (each one value per column).
  void append(const std::vector<std::vector<double>>& rows) {
    std::vector<double> column(rows.size());
    for (size_t k = 0; k < series_.size(); ++k) {
      for (size_t r = 0; r < rows.size(); ++r) column[r] = rows[r][k];
      series_[k].append(column);
    }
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

/// One frame as it goes into /frames/NNNNNN: the particles in node order.
struct FrameData {
  double time = 0.0;
  std::vector<int> ids;
  std::vector<double> radius, position, velocity, angular_velocity, force;  // 3 per particle for vectors
};

/// results.h5 is never written in place. Each update (the start, every flush, the end) copies it to
/// results.h5.tmp, opens the copy, appends, closes it and renames it over results.h5. A reader that
/// opens results.h5 gets a closed, whole file (the one before or the one after an update, never one
/// half-written), and keeps reading it undisturbed; a run killed at any moment leaves a whole
/// results.h5 (and maybe a stale .tmp). The copy costs time in proportion to the file: updates come
/// at most once a second, and at most once per 20 times the last update's duration (5 % of the run).
class Hdf5Writer : public OutputWriter {
 public:
  /// `resume_count` >= 0: a restart; the stopped run's file is cut back to that many outputs.
  Hdf5Writer(const Model& model, const std::string& out_dir, const std::string& version, long long resume_count)
      : model_(model),
        path_(out_dir + "/results.h5"),
        temporary_(path_ + ".tmp"),
        units_(model.units),
        columns_(history_columns(model)) {
    if (resume_count >= 0) {
      update([&](hid_t file) {
        cut_back(file, resume_count);
        set_string_attribute(file, "run_status", "running");
      });
    } else {
      h5::Handle file = create(version);
      set_string_attribute(file.get(), "run_status", "running");
      commit(file);
    }
  }

  /// Writes what it still holds; close() is where errors are reported, a destructor cannot.
  ~Hdf5Writer() override {
    try {
      flush();
    } catch (const std::exception&) {
    }
  }

  double interval() const override { return model_.outputs.hdf5_interval; }

  void write(const RunView& run) override {
    history_row(run, columns_, row_);
    pending_history_.push_back(row_);
    energy_row(run, row_);
    pending_energy_.push_back(row_);
    pending_frames_.push_back(frame(run));
    // Written now unless the last update is recent (see the class comment); flush() (the end of the
    // run, a failure, a restart file) always writes.
    if (std::chrono::steady_clock::now() - last_update_ >= next_gap_) flush();
  }

  void flush() override {
    if (pending_frames_.empty()) return;
    update([&](hid_t file) { append_pending(file); });
  }

  void close(RunEnd end) override {
    update([&](hid_t file) {
      append_pending(file);
      set_string_attribute(file, "run_status",
                           end == RunEnd::Finished ? "finished"
                           : end == RunEnd::Failed ? "failed"
                                                   : "interrupted");
    });
  }

 private:
  /// Writers take no HDF5 file lock: a reader holding the file open must never make the run fail.
  h5::Handle access_properties() const {
    h5::Handle fapl = h5::plist(checked(H5Pcreate(H5P_FILE_ACCESS), "file access properties"));
#if H5_VERSION_GE(1, 10, 7)
    checked(H5Pset_file_locking(fapl.get(), false, true), "disable file locking of", path_);
#endif
    return fapl;
  }

  /// Copy, edit the copy, rename it over results.h5 (the class comment says why).
  template <typename Edit>
  void update(Edit&& edit) {
    const auto start = std::chrono::steady_clock::now();
    std::error_code ec;
    try {
      std::filesystem::copy_file(path_, temporary_, std::filesystem::copy_options::overwrite_existing, ec);
      if (ec) throw RunError("cannot copy " + path_ + " to " + temporary_ + ": " + ec.message() + " (disk full?)");
      h5::Handle fapl = access_properties();
      const hid_t id = H5Fopen(temporary_.c_str(), H5F_ACC_RDWR, fapl.get());
      if (id < 0) throw RunError("cannot open " + temporary_ + " to append to it");
      h5::Handle file = h5::file(id);
      edit(file.get());
      commit(file);
    } catch (const RunError&) {  // a full disk: the copy cut short goes, results.h5 stays as it was
      std::filesystem::remove(temporary_, ec);
      throw;
    }
    last_update_ = std::chrono::steady_clock::now();
    next_gap_ = std::max<std::chrono::steady_clock::duration>(kFlushEvery, 20 * (last_update_ - start));
  }

  /// Flushes (where a full disk shows), closes and renames the temporary file to results.h5.
  void commit(h5::Handle& file) {
    checked(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "flush", temporary_);
    file.reset();
    rename_into_place(temporary_, path_);
  }

  /// results.h5.tmp made afresh with its layout and root attributes.
  h5::Handle create(const std::string& version) const {
    h5::Handle fapl = access_properties();
    const hid_t id = H5Fcreate(temporary_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
    if (id < 0) throw RunError("cannot create " + temporary_);
    h5::Handle file = h5::file(id);
    const hid_t root = file.get();
    string_attribute(root, "title", model_.title);
    string_attribute(root, "units", "length " + units_.length + ", mass " + units_.mass + ", time " + units_.time);
    string_attribute(root, "units_length", units_.length);
    string_attribute(root, "units_mass", units_.mass);
    string_attribute(root, "units_time", units_.time);
    string_attribute(root, "pdamp_version", version);
    string_attribute(root, "deck_path", model_.deck_path);
    string_attribute(root, "deck", deck_text(model_.deck_path));
    { Table history(root, "/history", history_column_names(columns_), units_); }
    { Table energy(root, "/energy", energy_column_names(), units_); }
    h5::Handle frames =
        h5::group(checked(H5Gcreate2(root, "/frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "/frames"));
    { Series times(frames.get(), "time", units_.time); }
    return file;
  }

  /// The stopped run's file cut back to its first `keep` outputs (a restart).
  void cut_back(hid_t root, long long keep) {
    { Table history(root, "/history", history_column_names(columns_), keep); }
    { Table energy(root, "/energy", energy_column_names(), keep); }
    const hid_t frames_id = H5Gopen2(root, "/frames", H5P_DEFAULT);
    if (frames_id < 0) throw RunError("restart: results.h5 has no group /frames");
    h5::Handle frames = h5::group(frames_id);
    { Series times(frames.get(), "time", keep); }
    // Frames written after the restart point go; the continued run writes them again.
    for (long long k = keep;; ++k) {
      const std::string name = frame_name(k);
      if (H5Lexists(frames.get(), name.c_str(), H5P_DEFAULT) <= 0) break;
      checked(H5Ldelete(frames.get(), name.c_str(), H5P_DEFAULT), "delete frame", name);
    }
    frame_count_ = keep;
  }

  /// The outputs since the last update.
  void append_pending(hid_t file) {
    if (pending_frames_.empty()) return;
    Table(file, "/history", history_column_names(columns_), -1).append(pending_history_);
    Table(file, "/energy", energy_column_names(), -1).append(pending_energy_);
    h5::Handle frames = h5::group(checked(H5Gopen2(file, "/frames", H5P_DEFAULT), "open /frames"));
    std::vector<double> times;
    for (const FrameData& f : pending_frames_) {
      write_frame(frames.get(), f);
      times.push_back(f.time);
    }
    Series(frames.get(), "time", -1).append(times);
    pending_history_.clear();
    pending_energy_.clear();
    pending_frames_.clear();
  }

  FrameData frame(const RunView& run) {
    const ParticleState& p = run.particles();
    const size_t n = p.size();
    frame_order(p, order_);
    FrameData f;
    f.time = run.time();
    f.ids.resize(n);
    f.radius.resize(n);
    for (size_t k = 0; k < n; ++k) {
      f.ids[k] = p.node_id[order_[k]];
      f.radius[k] = p.radius[order_[k]];
    }
    auto vectors = [&](const std::vector<Vec3>& values, std::vector<double>& out) {
      out.resize(3 * n);
      for (size_t k = 0; k < n; ++k)
        for (int d = 0; d < 3; ++d) out[3 * k + static_cast<size_t>(d)] = values[order_[k]][d];
    };
    vectors(p.x, f.position);
    vectors(p.v, f.velocity);
    vectors(p.omega, f.angular_velocity);
    vectors(p.force, f.force);
    return f;
  }

  void write_frame(hid_t frames, const FrameData& f) {
    const std::string name = frame_name(frame_count_);
    h5::Handle g =
        h5::group(checked(H5Gcreate2(frames, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "/frames/" + name));
    double_attribute(g.get(), "time", f.time);
    const size_t n = f.ids.size();
    write_array(g.get(), "id", H5T_STD_I32LE, H5T_NATIVE_INT, 1, f.ids.data(), n, "");
    write_array(g.get(), "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, f.radius.data(), n,
                units_.of(Quantity::Length));
    write_array(g.get(), "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, f.position.data(), n,
                units_.of(Quantity::Length));
    write_array(g.get(), "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, f.velocity.data(), n,
                units_.of(Quantity::Velocity));
    write_array(g.get(), "angular_velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, f.angular_velocity.data(), n,
                "rad/" + units_.time);
    write_array(g.get(), "force", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, f.force.data(), n, units_.of(Quantity::Force));
    ++frame_count_;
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
  std::string path_, temporary_;
  UnitLabels units_;
  std::vector<HistoryColumn> columns_;
  long long frame_count_ = 0;
  std::chrono::steady_clock::time_point last_update_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::duration next_gap_ = kFlushEvery;
  std::vector<double> row_;
  std::vector<size_t> order_;
  // The outputs since the last flush, written together at the next.
  std::vector<std::vector<double>> pending_history_, pending_energy_;
  std::vector<FrameData> pending_frames_;
};

}  // namespace

std::unique_ptr<OutputWriter> make_hdf5_writer(const Model& model, const std::string& out_dir,
                                               const std::string& pdamp_version, long long resume_count) {
  return std::make_unique<Hdf5Writer>(model, out_dir, pdamp_version, resume_count);
}

}  // namespace pdamp
