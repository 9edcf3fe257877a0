#pragma once
// MPI for the process's lifetime, when it was started by mpirun: initialised (threads funneled:
// only the thread that made it calls MPI) by the first MpiSession and finalised when the last one
// open ends. main() holds one for the whole process, so that a rank's last words (the error it
// prints) come before MPI_Finalize lets mpirun end the job. The
// code builds without MPI (PDAMP_HAVE_MPI undefined): every process is then a single rank.
#include <string>
#include <vector>

namespace pdamp {

/// True when the environment says this process was started by mpirun/mpiexec (OMPI_COMM_WORLD_SIZE
/// of Open MPI, or PMI_SIZE of MPICH's Hydra).
bool started_by_mpirun();
/// The world size mpirun announces, or 0 when not started by it.
int announced_ranks();
/// This process's rank as mpirun announces it, or 0 when not started by it.
int announced_rank();
/// Whether this pdamp was built with MPI.
bool built_with_mpi();
/// Throws InputError when started by mpirun with several processes in a build without MPI: every
/// process would then do all of `command`'s work (`what`: what that would mean, for the message).
void refuse_mpirun_without_mpi(const std::string& command, const std::string& what);

class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool mpi() const { return initialised_; }

  /// Collective: every rank's bytes, in rank order, on rank 0; nothing on the others.
  std::vector<std::vector<unsigned char>> gather(const std::vector<unsigned char>& mine) const;
  /// Collective: rank 0's bytes on every rank.
  std::vector<unsigned char> broadcast(std::vector<unsigned char> bytes) const;
  /// Collective: the element-wise largest of every rank's values.
  std::vector<long long> max(std::vector<long long> values) const;
  /// Collective: every rank's values, in rank order, on every rank.
  std::vector<double> all_gather(const std::vector<double>& mine) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

/// Bytes of a text, and back (for messages).
std::vector<unsigned char> text_bytes(const std::string& text);
std::string bytes_text(const std::vector<unsigned char>& bytes);

}  // namespace pdamp
