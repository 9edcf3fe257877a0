#pragma once
// The solver's link to the other ranks (solver/rank_link.h) over MPI_COMM_WORLD, counting what it
// sends: the collectives per step and their bytes are the run's communication (docs/scaling.md).
#include <functional>
#include <vector>

#include "parallel/mpi_session.h"
#include "solver/rank_link.h"

namespace pdamp {

/// What one rank has sent through the link so far.
struct LinkTraffic {
  long long collectives = 0;  ///< collective calls (each one message exchange among all ranks), and
                              ///< neighbour exchanges (point to point among the ranks concerned)
  long long bytes = 0;        ///< payload this rank contributed
};

class MpiLink final : public RankLink {
 public:
  explicit MpiLink(const MpiSession& session) : session_(&session) {}
  int rank() const override { return session_->rank(); }
  int ranks() const override { return session_->size(); }
  double max_or_fail(double value, const std::string* failure) override;
  /// Carries `agreement()`'s values (whole numbers >= 0), the largest of every rank's, as agreed().
  void end_step(const std::string* failure) override;
  void set_agreement(std::function<std::vector<double>()> agreement) { agreement_ = std::move(agreement); }
  /// The largest of every rank's agreement values at the last end_step.
  const std::vector<double>& agreed() const { return agreed_; }
  void share_cavity_forces(std::vector<Vec3>& force, const std::vector<int>& owner) override;
  std::vector<double> sum_in_rank_order(const std::vector<double>& values) override;
  RankMessages exchange(const RankMessages& to) override;
  RankMessages exchange_known(const RankMessages& to, const std::vector<size_t>& from_bytes) override;
  RankMessages all_gather(const std::vector<unsigned char>& mine) override;
  RankMessages all_gather_known(const std::vector<unsigned char>& mine, const std::vector<size_t>& sizes) override;
  std::vector<long long> sum_each(const std::vector<long long>& values) override;
  std::vector<double> max_each(const std::vector<double>& values) override;
  const LinkTraffic& traffic() const { return traffic_; }

 private:
  /// The largest value of `mine` (failure code first) over the ranks; throws the first failing
  /// rank's message on every rank when any failed.
  std::vector<double> max_or_throw(std::vector<double> mine, const std::string* failure);

  const MpiSession* session_;
  LinkTraffic traffic_;
  std::function<std::vector<double>()> agreement_;
  std::vector<double> agreed_;
};

}  // namespace pdamp
