#pragma once
// The MPI side of `pdamp batch`: under mpirun the rows are shared among the ranks (rank r takes
// rows r, r + P, r + 2P, ...) and their results gathered on rank 0, which writes the summary.
// Nothing of MPI is touched unless the process was started by mpirun, and the code builds without
// MPI (PDAMP_HAVE_MPI undefined): then every process is a single rank.
#include <string>
#include <vector>

#include "parallel/mpi_session.h"

namespace pdamp {

/// The ranks of a batch, for its lifetime (MPI initialised and finalised by its session).
class BatchRanks {
 public:
  /// Throws InputError when started by mpirun with several processes in a build without MPI.
  BatchRanks();
  BatchRanks(const BatchRanks&) = delete;
  BatchRanks& operator=(const BatchRanks&) = delete;

  int rank() const { return session_.rank(); }
  int size() const { return session_.size(); }
  bool mpi() const { return session_.mpi(); }

  /// Collective: every rank's `mine`, in rank order, on rank 0; an empty list on the others.
  std::vector<std::string> gather(const std::string& mine) const;
  /// Collective: rank 0's `value` on every rank.
  int broadcast(int value) const;
  /// Collective: true when `ok` is true on every rank.
  bool all(bool ok) const;

 private:
  MpiSession session_;
};

}  // namespace pdamp
