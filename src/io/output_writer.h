#pragma once
// Writers sit behind one interface and see the run only through read-only views; the schedule
// calls each when its interval comes round.
#include <memory>
#include <string>
#include <vector>

namespace pdamp {

class RunView;

/// How a run ended: results.h5 records it, and the CSVs take their final names on every one.
enum class RunEnd { Finished, Failed, Interrupted };

class OutputWriter {
 public:
  virtual ~OutputWriter() = default;
  /// Simulated time between writes (> 0).
  virtual double interval() const = 0;
  virtual void write(const RunView& run) = 0;
  /// Flushes to disk (called at the end, and when a run fails, so nothing written is lost).
  virtual void flush() = 0;
  /// The run is over (however it ended): flush and put the files in their final form.
  virtual void close(RunEnd /*end*/) { flush(); }
  /// True for a writer that records the schedule itself (the restart writer): it is called after
  /// every other writer due at the same step, so that what it records is the step's final schedule.
  virtual bool records_schedule() const { return false; }
};

/// What a restart needs of one schedule entry (the restart file keeps these).
struct ScheduleEntryState {
  std::string name;
  long long count = 0;    ///< outputs due so far (output k is due at k * interval)
  long long written = 0;  ///< outputs in this run folder's files: `count`, or fewer after a restart into a new folder
  double last_time = -1.0;
};

/// Calls every writer at t = 0 and then whenever its next output time is reached (the first step at
/// or past k * interval, within half a step).
class OutputSchedule {
 public:
  /// `name` identifies the entry in a restart file ("history", "energy", "vtk", "restart", ...).
  void add(std::unique_ptr<OutputWriter> writer, std::string name = "");
  void write_due(const RunView& run);
  /// The entries write_due at this time and step would write (a run over ranks gathers its state
  /// only then, and only what they need).
  std::vector<std::string> due_names(double time, double dt) const;
  /// Writes every writer whose last output is older than now (the final state), then flushes.
  void finish(const RunView& run);
  /// Writes every writer now, its counts kept: a restart's first outputs into a new folder.
  void start_new_folder(const RunView& run);
  void flush();
  /// Closes every writer (OutputWriter::close); called once, on every way a run ends. Throws the
  /// first RunError a writer met, after closing the others.
  void close(RunEnd end);

  /// Every entry's name, output count and last output time, in the order added.
  std::vector<ScheduleEntryState> state() const;
  /// Sets the counts and last times from a restart file; throws InputError unless the entries are
  /// the same (names, in order) as this schedule's. `same_folder`: the run continues in the folder
  /// that holds its files (their outputs so far count); else its new folder holds none yet.
  void restore(const std::vector<ScheduleEntryState>& saved, bool same_folder);

 private:
  struct Entry {
    std::unique_ptr<OutputWriter> writer;
    std::string name;
    long long count = 0;    // outputs due so far
    long long written = 0;  // outputs in this folder's files
    double last_time = -1.0;
  };
  /// Calls every writer for which `wanted(entry)` holds, those recording the schedule last;
  /// `kept_by_restarts`: the output counts among those a restart keeps (`written`).
  template <class Wanted>
  void write_each(const RunView& run, Wanted wanted, bool kept_by_restarts);
  std::vector<Entry> entries_;
};

}  // namespace pdamp
