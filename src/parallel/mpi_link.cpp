#include "parallel/mpi_link.h"

#include <limits>

#include "core/error.h"

#if PDAMP_HAVE_MPI
#include <mpi.h>
#endif

namespace pdamp {

#if PDAMP_HAVE_MPI

std::vector<double> MpiLink::max_or_throw(std::vector<double> mine, const std::string* failure) {
  // The lowest failing rank as the largest code: size - rank.
  mine.insert(mine.begin(), failure ? static_cast<double>(ranks() - rank()) : 0.0);
  std::vector<double> all(mine.size());
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  ++traffic_.collectives;
  traffic_.bytes += static_cast<long long>(mine.size() * sizeof(double));
  if (all[0] == 0.0) return {all.begin() + 1, all.end()};
  const int failed = ranks() - static_cast<int>(all[0]);
  std::string message = failure && rank() == failed ? *failure : std::string();
  long long length = static_cast<long long>(message.size());
  MPI_Bcast(&length, 1, MPI_LONG_LONG, failed, MPI_COMM_WORLD);
  message.resize(static_cast<size_t>(length));
  MPI_Bcast(message.data(), static_cast<int>(length), MPI_CHAR, failed, MPI_COMM_WORLD);
  throw RunError(message);
}

double MpiLink::max_or_fail(double value, const std::string* failure) { return max_or_throw({value}, failure)[0]; }

void MpiLink::end_step(const std::string* failure) {
  agreed_ = max_or_throw(agreement_ ? agreement_() : std::vector<double>{}, failure);
}

void MpiLink::share_cavity_forces(std::vector<Vec3>& force, const std::vector<int>& owner) {
  std::vector<int> counts(static_cast<size_t>(ranks()), 0), offsets(static_cast<size_t>(ranks()), 0);
  for (int r : owner) counts[static_cast<size_t>(r)] += 3;
  for (size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> mine;
  for (size_t c = 0; c < owner.size(); ++c)
    if (owner[c] == rank()) mine.insert(mine.end(), force[c].data(), force[c].data() + 3);
  std::vector<double> all(3 * owner.size());
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  ++traffic_.collectives;
  traffic_.bytes += static_cast<long long>(mine.size() * sizeof(double));
  std::vector<int> next(offsets);
  for (size_t c = 0; c < owner.size(); ++c) {
    int& at = next[static_cast<size_t>(owner[c])];
    force[c] = Vec3(all[static_cast<size_t>(at)], all[static_cast<size_t>(at) + 1], all[static_cast<size_t>(at) + 2]);
    at += 3;
  }
}

std::vector<double> MpiLink::sum_in_rank_order(const std::vector<double>& values) {
  const std::vector<double> all = session_->all_gather(values);
  ++traffic_.collectives;
  traffic_.bytes += static_cast<long long>(values.size() * sizeof(double));
  std::vector<double> sum(values.size(), 0.0);
  for (int r = 0; r < ranks(); ++r)
    for (size_t k = 0; k < values.size(); ++k) sum[k] += all[static_cast<size_t>(r) * values.size() + k];
  return sum;
}

namespace {

/// The displacements of blocks of `counts` laid end to end, and their total.
long long offsets_of(const std::vector<int>& counts, std::vector<int>& offsets) {
  offsets.assign(counts.size(), 0);
  long long total = 0;
  for (size_t r = 0; r < counts.size(); ++r) {
    if (total > std::numeric_limits<int>::max()) throw RunError("a message between ranks passed 2 GiB");
    offsets[r] = static_cast<int>(total);
    total += counts[r];
  }
  if (total > std::numeric_limits<int>::max()) throw RunError("a message between ranks passed 2 GiB");
  return total;
}

int byte_count(const std::vector<unsigned char>& bytes) {
  if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw RunError("a message between ranks passed 2 GiB");
  return static_cast<int>(bytes.size());
}

}  // namespace

RankMessages MpiLink::exchange(const RankMessages& to) {
  const size_t n = static_cast<size_t>(ranks());
  std::vector<int> send_counts(n, 0), receive_counts(n, 0), send_offsets, receive_offsets;
  std::vector<unsigned char> out;
  for (size_t r = 0; r < n; ++r) {
    send_counts[r] = byte_count(to[r]);
    out.insert(out.end(), to[r].begin(), to[r].end());
  }
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  offsets_of(send_counts, send_offsets);
  std::vector<unsigned char> in(static_cast<size_t>(offsets_of(receive_counts, receive_offsets)));
  MPI_Alltoallv(out.data(), send_counts.data(), send_offsets.data(), MPI_UNSIGNED_CHAR, in.data(),
                receive_counts.data(), receive_offsets.data(), MPI_UNSIGNED_CHAR, MPI_COMM_WORLD);
  traffic_.collectives += 2;
  traffic_.bytes += static_cast<long long>(out.size() + n * sizeof(int));
  RankMessages from(n);
  for (size_t r = 0; r < n; ++r)
    from[r].assign(in.begin() + receive_offsets[r], in.begin() + receive_offsets[r] + receive_counts[r]);
  return from;
}

RankMessages MpiLink::exchange_known(const RankMessages& to, const std::vector<size_t>& from_bytes) {
  const size_t n = static_cast<size_t>(ranks());
  RankMessages from(n);
  std::vector<MPI_Request> requests;
  constexpr int kTag = 13;
  for (size_t r = 0; r < n; ++r) {
    if (from_bytes[r] == 0) continue;
    from[r].resize(from_bytes[r]);
    requests.emplace_back();
    MPI_Irecv(from[r].data(), byte_count(from[r]), MPI_UNSIGNED_CHAR, static_cast<int>(r), kTag, MPI_COMM_WORLD,
              &requests.back());
  }
  for (size_t r = 0; r < n; ++r) {
    if (to[r].empty()) continue;
    requests.emplace_back();
    MPI_Isend(to[r].data(), byte_count(to[r]), MPI_UNSIGNED_CHAR, static_cast<int>(r), kTag, MPI_COMM_WORLD,
              &requests.back());
    traffic_.bytes += static_cast<long long>(to[r].size());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  ++traffic_.collectives;
  return from;
}

RankMessages MpiLink::all_gather(const std::vector<unsigned char>& mine) {
  const size_t n = static_cast<size_t>(ranks());
  int count = byte_count(mine);
  std::vector<int> counts(n, 0), offsets;
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<unsigned char> all(static_cast<size_t>(offsets_of(counts, offsets)));
  MPI_Allgatherv(mine.data(), count, MPI_UNSIGNED_CHAR, all.data(), counts.data(), offsets.data(), MPI_UNSIGNED_CHAR,
                 MPI_COMM_WORLD);
  traffic_.collectives += 2;
  traffic_.bytes += static_cast<long long>(mine.size() + sizeof(int));
  RankMessages from(n);
  for (size_t r = 0; r < n; ++r) from[r].assign(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return from;
}

RankMessages MpiLink::all_gather_known(const std::vector<unsigned char>& mine, const std::vector<size_t>& sizes) {
  const size_t n = static_cast<size_t>(ranks());
  std::vector<int> counts(n, 0), offsets;
  for (size_t r = 0; r < n; ++r) {
    if (sizes[r] > static_cast<size_t>(std::numeric_limits<int>::max()))
      throw RunError("a message between ranks passed 2 GiB");
    counts[r] = static_cast<int>(sizes[r]);
  }
  if (mine.size() != sizes[static_cast<size_t>(rank())])
    throw RunError("a rank's share of an exchange has the wrong size");
  std::vector<unsigned char> all(static_cast<size_t>(offsets_of(counts, offsets)));
  MPI_Allgatherv(mine.data(), byte_count(mine), MPI_UNSIGNED_CHAR, all.data(), counts.data(), offsets.data(),
                 MPI_UNSIGNED_CHAR, MPI_COMM_WORLD);
  ++traffic_.collectives;
  traffic_.bytes += static_cast<long long>(mine.size());
  RankMessages from(n);
  for (size_t r = 0; r < n; ++r) from[r].assign(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return from;
}

std::vector<long long> MpiLink::sum_each(const std::vector<long long>& values) {
  std::vector<long long> sum(values.size());
  MPI_Allreduce(values.data(), sum.data(), static_cast<int>(values.size()), MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  ++traffic_.collectives;
  traffic_.bytes += static_cast<long long>(values.size() * sizeof(long long));
  return sum;
}

std::vector<double> MpiLink::max_each(const std::vector<double>& values) {
  std::vector<double> largest(values.size());
  MPI_Allreduce(values.data(), largest.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  ++traffic_.collectives;
  traffic_.bytes += static_cast<long long>(values.size() * sizeof(double));
  return largest;
}

#else  // no MPI: the only rank

double MpiLink::max_or_fail(double value, const std::string* failure) {
  if (failure) throw RunError(*failure);
  return value;
}
void MpiLink::end_step(const std::string* failure) {
  if (failure) throw RunError(*failure);
  agreed_ = agreement_ ? agreement_() : std::vector<double>{};
}
void MpiLink::share_cavity_forces(std::vector<Vec3>&, const std::vector<int>&) {}
std::vector<double> MpiLink::sum_in_rank_order(const std::vector<double>& values) { return values; }
RankMessages MpiLink::exchange(const RankMessages& to) { return to; }
RankMessages MpiLink::exchange_known(const RankMessages& to, const std::vector<size_t>&) { return to; }
RankMessages MpiLink::all_gather(const std::vector<unsigned char>& mine) { return {mine}; }
RankMessages MpiLink::all_gather_known(const std::vector<unsigned char>& mine, const std::vector<size_t>&) {
  return {mine};
}
std::vector<long long> MpiLink::sum_each(const std::vector<long long>& values) { return values; }
std::vector<double> MpiLink::max_each(const std::vector<double>& values) { return values; }

#endif

}  // namespace pdamp
