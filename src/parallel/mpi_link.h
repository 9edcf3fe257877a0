#pragma once
// The solver's link to the other ranks (solver/rank_link.h) over MPI_COMM_WORLD, counting what it
// sends: the collectives per step and their bytes are the run's communication (docs/scaling.md).
#include "parallel/mpi_session.h"
#include "solver/rank_link.h"

namespace pdamp {

/// What one rank has sent through the link so far.
struct LinkTraffic {
  long long collectives = 0;  ///< collective calls (each one message exchange among all ranks)
  long long bytes = 0;        ///< payload this rank contributed
};

class MpiLink final : public RankLink {
 public:
  explicit MpiLink(const MpiSession& session) : session_(&session) {}
  int rank() const override { return session_->rank(); }
  int ranks() const override { return session_->size(); }
  double max_or_fail(double value, const std::string* failure) override;
  void share_cavity_forces(std::vector<Vec3>& force, const std::vector<int>& owner) override;
  std::vector<double> sum_in_rank_order(const std::vector<double>& values) override;
  const LinkTraffic& traffic() const { return traffic_; }

 private:
  const MpiSession* session_;
  LinkTraffic traffic_;
};

}  // namespace pdamp
