#include "io/output_writer.h"

#include "core/error.h"
#include "solver/run_view.h"

namespace pdamp {

void OutputSchedule::add(std::unique_ptr<OutputWriter> writer, std::string name) {
  entries_.push_back({std::move(writer), std::move(name), 0, 0, -1.0});
}

template <class Wanted>
void OutputSchedule::write_each(const RunView& run, Wanted wanted, bool kept_by_restarts) {
  // Writers that record the schedule go last; an entry's counts and time are updated before its
  // writer runs, so that what the restart writer records is the state after this step's outputs.
  for (int pass = 0; pass < 2; ++pass)
    for (Entry& e : entries_) {
      if (e.writer->records_schedule() != (pass == 1) || !wanted(e)) continue;
      e.last_time = run.time();
      if (kept_by_restarts) ++e.written;
      // What the restart file records as written must be on disk: a run killed later continues
      // from the files as they are.
      if (pass == 1) flush();
      e.writer->write(run);
    }
}

namespace {

// Output k is due at k * interval; computing it from k avoids drift from repeated addition.
bool entry_due(long long count, double interval, double time, double dt) {
  return time >= static_cast<double>(count) * interval - 0.5 * dt;
}

}  // namespace

void OutputSchedule::write_due(const RunView& run) {
  write_each(
      run,
      [&](Entry& e) {
        const bool is_due = entry_due(e.count, e.writer->interval(), run.time(), run.dt());
        if (is_due) ++e.count;
        return is_due;
      },
      true);
}

std::vector<std::string> OutputSchedule::due_names(double time, double dt) const {
  std::vector<std::string> names;
  for (const Entry& e : entries_)
    if (entry_due(e.count, e.writer->interval(), time, dt)) names.push_back(e.name);
  return names;
}

void OutputSchedule::finish(const RunView& run) {
  // The final state, off the schedule's times: a restart from a file written now drops it again, so
  // that the continued run's files are those of a run that never stopped.
  write_each(
      run, [&](const Entry& e) { return e.last_time < run.time(); }, false);
  flush();
}

void OutputSchedule::start_new_folder(const RunView& run) {
  write_each(
      run, [](const Entry&) { return true; }, true);
}

void OutputSchedule::flush() {
  for (Entry& e : entries_) e.writer->flush();
}

void OutputSchedule::close(RunEnd end) {
  // Every writer gets its close, whatever one of them met (a full disk): the first error is thrown.
  std::string first_error;
  for (Entry& e : entries_) try {
      e.writer->close(end);
    } catch (const RunError& error) {
      if (first_error.empty()) first_error = error.what();
    }
  if (!first_error.empty()) throw RunError(first_error);
}

std::vector<ScheduleEntryState> OutputSchedule::state() const {
  std::vector<ScheduleEntryState> s;
  for (const Entry& e : entries_) s.push_back({e.name, e.count, e.written, e.last_time});
  return s;
}

void OutputSchedule::restore(const std::vector<ScheduleEntryState>& saved, bool same_folder) {
  auto names = [](auto begin, auto end) {
    std::string text;
    for (auto it = begin; it != end; ++it) text += (text.empty() ? "" : ", ") + it->name;
    return "(" + text + ")";
  };
  bool same = saved.size() == entries_.size();
  for (size_t k = 0; same && k < saved.size(); ++k) same = saved[k].name == entries_[k].name;
  if (!same)
    throw InputError("restart: the file's outputs " + names(saved.begin(), saved.end()) + " are not the deck's " +
                     names(entries_.begin(), entries_.end()));
  for (size_t k = 0; k < saved.size(); ++k) {
    entries_[k].count = saved[k].count;
    entries_[k].written = same_folder ? saved[k].written : 0;
    entries_[k].last_time = saved[k].last_time;
  }
}

}  // namespace pdamp
