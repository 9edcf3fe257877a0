#include "parallel/mpi_session.h"

#include <algorithm>
#include <cstdlib>

#include "core/error.h"

#if PDAMP_HAVE_MPI
#include <mpi.h>
#endif

namespace pdamp {

int announced_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* value = std::getenv(name);
    if (value && *value) return std::max(1, std::atoi(value));
  }
  return 0;
}

int announced_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK"}) {
    const char* value = std::getenv(name);
    if (value && *value) return std::max(0, std::atoi(value));
  }
  return 0;
}

bool started_by_mpirun() { return announced_ranks() > 0; }

void refuse_mpirun_without_mpi(const std::string& command, const std::string& what) {
  if (!built_with_mpi() && announced_ranks() > 1)
    throw InputError(command + ": this pdamp was built without MPI (PDAMP_MPI=OFF or no MPI found), so under mpirun " +
                     what);
}

std::vector<unsigned char> text_bytes(const std::string& text) { return {text.begin(), text.end()}; }
std::string bytes_text(const std::vector<unsigned char>& bytes) { return {bytes.begin(), bytes.end()}; }

#if PDAMP_HAVE_MPI

bool built_with_mpi() { return true; }

namespace {
int open_sessions = 0;  // the first session initialises MPI and the last one finalises it
}  // namespace

MpiSession::MpiSession() {
  if (!started_by_mpirun()) return;
  if (open_sessions++ == 0) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (initialised_ && --open_sessions == 0) MPI_Finalize();
}

std::vector<std::vector<unsigned char>> MpiSession::gather(const std::vector<unsigned char>& mine) const {
  if (!initialised_) return {mine};
  // Counts as 64-bit in a first message; the data in chunks MPI's int counts can hold.
  const long long length = static_cast<long long>(mine.size());
  std::vector<long long> lengths(static_cast<size_t>(size_));
  MPI_Gather(&length, 1, MPI_LONG_LONG, lengths.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<std::vector<unsigned char>> parts;
  if (rank_ == 0) {
    parts.resize(static_cast<size_t>(size_));
    parts[0] = mine;
    for (int r = 1; r < size_; ++r) {
      std::vector<unsigned char>& part = parts[static_cast<size_t>(r)];
      part.resize(static_cast<size_t>(lengths[static_cast<size_t>(r)]));
      constexpr size_t kChunk = 1u << 30;
      for (size_t at = 0; at < part.size(); at += kChunk)
        MPI_Recv(part.data() + at, static_cast<int>(std::min(kChunk, part.size() - at)), MPI_UNSIGNED_CHAR, r, 0,
                 MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
  } else {
    constexpr size_t kChunk = 1u << 30;
    for (size_t at = 0; at < mine.size(); at += kChunk)
      MPI_Send(mine.data() + at, static_cast<int>(std::min(kChunk, mine.size() - at)), MPI_UNSIGNED_CHAR, 0, 0,
               MPI_COMM_WORLD);
  }
  return parts;
}

std::vector<unsigned char> MpiSession::broadcast(std::vector<unsigned char> bytes) const {
  if (!initialised_) return bytes;
  long long length = static_cast<long long>(bytes.size());
  MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  bytes.resize(static_cast<size_t>(length));
  constexpr size_t kChunk = 1u << 30;
  for (size_t at = 0; at < bytes.size(); at += kChunk)
    MPI_Bcast(bytes.data() + at, static_cast<int>(std::min(kChunk, bytes.size() - at)), MPI_UNSIGNED_CHAR, 0,
              MPI_COMM_WORLD);
  return bytes;
}

std::vector<long long> MpiSession::max(std::vector<long long> values) const {
  if (initialised_)
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  return values;
}

std::vector<double> MpiSession::all_gather(const std::vector<double>& mine) const {
  if (!initialised_) return mine;
  std::vector<double> all(mine.size() * static_cast<size_t>(size_));
  MPI_Allgather(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), static_cast<int>(mine.size()),
                MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

#else  // no MPI: one rank

bool built_with_mpi() { return false; }
MpiSession::MpiSession() = default;
MpiSession::~MpiSession() = default;
std::vector<std::vector<unsigned char>> MpiSession::gather(const std::vector<unsigned char>& mine) const {
  return {mine};
}
std::vector<unsigned char> MpiSession::broadcast(std::vector<unsigned char> bytes) const { return bytes; }
std::vector<long long> MpiSession::max(std::vector<long long> values) const { return values; }
std::vector<double> MpiSession::all_gather(const std::vector<double>& mine) const { return mine; }

#endif

}  // namespace pdamp
