#include "app/batch_mpi.h"

namespace pdamp {

BatchRanks::BatchRanks() {
  refuse_mpirun_without_mpi("batch", "every process would run every row; run it without mpirun (and -j N for threads)");
}

std::vector<std::string> BatchRanks::gather(const std::string& mine) const {
  std::vector<std::string> parts;
  for (const auto& bytes : session_.gather(text_bytes(mine))) parts.push_back(bytes_text(bytes));
  return parts;
}

int BatchRanks::broadcast(int value) const {
  const auto bytes = session_.broadcast(text_bytes(std::to_string(value)));
  return std::stoi(bytes_text(bytes));
}

bool BatchRanks::all(bool ok) const { return session_.max({ok ? 0LL : 1LL})[0] == 0; }

}  // namespace pdamp
