#pragma once
// The MPI side of `pdamp batch`: under mpirun the rows are shared among the ranks (rank r takes
// rows r, r + P, r + 2P, ...) and their results gathered on rank 0, which writes the summary.
// Nothing of MPI is touched unless the process was started by mpirun, and the code builds without
// MPI (PDAMP_HAVE_MPI undefined): then every process is a single rank.
#include <string>
#include <vector>

namespace pdamp {

/// True when the environment says this process was started by mpirun/mpiexec (OMPI_COMM_WORLD_SIZE
/// of Open MPI, or PMI_SIZE of MPICH's Hydra).
bool started_by_mpirun();

/// The ranks of a batch, for its lifetime: initialises MPI (threads funneled: only the thread that
/// made it calls MPI) when started by mpirun, and finalises it at the end. Only one may exist.
class BatchRanks {
 public:
  /// Throws InputError when started by mpirun with several processes in a build without MPI.
  BatchRanks();
  ~BatchRanks();
  BatchRanks(const BatchRanks&) = delete;
  BatchRanks& operator=(const BatchRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool mpi() const { return initialised_; }

  /// Collective: every rank's `mine`, in rank order, on rank 0; an empty list on the others.
  std::vector<std::string> gather(const std::string& mine) const;
  /// Collective: rank 0's `value` on every rank.
  int broadcast(int value) const;
  /// Collective: true when `ok` is true on every rank.
  bool all(bool ok) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace pdamp
