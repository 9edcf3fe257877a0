#include "parallel/mpi_link.h"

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

#endif

}  // namespace pdamp
