#pragma once
// The fixed blocks the contact work is summed in. The ledger's work totals are sums over every
// contact; a sum's bits depend on its order, so both force passes, serial and threaded, sum each
// block of kBlockParticles consecutive particles (by list entry's particle i) on its own and add
// the blocks in order. The blocks depend only on the lists, never on the thread count.

namespace pdamp {

constexpr int kBlockParticles = 16;

/// The block of particle index `particle` (>= 0; unsigned: a shift, no sign fix-up in the hot loop).
inline int block_of(int particle) {
  return static_cast<int>(static_cast<unsigned>(particle) / static_cast<unsigned>(kBlockParticles));
}

/// The work absorbed in one block's contacts (a negative sum, as the ledger books it).
struct BlockWork {
  double normal = 0.0, tangential = 0.0;
  bool used = false;  ///< a block without entries adds nothing (not even +0.0 to a -0.0)

  void add_to(double& total_normal, double& total_tangential) const {
    if (!used) return;
    total_normal += normal;
    total_tangential += tangential;
  }
};

}  // namespace pdamp
