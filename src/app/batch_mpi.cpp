#include "app/batch_mpi.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "core/error.h"

#if PDAMP_HAVE_MPI
#include <mpi.h>
#endif

namespace pdamp {
namespace {

// The world size mpirun announces, or 0 when not started by it.
int announced_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* value = std::getenv(name);
    if (value && *value) return std::max(1, std::atoi(value));
  }
  return 0;
}

}  // namespace

bool started_by_mpirun() { return announced_size() > 0; }

#if PDAMP_HAVE_MPI

BatchRanks::BatchRanks() {
  if (!started_by_mpirun()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

BatchRanks::~BatchRanks() {
  if (initialised_) MPI_Finalize();
}

std::vector<std::string> BatchRanks::gather(const std::string& mine) const {
  if (!initialised_) return {mine};
  const int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<size_t>(size_)), offsets(static_cast<size_t>(size_));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (rank_ == 0) {
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[static_cast<size_t>(r)] = total;
      total += lengths[static_cast<size_t>(r)];
    }
    all.resize(static_cast<size_t>(total));
  }
  MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (rank_ != 0) return {};
  std::vector<std::string> parts;
  for (int r = 0; r < size_; ++r)
    parts.push_back(all.substr(static_cast<size_t>(offsets[static_cast<size_t>(r)]),
                               static_cast<size_t>(lengths[static_cast<size_t>(r)])));
  return parts;
}

int BatchRanks::broadcast(int value) const {
  if (initialised_) MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

bool BatchRanks::all(bool ok) const {
  int mine = ok ? 1 : 0, every = mine;
  if (initialised_) MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return every == 1;
}

#else  // no MPI: one rank, and a clear refusal under mpirun

BatchRanks::BatchRanks() {
  if (announced_size() > 1)
    throw InputError(
        "batch: this pdamp was built without MPI (PDAMP_MPI=OFF or no MPI found), so under mpirun "
        "every process would run every row; run it without mpirun (and -j N for threads)");
}

BatchRanks::~BatchRanks() = default;

std::vector<std::string> BatchRanks::gather(const std::string& mine) const { return {mine}; }
int BatchRanks::broadcast(int value) const { return value; }
bool BatchRanks::all(bool ok) const { return ok; }

#endif

}  // namespace pdamp
